// Builds the Simbody tree of each plant, sets its initial state, and reads a state out.
#include "plant/Plant.h"

#include <cmath>
#include <stdexcept>

namespace spacearm::plant {

using namespace SimTK;
// SimTK has a class Eigen (simmath's eigenvalue solver): under the using-directive, `Eigen::` is
// ambiguous (clang says so; gcc picks the namespace). This alias makes it the library.
namespace Eigen = ::Eigen;

std::string toString(PlantKind kind) {
  return kind == PlantKind::FreeFloating ? "free-floating" : "dem";
}

bool aboutZ(const Eigen::Quaterniond& attitude) {
  return attitude.x() == 0 && attitude.y() == 0;
}

bool aboutZ(const Eigen::Vector3d& angular_velocity) {
  return angular_velocity.x() == 0 && angular_velocity.y() == 0;
}

namespace {
Vec3 toVec3(const Eigen::Vector3d& v) {
  return Vec3(v.x(), v.y(), v.z());
}
Eigen::Vector3d toEigen(const Vec3& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Inertia toInertia(const Eigen::Matrix3d& I) {
  return Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
}

// A frame whose z axis is the joint axis: Pin mobilizers turn about z of their F and M frames.
Rotation jointFrame(const Eigen::Vector3d& axis) {
  return Rotation(UnitVec3(toVec3(axis)), ZAxis);
}

const Vec3 kBaseColour(0.45, 0.55, 0.70);
const Vec3 kLinkColour(0.90, 0.60, 0.00);  // Okabe-Ito orange
const Vec3 kDemColour(0.00, 0.62, 0.45);   // Okabe-Ito bluish green
const Vec3 kJointColour(0.25, 0.25, 0.25);
const Vec3 kComColour(0.80, 0.47, 0.65);  // Okabe-Ito reddish purple
}  // namespace

// Applies the drive's torques to the active joints and integrates its auxiliary state z.
class Plant::DriveForce : public Force::Custom::Implementation {
 public:
  explicit DriveForce(const Plant& plant) : plant_(plant) {}

  void realizeTopology(State& s) const override {
    const int nz = plant_.drive_->auxiliaryStateSize();
    z_start_ = nz > 0 ? plant_.forces_.allocateZ(s, Vector(nz, 0.0)) : ZIndex(0);
    epoch_index_ =
        plant_.forces_.allocateDiscreteVariable(s, Stage::Dynamics, new Value<double>(0.0));
  }

  void calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&,
                 Vector& mobility_forces) const override {
    plant_.fillDriveInput(s, in_);
    plant_.drive_->evaluate(in_, tau_, dz_);
    for (int k = 0; k < plant_.activeJointCount(); ++k)
      mobility_forces[plant_.joint_u_[k]] += tau_(k);  // what applyOneMobilityForce does
    if (plant_.drive_->appliesExternalWrenches()) applyWrenches(s, body_forces);
    if (dz_.size() > 0) {
      Vector& zdot = plant_.forces_.updZDot(s);
      for (int i = 0; i < dz_.size(); ++i) zdot[z_start_ + i] = dz_(i);
    }
  }

  Real calcPotentialEnergy(const State&) const override { return 0; }

  // The force at the end-effector point of the last link or through the base's centre of mass
  // (the base frame's origin), the torque on the same body; both given in G.
  void applyWrenches(const State& s, Vector_<SpatialVec>& body_forces) const {
    wrenches_.clear();
    plant_.drive_->externalWrenches(in_, wrenches_);
    for (const ExternalWrench& w : wrenches_) {
      const bool at_tip = w.body == WrenchBody::EndEffector;
      const MobilizedBody& body = at_tip ? plant_.joints_.back() : plant_.base_;
      const Vec3 station = at_tip ? plant_.p_last_E_ : Vec3(0);
      body.applyForceToBodyPoint(s, station, Vec3(w.force.x(), w.force.y(), w.force.z()),
                                 body_forces);
      body.applyBodyTorque(s, Vec3(w.torque.x(), w.torque.y(), w.torque.z()), body_forces);
    }
  }

  void fillZ(const State& s, Eigen::VectorXd& z) const {
    const int nz = plant_.drive_->auxiliaryStateSize();
    z.resize(nz);
    const Vector& all = plant_.forces_.getZ(s);
    for (int i = 0; i < nz; ++i) z(i) = all[z_start_ + i];
  }
  double epoch(const State& s) const {
    return Value<double>::downcast(plant_.forces_.getDiscreteVariable(s, epoch_index_));
  }
  void setEpoch(State& s, double e) const {
    Value<double>::updDowncast(plant_.forces_.updDiscreteVariable(s, epoch_index_)) = e;
  }

 private:
  const Plant& plant_;
  mutable ZIndex z_start_;
  mutable DiscreteVariableIndex epoch_index_;
  // Scratch: calcForce is const and runs at every stage; kept, so that no stage allocates.
  mutable DriveInput in_;
  mutable Eigen::VectorXd tau_, dz_;
  mutable std::vector<ExternalWrench> wrenches_;
};

Plant::Plant(PlantKind kind, const model::ManipulatorParameters& params,
             std::shared_ptr<const JointDrive> drive, BaseMotion motion)
    : kind_(kind), motion_(motion), matter_(system_), forces_(system_), drive_(std::move(drive)) {
  if (!drive_) throw std::invalid_argument("Plant: a drive is required");
  if (motion == BaseMotion::Planar && !model::movesInAPlane(params))
    throw std::invalid_argument(
        "Plant: a planar base needs an arm that moves in the xy-plane (joint axes along z, "
        "bodies and inertias in the plane)");
  // The DEM's pivot is fixed at the system's centre of mass, which an external force moves: the
  // equivalence holds for joint torques only.
  if (kind == PlantKind::Dem && drive_->appliesExternalWrenches())
    throw std::invalid_argument(
        "Plant: the DEM takes no external wrench (its pivot is the system's centre of mass, which "
        "an external force would move)");
  // Free-floating in space: no gravity, no contact. Simbody adds no gravity unless asked.
  // Only our decorations describe the bodies (no default frames drawn by Simbody).
  matter_.setShowDefaultGeometry(false);
  if (kind == PlantKind::FreeFloating)
    buildFreeFloating(params);
  else
    buildDem(model::mapToDem(params));
  drive_force_ = new DriveForce(*this);
  Force::Custom(forces_, drive_force_);
  system_.realizeTopology();
  const State& s = system_.getDefaultState();  // realized through Model: indices assigned
  for (const auto& joint : joints_) {
    joint_q_.push_back(joint.getFirstQIndex(s));
    joint_u_.push_back(joint.getFirstUIndex(s));
  }
}

void Plant::buildFreeFloating(const model::ManipulatorParameters& p) {
  const auto& b0 = p.bodies[0];
  Body::Rigid base_body(MassProperties(b0.mass, Vec3(0), toInertia(b0.inertia)));
  MobilizedBody base = mobilizeBase(base_body, Transform());
  decorate(base, Vec3(0), toVec3(b0.R), 0, p.bodies.size() == 1);
  base_ = base;
  MobilizedBody parent = base;
  for (std::size_t i = 1; i < p.bodies.size(); ++i) {
    const auto& b = p.bodies[i];
    const Rotation R_axis = jointFrame(p.joint_axes[i - 1]);
    Body::Rigid body(MassProperties(b.mass, Vec3(0), toInertia(b.inertia)));
    MobilizedBody::Pin joint(parent, Transform(R_axis, toVec3(p.bodies[i - 1].R)), body,
                             Transform(R_axis, -toVec3(b.L)));
    decorate(joint, -toVec3(b.L), toVec3(b.R), static_cast<int>(i), i + 1 == p.bodies.size());
    joints_.push_back(joint);
    parent = joint;
  }
  p_last_E_ = toVec3(p.bodies.back().R);
}

MobilizedBody Plant::mobilizeBase(const Body::Rigid& body, const Transform& X_BM) {
  const bool dem = kind_ == PlantKind::Dem;
  if (motion_ == BaseMotion::Planar) {
    // Planar: x, y along F's axes and a turn about its z; Pin: the turn alone.
    if (dem) return MobilizedBody::Pin(matter_.Ground(), Transform(), body, X_BM);
    return MobilizedBody::Planar(matter_.Ground(), Transform(), body, X_BM);
  }
  if (dem) return MobilizedBody::Ball(matter_.Ground(), Transform(), body, X_BM);
  return MobilizedBody::Free(matter_.Ground(), Transform(), body, X_BM);
}

void Plant::buildDem(const model::DemParameters& dem) {
  // Each body frame sits at the link's centre of mass C'_i, parallel to the free-floating body's.
  const auto& l0 = dem.links[0];
  Body::Rigid pivot_body(MassProperties(l0.mass, Vec3(0), toInertia(l0.inertia)));
  MobilizedBody pivot = mobilizeBase(pivot_body, Transform(-toVec3(l0.lc)));
  decorate(pivot, -toVec3(l0.lc), toVec3(l0.W - l0.lc), 0, dem.links.size() == 1);
  base_ = pivot;
  MobilizedBody parent = pivot;
  for (std::size_t i = 1; i < dem.links.size(); ++i) {
    const auto& prev = dem.links[i - 1];
    const auto& l = dem.links[i];
    const Rotation R_axis = jointFrame(dem.joint_axes[i - 1]);
    Body::Rigid body(MassProperties(l.mass, Vec3(0), toInertia(l.inertia)));
    MobilizedBody::Pin joint(parent, Transform(R_axis, toVec3(prev.W - prev.lc)), body,
                             Transform(R_axis, -toVec3(l.lc)));
    decorate(joint, -toVec3(l.lc), toVec3(l.W - l.lc), static_cast<int>(i),
             i + 1 == dem.links.size());
    joints_.push_back(joint);
    parent = joint;
  }
  p_last_E_ = toVec3(dem.links.back().W - dem.links.back().lc);
}

// A body drawn as what it is: a rod from its inboard joint to its outboard point, a sphere at the
// joint, a marker at the centre of mass, a box for the free-floating base, a ball at the end.
void Plant::decorate(MobilizedBody& body, const Vec3& p_B_in, const Vec3& p_B_out, int index,
                     bool last) {
  const bool dem = kind_ == PlantKind::Dem;
  const Vec3 colour = index == 0 && !dem ? kBaseColour : (dem ? kDemColour : kLinkColour);
  const Vec3 d = p_B_out - p_B_in;
  if (d.norm() > 1e-12) {
    const Rotation R_rod(UnitVec3(d), YAxis);  // DecorativeCylinder lies along y
    body.addBodyDecoration(Transform(R_rod, (p_B_in + p_B_out) / 2),
                           DecorativeCylinder(dem ? 0.03 : 0.05, d.norm() / 2).setColor(colour));
  }
  if (index == 0 && !dem) {
    body.addBodyDecoration(Transform(), DecorativeBrick(Vec3(0.25)).setColor(colour));
  } else {
    body.addBodyDecoration(
        Transform(p_B_in),
        DecorativeSphere(dem && index == 0 ? 0.07 : 0.06).setColor(kJointColour));
  }
  body.addBodyDecoration(Transform(), DecorativeSphere(0.035).setColor(kComColour));
  if (last) body.addBodyDecoration(Transform(p_B_out), DecorativeSphere(0.05).setColor(colour));
}

SimTK::State Plant::makeInitialState(const InitialConditions& ic) const {
  const int n = activeJointCount();
  auto value = [](const Eigen::VectorXd& v, int k) { return v.size() == 0 ? 0.0 : v(k); };
  if ((ic.q.size() != 0 && ic.q.size() != n) || (ic.dq.size() != 0 && ic.dq.size() != n))
    throw std::invalid_argument("initial joint angles and rates need one value per active joint");
  if (motion_ == BaseMotion::Planar && !aboutZ(ic.base_angular_velocity))
    throw std::invalid_argument(
        "Plant: a planar base turns about z only; the initial angular velocity has x or y parts");
  State s = system_.getDefaultState();
  setPose(s, ic.q.size() == 0 ? Eigen::VectorXd::Zero(n) : ic.q, ic.base_attitude);
  base_.setUToFitAngularVelocity(s, toVec3(ic.base_angular_velocity));
  for (int k = 0; k < n; ++k) joints_[k].setOneU(s, 0, value(ic.dq, k));
  if (kind_ == PlantKind::FreeFloating) {
    // C0 sits at the origin (setPose); now it must move with zero velocity.
    system_.realize(s, Stage::Velocity);
    const Vec3 v_GC0 = matter_.calcSystemMassCenterVelocityInGround(s);
    base_.setUToFitLinearVelocity(s, base_.getBodyOriginVelocity(s) - v_GC0);
  }
  system_.realize(s, Stage::Velocity);
  return s;
}

DriveInput Plant::driveInput(const State& s) const {
  DriveInput in;
  fillDriveInput(s, in);
  return in;
}

void Plant::fillDriveInput(const State& s, DriveInput& in) const {
  const int n = activeJointCount();
  in.t = s.getTime();
  in.epoch = epoch(s);
  in.q.resize(n);
  in.dq.resize(n);
  const Vector& q = s.getQ(matter_.getMySubsystemIndex());  // the partition the indices are of
  const Vector& u = s.getU(matter_.getMySubsystemIndex());
  for (int k = 0; k < n; ++k) {
    in.q(k) = q[joint_q_[k]];
    in.dq(k) = u[joint_u_[k]];
  }
  drive_force_->fillZ(s, in.z);
  const Quaternion qb = base_.getBodyRotation(s).convertRotationToQuaternion();
  in.base_attitude = Eigen::Quaterniond(qb[0], qb[1], qb[2], qb[3]);
  in.base_position = toEigen(base_.getBodyOriginLocation(s));
}

double Plant::epoch(const State& s) const {
  return drive_force_->epoch(s);
}
void Plant::setEpoch(State& s, double e) const {
  drive_force_->setEpoch(s, e);
}

Eigen::VectorXd Plant::jointTorques(const State& s) const {
  Eigen::VectorXd tau, dz;
  drive_->evaluate(driveInput(s), tau, dz);
  return tau;
}

PlantReadout Plant::readout(const State& s) const {
  PlantReadout r;
  const DriveInput in = driveInput(s);
  r.q = in.q;
  r.dq = in.dq;
  const Quaternion qb = base_.getBodyRotation(s).convertRotationToQuaternion();
  const double sign = qb[0] < 0 ? -1.0 : 1.0;
  r.base_attitude = Eigen::Quaterniond(sign * qb[0], sign * qb[1], sign * qb[2], sign * qb[3]);
  r.p_GE = toEigen(joints_.back().findStationLocationInGround(s, p_last_E_));
  if (kind_ == PlantKind::FreeFloating) {
    r.p_GC0 = toEigen(matter_.calcSystemMassCenterLocationInGround(s));
    r.L = toEigen(matter_.calcSystemCentralMomentum(s)[0]);
  } else {
    r.p_GC0 = toEigen(base_.getBodyOriginLocation(s) -
                      base_.getBodyRotation(s) * base_.getOutboardFrame(s).p());
    r.L = toEigen(matter_.calcSystemMomentumAboutGroundOrigin(s)[0]);
  }
  r.kinetic_energy = matter_.calcKineticEnergy(s);
  return r;
}

Eigen::Vector3d Plant::baseAngularVelocity(const State& s) const {
  return toEigen(base_.getBodyAngularVelocity(s));
}

void Plant::normalizeBaseAttitude(State& s) const {
  if (motion_ == BaseMotion::Planar) return;  // an angle, not a quaternion
  const int i0 = base_.getFirstQIndex(s);     // Free and Ball: the quaternion comes first
  Vector& q = s.updQ();
  const double n = std::sqrt(q[i0] * q[i0] + q[i0 + 1] * q[i0 + 1] + q[i0 + 2] * q[i0 + 2] +
                             q[i0 + 3] * q[i0 + 3]);
  for (int i = 0; i < 4; ++i) q[i0 + i] /= n;
}

void Plant::setPose(State& s, const Eigen::VectorXd& q,
                    const Eigen::Quaterniond& base_attitude) const {
  const int n = activeJointCount();
  if (q.size() != n) throw std::invalid_argument("setPose: one joint angle per active joint");
  // In place: a State copy costs more than posing.
  checkPlanarAttitude(base_attitude, "setPose");
  s.updU() = 0;
  const Eigen::Quaterniond qa = base_attitude.normalized();
  base_.setQToFitRotation(s, Rotation(Quaternion(qa.w(), qa.x(), qa.y(), qa.z())));
  if (kind_ == PlantKind::FreeFloating) base_.setQToFitTranslation(s, Vec3(0));
  for (int k = 0; k < n; ++k) joints_[k].setOneQ(s, 0, q(k));
  if (kind_ == PlantKind::FreeFloating) {
    // Shift the whole system so that C0 sits at the origin.
    system_.realize(s, Stage::Position);
    const Vec3 p_GC0 = matter_.calcSystemMassCenterLocationInGround(s);
    base_.setQToFitTranslation(s, base_.getBodyOriginLocation(s) - p_GC0);
  }
  system_.realize(s, Stage::Velocity);
}

void Plant::checkPlanarAttitude(const Eigen::Quaterniond& attitude, const char* what) const {
  if (motion_ == BaseMotion::Planar && !aboutZ(attitude))
    throw std::invalid_argument(std::string("Plant::") + what +
                                ": a planar base is turned about z only; the attitude has x or "
                                "y parts");
}

}  // namespace spacearm::plant
