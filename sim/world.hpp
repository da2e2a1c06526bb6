#pragma once
// The ODE world of the work cell: table plane, objects, static walls, and the kinematic end
// effector carrying the tactile dome (sphere + cylinder behind it). SI units, table frame T.
//
// The world only steps physics; the arm's motion comes from outside (set_end_effector_motion
// before each step). Ground truth (object poses, sensor forces) is for the harness and metrics.
#include <ode/ode.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.hpp"
#include "sim/cell_snapshot.hpp"
#include "sim/scene.hpp"

namespace c2f::sim {

/// Initialises ODE once per process and per thread (safe to call repeatedly).
void ensure_ode_initialised();

/// Contact diagnostics of the last step.
struct ContactStats {
  /// Deepest penetration among object/table/wall/object contacts (metres).
  double max_penetration_m = 0;
  /// Which pair: "'cuboid' and the table" (empty when there was no such contact).
  std::string deepest_pair() const;
  int deepest_object = -1;
  /// -1 table, -2 wall, else an object index.
  int deepest_other = -1;
  std::vector<std::string> const* names = nullptr;
  /// Deepest penetration of the dome into an object (metres).
  double max_sensor_penetration_m = 0;
  /// Deepest overlap of the end effector with a wall (metres; walls do not stop it).
  double max_sensor_wall_penetration_m = 0;
  int sensor_contacts = 0;
  /// Contact joints between objects and the table, walls or other objects.
  int object_contacts = 0;
  /// Total contact force on the end effector from objects, table frame (N).
  Eigen::Vector3d sensor_force_n = Eigen::Vector3d::Zero();
};

class World {
 public:
  World(const Scene& scene, const std::vector<PlacedObject>& objects);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Places the end effector at `flange_now` with the velocity that reaches `flange_next` after
  /// one step. Call before every step.
  void set_end_effector_motion(const geometry::Pose4& flange_now, const geometry::Pose4& flange_next);
  /// Advances physics by one step of step_s().
  void step();

  double time_s() const { return time_s_; }
  double step_s() const { return step_s_; }
  std::uint64_t steps() const { return steps_; }

  std::size_t object_count() const { return objects_.size(); }
  const std::string& object_name(std::size_t i) const { return objects_[i]->name; }
  const ObjectSpec& object_spec(std::size_t i) const { return objects_[i]->spec; }
  /// Ground truth: the pose of object i's body frame O in the table frame, and its planar pose.
  Eigen::Isometry3d object_isometry(std::size_t i) const;
  geometry::Pose2 object_pose(std::size_t i) const;
  Eigen::Vector3d object_linear_velocity(std::size_t i) const;
  Eigen::Vector3d object_angular_velocity(std::size_t i) const;
  /// True if object i's state (position, rotation, velocities) is bit for bit what it was after
  /// the step before the last one: a sleeping object (ODE auto-disable), unless teleported. The
  /// physics monitor skips such objects: their state has been checked already.
  bool object_unchanged_by_last_step(std::size_t i) const { return objects_.at(i)->unchanged; }
  /// Teleports object i (at rest) to a planar pose on the table.
  void set_object_pose(std::size_t i, const geometry::Pose2& pose);

  const ContactStats& contact_stats() const { return stats_; }
  const geometry::Pose4& flange() const { return flange_; }
  Eigen::Isometry3d X_TableSensor() const;
  const TableSpec& table() const { return table_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const TactileSpec& tactile() const { return tactile_; }

  /// A copy of the geometry for the renderers.
  CellSnapshot snapshot() const;

 private:
  enum class Kind { kTable, kWall, kObject, kSensor };
  struct GeomTag {
    Kind kind;
    int object_index;
  };
  struct Body {
    std::string name;
    ObjectSpec spec;
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    double com_height_m = 0;  ///< body frame origin above O
    std::vector<double> planes, points;
    std::vector<unsigned> polygons;
    /// Prisms: the bottom vertices whose table contacts carry the body while it rests flat
    /// (flat_support_vertices); empty to keep every contact.
    std::vector<int> flat_support;
    GeomTag tag{Kind::kObject, 0};
    /// The body's position, rotation, linear and angular velocity after the last step.
    std::array<dReal, 21> state_after_step{};
    bool unchanged = false;
  };

  /// A colliding pair found by the space, object geom first: its contact geoms are
  /// contact_geoms_[first, first + count), or count < 0 if the object was asleep and the pair
  /// was left for after the pass (it is collided only if the object has woken meanwhile).
  struct PendingPair {
    dGeomID object_geom;
    dGeomID other_geom;
    std::size_t first;
    int count;
  };
  static constexpr int kMaxContactsPerPair = 8;

  static void near_callback(void* data, dGeomID a, dGeomID b);
  /// The space's callback: wakes objects the sensor or another object touches and queues the pair.
  void collide_pair(dGeomID a, dGeomID b);
  /// The dome's contact with prism `b` (a convex geom) in closed form (sphere_prism_contact.hpp),
  /// as dCollide would give it: writes cg[0] and returns 1, or returns 0.
  int collide_dome_prism(const Body& b, dContactGeom* cg) const;
  /// Creates the contact joints of one pair (object geom `ga` first) and updates stats_.
  void add_contacts(dGeomID ga, dGeomID gb, const dContactGeom* cg, int n);
  /// True if the table contacts cg[0, n) of prism `b` are its bottom vertices in order, every one
  /// of them (are_bottom_vertices): the prism rests flat, so b.flat_support alone can carry it.
  bool rests_flat(const Body& b, const dContactGeom* cg, int n) const;
  void add_object(const PlacedObject& placed, int index);

  double step_s_;
  double time_s_ = 0;
  std::uint64_t steps_ = 0;
  TableSpec table_;
  std::vector<Wall> walls_;
  TactileSpec tactile_;
  geometry::Pose4 flange_;
  /// The last `next` flange pose and its dome centre: the next call's `now` is usually it.
  geometry::Pose4 next_flange_{std::nan(""), 0, 0, 0};
  Eigen::Vector3d p_next_dome_ = Eigen::Vector3d::Zero();

  dWorldID world_ = nullptr;
  /// This world's own stepping implementation: ODE's default one is shared by every world of
  /// the process, so worlds stepped on different threads (c2f experiment --jobs) would race.
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dBodyID sensor_body_ = nullptr;
  dGeomID dome_ = nullptr;
  std::vector<std::unique_ptr<Body>> objects_;
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<GeomTag>> static_tags_;
  GeomTag table_tag_{Kind::kTable, -1};
  GeomTag sensor_tag_{Kind::kSensor, -1};

  static constexpr int kMaxSensorFeedback = 64;
  std::array<dJointFeedback, kMaxSensorFeedback> feedback_{};
  int feedback_count_ = 0;
  // Per-step scratch, kept to avoid allocating every step.
  std::vector<PendingPair> pairs_;
  std::vector<dContactGeom> contact_geoms_;
  std::size_t contact_geom_count_ = 0;
  ContactStats stats_;
};

}  // namespace c2f::sim
