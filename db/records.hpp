#pragma once
// Plain records written to and read from the trial database. Units are the database's:
// millimetres, degrees, seconds (docs/design.md §7, §9). Planar poses are in the table frame.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace c2f::db {

/// A planar pose in the table frame: x, y in mm, theta in degrees.
struct PlanarPoseMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double theta_deg = 0.0;
};

/// One invocation of a c2f command that runs trials (`c2f run`, `demo`, `experiment`).
struct RunInfo {
  std::string command;     ///< the command line
  std::string tree_file;   ///< may be empty
  std::string tree_xml;    ///< the tree's XML as loaded, may be empty
  std::string scene_file;  ///< may be empty
  std::string scene_xml;
  std::string backend = "sim";  ///< sim | mg400 | none
  std::optional<std::int64_t> seed;
  std::string version;     ///< c2f version; empty → the library's build version
  std::string started_at;  ///< ISO 8601 UTC; empty → now
  std::string realism;     ///< the simulator's realism profile; empty → NULL (real robot)
};

/// What is known about a trial before it runs.
struct TrialInfo {
  int trial_index = -1;                  ///< unique within its run; < 0: the run's next free index
  std::string method;                    ///< coarse | single | multi | task | ...
  std::string object;                    ///< catalogue name
  std::optional<int> position_index;     ///< the protocol's initial position, if any
  std::optional<int> orientation_index;  ///< the protocol's initial orientation, if any
  std::optional<std::int64_t> seed;
  /// The object's outline in its own frame (mm), counter-clockwise; empty if unknown.
  std::vector<std::pair<double, double>> outline_mm;
  std::optional<PlanarPoseMm> initial;
  std::optional<PlanarPoseMm> target;
};

/// How a trial ended.
enum class TrialStatus { kSuccess, kFailure, kFault, kAborted };
std::string to_string(TrialStatus status);
/// Parses "success" | "failure" | "fault" | "aborted"; nullopt otherwise.
std::optional<TrialStatus> parse_trial_status(const std::string& text);

/// What is known about a trial after it ran.
struct TrialResult {
  std::optional<PlanarPoseMm> final_pose;  ///< ground truth in sim, tracked on a real robot
  std::optional<double> error_x_mm;        ///< signed, final − target
  std::optional<double> error_y_mm;
  std::optional<double> error_theta_deg;  ///< modulo symmetry; nullopt where undefined
  TrialStatus status = TrialStatus::kSuccess;
  std::string reason;  ///< why it failed / faulted; may be empty
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::int64_t ticks = 0;
  std::int64_t pushes = 0;
};

/// One object of a trial (table trial_objects): a multi-object task has one per scene object.
struct ObjectResult {
  int index = 0;                                      ///< the scene's <Object> order, 0-based
  std::string name;                                   ///< instance name
  std::string type;                                   ///< catalogue name
  std::vector<std::pair<double, double>> outline_mm;  ///< object frame, counter-clockwise
  std::optional<PlanarPoseMm> initial;
  std::optional<PlanarPoseMm> target;
  std::optional<PlanarPoseMm> final_pose;
  std::optional<double> error_x_mm, error_y_mm, error_theta_deg;  ///< final − target
  std::optional<bool> inside_box;                                 ///< nullopt: the scene has no box
  std::optional<std::string> moved_by;                            ///< subtree path whose pushes moved it most
};

/// One status change of one tree node (the engine's Transition, with statuses as names).
struct TransitionRow {
  double time_s = 0.0;
  std::uint16_t uid = 0;
  std::string path;      ///< e.g. BoxPacking/PushToPose#2/PushStage3
  std::string type;      ///< node type id, e.g. PushStage3
  std::string previous;  ///< IDLE | RUNNING | SUCCESS | FAILURE | SKIPPED
  std::string current;
};

/// One execution of a skill, from its start to its end.
struct SkillEvent {
  std::string path;          ///< the node's full path
  std::string skill;         ///< node type id
  std::optional<int> stage;  ///< 1..3 for the pushing stages
  double start_time_s = 0.0;
  std::optional<double> end_time_s;  ///< nullopt if still running when the trial ended
  std::string result = "success";    ///< success | failure | halted | fault | running
  std::string details;               ///< reason or JSON
};

/// A vision estimate of an object's pose beside the ground truth (Table II).
struct Localisation {
  double time_s = 0.0;
  std::string kind = "coarse";  ///< coarse | relocalise
  double estimate_x_mm = 0.0;
  double estimate_y_mm = 0.0;
  std::optional<double> estimate_theta_deg;  ///< nullopt: orientation undefined (N/A)
  std::optional<PlanarPoseMm> truth;
  std::optional<double> error_theta_deg;  ///< estimate − truth modulo symmetry
};

/// One point of a trial's trajectory.
struct Sample {
  double time_s = 0.0;
  double ee_x_mm = 0.0, ee_y_mm = 0.0, ee_z_mm = 0.0, ee_r_deg = 0.0;
  std::optional<PlanarPoseMm> object;  ///< object pose (ground truth in sim)
  int stage = 0;                       ///< 0 none, 1..3 pushing stage
  std::optional<int> object_index;     ///< which ObjectResult `object` is (multi-object trials)
  std::optional<double> contact_depth_mm;
  std::optional<double> contact_angle_deg;
};

}  // namespace c2f::db
