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
  const YAML::Node takeOver = root["take_over"];
  if (!takeOver) throw InputError({path, 0, 0}, "take_over", "missing the take-over constants");
  parameters.takeOver.offsetTime = std::max(1e-3, readNumber(takeOver, "offset_time", path));
  parameters.takeOver.comVelocityGain = readNumber(takeOver, "com_velocity_gain", path);
  parameters.takeOver.comIntegralGain = readNumber(takeOver, "com_integral_gain", path);
  parameters.takeOver.targetTime = readNumber(takeOver, "target_time", path);
  parameters.takeOver.stiffnessScale = readNumber(takeOver, "stiffness_scale", path);
  parameters.takeOver.loadCompensation = readNumber(takeOver, "load_compensation", path);
  parameters.takeOver.copMargin = readNumber(takeOver, "ankle_cop_margin", path);
  parameters.takeOver.comLateralVelocityGain = readNumber(takeOver, "com_lateral_velocity_gain", path);
  parameters.takeOver.integralLimit = readNumber(takeOver, "integral_limit", path);
  parameters.takeOver.ankleComGain = readNumber(takeOver, "hold_ankle_com_gain", path);
  parameters.takeOver.ankleComVelocityGain = readNumber(takeOver, "hold_ankle_com_velocity_gain", path);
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
  // The legs' geometry for the take-over's inverse kinematics (reference pose: body frames
  // parallel to the model frame, each joint at its child segment's origin).
  const auto origin = [&](const std::string& segment) {
    const int index = actor.description.segmentIndex(segment);
    return index >= 0 ? actor.bodyOriginInModel[index] : Vec3(NaN);
  };
  for (int s = 0; s < 2; ++s) hipInPelvis_[s] = origin(s == 0 ? "thigh_l" : "thigh_r") - actor.bodyOriginInModel[0];
  for (int s = 0; s < 2; ++s) thighSegment_[s] = actor.description.segmentIndex(s == 0 ? "thigh_l" : "thigh_r");
  for (int s = 0; s < 2; ++s) shankSegment_[s] = actor.description.segmentIndex(s == 0 ? "shank_l" : "shank_r");
  thigh_ = (origin("thigh_l") - origin("shank_l")).norm();
  shank_ = (origin("shank_l") - origin("foot_l")).norm();
  ankleHeight_ = origin("foot_l")[2];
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
  // After a take-over the target is between the feet wherever they are (every foot sphere, in
  // contact or not, so that a heel lifting does not move it), starting from where the COM
  // arrived.
  SupportPolygon support =
      supportPolygon(matter_, actor_, state, actor_.footSegments, takenOver_ ? Infinity : kContactTolerance);
  if (support.empty()) support = supportPolygon(matter_, actor_, state, actor_.footSegments, Infinity);
  Vec2 offset(parameters_.comTargetForward + comShift_[0], comShift_[1]);
  if (takenOver_)
    offset = arrivalOffset_ * (1 - SmoothTransition{riseStart_, parameters_.takeOver.targetTime, 0, 1}.value(state.getTime()));
  const Vec3 target = Vec3(support.centroid[0], support.centroid[1], 0) + ~headingFromWorld_ * Vec3(offset[0], offset[1], 0);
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
    commands[i] = {neutral_[i], 0, actor_.dofs[i].description->kp, actor_.dofs[i].description->kd};
  upperBodyPose(state.getTime(), commands);
  if (state.getSystemStage() < Stage::Velocity) return;  // initial pose only

  const Balance balance = measureBalance(state);
  if (takenOver_) {
    holdCommand(state, balance, commands);
    return;
  }
  const MobilizedBody& pelvis = actor_.bodies[0];
  const Vec2 pelvisTilt = pitchRoll(headingFromWorld_ * pelvis.getBodyRotation(state));
  const Vec3 pelvisRate = headingFromWorld_ * pelvis.getBodyAngularVelocity(state);

  // Hip strategy: pitch the pelvis (and the trunk with it) towards the fall, which pushes the
  // hips the other way, once the capture point nears the edge of the feet.
  // A continuous function of the capture point (zero inside the deadband), so the servo
  // torques never jump when the state machine changes state.
  const double forward = balance.captureError[0];
  const double excess = std::max(0.0, std::abs(forward) - parameters_.hipStrategyDeadband);
  const double pelvisPitchTarget = std::clamp(std::copysign(parameters_.hipStrategyGain * excess, forward),
                                              -parameters_.hipStrategyMaxPitch, parameters_.hipStrategyMaxPitch);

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
      commands[leg.anklePitch].angle = neutral_[leg.anklePitch] + ankleOffset[0] + feedForwardLean(state.getTime());
      stance(leg.anklePitch, "ankle");
      // Plantarflexion (positive) pushes the COP towards the ball of the foot.
      commands[leg.anklePitch].maxTorque = parameters_.copMargin * load * footToe_;
      commands[leg.anklePitch].minTorque = -parameters_.copMargin * load * footHeel_;
    }
    if (leg.ankleRoll >= 0) {
      commands[leg.ankleRoll].angle = neutral_[leg.ankleRoll] - ankleOffset[1];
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
      commands[leg.hipRoll].angle = neutral_[leg.hipRoll] + pelvisTilt[1] + ankleOffset[1];
      commands[leg.hipRoll].velocity = pelvisRate[0];
      stance(leg.hipRoll, "hip");
    }
    stance(leg.hipYaw, "hip");
    stance(leg.knee, "knee");
    stance(leg.toe, "toe");
  }
}

std::vector<ActorController::Signal> StandController::signals() const {
  return {{"com_error_forward", "m", "the centre of mass ahead of its target over the feet, along the heading"},
          {"com_error_left", "m", "the centre of mass to the left of its target over the feet"},
          {"capture_margin", "m", "the capture point's distance inside the support polygon (< 0: outside, a step would be needed)"}};
}

void StandController::sampleSignals(const SimTK::State& state, std::vector<double>& values) const {
  const Balance balance = measureBalance(state);
  values = {balance.error[0], balance.error[1], balance.margin};
}

Vec2 StandController::pelvisFromCom(const SimTK::State& state, const Balance& balance) const {
  const Vec3 pelvis = headingFromWorld_ * actor_.bodies[0].getBodyOriginLocation(state);
  return Vec2(pelvis[0] - balance.comInHeading[0], pelvis[1] - balance.comInHeading[1]);
}

double StandController::holdProgress(double time) const { return SmoothTransition{riseStart_, riseTime_, 0, 1}.value(time); }

void StandController::holdCommand(const SimTK::State& state, const Balance& balance, std::vector<ServoCommand>& commands) const {
  // A stance the stand did not choose (a runner's stop: the feet staggered, apart, one of them
  // perhaps still coming down): instead of servoing each joint about the standing pose, which
  // on such a stance makes the legs fight each other and leaves the weight on one foot, both
  // legs hold one desired pelvis pose by inverse kinematics to where the feet are. The pelvis's
  // place over the feet is where it holds the COM on its target (the ankle strategy, done with
  // the whole leg); its attitude is upright at the heading; its height rises from where it
  // arrived to standing. docs/running.md "Round 9" has the measurements behind each part.
  const double t = state.getTime();
  const auto& gains = parameters_.takeOver;
  const MobilizedBody& pelvis = actor_.bodies[0];
  const double rise = holdProgress(t);
  const double pitchDesired = risePelvisPitch_ * (1 - rise);  // upright from where it arrived
  const Rotation pelvisDesired(pitchDesired, YAxis);           // heading frame
  // Where the pelvis would put the COM on its target, with the pelvis-to-COM offset of the
  // last take_over.offset_time (the joints' stiffness then holds the COM there), less the
  // velocity and integral terms.
  const Vec2 comTarget = Vec2(balance.comInHeading[0], balance.comInHeading[1]) - balance.error;
  const Vec2 damping(gains.comVelocityGain * balance.velocity[0], gains.comLateralVelocityGain * balance.velocity[1]);
  const Vec2 place = comTarget + pelvisFromCom_ - damping - gains.comIntegralGain * comErrorIntegral_;
  // The pelvis's place alone does not brake a body that arrives moving: its velocity term puts
  // the target out of the legs' reach, they straighten and the feet go up on tiptoe
  // (docs/running.md, round 12), and the COM ran on at 0.4-0.6 m/s after a landing that had
  // captured it (round 23). The ankles brake within their reach: plantarflexion while the COM is
  // ahead of its target or moving forward moves the centre of pressure towards the toes (and
  // dorsiflexion, behind or backwards, towards the heels), up to the COP bound.
  const double ankleBrake = gains.ankleComGain * balance.error[0] + gains.ankleComVelocityGain * balance.velocity[0];
  Vec3 pelvisTarget(place[0], place[1], 0);

  // The ankles stay where they are on the ground, flat (a foot still in the air comes down),
  // and the feet keep their headings: each thigh turns to its foot's (with the knee bent the
  // leg could otherwise swing its knee sideways about the hip–ankle line, a motion no pelvis
  // set point sees).
  Vec3 ankle[2];
  double footYaw[2];
  for (int s = 0; s < 2; ++s) {
    const Transform& foot = actor_.bodies[footSegment_[s]].getBodyTransform(state);
    ankle[s] = headingFromWorld_ * foot.p();
    ankle[s][2] = ankleHeight_;
    const Vec3 forward = headingFromWorld_ * foot.R().x();
    footYaw[s] = std::atan2(forward[1], forward[0]);
  }
  // Standing height: the highest pelvis at which both legs keep the standing knee bend.
  const double bentLeg = std::sqrt(thigh_ * thigh_ + shank_ * shank_ + 2 * thigh_ * shank_ * std::cos(parameters_.kneeBend));
  double standing = Infinity;
  for (int s = 0; s < 2; ++s) {
    const Vec3 hipOffset = pelvisDesired * hipInPelvis_[s];
    const Vec2 across(pelvisTarget[0] + hipOffset[0] - ankle[s][0], pelvisTarget[1] + hipOffset[1] - ankle[s][1]);
    const double below = std::sqrt(std::max(0.0, bentLeg * bentLeg - across.normSqr()));
    standing = std::min(standing, ankle[s][2] + below - hipOffset[2]);
  }
  pelvisTarget[2] = t < riseStart_ ? risePelvisHeight_ : (1 - rise) * risePelvisHeight_ + rise * standing;

  const double mass = actor_.mass;
  const auto q = [&](int dof) { return matter_.getMobilizedBody(actor_.dofs[dof].body).getOneQ(state, actor_.dofs[dof].coordinate); };
  // scale: gains.stiffnessScale, but 1 for the toes: their segment is light, and its servo's
  // time constant at ×3 (kd/I ~ µs) is needlessly stiff for the integrator (the ankles, also
  // light, need it: ×1 there gave a fall in stop_3 at 12.2 s).
  const auto stance = [&](int dof, const char* kind, double scale) {
    const auto found = parameters_.stanceGainsPerKg.find(kind);
    if (dof < 0 || found == parameters_.stanceGainsPerKg.end()) return;
    commands[dof].kp = scale * found->second.first * mass;
    commands[dof].kd = scale * found->second.second * mass;
    commands[dof].velocity = 0;
  };

  // Share of the weight on each foot, from where the COM projects onto the line between the
  // ankles (the feet may be staggered along the heading as well as apart): it bounds the
  // ankle torque the foot can transmit before its heel or toe lifts.
  double leftShare = 0.5;
  const Vec2 between(ankle[0][0] - ankle[1][0], ankle[0][1] - ankle[1][1]);
  if (between.normSqr() > 1e-6) {
    const Vec2 comFromRight(balance.comInHeading[0] - ankle[1][0], balance.comInHeading[1] - ankle[1][1]);
    leftShare = std::clamp(dot(comFromRight, between) / between.normSqr(), 0.0, 1.0);
  }
  const double weight = mass * kGravity;
  for (int side = 0; side < 2; ++side) {
    const LegDofs& leg = legs_[side];
    const Vec3 hip = pelvisTarget + pelvisDesired * hipInPelvis_[side];
    const LegAngles angles = legInverseKinematics(thigh_, shank_, ~pelvisDesired * (ankle[side] - hip), footYaw[side]);
    if (leg.hipPitch >= 0) {
      commands[leg.hipPitch].angle = angles.hipPitch;
      stance(leg.hipPitch, "hip", gains.stiffnessScale);
    }
    if (leg.hipRoll >= 0) {
      commands[leg.hipRoll].angle = angles.hipRoll;
      stance(leg.hipRoll, "hip", gains.stiffnessScale);
    }
    const double yawAxis = leg.hipYaw >= 0 ? actor_.dofs[leg.hipYaw].description->axis[2] : 0;  // ±1 for a ±z axis
    if (std::abs(yawAxis) > 0.5) {  // the thigh turned by footYaw about +z of the (unturned) pelvis
      stance(leg.hipYaw, "hip", gains.stiffnessScale);
      commands[leg.hipYaw].angle = footYaw[side] / yawAxis;
    }
    if (leg.knee >= 0) {
      commands[leg.knee].angle = angles.knee;
      stance(leg.knee, "knee", gains.stiffnessScale);
    }
    if (leg.anklePitch >= 0) {  // the foot flat under the desired leg
      commands[leg.anklePitch].angle = -(pitchDesired + angles.hipPitch + angles.knee) + ankleBrake;
      stance(leg.anklePitch, "ankle", gains.stiffnessScale);
      const double load = weight * (side == 0 ? leftShare : 1 - leftShare);
      commands[leg.anklePitch].maxTorque = gains.copMargin * load * footToe_;
      commands[leg.anklePitch].minTorque = -gains.copMargin * load * footHeel_;
    }
    if (leg.ankleRoll >= 0) {
      commands[leg.ankleRoll].angle = -angles.hipRoll;
      stance(leg.ankleRoll, "ankle", gains.stiffnessScale);
    }
    if (leg.toe >= 0) {
      commands[leg.toe].angle = 0;
      stance(leg.toe, "toe", 1.0);
    }
    // Load compensation: each leg carries its share of the weight as a vertical push on the
    // ground below its ankle (τ = Jᵀ f, added to the set points as τ/kp). Without it the servos
    // hold the weight by their errors alone, and on a wide or staggered stance the legs then
    // also push their feet apart or along, which the friction only holds by creeping.
    const Vec3 up = Vec3(0, 0, weight * (side == 0 ? leftShare : 1 - leftShare) * gains.loadCompensation);
    const Vec3 ground = actor_.bodies[footSegment_[side]].getBodyOriginLocation(state) - Vec3(0, 0, ankleHeight_);
    const auto compensate = [&](int dof, const Vec3& jointAxis, const Vec3& jointCentre) {
      if (dof < 0 || commands[dof].kp <= 0) return;
      const double torque = -dot(jointAxis, cross(ground - jointCentre, up));  // on the distal segment
      commands[dof].angle += torque / commands[dof].kp;
    };
    const Rotation& pelvisR = pelvis.getBodyRotation(state);
    const Vec3 hipCentre = actor_.bodies[thighSegment_[side]].getBodyOriginLocation(state);
    compensate(leg.hipPitch, pelvisR * Vec3(0, 1, 0), hipCentre);
    if (leg.hipPitch >= 0) compensate(leg.hipRoll, pelvisR * (Rotation(q(leg.hipPitch), YAxis) * Vec3(1, 0, 0)), hipCentre);
    compensate(leg.knee, actor_.bodies[thighSegment_[side]].getBodyRotation(state) * Vec3(0, 1, 0),
               actor_.bodies[shankSegment_[side]].getBodyOriginLocation(state));
  }
}

void StandController::takeOver(const SimTK::State& state, double riseTime, double landingTime) {
  takenOver_ = true;
  riseStart_ = state.getTime() + landingTime;
  riseTime_ = riseTime;
  landingEnd_ = landingTime > 0 ? riseStart_ : -1;
  const Mat33& R = actor_.bodies[0].getBodyRotation(state).asMat33();
  const double yaw = std::atan2(R(1, 0), R(0, 0));  // of the pelvis's forward (x) axis
  headingFromWorld_ = Rotation(-yaw, ZAxis);
  risePelvisPitch_ = pitchRoll(headingFromWorld_ * actor_.bodies[0].getBodyRotation(state))[0];
  risePelvisHeight_ = actor_.bodies[0].getBodyOriginLocation(state)[2];
  arrivalOffset_ = Vec2(0, 0);
  const Balance arrival = measureBalance(state);  // (after the new heading and with no offset yet)
  arrivalOffset_ = arrival.error;
  pelvisFromCom_ = pelvisFromCom(state, arrival);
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
  // A landing: the pelvis's set height follows it down (the legs give, storing nothing).
  if (time < landingEnd_) risePelvisHeight_ = std::min(risePelvisHeight_, actor_.bodies[0].getBodyOriginLocation(state)[2]);
  const Balance balance = measureBalance(state);
  if (takenOver_) {  // the pelvis-to-COM offset follows the upper body's pose, slowly (holdCommand)
    pelvisFromCom_ += std::min(1.0, dt / parameters_.takeOver.offsetTime) * (pelvisFromCom(state, balance) - pelvisFromCom_);
  }
  comErrorIntegral_ += dt * balance.error;
  // Anti-windup; after a take-over the integral's share of the pelvis set point is bounded instead.
  const double limit = takenOver_ ? parameters_.takeOver.integralLimit / std::max(1e-9, parameters_.takeOver.comIntegralGain) : kIntegralLimit;
  for (int k = 0; k < 2; ++k) comErrorIntegral_[k] = std::clamp(comErrorIntegral_[k], -limit, limit);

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
