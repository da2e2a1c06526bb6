#include "sim/world.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "geometry/units.hpp"
#include "sim/flat_support.hpp"
#include "sim/shape_mesh.hpp"
#include "sim/sphere_prism_contact.hpp"

namespace c2f::sim {

namespace {

/// Contacts slipping faster than this are treated as sliding.
constexpr double kSlidingSpeed_m_s = 5e-4;

/// ODE space categories: the space hands the callback only pairs where one geom's category is in
/// the other's collide bits, so table/wall pairs (static, they exert nothing on each other) and
/// table/sensor pairs (the dome grazes the table at push height; the table does not act on a
/// kinematic body) never reach it. Walls still meet the sensor: the monitor reports that.
constexpr unsigned long kTableCategory = 1, kWallCategory = 2, kObjectCategory = 4, kSensorCategory = 8;
constexpr unsigned long kTableCollides = kObjectCategory;
constexpr unsigned long kWallCollides = kObjectCategory | kSensorCategory;
constexpr unsigned long kObjectCollides = kTableCategory | kWallCategory | kObjectCategory | kSensorCategory;
constexpr unsigned long kSensorCollides = kWallCategory | kObjectCategory;

void set_bits(dGeomID g, unsigned long category, unsigned long collides) {
  dGeomSetCategoryBits(g, category);
  dGeomSetCollideBits(g, collides);
}

struct OdeProcess {
  OdeProcess() { dInitODE2(0); }
  ~OdeProcess() { dCloseODE(); }
};

struct OdeThread {
  OdeThread() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~OdeThread() { dCleanupODEAllDataForThread(); }
};

void set_rotation_z(dBodyID body, double yaw) {
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, yaw);
  dBodySetRotation(body, R);
}

/// Mass properties of a uniform prism over a convex CCW footprint centred on its centroid.
void prism_mass(dMass& m, const std::vector<Eigen::Vector2d>& fp, double height, double mass) {
  double area = 0, ixx = 0, iyy = 0;  // second moments of area about the centroid
  for (std::size_t i = 0; i < fp.size(); ++i) {
    const Eigen::Vector2d& a = fp[i];
    const Eigen::Vector2d& b = fp[(i + 1) % fp.size()];
    const double c = a.x() * b.y() - b.x() * a.y();
    area += c / 2;
    ixx += c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12;
    iyy += c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12;
  }
  const double per_area = mass / area;
  const double h2 = height * height / 12;
  dMassSetZero(&m);
  m.mass = mass;
  m.I[0] = per_area * ixx + mass * h2;  // about x: y^2 + z^2
  m.I[5] = per_area * iyy + mass * h2;  // about y
  m.I[10] = per_area * (ixx + iyy);     // about z
}

}  // namespace

void ensure_ode_initialised() {
  static const OdeProcess process;
  thread_local const OdeThread thread;
  (void)process;
  (void)thread;
}

World::World(const Scene& scene, const std::vector<PlacedObject>& objects)
    : step_s_(scene.step_s),
      table_(scene.table),
      walls_(scene.walls),
      tactile_(scene.tactile),
      flange_(scene.arm.home) {
  ensure_ode_initialised();
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0, 0, -9.81);
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-6);
  dWorldSetQuickStepNumIterations(world_, scene.solver_iterations);
  dWorldSetContactSurfaceLayer(world_, 0.0002);
  dWorldSetContactMaxCorrectingVel(world_, 0.5);
  // Objects at rest sleep (ODE auto-disable) until something touches them: a resting object
  // costs no solver time, and it cannot creep.
  dWorldSetAutoDisableFlag(world_, 1);
  dWorldSetAutoDisableLinearThreshold(world_, 0.001);
  dWorldSetAutoDisableAngularThreshold(world_, 0.01);
  dWorldSetAutoDisableSteps(world_, 100);
  dWorldSetAutoDisableTime(world_, 0);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);

  dGeomID table = dCreatePlane(space_, 0, 0, 1, 0);
  dGeomSetData(table, &table_tag_);
  set_bits(table, kTableCategory, kTableCollides);

  for (const Wall& w : walls_) {
    dGeomID g = dCreateBox(space_, w.length_m, w.thickness_m, w.height_m);
    dGeomSetPosition(g, w.pose.x_m, w.pose.y_m, w.height_m / 2);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, w.pose.theta_rad);
    dGeomSetRotation(g, R);
    static_tags_.push_back(std::make_unique<GeomTag>(GeomTag{Kind::kWall, -1}));
    dGeomSetData(g, static_tags_.back().get());
    set_bits(g, kWallCategory, kWallCollides);
  }

  for (std::size_t i = 0; i < objects.size(); ++i) add_object(objects[i], static_cast<int>(i));

  // The end effector: kinematic body in the sensor frame S; dome sphere at the origin, a
  // cylinder (the sensor's body) behind it along -x_S.
  sensor_body_ = dBodyCreate(world_);
  dBodySetKinematic(sensor_body_);
  const double R = tactile_.dome_radius_m;
  dome_ = dCreateSphere(space_, R);
  dGeomSetBody(dome_, sensor_body_);
  dGeomSetData(dome_, &sensor_tag_);
  set_bits(dome_, kSensorCategory, kSensorCollides);
  const double body_len = 0.03;
  dGeomID shaft = dCreateCylinder(space_, R, body_len);
  dGeomSetBody(shaft, sensor_body_);
  dGeomSetData(shaft, &sensor_tag_);
  set_bits(shaft, kSensorCategory, kSensorCollides);
  dMatrix3 Ry;
  dRFromAxisAndAngle(Ry, 0, 1, 0, geometry::kPi / 2);  // cylinder axis z -> x
  dGeomSetOffsetRotation(shaft, Ry);
  dGeomSetOffsetPosition(shaft, -body_len / 2, 0, 0);
  set_end_effector_motion(flange_, flange_);
}

World::~World() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // destroys the geoms it holds
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

void World::add_object(const PlacedObject& placed, int index) {
  auto b = std::make_unique<Body>();
  b->name = placed.name;
  b->spec = placed.spec;
  b->tag = {Kind::kObject, index};
  b->state_after_step.fill(std::nan(""));
  const ObjectSpec& s = b->spec;
  b->body = dBodyCreate(world_);
  dMass m;
  if (s.shape == ShapeKind::kBox) {
    b->geom = dCreateBox(space_, s.size_x_m, s.size_y_m, s.height_m);
    dMassSetBoxTotal(&m, s.mass_kg, s.size_x_m, s.size_y_m, s.height_m);
    b->com_height_m = s.height_m / 2;
  } else if (s.is_prism()) {
    // Convex hull data in the body frame (centre of mass at the prism's middle).
    const double hz = s.height_m / 2;
    for (const auto& v : s.footprint_m) b->points.insert(b->points.end(), {v.x(), v.y(), -hz});
    for (const auto& v : s.footprint_m) b->points.insert(b->points.end(), {v.x(), v.y(), hz});
    const unsigned n = static_cast<unsigned>(s.footprint_m.size());
    b->planes.insert(b->planes.end(), {0, 0, 1, hz, 0, 0, -1, hz});
    b->polygons.push_back(n);
    for (unsigned k = 0; k < n; ++k) b->polygons.push_back(n + k);
    b->polygons.push_back(n);
    for (unsigned k = n; k-- > 0;) b->polygons.push_back(k);
    for (unsigned k = 0; k < n; ++k) {
      const Eigen::Vector2d& p = s.footprint_m[k];
      const Eigen::Vector2d& q = s.footprint_m[(k + 1) % n];
      const Eigen::Vector2d e = (q - p).normalized();
      const Eigen::Vector2d nrm(e.y(), -e.x());
      b->planes.insert(b->planes.end(), {nrm.x(), nrm.y(), 0, nrm.dot(p)});
      b->polygons.insert(b->polygons.end(), {4u, k, (k + 1) % n, n + (k + 1) % n, n + k});
    }
    b->geom = dCreateConvex(space_, b->planes.data(), static_cast<unsigned>(b->planes.size() / 4), b->points.data(),
                            2 * n, b->polygons.data());
    prism_mass(m, s.footprint_m, s.height_m, s.mass_kg);
    b->com_height_m = hz;
    b->flat_support = flat_support_vertices(s.footprint_m);
  } else if (s.shape == ShapeKind::kCylinder) {
    b->geom = dCreateCylinder(space_, s.radius_m, s.height_m);
    dMassSetCylinderTotal(&m, s.mass_kg, 3, s.radius_m, s.height_m);
    b->com_height_m = s.height_m / 2;
  } else {
    b->geom = dCreateSphere(space_, s.radius_m);
    dMassSetSphereTotal(&m, s.mass_kg, s.radius_m);
    b->com_height_m = s.radius_m;
  }
  dBodySetMass(b->body, &m);
  dGeomSetBody(b->geom, b->body);
  dGeomSetData(b->geom, &b->tag);
  set_bits(b->geom, kObjectCategory, kObjectCollides);
  names_.push_back(b->name);
  objects_.push_back(std::move(b));
  set_object_pose(static_cast<std::size_t>(index), placed.pose);
}

void World::set_object_pose(std::size_t i, const geometry::Pose2& pose) {
  Body& b = *objects_.at(i);
  dBodySetPosition(b.body, pose.x_m, pose.y_m, b.com_height_m);
  set_rotation_z(b.body, pose.theta_rad);
  dBodySetLinearVel(b.body, 0, 0, 0);
  dBodySetAngularVel(b.body, 0, 0, 0);
  dBodyEnable(b.body);
  b.unchanged = false;  // the monitor must look at the new pose
}

Eigen::Isometry3d World::object_isometry(std::size_t i) const {
  const Body& b = *objects_.at(i);
  const dReal* p = dBodyGetPosition(b.body);
  const dReal* R = dBodyGetRotation(b.body);  // row-major 3x4
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d rot;
  rot << R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10];
  X.linear() = rot;
  const Eigen::Vector3d com(p[0], p[1], p[2]);
  if (b.spec.shape == ShapeKind::kSphere) {
    // A sphere rolls: O stays straight below its centre, upright, turned by the body's heading.
    const double yaw = std::atan2(rot(1, 0), rot(0, 0));
    X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() = com - Eigen::Vector3d(0, 0, b.com_height_m);
    return X;
  }
  // O sits below the centre of mass along the body's z axis.
  X.translation() = com - rot.col(2) * b.com_height_m;
  return X;
}

geometry::Pose2 World::object_pose(std::size_t i) const {
  const Eigen::Isometry3d X = object_isometry(i);
  const Eigen::Vector3d x_axis = X.linear().col(0);
  return {X.translation().x(), X.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

Eigen::Vector3d World::object_linear_velocity(std::size_t i) const {
  const dReal* v = dBodyGetLinearVel(objects_.at(i)->body);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d World::object_angular_velocity(std::size_t i) const {
  const dReal* w = dBodyGetAngularVel(objects_.at(i)->body);
  return {w[0], w[1], w[2]};
}

Eigen::Isometry3d World::X_TableSensor() const { return sensor_frame(flange_, tactile_.p_FlangeDomeCentre_m); }

void World::set_end_effector_motion(const geometry::Pose4& now, const geometry::Pose4& next) {
  flange_ = now;
  // Each step's `now` is the previous step's `next`: reuse its dome centre (compared bit for
  // bit, so the result is the same as computing it again).
  const Eigen::Vector3d p = std::memcmp(&now, &next_flange_, sizeof now) == 0
                                ? p_next_dome_
                                : Eigen::Vector3d(sensor_frame(now, tactile_.p_FlangeDomeCentre_m).translation());
  next_flange_ = next;
  p_next_dome_ = sensor_frame(next, tactile_.p_FlangeDomeCentre_m).translation();
  const Eigen::Vector3d v = (p_next_dome_ - p) / step_s_;
  dBodySetPosition(sensor_body_, p.x(), p.y(), p.z());
  set_rotation_z(sensor_body_, now.r_rad);
  dBodySetLinearVel(sensor_body_, v.x(), v.y(), v.z());
  dBodySetAngularVel(sensor_body_, 0, 0, (next.r_rad - now.r_rad) / step_s_);
}

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide_pair(a, b); }

void World::collide_pair(dGeomID ga, dGeomID gb) {
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(ga));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(gb));
  const bool a_obj = ta->kind == Kind::kObject, b_obj = tb->kind == Kind::kObject;
  if (!a_obj && !b_obj) {
    // Static and kinematic geoms exert nothing on each other, but the end effector driving
    // into a wall is a failure the monitor reports.
    const bool sensor_wall = (ta->kind == Kind::kSensor && tb->kind == Kind::kWall) ||
                             (ta->kind == Kind::kWall && tb->kind == Kind::kSensor);
    dContactGeom c;
    if (sensor_wall && dCollide(ga, gb, 1, &c, sizeof(dContactGeom)) > 0)
      stats_.max_sensor_wall_penetration_m = std::max(stats_.max_sensor_wall_penetration_m, c.depth);
    return;
  }
  // Order so that `ga` is an object.
  if (!a_obj) std::swap(ga, gb);
  const auto* t_other = static_cast<const GeomTag*>(dGeomGetData(gb));
  const Body& oa = *objects_[static_cast<std::size_t>(static_cast<const GeomTag*>(dGeomGetData(ga))->object_index)];
  // A sleeping object on the table or against a wall: its contacts only matter if something
  // wakes it later in this pass (ODE builds islands from awake bodies only, and a sleeping body
  // has not moved since its penetration was last checked), so the pair waits in the queue and
  // is collided after the pass only then. (ODE 0.16's simple space visits an object's pairs with
  // the table and walls after those with the sensor and other objects, so this never defers a
  // contact that is used; the queue keeps the result right whatever the order.)
  if ((t_other->kind == Kind::kTable || t_other->kind == Kind::kWall) && !dBodyIsEnabled(oa.body)) {
    pairs_.push_back({ga, gb, 0, -1});
    return;
  }
  if (contact_geoms_.size() < contact_geom_count_ + kMaxContactsPerPair)
    contact_geoms_.resize(contact_geom_count_ + kMaxContactsPerPair);
  dContactGeom* cg = contact_geoms_.data() + contact_geom_count_;
  const int n = gb == dome_ && dGeomGetClass(ga) == dConvexClass
                    ? collide_dome_prism(oa, cg)
                    : dCollide(ga, gb, kMaxContactsPerPair, cg, sizeof(dContactGeom));
  if (n == 0) return;
  if (t_other->kind == Kind::kSensor || t_other->kind == Kind::kObject) {
    dBodyEnable(oa.body);
    if (t_other->kind == Kind::kObject) dBodyEnable(dGeomGetBody(gb));
  }
  pairs_.push_back({ga, gb, contact_geom_count_, n});
  contact_geom_count_ += static_cast<std::size_t>(n);
}

int World::collide_dome_prism(const Body& b, dContactGeom* cg) const {
  const dReal* p = dBodyGetPosition(b.body);
  const dReal* R = dBodyGetRotation(b.body);  // row-major 3x4; the geom has no offset
  Eigen::Matrix3d R_TB;
  R_TB << R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10];
  const Eigen::Vector3d p_TB(p[0], p[1], p[2]);
  const dReal* c = dGeomGetPosition(dome_);
  const Eigen::Vector3d p_B = R_TB.transpose() * (Eigen::Vector3d(c[0], c[1], c[2]) - p_TB);
  const auto contact = sphere_prism_contact(b.spec.footprint_m, b.com_height_m, p_B, dGeomSphereGetRadius(dome_));
  if (!contact) return 0;
  const Eigen::Vector3d pos = R_TB * contact->position_m + p_TB;
  const Eigen::Vector3d nrm = R_TB * contact->normal;
  *cg = dContactGeom{};
  for (int k = 0; k < 3; ++k) {
    cg->pos[k] = pos[k];
    cg->normal[k] = nrm[k];
  }
  cg->depth = contact->depth_m;
  cg->g1 = b.geom;
  cg->g2 = dome_;
  cg->side1 = cg->side2 = -1;
  return 1;
}

void World::add_contacts(dGeomID ga, dGeomID gb, const dContactGeom* cg, int n) {
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(ga));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(gb));
  const bool sensor = tb->kind == Kind::kSensor;
  const Body& oa = *objects_[static_cast<std::size_t>(ta->object_index)];
  double mu = oa.spec.friction;
  if (tb->kind == Kind::kTable) mu = std::sqrt(oa.spec.friction * table_.friction);
  if (tb->kind == Kind::kObject)
    mu = std::sqrt(oa.spec.friction * objects_[static_cast<std::size_t>(tb->object_index)]->spec.friction);
  if (sensor) mu = tactile_.friction;
  const bool table_field = tb->kind == Kind::kTable && table_.friction_field.amplitude != 0;
  dBodyID ba = dGeomGetBody(ga), bb = dGeomGetBody(gb);
  // Soft contact of the dome: erp = h k / (h k + c), cfm = 1 / (h k + c).
  const double hk = step_s_ * tactile_.stiffness_n_m;
  const double soft_erp = hk / (hk + tactile_.damping_n_s_m);
  const double soft_cfm = 1.0 / (hk + tactile_.damping_n_s_m);
  // A prism resting flat on the table: only its support vertices' contacts become joints
  // (flat_support.hpp says why that carries it the same way); the depths of all are monitored.
  const bool thin = tb->kind == Kind::kTable && !oa.flat_support.empty() && rests_flat(oa, cg, n);
  std::size_t next_support = 0;
  for (int i = 0; i < n; ++i) {
    if (sensor) {
      stats_.max_sensor_penetration_m = std::max(stats_.max_sensor_penetration_m, cg[i].depth);
      ++stats_.sensor_contacts;
    } else if (cg[i].depth > stats_.max_penetration_m) {
      stats_.max_penetration_m = cg[i].depth;
      stats_.deepest_object = ta->object_index;
      stats_.deepest_other = tb->kind == Kind::kTable ? -1 : tb->kind == Kind::kWall ? -2 : tb->object_index;
    }
    if (thin) {
      if (next_support == oa.flat_support.size() || oa.flat_support[next_support] != i) continue;
      ++next_support;
    }
    dContact c{};
    c.geom = cg[i];
    c.surface.mode = dContactApprox1;
    c.surface.mu = mu;
    if (table_field) {  // the table's friction where this contact is (realism.hpp's FrictionField)
      c.surface.mu =
          std::sqrt(oa.spec.friction * table_.friction * table_.friction_field.scale(cg[i].pos[0], cg[i].pos[1]));
    }
    if (sensor) {
      c.surface.mode |= dContactSoftERP | dContactSoftCFM;
      c.surface.soft_erp = soft_erp;
      c.surface.soft_cfm = soft_cfm;
    }
    // Slip-aligned friction: the first friction direction along the relative sliding velocity.
    dVector3 va{0, 0, 0, 0}, vb{0, 0, 0, 0};
    dBodyGetPointVel(ba, cg[i].pos[0], cg[i].pos[1], cg[i].pos[2], va);
    if (bb) dBodyGetPointVel(bb, cg[i].pos[0], cg[i].pos[1], cg[i].pos[2], vb);
    Eigen::Vector3d rel(va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]);
    const Eigen::Vector3d nrm(cg[i].normal[0], cg[i].normal[1], cg[i].normal[2]);
    const Eigen::Vector3d slip = rel - rel.dot(nrm) * nrm;
    // While sliding, friction acts only along the slip (Coulomb: |f| <= mu N in total); the
    // default pyramid would also resist the perpendicular slip that lets a pushed object turn.
    if (slip.norm() > kSlidingSpeed_m_s) {
      const Eigen::Vector3d dir = slip.normalized();
      c.surface.mode |= dContactFDir1 | dContactMu2;
      c.surface.mu2 = 0;
      c.fdir1[0] = dir.x();
      c.fdir1[1] = dir.y();
      c.fdir1[2] = dir.z();
    }
    if (oa.spec.rolling_resistance_m > 0 && !sensor) {
      c.surface.mode |= dContactRolling;
      c.surface.rho = c.surface.rho2 = oa.spec.rolling_resistance_m;
      c.surface.rhoN = 0;
    }
    dJointID j = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(j, ba, bb);
    if (!sensor) ++stats_.object_contacts;
    if (sensor && feedback_count_ < kMaxSensorFeedback)
      dJointSetFeedback(j, &feedback_[static_cast<std::size_t>(feedback_count_++)]);
  }
}

bool World::rests_flat(const Body& b, const dContactGeom* cg, int n) const {
  if (static_cast<std::size_t>(n) != b.spec.footprint_m.size()) return false;
  const dReal* p = dBodyGetPosition(b.body);
  const dReal* R = dBodyGetRotation(b.body);  // row-major 3x4; the geom has no offset
  Eigen::Isometry3d X_TB = Eigen::Isometry3d::Identity();
  X_TB.linear() << R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10];
  X_TB.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  std::array<Eigen::Vector3d, kMaxContactsPerPair> points_T;
  for (int i = 0; i < n; ++i)
    points_T[static_cast<std::size_t>(i)] = Eigen::Vector3d(cg[i].pos[0], cg[i].pos[1], cg[i].pos[2]);
  return are_bottom_vertices(b.spec.footprint_m, b.com_height_m, X_TB,
                             std::span(points_T.data(), static_cast<std::size_t>(n)));
}

std::string ContactStats::deepest_pair() const {
  if (deepest_object < 0 || names == nullptr) return {};
  const std::string other = deepest_other == -1   ? "the table"
                            : deepest_other == -2 ? "a wall"
                                                  : "'" + (*names)[static_cast<std::size_t>(deepest_other)] + "'";
  return fmt::format("'{}' and {}", (*names)[static_cast<std::size_t>(deepest_object)], other);
}

void World::step() {
  stats_ = ContactStats{};
  stats_.names = &names_;
  feedback_count_ = 0;
  pairs_.clear();
  contact_geom_count_ = 0;
  dSpaceCollide(space_, this, &World::near_callback);
  // Contact joints in the order the space found the pairs, as if each had been made at once:
  // the solver's constraint order (and so its bits) depends on it.
  for (const PendingPair& p : pairs_) {
    if (p.count >= 0) {
      add_contacts(p.object_geom, p.other_geom, contact_geoms_.data() + p.first, p.count);
    } else if (dBodyIsEnabled(dGeomGetBody(p.object_geom))) {  // woken in this pass
      dContactGeom cg[kMaxContactsPerPair];
      add_contacts(p.object_geom, p.other_geom, cg,
                   dCollide(p.object_geom, p.other_geom, kMaxContactsPerPair, cg, sizeof(dContactGeom)));
    }
  }
  // ODE's quick step reorders constraints with its process-wide generator: reseed it per step
  // so a world's trajectory does not depend on what ran before it in the process.
  dRandSetSeed(steps_);
  dWorldQuickStep(world_, step_s_);
  for (int i = 0; i < feedback_count_; ++i) {
    const dJointFeedback& f = feedback_[static_cast<std::size_t>(i)];
    stats_.sensor_force_n -= Eigen::Vector3d(f.f1[0], f.f1[1], f.f1[2]);  // reaction on the sensor
  }
  dJointGroupEmpty(contacts_);
  for (auto& o : objects_) {
    std::array<dReal, 21> x;
    std::memcpy(x.data(), dBodyGetPosition(o->body), 3 * sizeof(dReal));
    std::memcpy(x.data() + 3, dBodyGetRotation(o->body), 12 * sizeof(dReal));
    std::memcpy(x.data() + 15, dBodyGetLinearVel(o->body), 3 * sizeof(dReal));
    std::memcpy(x.data() + 18, dBodyGetAngularVel(o->body), 3 * sizeof(dReal));
    o->unchanged = std::memcmp(x.data(), o->state_after_step.data(), sizeof x) == 0;
    o->state_after_step = x;
  }
  time_s_ += step_s_;
  ++steps_;
}

CellSnapshot World::snapshot() const {
  CellSnapshot s;
  s.table = table_;
  s.walls = walls_;
  for (std::size_t i = 0; i < objects_.size(); ++i)
    s.objects.push_back({objects_[i]->name, objects_[i]->spec, object_isometry(i)});
  s.flange = flange_;
  s.X_TableSensor = X_TableSensor();
  s.dome_radius_m = tactile_.dome_radius_m;
  return s;
}

}  // namespace c2f::sim
