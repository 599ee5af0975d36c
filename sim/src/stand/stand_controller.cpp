#include "stand/stand_controller.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "athletics/errors.hpp"
#include "controller/behaviour_data.hpp"

namespace athletics::sim {

using namespace SimTK;

namespace {

constexpr double kDegToRad = M_PI / 180;
constexpr double kGravity = 9.80665;
constexpr double kContactTolerance = 0.02;  // m: a foot sphere this close to the ground supports
constexpr double kIntegralLimit = 0.05;     // m·s: anti-windup for the COM integral

double readNumber(const YAML::Node& map, const std::string& key, const std::string& file) {
  const YAML::Node value = map[key];
  if (!value) throw InputError({file, map.Mark().line + 1, map.Mark().column + 1}, "balance", "missing '" + key + "'");
  try {
    return value.as<double>();
  } catch (const YAML::BadConversion&) {
    throw InputError({file, value.Mark().line + 1, value.Mark().column + 1}, "balance." + key, "expected a number");
  }
}

// Pitch (about the heading frame's y) and roll (about x) of a body, rad.
Vec2 pitchRoll(const Rotation& R_HB) {
  const Vec3 attitude = bodyAttitude(R_HB);
  return Vec2(attitude[0], attitude[1]);
}

}  // namespace

StandParameters loadStandParameters(const std::string& path) {
  const YAML::Node root = loadBehaviourData(path, "stand");
  StandParameters parameters;
  for (const auto& pose : root["poses"]) {
    auto& angles = parameters.poses[pose.first.as<std::string>()];
    if (pose.second.IsMap())
      for (const auto& dof : pose.second) angles[dof.first.as<std::string>()] = dof.second.as<double>() * kDegToRad;
  }
  const YAML::Node balance = root["balance"];
  if (!balance) throw InputError({path, 0, 0}, "balance", "missing the balance constants");
  parameters.kneeBend = readNumber(balance, "knee_bend_deg", path) * kDegToRad;
  parameters.ankleComGain = readNumber(balance, "ankle_com_gain", path);
  parameters.ankleComVelocityGain = readNumber(balance, "ankle_com_velocity_gain", path);
  parameters.ankleComIntegralGain = readNumber(balance, "ankle_com_integral_gain", path);
  parameters.comTargetForward = readNumber(balance, "com_target_forward", path);
  parameters.hipStrategyGain = readNumber(balance, "hip_strategy_gain", path);
  parameters.hipStrategyDeadband = readNumber(balance, "hip_strategy_deadband", path);
  parameters.hipStrategyMaxPitch = readNumber(balance, "hip_strategy_max_pitch_deg", path) * kDegToRad;
  parameters.recoverSpeed = readNumber(balance, "recover_speed", path);
  parameters.recoverHold = readNumber(balance, "recover_hold", path);
  parameters.copMargin = readNumber(balance, "cop_margin", path);
  parameters.feedForwardLead = readNumber(balance, "feed_forward_lead", path);
  for (const auto& joint : balance["stance_gains_per_kg"]) {
    const YAML::Node gains = joint.second;
    parameters.stanceGainsPerKg[joint.first.as<std::string>()] = {readNumber(gains, "kp", path), readNumber(gains, "kd", path)};
  }
  return parameters;
}

StandController::StandController(const ActorModel& actor, const SimbodyMatterSubsystem& matter, StandParameters parameters)
    : ActorController({"balance", "gesture", "recover"}, kBalance),
      actor_(actor),
      matter_(matter),
      parameters_(std::move(parameters)) {
  headingFromWorld_ = Rotation(-actor.actor->startHeadingRad, ZAxis);
  const char* sides[2] = {"l", "r"};
  isLegDof_.assign(actor.dofs.size(), false);
  for (int s = 0; s < 2; ++s) {
    const std::string side = sides[s];
    const auto find = [&](const std::string& name) {
      const int index = actor.dofIndex(name);
      if (index >= 0) isLegDof_[index] = true;
      return index;
    };
    legs_[s] = {find("hip_" + side + "_pitch"), find("hip_" + side + "_roll"), find("hip_" + side + "_yaw"),
                find("knee_" + side + "_pitch"), find("ankle_" + side + "_pitch"), find("ankle_" + side + "_roll"),
                find("toe_" + side + "_pitch")};
  }
  neutral_ = poseVector("neutral");
  for (int s = 0; s < 2; ++s) {
    if (legs_[s].knee >= 0) neutral_[legs_[s].knee] = parameters_.kneeBend;
    // Ankle and hip flexion that keep the shank and the trunk vertical over a bent knee.
    if (legs_[s].anklePitch >= 0) neutral_[legs_[s].anklePitch] = -parameters_.kneeBend / 2;
    if (legs_[s].hipPitch >= 0) neutral_[legs_[s].hipPitch] = -parameters_.kneeBend / 2;
  }

  // Each choreography key blends from wherever the previous keys had taken the pose.
  std::vector<double> current = neutral_;
  for (const ChoreographyKey& key : actor.actor->choreography) {
    const auto pose = key.names.find("pose");
    if (pose == key.names.end()) continue;
    PoseKey poseKey;
    poseKey.blend = {key.time, key.ramp, 0, 1};
    if (!keys_.empty()) {
      const PoseKey& previous = keys_.back();
      const double s = previous.blend.value(key.time);
      for (std::size_t i = 0; i < current.size(); ++i) current[i] = previous.from[i] + (previous.to[i] - previous.from[i]) * s;
    }
    poseKey.from = current;
    poseKey.to = poseVector(pose->second);
    keys_.push_back(poseKey);
  }
  // The foot's reach from the ankle to its rearmost and foremost ground spheres (on the foot
  // and, for two-part feet, the toes), along the foot, m; model frame of the reference pose.
  for (int s = 0; s < 2; ++s) footSegment_[s] = actor.description.segmentIndex(s == 0 ? "foot_l" : "foot_r");
  const Vec3 ankle = actor.bodyOriginInModel[footSegment_[0]];
  for (const ContactSphere& sphere : actor.description.contacts) {
    const std::string& segment = actor.description.segments[sphere.segment].name;
    if (segment != "foot_l" && segment != "toes_l") continue;
    const double x = sphere.center[0] - ankle[0];
    footHeel_ = std::max(footHeel_, -x);
    footToe_ = std::max(footToe_, x);
  }
  const double pelvisHeight = actor.bodyOriginInModel[0][2];
  comHeight_ = std::max(0.5, pelvisHeight);
}

std::vector<double> StandController::poseVector(const std::string& pose) const {
  std::vector<double> angles(actor_.dofs.size(), 0.0);
  const auto found = parameters_.poses.find(pose);
  if (found == parameters_.poses.end()) return angles;
  for (const auto& [dofName, angle] : found->second) {
    const int index = actor_.dofIndex(dofName);
    if (index >= 0) angles[index] = angle;  // a DOF this model lacks (e.g. toes) is skipped
  }
  return angles;
}

void StandController::computePoseComShifts() {
  // A fresh default state, not a copy of the integrator's (whose cache entries are tied to it).
  SimTK::State scratch = matter_.getSystem().getDefaultState();
  const auto comForward = [&](const std::vector<double>& pose) {
    for (std::size_t i = 0; i < pose.size(); ++i) {
      const DofHandle& dof = actor_.dofs[i];
      matter_.getMobilizedBody(dof.body).setOneQ(scratch, dof.coordinate, isLegDof_[i] ? neutral_[i] : pose[i]);
    }
    matter_.getSystem().realize(scratch, Stage::Velocity);  // actorCenterOfMass also reads velocities
    const Vec3 com = actorCenterOfMass(matter_, actor_, scratch).position;
    const Transform& X_GP = actor_.bodies[0].getBodyTransform(scratch);
    return (~X_GP.R() * (com - X_GP.p()))[0];  // forward in the pelvis frame
  };
  const double neutral = comForward(neutral_);
  for (const PoseKey& key : keys_) {
    keyFromShift_.push_back(comForward(key.from) - neutral);
    keyToShift_.push_back(comForward(key.to) - neutral);
  }
  poseShiftsReady_ = true;
}

double StandController::poseComShift(double time) const {
  for (std::size_t k = keys_.size(); k-- > 0;) {
    if (keys_[k].blend.start > time) continue;
    return keyFromShift_[k] + (keyToShift_[k] - keyFromShift_[k]) * keys_[k].blend.value(time);
  }
  return 0;
}

double StandController::feedForwardLean(double now) const {
  if (!poseShiftsReady_) return 0;
  // The ankles need time to move the body: the lean leads a pose that carries the COM away
  // from neutral, and lags one that brings it back (the larger of now and ahead), so it never
  // leans the body back before the trunk has come up.
  const double current = poseComShift(now);
  const double ahead = poseComShift(now + parameters_.feedForwardLead);
  const double shift = std::abs(ahead) > std::abs(current) ? ahead : current;
  return shift / comHeight_;  // rad: lean back (positive ankle pitch) by the pose's COM shift
}

void StandController::upperBodyPose(double time, std::vector<ServoCommand>& commands) const {
  const PoseKey* active = nullptr;
  for (const PoseKey& key : keys_)
    if (key.blend.start <= time) active = &key;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (isLegDof_[i]) continue;
    if (!active) {
      commands[i].angle = neutral_[i];
      continue;
    }
    const double delta = active->to[i] - active->from[i];
    commands[i].angle = active->from[i] + delta * active->blend.value(time);
    commands[i].velocity = delta * active->blend.rate(time);
  }
}

StandController::Balance StandController::measureBalance(const SimTK::State& state) const {
  Balance balance;
  const CenterOfMass com = actorCenterOfMass(matter_, actor_, state);
  SupportPolygon support = supportPolygon(matter_, actor_, state, actor_.footSegments, kContactTolerance);
  if (support.empty()) support = supportPolygon(matter_, actor_, state, actor_.footSegments, Infinity);
  const Vec3 target = Vec3(support.centroid[0], support.centroid[1], 0) +
                      ~headingFromWorld_ * Vec3(parameters_.comTargetForward + comShift_[0], comShift_[1], 0);
  const Vec3 errorH = headingFromWorld_ * (com.position - target);
  const Vec3 velocityH = headingFromWorld_ * com.velocity;
  const double timeConstant = std::sqrt(comHeight_ / kGravity);  // capture point (linear inverted pendulum)
  balance.error = Vec2(errorH[0], errorH[1]);
  balance.velocity = Vec2(velocityH[0], velocityH[1]);
  balance.captureError = balance.error + timeConstant * balance.velocity;
  const Vec3 capture = com.position + timeConstant * Vec3(com.velocity[0], com.velocity[1], 0);
  balance.margin = support.signedDistance(Vec2(capture[0], capture[1]));
  balance.comInHeading = headingFromWorld_ * com.position;
  return balance;
}

void StandController::command(const SimTK::State& state, std::vector<ServoCommand>& commands) const {
  const std::size_t n = actor_.dofs.size();
  commands.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    commands[i] = {legNeutral(i, state.getTime()), 0, actor_.dofs[i].description->kp, actor_.dofs[i].description->kd};
  upperBodyPose(state.getTime(), commands);
  if (state.getSystemStage() < Stage::Velocity) return;  // initial pose only

  const Balance balance = measureBalance(state);
  const MobilizedBody& pelvis = actor_.bodies[0];
  const Vec2 pelvisTilt = pitchRoll(headingFromWorld_ * pelvis.getBodyRotation(state));
  const Vec3 pelvisRate = headingFromWorld_ * pelvis.getBodyAngularVelocity(state);

  // Hip strategy: pitch the pelvis (and the trunk with it) towards the fall, which pushes the
  // hips the other way, once the capture point nears the edge of the feet.
  // A continuous function of the capture point (zero inside the deadband), so the servo
  // torques never jump when the state machine changes state.
  const double forward = balance.captureError[0];
  const double excess = std::max(0.0, std::abs(forward) - parameters_.hipStrategyDeadband);
  double pelvisPitchTarget = std::clamp(std::copysign(parameters_.hipStrategyGain * excess, forward),
                                        -parameters_.hipStrategyMaxPitch, parameters_.hipStrategyMaxPitch);
  // After a take-over the pelvis, like the legs, comes upright from where it arrived.
  if (!riseFrom_.empty())
    pelvisPitchTarget += (1 - SmoothTransition{riseStart_, riseTime_, 0, 1}.value(state.getTime())) * risePelvisPitch_;

  const double mass = actor_.mass;
  const auto stance = [&](int dof, const char* kind) {
    const auto gains = parameters_.stanceGainsPerKg.find(kind);
    if (dof < 0 || gains == parameters_.stanceGainsPerKg.end()) return;
    commands[dof].kp = gains->second.first * mass;
    commands[dof].kd = gains->second.second * mass;
  };
  const auto q = [&](int dof) { return matter_.getMobilizedBody(actor_.dofs[dof].body).getOneQ(state, actor_.dofs[dof].coordinate); };
  const auto u = [&](int dof) { return matter_.getMobilizedBody(actor_.dofs[dof].body).getOneU(state, actor_.dofs[dof].coordinate); };

  // Share of the body weight on each foot, from where the COM lies between them; it bounds
  // the ankle torque the foot can transmit before its heel or toe lifts (COP inside the foot).
  const double weight = mass * kGravity;
  double leftShare = 0.5;
  {
    const Vec3 left = headingFromWorld_ * actor_.bodies[footSegment_[0]].getBodyOriginLocation(state);
    const Vec3 right = headingFromWorld_ * actor_.bodies[footSegment_[1]].getBodyOriginLocation(state);
    const Vec3& com = balance.comInHeading;
    if (std::abs(left[1] - right[1]) > 1e-3) leftShare = std::clamp((com[1] - right[1]) / (left[1] - right[1]), 0.0, 1.0);
  }

  for (int side = 0; side < 2; ++side) {
    const LegDofs& leg = legs_[side];
    const double load = weight * (side == 0 ? leftShare : 1 - leftShare);
    // Ankle strategy: lean the whole body back over the feet in proportion to the COM error.
    const Vec2 ankleOffset = parameters_.ankleComGain * balance.error + parameters_.ankleComVelocityGain * balance.velocity +
                             parameters_.ankleComIntegralGain * comErrorIntegral_;
    if (leg.anklePitch >= 0) {
      commands[leg.anklePitch].angle = legNeutral(leg.anklePitch, state.getTime()) + ankleOffset[0] + feedForwardLean(state.getTime());
      stance(leg.anklePitch, "ankle");
      // Plantarflexion (positive) pushes the COP towards the ball of the foot.
      commands[leg.anklePitch].maxTorque = parameters_.copMargin * load * footToe_;
      commands[leg.anklePitch].minTorque = -parameters_.copMargin * load * footHeel_;
    }
    if (leg.ankleRoll >= 0) {
      commands[leg.ankleRoll].angle = legNeutral(leg.ankleRoll, state.getTime()) - ankleOffset[1];
      stance(leg.ankleRoll, "ankle");
    }
    // Stance hips servo the pelvis's world orientation (pitch and roll), as the paper's
    // stance hip does for the runner's body.
    if (leg.hipPitch >= 0) {
      commands[leg.hipPitch].angle = q(leg.hipPitch) + (pelvisTilt[0] - pelvisPitchTarget);
      commands[leg.hipPitch].velocity = u(leg.hipPitch) + pelvisRate[1];
      stance(leg.hipPitch, "hip");
    }
    // Hip roll: unlike pitch (where the long feet and the ankles hold the sway), the feet are
    // narrow, so the hips keep their own stiffness against sideways sway of the legs and add
    // the pelvis's world roll and the lateral COM error on top.
    if (leg.hipRoll >= 0) {
      commands[leg.hipRoll].angle = legNeutral(leg.hipRoll, state.getTime()) + pelvisTilt[1] + ankleOffset[1];
      commands[leg.hipRoll].velocity = pelvisRate[0];
      stance(leg.hipRoll, "hip");
    }
    stance(leg.hipYaw, "hip");
    stance(leg.knee, "knee");
    stance(leg.toe, "toe");
  }
}

double StandController::legNeutral(int dof, double time) const {
  if (riseFrom_.empty() || !isLegDof_[dof]) return neutral_[dof];
  const double w = SmoothTransition{riseStart_, riseTime_, 0, 1}.value(time);
  return (1 - w) * riseFrom_[dof] + w * neutral_[dof];
}

void StandController::takeOver(const SimTK::State& state, double riseTime) {
  // The legs' set points start from the pose they arrive in (a runner's stop ends crouched)
  // and rise to the standing pose over riseTime: straightening the knees at once would throw
  // the body up off its feet.
  riseFrom_.assign(actor_.dofs.size(), 0);
  for (std::size_t i = 0; i < actor_.dofs.size(); ++i)
    riseFrom_[i] = matter_.getMobilizedBody(actor_.dofs[i].body).getOneQ(state, actor_.dofs[i].coordinate);
  riseStart_ = state.getTime();
  riseTime_ = riseTime;
  const Mat33& R = actor_.bodies[0].getBodyRotation(state).asMat33();
  const double yaw = std::atan2(R(1, 0), R(0, 0));  // of the pelvis's forward (x) axis
  headingFromWorld_ = Rotation(-yaw, ZAxis);
  risePelvisPitch_ = pitchRoll(headingFromWorld_ * actor_.bodies[0].getBodyRotation(state))[0];
  comErrorIntegral_ = Vec2(0, 0);
  calmSince_ = state.getTime();
  lastUpdate_ = state.getTime();
  machine_.transition(kRecover, state.getTime());
}

void StandController::update(const SimTK::State& state) {
  const double time = state.getTime();
  const double dt = std::max(0.0, time - lastUpdate_);
  lastUpdate_ = time;
  if (state.getSystemStage() < Stage::Velocity) return;
  if (!poseShiftsReady_) computePoseComShifts();
  const Balance balance = measureBalance(state);
  comErrorIntegral_ += dt * balance.error;
  for (int k = 0; k < 2; ++k) comErrorIntegral_[k] = std::clamp(comErrorIntegral_[k], -kIntegralLimit, kIntegralLimit);

  const double speed = balance.velocity.norm();
  const bool disturbed = speed > parameters_.recoverSpeed || balance.margin < parameters_.hipStrategyDeadband;
  if (disturbed) calmSince_ = time;
  if (machine_.current() == kRecover && time - calmSince_ < parameters_.recoverHold) return;
  if (disturbed && time > 0.5) {  // the first half second is the athlete settling onto the ground
    machine_.transition(kRecover, time);
    return;
  }
  bool blending = false;
  for (const PoseKey& key : keys_)
    if (time >= key.blend.start && time < key.blend.start + key.blend.duration) blending = true;
  machine_.transition(blending ? kGesture : kBalance, time);
}

}  // namespace athletics::sim
