#include "run/run_controller.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "athletics/errors.hpp"
#include "controller/behaviour_data.hpp"

namespace athletics::sim {

using namespace SimTK;

namespace {

constexpr double kDegToRad = M_PI / 180;
constexpr double kGravity = 9.80665;
// m/s: a stop from at most this much above stop_approach_speed brakes at once (the suite's and
// the acceptance stops at 2.85-3.15 m/s, which the stop was tuned on, stay as they were).
constexpr double kStopApproachMargin = 0.2;
// m/s: a standing start to at most this much above start_stage_speed ramps straight to its speed
// (the acceptance starts at 3 and 3.015 m/s stay as they were).
constexpr double kStartStageMargin = 0.2;

Vec3 attitude(const Rotation& R_HB) { return bodyAttitude(R_HB); }

double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

namespace {

// Every constant of run.yaml: its key, the member it sets and whether the file gives degrees.
struct RunField {
  const char* key;
  double RunParameters::*member;
  bool angle;
};

const std::vector<RunField>& runFields() {
  static const std::vector<RunField> fields = {
    {"speed_gain", &RunParameters::speedGain, false},
    {"speed_integral_gain", &RunParameters::speedIntegralGain, false},
    {"speed_integral_limit", &RunParameters::speedIntegralLimit, false},
    {"speed_integral_start", &RunParameters::speedIntegralStart, false},
    {"speed_integral_steady", &RunParameters::speedIntegralSteady, false},
    {"descent_integral_rate", &RunParameters::descentIntegralRate, false},
    {"speedup_speed_gain", &RunParameters::speedupSpeedGain, false},
    {"speedup_placement_min", &RunParameters::speedupPlacementMin, false},
    {"speedup_share_lead", &RunParameters::speedupShareLead, false},
    {"pinned_pacing_above", &RunParameters::pinnedPacingAbove, false},
    {"pinned_until", &RunParameters::pinnedUntil, false},
    {"pinned_acceleration_lean_gain", &RunParameters::pinnedAccelerationLeanGain, false},
    {"slowdown_share_offset", &RunParameters::slowdownShareOffset, false},
    {"thrust_scale_steady", &RunParameters::thrustScaleSteady, false},
    {"speed_lead_max", &RunParameters::speedLeadMax, false},
    {"speed_trail_max", &RunParameters::speedTrailMax, false},
    {"acceleration_lean_gain", &RunParameters::accelerationLeanGain, false},
    {"pitch_placement_gain", &RunParameters::pitchPlacementGain, false},
    {"placement_actual_attitude", &RunParameters::placementActualAttitude, false},
    {"leg_length_touchdown", &RunParameters::legLengthTouchdown, false},
    {"lateral_offset", &RunParameters::lateralOffset, false},
    {"stop_lateral_offset", &RunParameters::stopLateralOffset, false},
    {"lateral_speed_gain", &RunParameters::lateralSpeedGain, false},
    {"lateral_step_mean", &RunParameters::lateralStepMean, false},
    {"curve_placement_gain", &RunParameters::curvePlacementGain, false},
    {"curve_smoothing", &RunParameters::curveSmoothing, false},
    {"curve_preview", &RunParameters::curvePreview, false},
    {"curve_heading_smoothing", &RunParameters::curveHeadingSmoothing, false},
    {"curve_offset_max", &RunParameters::curveOffsetMax, false},
    {"curve_offset_min_gain", &RunParameters::curveOffsetMinGain, false},
    {"tight_curve_curvature", &RunParameters::tightCurveCurvature, false},
    {"vpp_lean_gain", &RunParameters::vppLeanGain, false},
    {"curve_lean_preview", &RunParameters::curveLeanPreview, false},
    {"curve_actual_roll", &RunParameters::curveActualRoll, false},
    {"curve_actual_yaw", &RunParameters::curveActualYaw, false},
    {"curve_yaw_gain_scale", &RunParameters::curveYawGainScale, false},
    {"yaw_rate_feedforward", &RunParameters::yawRateFeedforward, false},
    {"curve_integral_limit", &RunParameters::curveIntegralLimit, false},
    {"curve_integral_hold", &RunParameters::curveIntegralHold, false},
    {"curve_integral_recovery", &RunParameters::curveIntegralRecovery, false},
    {"curve_vpp_weight", &RunParameters::curveVppWeight, false},
    {"curve_knee_scale", &RunParameters::curveKneeScale, false},
    {"curve_liftoff_vz_scale", &RunParameters::curveLiftoffVzScale, false},
    {"vpp_height", &RunParameters::vppHeight, false},
    {"ground_speed_match", &RunParameters::groundSpeedMatch, false},
    {"foot_pitch_touchdown_deg", &RunParameters::footPitchTouchdown, true},
    {"stance_duration_initial", &RunParameters::stanceDurationInitial, false},
    {"placement_stance_max", &RunParameters::placementStanceMax, false},
    {"placement_stance_fade", &RunParameters::placementStanceFade, false},
    {"toe_contact_fraction", &RunParameters::toeContactFraction, false},
    {"toe_on_rebound", &RunParameters::toeOnRebound, false},
    {"thrust_com_ahead", &RunParameters::thrustComAhead, false},
    {"knee_touchdown_deg", &RunParameters::kneeTouchdown, true},
    {"knee_start_compression_deg", &RunParameters::kneeStartCompression, true},
    {"start_foot_ahead_deg", &RunParameters::startFootAhead, true},
    {"start_compliance_time", &RunParameters::startComplianceTime, false},
    {"knee_stance_kp", &RunParameters::kneeStanceKp, false},
    {"knee_stance_kd", &RunParameters::kneeStanceKd, false},
    {"hip_stance_kp", &RunParameters::hipStanceKp, false},
    {"hip_stance_kd", &RunParameters::hipStanceKd, false},
    {"stance_momentum_gain", &RunParameters::stanceMomentumGain, false},
    {"swing_torque_compensation", &RunParameters::swingTorqueCompensation, false},
    {"hip_yaw_stance_kp", &RunParameters::hipYawStanceKp, false},
    {"hip_yaw_stance_kd", &RunParameters::hipYawStanceKd, false},
    {"ankle_stance_kp", &RunParameters::ankleStanceKp, false},
    {"ankle_stance_kd", &RunParameters::ankleStanceKd, false},
    {"ankle_thrust_deg", &RunParameters::ankleThrust, true},
    {"ankle_thrust_kp", &RunParameters::ankleThrustKp, false},
    {"ankle_thrust_kd", &RunParameters::ankleThrustKd, false},
    {"knee_thrust_deg", &RunParameters::kneeThrust, true},
    {"knee_thrust_weight", &RunParameters::kneeThrustWeight, false},
    {"liftoff_vz", &RunParameters::liftoffVz, false},
    {"thrust_vz_gain_deg", &RunParameters::thrustVzGain, true},
    {"thrust_adapt_gain", &RunParameters::thrustAdaptGain, false},
    {"thrust_scale_min", &RunParameters::thrustScaleMin, false},
    {"thrust_scale_max", &RunParameters::thrustScaleMax, false},
    {"start_thrust_scale", &RunParameters::startThrustScale, false},
    {"thrust_energy_cutoff", &RunParameters::thrustEnergyCutoff, false},
    {"thrust_energy_gain_deg", &RunParameters::thrustEnergyGain, true},
    {"swing_unfold_time", &RunParameters::swingUnfoldTime, false},
    {"touchdown_behind_max", &RunParameters::touchdownBehindMax, false},
    {"toe_kp", &RunParameters::toeKp, false},
    {"toe_kd", &RunParameters::toeKd, false},
    {"body_pitch_deg", &RunParameters::bodyPitch, true},
    {"touchdown_pitch_gain", &RunParameters::touchdownPitchGain, false},
    {"roll_gain", &RunParameters::rollGain, false},
    {"path_lookahead", &RunParameters::pathLookahead, false},
    {"heading_bandwidth", &RunParameters::headingBandwidth, false},
    {"path_steer_by_velocity", &RunParameters::pathSteerByVelocity, false},
    {"path_steer_gain", &RunParameters::pathSteerGain, false},
    {"swing_hip_kp", &RunParameters::swingHipKp, false},
    {"swing_hip_kd", &RunParameters::swingHipKd, false},
    {"swing_knee_kp", &RunParameters::swingKneeKp, false},
    {"swing_knee_kd", &RunParameters::swingKneeKd, false},
    {"swing_ankle_kp", &RunParameters::swingAnkleKp, false},
    {"swing_ankle_kd", &RunParameters::swingAnkleKd, false},
    {"swing_knee_hip_coupling", &RunParameters::swingKneeHipCoupling, false},
    {"idle_knee_deg", &RunParameters::idleKnee, true},
    {"idle_ankle_deg", &RunParameters::idleAnkle, true},
    {"idle_hip_max_deg", &RunParameters::idleHipMax, true},
    {"arm_scale", &RunParameters::armScale, false},
    {"arm_offset_deg", &RunParameters::armOffset, true},
    {"elbow_deg", &RunParameters::elbow, true},
    {"elbow_swing", &RunParameters::elbowSwing, false},
    {"shoulder_roll_deg", &RunParameters::shoulderRoll, true},
    {"waist_pitch_deg", &RunParameters::waistPitch, true},
    {"trunk_kp_scale", &RunParameters::trunkKpScale, false},
    {"set_point_bandwidth", &RunParameters::setPointBandwidth, false},
    {"gain_blend_time", &RunParameters::gainBlendTime, false},
    {"stop_deceleration", &RunParameters::stopDeceleration, false},
    {"stop_approach_speed", &RunParameters::stopApproachSpeed, false},
    {"stop_approach_deceleration", &RunParameters::stopApproachDeceleration, false},
    {"stop_handover_speed", &RunParameters::stopHandoverSpeed, false},
    {"stop_speed_gain", &RunParameters::stopSpeedGain, false},
    {"stop_final_speed", &RunParameters::stopFinalSpeed, false},
    {"stop_handover_time", &RunParameters::stopHandoverTime, false},
    {"stop_capture_gain", &RunParameters::stopCaptureGain, false},
    {"start_knee_kp", &RunParameters::startKneeKp, false},
    {"start_knee_kd", &RunParameters::startKneeKd, false},
    {"stop_knee_kp", &RunParameters::stopKneeKp, false},
    {"stop_knee_kd", &RunParameters::stopKneeKd, false},
    {"jump_stop_speed", &RunParameters::jumpStopSpeed, false},
    {"jump_stop_capture", &RunParameters::jumpStopCapture, false},
    {"jump_stop_half_width", &RunParameters::jumpStopHalfWidth, false},
    {"jump_stop_leg_length", &RunParameters::jumpStopLegLength, false},
    {"jump_stop_swing_gain_scale", &RunParameters::jumpStopSwingGainScale, false},
    {"jump_stop_actual_pitch", &RunParameters::jumpStopActualPitch, false},
    {"jump_stop_second_foot_time", &RunParameters::jumpStopSecondFootTime, false},
    {"jump_stop_arm_speed", &RunParameters::jumpStopArmSpeed, false},
    {"jump_stop_trailing_reach", &RunParameters::jumpStopTrailingReach, false},
    {"jump_stop_landing_time", &RunParameters::jumpStopLandingTime, false},
    {"jump_stop_stance_pitch_deg", &RunParameters::jumpStopStancePitch, true},
    {"jump_stop_fold_knee_deg", &RunParameters::jumpStopFoldKnee, true},
    {"start_lean_time", &RunParameters::startLeanTime, false},
    {"start_com_shift", &RunParameters::startComShift, false},
    {"start_com_lateral", &RunParameters::startComLateral, false},
    {"start_step_com_ahead", &RunParameters::startStepComAhead, false},
    {"start_acceleration", &RunParameters::startAcceleration, false},
    {"start_stage_speed", &RunParameters::startStageSpeed, false},
    {"start_stage_hold", &RunParameters::startStageHold, false},
    {"start_stage_rate", &RunParameters::startStageRate, false},
    {"start_thrust_deg", &RunParameters::startThrust, true},
    {"start_push_com_ahead", &RunParameters::startPushComAhead, false},
    {"step_leg_length", &RunParameters::stepLegLength, false},
    {"step_lateral_capture", &RunParameters::stepLateralCapture, false},
    {"stop_max_reach", &RunParameters::stopMaxReach, false},
    {"stop_body_pitch_deg", &RunParameters::stopBodyPitch, true},
    {"stop_rise_time", &RunParameters::stopRiseTime, false},
    {"stop_swing_compensation", &RunParameters::stopSwingCompensation, false},
    {"stop_waist_pitch_deg", &RunParameters::stopWaistPitch, true},
    {"stop_swing_gain_scale", &RunParameters::stopSwingGainScale, false},
    {"stop_hip_kp", &RunParameters::stopHipKp, false},
    {"stop_hip_kd", &RunParameters::stopHipKd, false},
    {"stop_reach_com_behind", &RunParameters::stopReachComBehind, false},
    {"contact_force", &RunParameters::contactForce, false},
    {"liftoff_force", &RunParameters::liftoffForce, false},
    {"unload_force", &RunParameters::unloadForce, false},
    {"loading_time", &RunParameters::loadingTime, false},
  };
  return fields;
}

const RunField* findRunField(const std::string& key) {
  for (const RunField& field : runFields())
    if (key == field.key) return &field;
  return nullptr;
}

// Reads the constants of one map (`run`, or a `by_speed` entry) into p. complete: every
// constant must be there (the base set); otherwise the map overrides some of them. `skip` is a
// key the map may hold that is not a constant (a by_speed entry's `speed`).
void readRunConstants(const YAML::Node& map, const std::string& path, const std::string& where, bool complete,
                      RunParameters& p, std::initializer_list<const char*> skip = {}) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (std::any_of(skip.begin(), skip.end(), [&](const char* s) { return key == s; })) continue;
    const RunField* field = findRunField(key);
    if (!field)
      throw InputError({path, entry.first.Mark().line + 1, entry.first.Mark().column + 1}, where + "." + key, "unknown constant");
    try {
      p.*(field->member) = entry.second.as<double>() * (field->angle ? kDegToRad : 1.0);
    } catch (const YAML::BadConversion&) {
      throw InputError({path, entry.second.Mark().line + 1, entry.second.Mark().column + 1}, where + "." + key, "expected a number");
    }
  }
  if (!complete) return;
  for (const RunField& field : runFields())
    if (!map[field.key])
      throw InputError({path, map.Mark().line + 1, map.Mark().column + 1}, where, std::string("missing '") + field.key + "'");
}

}  // namespace

RunSchedule loadRunSchedule(const std::string& path) {
  const YAML::Node root = loadBehaviourData(path, "run");
  RunSchedule schedule;
  const YAML::Node run = root["run"];
  if (!run || !run.IsMap()) throw InputError({path, 0, 0}, "run", "missing the run constants");
  readRunConstants(run, path, "run", true, schedule.base);
  if (const YAML::Node table = root["steady_share"]) {
    const auto bad = [&](const YAML::Node& at) {
      return InputError({path, at.Mark().line + 1, at.Mark().column + 1}, "steady_share",
                        "expected a list of [speed m/s, share m] at increasing speeds");
    };
    if (!table.IsSequence()) throw bad(table);
    for (const YAML::Node& row : table) {
      if (!row.IsSequence() || row.size() != 2) throw bad(row);
      std::pair<double, double> point;
      try {
        point = {row[0].as<double>(), row[1].as<double>()};
      } catch (const YAML::BadConversion&) {
        throw bad(row);
      }
      if (!schedule.steadyShare.empty() && point.first <= schedule.steadyShare.back().first) throw bad(row);
      schedule.steadyShare.push_back(point);
    }
  }
  const YAML::Node bySpeed = root["by_speed"];
  if (!bySpeed) return schedule;
  if (!bySpeed.IsSequence())
    throw InputError({path, bySpeed.Mark().line + 1, bySpeed.Mark().column + 1}, "by_speed", "expected a list of {speed: m/s, constant: value, ...}");
  for (std::size_t i = 0; i < bySpeed.size(); ++i) {
    const YAML::Node entry = bySpeed[i];
    const std::string where = "by_speed[" + std::to_string(i) + "]";
    const SourceLocation at{path, entry.Mark().line + 1, entry.Mark().column + 1};
    if (!entry.IsMap() || !entry["speed"]) throw InputError(at, where, "expected {speed: m/s, constant: value, ...}");
    RunParameters p = schedule.base;
    readRunConstants(entry, path, where, false, p, {"speed", "tight_curve"});
    RunParameters tight = p;
    if (const YAML::Node keys = entry["tight_curve"]) {
      if (!keys.IsMap())
        throw InputError({path, keys.Mark().line + 1, keys.Mark().column + 1}, where + ".tight_curve", "expected a map of {constant: value}");
      readRunConstants(keys, path, where + ".tight_curve", false, tight);
    }
    // The threshold is the schedule's, read from the run map only: set here it would be ignored.
    for (const YAML::Node& map : {entry, entry["tight_curve"]})
      if (map && map.IsMap() && map["tight_curve_curvature"])
        throw InputError({path, map["tight_curve_curvature"].Mark().line + 1, map["tight_curve_curvature"].Mark().column + 1},
                         where + ".tight_curve_curvature", "allowed only in the run map (the base set)");
    double speed = 0;
    try {
      speed = entry["speed"].as<double>();
    } catch (const YAML::BadConversion&) {
      throw InputError(at, where + ".speed", "expected a number (m/s)");
    }
    if (!schedule.points.empty() && speed <= schedule.points.back().first)
      throw InputError(at, where + ".speed", "speeds must increase down the list");
    schedule.points.emplace_back(speed, p);
    schedule.tightPoints.emplace_back(speed, tight);
  }
  return schedule;
}

RunParameters loadRunParameters(const std::string& path) { return loadRunSchedule(path).base; }

namespace {

// Where `speed` falls in a list of increasing speeds: the entry at or below it and the weight of
// the next one, held at the ends (weight 0 there).
template <typename T>
std::pair<std::size_t, double> bracket(const std::vector<std::pair<double, T>>& points, double speed) {
  if (speed <= points.front().first) return {0, 0.0};
  if (speed >= points.back().first) return {points.size() - 1, 0.0};
  std::size_t i = 1;
  while (points[i].first < speed) ++i;
  return {i - 1, (speed - points[i - 1].first) / (points[i].first - points[i - 1].first)};
}

}  // namespace

namespace {
RunParameters interpolate(const RunParameters& base, const std::vector<std::pair<double, RunParameters>>& points, double speed) {
  if (points.empty()) return base;
  const auto [i, w] = bracket(points, speed);
  if (w == 0) return points[i].second;
  const RunParameters& p0 = points[i].second;
  const RunParameters& p1 = points[i + 1].second;
  RunParameters p = p0;
  for (const RunField& field : runFields()) p.*(field.member) = (1 - w) * p0.*(field.member) + w * p1.*(field.member);
  return p;
}
}  // namespace

RunParameters RunSchedule::at(double speed) const { return interpolate(base, points, speed); }
RunParameters RunSchedule::tightAt(double speed) const { return interpolate(base, tightPoints, speed); }

double RunSchedule::steadyShareAt(double speed) const {
  if (steadyShare.empty()) return 0;
  const auto [i, w] = bracket(steadyShare, speed);
  return w == 0 ? steadyShare[i].second : (1 - w) * steadyShare[i].second + w * steadyShare[i + 1].second;
}

Vec2 footPlacement(double ts, const Vec2& velocity, const Vec2& desired, double heading, double footLength, double k) {
  return Vec2(0.5 * (ts * velocity[0] - std::cos(heading) * footLength) + k * (velocity[0] - desired[0]),   // (2)
              0.5 * (ts * velocity[1] - std::sin(heading) * footLength) + k * (velocity[1] - desired[1]));  // (3)
}

double pathSteeringHeading(double pathHeading, double lateralError, double lookahead) {
  return pathHeading - std::atan2(lateralError, lookahead);
}

PathSteering pathSteering(double pathHeading, double lateralError, double lookahead, double byVelocity) {
  return {pathSteeringHeading(pathHeading, (1 - byVelocity) * lateralError, lookahead),
          -byVelocity * std::atan2(lateralError, lookahead)};
}

double curvePlacement(double gain, double speed, double curvature) { return -gain * speed * speed * curvature; }

double boundedCurveOffset(double heelOut, double minGain, double speed, double curvature, double maxOut) {
  double bounded = heelOut;
  if (minGain > 0) bounded = std::max(bounded, minGain * speed * speed * std::abs(curvature));
  if (maxOut > 0) bounded = std::min(bounded, maxOut);
  return bounded;
}

// The mean of value(path.at(x)) over 17 points x, every length/16 across [s − length/2, s + length/2]
// (length <= 0: value at s).
template <class Value>
double windowAverage(const GroundPath& path, double s, double length, Value value) {
  if (length <= 0) return value(path.at(s));
  constexpr int kSamples = 16;
  double sum = 0;
  for (int i = 0; i <= kSamples; ++i) sum += value(path.at(s + length * (double(i) / kSamples - 0.5)));
  return sum / (kSamples + 1);
}

double smoothedCurvature(const GroundPath& path, double s, double length) {
  return windowAverage(path, s, length, [](const GroundPath::Sample& p) { return p.curvature; });
}

double smoothedHeadingChange(const GroundPath& path, double s0, double s, double length) {
  const double from = path.at(s0).headingRad;
  return windowAverage(path, s, length, [from](const GroundPath::Sample& p) { return wrapAngle(p.headingRad - from); });
}

Vec3 leanTiltedPivotAxis(const Vec3& axis, double roll, double desiredRoll, double gain) {
  return Rotation(gain * (roll - desiredRoll), XAxis) * axis;
}

double virtualPivotHipTorque(const Vec3& pressure, const Vec3& force, const Vec3& pivot, const Vec3& hip, const Vec3& across, const Vec3& axis) {
  const Vec3 toPivot = pivot - pressure;
  const Vec3 aimed = force + (force[2] * dot(toPivot, across) / toPivot[2] - dot(force, across)) * across;
  return dot(cross(hip - pressure, aimed), axis);
}

double curveLean(double speed, double curvature) {
  return -std::atan(speed * speed * curvature / kGravity);
}

double accelerationLean(double acceleration) { return std::atan(acceleration / kGravity); }

double pacedSpeed(double asked, double measured, double lead, double trail) {
  return std::clamp(asked, measured - trail, measured + lead);
}

void RunController::Filtered::step(double target, double t, double omega) {
  // Advance to t along the current segment, then choose the acceleration of a critically
  // damped follower for the next segment (held constant until the next step).
  value = at(t);
  rate = rateAt(t);
  since = t;
  acceleration = omega * omega * (target - value) - 2 * omega * rate;
}

RunController::RunController(const ActorModel& actor, const SimbodyMatterSubsystem& matter, RunSchedule schedule,
                             StandParameters standParameters)
    : ActorController({"flight", "loading", "heel", "heel_toe", "toe", "unloading", "stand", "start"},
                      actor.actor->startSpeed > 0 ? kHeelToe : kStart),
      actor_(actor),
      matter_(matter),
      schedule_(std::move(schedule)),
      p_(schedule_.base),
      stand_(actor, matter, std::move(standParameters)) {
  trace_ = std::getenv("ATHLETICS_RUN_TRACE") != nullptr;
  p_ = schedule_.at(desiredSpeed(0));
  forwardSpeedFiltered_ = actor.actor->startSpeed;
  const char* sides[2] = {"l", "r"};
  for (int s = 0; s < 2; ++s) {
    const std::string side = sides[s];
    legs_[s] = {actor.dofIndex("hip_" + side + "_pitch"), actor.dofIndex("hip_" + side + "_roll"),
                actor.dofIndex("hip_" + side + "_yaw"),   actor.dofIndex("knee_" + side + "_pitch"),
                actor.dofIndex("ankle_" + side + "_pitch"), actor.dofIndex("toe_" + side + "_pitch")};
    shoulder_[s][0] = actor.dofIndex("shoulder_" + side + "_pitch");
    shoulder_[s][1] = actor.dofIndex("shoulder_" + side + "_roll");
    shoulder_[s][2] = actor.dofIndex("shoulder_" + side + "_yaw");
    elbow_[s] = actor.dofIndex("elbow_" + side + "_pitch");
    wrist_[s][0] = actor.dofIndex("wrist_" + side + "_pitch");
    wrist_[s][1] = actor.dofIndex("wrist_" + side + "_roll");
    footSegment_[s] = actor.description.segmentIndex("foot_" + side);
    thighSegment_[s] = actor.description.segmentIndex("thigh_" + side);
    toesSegment_[s] = actor.description.segmentIndex("toes_" + side);
    if (legs_[s].hipPitch < 0 || legs_[s].knee < 0 || legs_[s].ankle < 0 || footSegment_[s] < 0 || thighSegment_[s] < 0)
      throw RunError("actor '" + actor.actor->name + "': the run behaviour needs hips, knees, ankles and feet");
  }
  const char* axes[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) {
    waist_[k] = actor.dofIndex(std::string("waist_") + axes[k]);
    neck_[k] = actor.dofIndex(std::string("neck_") + axes[k]);
  }

  // Leg geometry from the reference pose (model frame).
  const auto jointPosition = [&](const std::string& segment) { return actor.bodyOriginInModel[actor.description.segmentIndex(segment)]; };
  const Vec3 hip = jointPosition("thigh_l"), knee = jointPosition("shank_l"), ankle = jointPosition("foot_l");
  thigh_ = (hip - knee).norm();
  shank_ = (knee - ankle).norm();
  ankleHeight_ = ankle[2];
  double heel = 0, ball = 0;
  for (std::size_t c = 0; c < actor.contacts.size(); ++c) {
    const ContactHandle& contact = actor.contacts[c];
    for (int s = 0; s < 2; ++s) {
      if (contact.segment != footSegment_[s] && contact.segment != toesSegment_[s]) continue;
      const bool isHeel = contact.name.find("heel") != std::string::npos;
      (isHeel ? heelContacts_[s] : ballContacts_[s]).push_back(static_cast<int>(c));
    }
  }
  for (const ContactSphere& sphere : actor.description.contacts) {
    if (sphere.segment != footSegment_[0]) continue;
    const double x = sphere.center[0] - ankle[0];
    if (sphere.name.find("heel") != std::string::npos) heel = std::max(heel, -x);
    if (sphere.name.find("ball") != std::string::npos) ball = std::max(ball, x);
  }
  heelBehindAnkle_ = heel;
  footLength_ = heel + ball;
  stanceEstimate_ = p_.stanceDurationInitial;

  // The ground contact forces come from the system's compliant contact subsystem.
  const System& system = matter.getSystem();
  for (int i = 0; i < system.getNumSubsystems(); ++i) {
    const Subsystem& subsystem = system.getSubsystem(SubsystemIndex(i));
    if (subsystem.getName() == "CompliantContactSubsystem")
      contact_ = &static_cast<const CompliantContactSubsystem&>(subsystem);  // a handle: no data of its own
  }

  // Start pose: mid-stance on the left (active) leg, the bottom of the bounce where the
  // vertical velocity is zero: the leg under the hip, knee bent, foot flat; the right (idle)
  // leg tucked under the body, swinging forward. The shot starts the body moving (start.speed).
  const std::size_t n = actor.dofs.size();
  angle_.resize(n);
  kp_.resize(n);
  kd_.resize(n);
  target_.assign(n, 0);
  targetKp_.assign(n, 0);
  targetKd_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    targetKp_[i] = actor.dofs[i].description->kp;
    targetKd_[i] = actor.dofs[i].description->kd;
  }
  const double kneeMid = p_.kneeTouchdown + p_.kneeStartCompression;
  target_[legs_[0].hipPitch] = -kneeMid / 2 - p_.bodyPitch - p_.startFootAhead;
  target_[legs_[0].knee] = kneeMid;
  target_[legs_[0].ankle] = -kneeMid / 2 + p_.startFootAhead;  // foot flat
  // Hip angles at the (virtual) previous liftoff, for equation 4: idle leg back, active forward.
  alphaLo_[0] = 0.3;
  betaLo_[0] = -0.6;
  target_[legs_[1].hipPitch] = alphaLo_[0] - (target_[legs_[0].hipPitch] - betaLo_[0]);
  target_[legs_[1].knee] = p_.idleKnee;
  target_[legs_[1].ankle] = p_.idleAnkle;
  kneeRest_ = kneeMid;
  thrustScale_ = p_.startThrustScale;
  // A running start is an estimated initial condition (the paper's simulations start from
  // one), and so is the controller's own state: the speed integral starts at
  // speed_integral_start. The 4.0 set's is the share that steady running at 4 m/s holds it at:
  // from 0, the first steps placed the feet as if no integral were needed and braked (a start
  // at 4 m/s fell to 3.0 m/s in its first second and was back above 3.7 m/s only after 3.6 s).
  // The base set's is 0: a 3 m/s start from its steady share falls (docs/running.md, round 17).
  if (actor.actor->startSpeed > 0 && p_.speedIntegralGain > 0)
    speedErrorIntegral_ = std::clamp(p_.speedIntegralStart, -p_.speedIntegralLimit, p_.speedIntegralLimit) / p_.speedIntegralGain;
  touchdownTime_ = -0.5 * stanceEstimate_;
  stanceWeight_[0] = {0, 0, 1, 1};
  stanceWeight_[1] = {0, 0, 0, 0};
  standingStart_ = actor.actor->startSpeed <= 0;
  if (standingStart_) {
    // Standing start: the set phase is the stand behaviour's (command()); the runner's set
    // points take over from the stand's commands at the first step (update()).
    kneeRest_ = p_.kneeTouchdown;
    stanceWeight_[1] = {0, 0, 1, 1};
    touchdownTime_ = 0;
  }
  if (actor.actor->path) {
    path_.emplace(actor.actor->path->waypoints);
    const athletics::Vec3& start = actor.actor->startPosition;
    const GroundPath::Projection here = path_->project({start[0], start[1]});
    pathS_ = here.s;
    pathHeading_.reset(pathSteering(here.headingRad, here.lateralError, p_.pathLookahead, p_.pathSteerByVelocity).heading, 0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    angle_[i].reset(target_[i], 0);
    kp_[i].reset(targetKp_[i], 0);
    kd_[i].reset(targetKd_[i], 0);
  }
}

double RunController::choreographySpeed(double t) const {
  double speed = actor_.actor->startSpeed > 0 ? actor_.actor->startSpeed : 3.0;
  for (const ChoreographyKey& key : actor_.actor->choreography) {
    const auto v = key.numbers.find("speed");
    if (v == key.numbers.end() || key.time > t) continue;
    speed = SmoothTransition{key.time, key.ramp, speed, v->second}.value(t);
  }
  // A stop's slow-down (checkStop) is a key of its own: from its start the speed asked for is
  // the approach speed, and governSpeed() paces the change as any other.
  if (approachStart_ >= 0 && t >= approachStart_) speed = std::min(speed, schedule_.base.stopApproachSpeed);
  return std::min(speed, startStageSpeed(t, speed));
}

double RunController::startStageSpeed(double t, double asked) const {
  // A standing start to a fast speed runs first at the stage speed, then changes up to the speed
  // asked for as a key ramping over (asked - stage) / start_stage_rate would, which
  // governSpeed() paces as any other change (RunParameters::startStageSpeed).
  const RunParameters& base = schedule_.base;
  if (!standingStart_ || base.startStageSpeed <= 0 || asked <= base.startStageSpeed + kStartStageMargin) return Infinity;
  if (firstStepTime_ < 0) return base.startStageSpeed;
  const double changeStart = firstStepTime_ + base.startStageSpeed / base.startAcceleration + base.startStageHold;
  const double ramp = base.startStageRate > 0 ? (asked - base.startStageSpeed) / base.startStageRate : 0.0;
  return SmoothTransition{changeStart, ramp, base.startStageSpeed, asked}.value(t);
}

bool RunController::nearCurve(const RunParameters& p, double minCurvature) const {
  // Within path_lookahead of an arc, or within half of curve_smoothing: as far as the smoothed
  // curvature reaches, so that what acts near a curve lasts as long as the lean does (which
  // curve_preview and curve_lean_preview move ahead).
  const double window = std::max(p.pathLookahead, 0.5 * p.curveSmoothing);
  const double ahead = window + std::max(0.0, p.curvePreview) + std::max(0.0, p.curveLeanPreview);
  for (const GroundPath::Piece& piece : path_->pieces())
    if (piece.curvature != 0 && std::abs(piece.curvature) >= minCurvature && piece.startS < pathS_ + ahead && piece.startS + piece.length > pathS_ - window)
      return true;
  return false;
}

double RunController::curvatureAt(double s) const { return smoothedCurvature(*path_, s + p_.curvePreview, p_.curveSmoothing); }

double RunController::desiredSpeed(double t) const {
  double speed = choreographySpeed(t);
  // A change of speed is paced (a reference governor, governSpeed()): while it lasts, the
  // speed asked for stays within speed_lead_max above and speed_trail_max below the measured
  // one, so equation 2 and the speed integral never ask for more than the runner follows, and
  // the by_speed constants, scheduled on this speed, stay those of the gait it runs.
  if (pacing_) speed = pacedSpeed(speed, forwardSpeedFiltered_, p_.speedLeadMax, p_.speedTrailMax);
  speed = std::min(speed, rampUpSpeed(t));
  if (stopping_) speed = std::min(speed, std::max(0.0, stopFromSpeed_ - p_.stopDeceleration * (t - stopStart_)));
  return speed;
}

double RunController::rampUpSpeed(double t) const {
  if (!standingStart_) return Infinity;
  return firstStepTime_ < 0 ? 0.0 : schedule_.base.startAcceleration * (t - firstStepTime_);  // from a stand: 0 until the first step, then a ramp up
}

void RunController::governSpeed(double t, double forwardSpeed, double dt) {
  constexpr double kFilterTime = 0.3;  // s, about a stride: the ripple within it is not a change of speed
  forwardSpeedFiltered_ += (forwardSpeed - forwardSpeedFiltered_) * std::min(1.0, dt / kFilterTime);
  // Pacing starts with a ramp of the shot's speed keys and lasts until the runner has come
  // within 0.05 m/s of the speed asked for after it; a standing start's ramp up and the stop
  // have their own ramps and are not paced. At a steady speed nothing here acts.
  const double target = choreographySpeed(t);
  // While the standing start's ramp up is below the shot's speed, a key's ramp is no change to
  // pace either. (Without this test a first key ramping from the default 3 m/s to 3.01 paced
  // the start, and one to exactly 3 did not; docs/running.md, round 11.)
  const bool rampingUp = rampUpSpeed(t) < target;
  if (stopping_ || handoverTime_ >= 0 || rampingUp) pacing_ = false;
  else if (const double before = choreographySpeed(std::max(0.0, t - 0.01)); before != target) {  // (before 0 it is the start speed, not a ramp)
    pacing_ = true;
    pacingUp_ = target > before;
  }
  else if (std::abs(target - forwardSpeedFiltered_) < 0.05) pacing_ = false;
}

void RunController::checkStop(const SimTK::State& state, const CenterOfMass& com) {
  const double t = state.getTime();
  if (!stopping_) {
    bool cue = false;
    for (const ChoreographyKey& key : actor_.actor->choreography)
      if (key.numbers.count("stop") && key.time <= t) cue = true;
    // From faster than the approach speed a stop first slows to it: a stop key starts that
    // slow-down, and the stop itself follows once it is done (the paced change has come within
    // its 0.05 m/s, or has taken twice as long as the deceleration it measures).
    const double approachSpeed = schedule_.base.stopApproachSpeed;
    const double approachDeceleration = schedule_.base.stopApproachDeceleration;
    const auto stopDistance = [&](double v) { return v * v / (2 * p_.stopDeceleration) + 0.5 * v; };
    const bool tooFast = approachSpeed > 0 && choreographySpeed(t) > approachSpeed + kStopApproachMargin;
    const auto startApproach = [&] {
      approachFromSpeed_ = choreographySpeed(t);  // (before approachStart_ caps it)
      approachStart_ = t;
    };
    if (cue && approachStart_ < 0 && tooFast) startApproach();
    if (approachStart_ >= 0 && cue) {
      const double expected = (approachFromSpeed_ - approachSpeed) / approachDeceleration;
      const double since = t - approachStart_;
      cue = (since > 0.1 && !pacing_) || since > 2 * expected;
    }
    // The end of the path: start slowing where the ramp down brings the runner to rest at the
    // last point (plus half a second of running in hand for the last steps), and from faster
    // than the approach speed, slow to it first, far enough ahead to be done by then.
    if (path_ && actor_.actor->path->stopAtEnd) {
      const double v = desiredSpeed(t), remaining = path_->length() - pathS_;
      if (remaining <= stopDistance(v)) cue = true;
      else if (approachStart_ < 0 && tooFast &&
               remaining <= stopDistance(approachSpeed) + (v * v - approachSpeed * approachSpeed) / (2 * approachDeceleration))
        startApproach();
    }
    if (cue) {
      stopFromSpeed_ = desiredSpeed(t);
      stopStart_ = t;
      stopping_ = true;
      speedErrorIntegral_ = 0;
    }
    return;
  }
  if (handoverTime_ >= 0) return;
  const double speed = Vec2(com.velocity[0], com.velocity[1]).norm();
  const double loaded = 0.1 * actor_.mass * kGravity;
  // Both feet down, side by side (not a lunge: the walking steps close that first), slow.
  const bool sideBySide = std::abs(ankleAheadOfCom(state, 0) - ankleAheadOfCom(state, 1)) < 0.2;
  if (speed <= p_.stopHandoverSpeed && sideBySide && measureFoot(state, 0).force > loaded && measureFoot(state, 1).force > loaded)
    handOverToStand(state);
}

void RunController::handOverToStand(const SimTK::State& state) {
  handoverTime_ = state.getTime();
  stand_.takeOver(state, p_.stopRiseTime, jumpStop_ ? p_.jumpStopLandingTime : 0.0);
  machine_.transition(kStand, state.getTime());
}

double RunController::desiredHeading(double t) const {
  if (path_) return pathHeading_.at(t);
  double heading = actor_.actor->startHeadingRad;
  for (const ChoreographyKey& key : actor_.actor->choreography) {
    const auto v = key.numbers.find("heading");
    if (v == key.numbers.end() || key.time > t) continue;
    heading = SmoothTransition{key.time, key.ramp, heading, v->second}.value(t);
  }
  return heading;
}

double RunController::desiredHeadingRate(double t) const {
  if (path_) return pathHeading_.rateAt(t);
  // The choreography's keys are smooth ramps; their composition's rate by a central difference.
  const double dt = 1e-4;
  return wrapAngle(desiredHeading(t + dt) - desiredHeading(t - dt)) / (2 * dt);
}

void RunController::followPath(const SimTK::State& state) {
  const double t = state.getTime();
  const CenterOfMass com = actorCenterOfMass(matter_, actor_, state);
  double curvature = 0;
  if (path_) {
    const GroundPath::Projection here = path_->project({com.position[0], com.position[1]}, pathS_);
    pathS_ = here.s;
    pathLateralError_ = here.lateralError;
    // The heading filter lags its target by about 2/ω (critically damped): take the path's
    // heading that far ahead, so the runner turns with the corner instead of after it.
    const double lagDistance = desiredSpeed(t) * 2 / p_.headingBandwidth;
    double aheadHeading = here.headingRad + (path_->at(pathS_ + lagDistance).headingRad - path_->at(pathS_).headingRad);
    // The lean and the curve placement turn the runner along the path the smoothed curvature
    // draws (curve_smoothing, read curve_preview ahead), which starts turning before the arc; a
    // heading that turns only with the arc then reads that early turn as a sideways speed error,
    // and equation 3 places the feet to undo it (docs/running.md, round 29).
    if (p_.curveHeadingSmoothing > 0) {
      const double smoothed = here.headingRad + smoothedHeadingChange(*path_, pathS_, pathS_ + lagDistance + p_.curvePreview, p_.curveSmoothing);
      aheadHeading += p_.curveHeadingSmoothing * wrapAngle(smoothed - aheadHeading);
    }
    // The lateral error steers the heading, or (path_steer_by_velocity) only the desired
    // velocity of equations 2–3, so that the body keeps facing along the path while it corrects.
    const PathSteering steering = pathSteering(aheadHeading, here.lateralError, p_.pathLookahead, p_.pathSteerByVelocity);
    pathHeading_.step(steering.heading, t, p_.headingBandwidth);
    steeringAngle_ = steering.velocityAngle;
    // Lean for the curvature a little ahead (about one step), so the lean is there on entry.
    // (curve_lean_preview: the lean further ahead again, so that with vpp_lean_gain the stance
    // before the arc leans the body in while the placement and the heading still run straight.)
    curvature = curvatureAt(pathS_ + 0.5 * desiredSpeed(t) * stanceEstimate_ * 2 + std::max(0.0, p_.curveLeanPreview));
  }
  desiredRoll_.step(p_.rollGain * curveLean(desiredSpeed(t), curvature), t, p_.headingBandwidth);
}

RunController::Foot RunController::measureFoot(const SimTK::State& state, int leg) const {
  Foot foot;
  const auto touching = [&](int c) {
    const ContactHandle& contact = actor_.contacts[c];
    const Vec3 center = actor_.bodies[contact.segment].findStationLocationInGround(state, contact.centerInBody);
    return center[2] - contact.radius < 1e-3 || sphereForce_[c][2] > 1;
  };
  for (int c : heelContacts_[leg]) {
    foot.force += sphereForce_[c][2];
    foot.heel = foot.heel || touching(c);
  }
  for (int c : ballContacts_[leg]) {
    foot.force += sphereForce_[c][2];
    foot.ball = foot.ball || touching(c);
  }
  foot.any = foot.heel || foot.ball;
  return foot;
}

double RunController::vppRollTorque(const SimTK::State& state, int leg) const {
  // Humans running point the ground force at a virtual pivot above the COM in the frontal plane
  // (Maus et al. 2010; Drama et al. 2022, J. Exp. Biol. 225): the body then hangs from that
  // point like a pendulum, and in a curve it leans into the tilted resultant of gravity and the
  // centripetal force by itself. The foot's measured force (at the last update) keeps its
  // vertical and forward parts; its sideways part is the one that points it at the pivot. For
  // a massless leg the hip then holds the moment (H − P) × F about its centre H.
  Vec3 pressure(0);
  Vec3 force(0);
  for (const std::vector<int>* group : {&heelContacts_[leg], &ballContacts_[leg]})
    for (int c : *group) {
      const double fz = sphereForce_[c][2];
      if (fz <= 0) continue;
      const ContactHandle& contact = actor_.contacts[c];
      const Vec3 center = actor_.bodies[contact.segment].findStationLocationInGround(state, contact.centerInBody);
      pressure += fz * (center - Vec3(0, 0, contact.radius));
      force += sphereForce_[c];
    }
  if (force[2] < 0.1 * actor_.mass * kGravity) return std::numeric_limits<double>::quiet_NaN();
  pressure /= force[2];
  const MobilizedBody& pelvis = actor_.bodies[0];
  const double heading = desiredHeading(state.getTime());
  Vec3 pivotAxis = pelvis.getBodyRotation(state).z();
  // The pivot along the pelvis's axis makes the body hang along the ground force, and the lean
  // comes only as fast as the force tilts: the first curve stances are under-leaned and
  // under-turn (round 29). Tilting the pivot out of the curve by the lean's shortfall aims the
  // force higher on the inside: more roll torque into the curve, less sideways force, the trade
  // a runner makes in the step before a bend.
  if (p_.vppLeanGain != 0) {
    const Rotation headingFromWorld(-heading, ZAxis);
    const double roll = attitude(headingFromWorld * pelvis.getBodyRotation(state))[1];
    pivotAxis = ~headingFromWorld * leanTiltedPivotAxis(headingFromWorld * pivotAxis, roll, desiredRoll_.at(state.getTime()), p_.vppLeanGain);
  }
  const Vec3 pivot = actorCenterOfMass(matter_, actor_, state).position + p_.vppHeight * pivotAxis;
  const Vec3 across(-std::sin(heading), std::cos(heading), 0);
  const DofHandle& roll = actor_.dofs[legs_[leg].hipRoll];
  const MobilizedBody& thigh = matter_.getMobilizedBody(roll.body);
  const Vec3 hip = thigh.findStationLocationInGround(state, thigh.getOutboardFrame(state).p());
  const Rotation groundFromF = thigh.getParentMobilizedBody().getBodyRotation(state) * thigh.getInboardFrame(state).R();
  const Vec3 axis = groundFromF * thigh.getH_FMCol(state, MobilizerUIndex(roll.coordinate))[0];
  const double limit = roll.description->torqueLimit;
  return std::clamp(virtualPivotHipTorque(pressure, force, pivot, hip, across, axis), -limit, limit);
}

std::vector<ActorController::Signal> RunController::signals() const {
  std::vector<Signal> names = {
      {"requested_speed", "m/s", "the shot's speed keys, ramped (from a stop's slow-down on, at most its approach speed; in a fast standing start, at most its stage speed until its change up): before a standing start's ramp, the pacing of a change and the stop's deceleration"},
      {"desired_speed", "m/s", "the speed the controller aims for (equation 2's desired velocity): the request paced, bounded by a standing start's ramp and a stop's deceleration"},
      {"forward_speed", "m/s", "the centre of mass's speed along the heading through the controller's low-pass (a stride's ripple out): what the pacing and the constants' schedule read"},
      {"desired_heading", "rad", "the facing direction the stance hip servos the pelvis to (about +Z; from the heading keys or the path)"},
      {"desired_lean", "rad", "the pelvis roll target, the lean into a curve (about the heading's forward axis; positive lifts the left side)"},
      {"speed_integral_share", "m", "the speed error integral's share of the foot placement ahead of the hip (added to equation 2, within its limit)"},
      {"thrust_scale", "1", "the push-off regulation's factor on the stance ankle's thrust angle and stiffness"},
      {"stance_estimate", "s", "t_s of equation 2: the stance duration expected from the previous stances"},
      {"active_leg", "1", "the leg the state machine (Figure 3) follows: 0 left, 1 right"},
      {"pacing", "1", "1 while a change of speed is paced (the desired speed held near the measured one), else 0"},
      {"stop_phase", "1", "0 running, 1 slowing to the stop's approach speed, 2 stopping, 3 the stand behaviour has taken over"},
  };
  if (path_) {
    names.push_back({"path_arc_length", "m", "the arc length of the runner's projection on the shot's path"});
    names.push_back({"path_lateral_error", "m", "the centre of mass's distance from the path, across it (> 0: to its left), which the steering corrects"});
  }
  // The stand behaviour's, which balances a standing start's set phase and the end of a stop.
  for (Signal signal : stand_.signals()) {
    signal.name = "stand_" + signal.name;
    signal.description = "the stand behaviour's (a standing start's set phase, and from stop_phase 3): " + signal.description;
    names.push_back(signal);
  }
  return names;
}

void RunController::sampleSignals(const SimTK::State& state, std::vector<double>& values) const {
  const double t = state.getTime();
  const double stopPhase = handoverTime_ >= 0 ? 3 : stopping_ ? 2 : approachStart_ >= 0 ? 1 : 0;
  values = {choreographySpeed(t), desiredSpeed(t), forwardSpeedFiltered_, desiredHeading(t), desiredRoll_.at(t), speedIntegralShare(),
            thrustScale_, stanceEstimate_, static_cast<double>(active_), pacing_ ? 1.0 : 0.0, stopPhase};
  if (path_) values.insert(values.end(), {pathS_, pathLateralError_});
  std::vector<double> stand;
  stand_.sampleSignals(state, stand);
  values.insert(values.end(), stand.begin(), stand.end());
}

double RunController::ankleAheadOfCom(const SimTK::State& state, int leg) const {
  const double heading = desiredHeading(state.getTime());
  const Vec3 ankle = actor_.bodies[footSegment_[leg]].getBodyOriginLocation(state);
  const Vec3 d = ankle - actorCenterOfMass(matter_, actor_, state).position;
  return std::cos(heading) * d[0] + std::sin(heading) * d[1];
}

void RunController::command(const SimTK::State& state, std::vector<ServoCommand>& commands) const {
  if (machine_.current() == kStart) {  // the standing start's set phase: the stand behaviour
    stand_.command(state, commands);
    return;
  }
  runCommand(state, commands);
  if (handoverTime_ < 0) return;
  // Stopped: the stand controller's commands take over, blended in over stop_handover_time so
  // no servo torque jumps (a quintic from the runner's commands to the stand's).
  std::vector<ServoCommand> stand;
  stand_.command(state, stand);
  const double w = SmoothTransition{handoverTime_, p_.stopHandoverTime, 0, 1}.value(state.getTime());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    ServoCommand& c = commands[i];
    const ServoCommand& s = stand[i];
    const double limit = actor_.dofs[i].description->torqueLimit;
    c.angle = (1 - w) * c.angle + w * s.angle;
    c.velocity = (1 - w) * c.velocity + w * s.velocity;
    c.kp = (1 - w) * c.kp + w * s.kp;
    c.kd = (1 - w) * c.kd + w * s.kd;
    if (std::isfinite(s.minTorque)) c.minTorque = w * s.minTorque - (1 - w) * limit;
    if (std::isfinite(s.maxTorque)) c.maxTorque = w * s.maxTorque + (1 - w) * limit;
  }
}

void RunController::runCommand(const SimTK::State& state, std::vector<ServoCommand>& commands) const {
  const std::size_t n = actor_.dofs.size();
  commands.resize(n);
  const double t = state.getTime();
  for (std::size_t i = 0; i < n; ++i)
    commands[i] = {angle_[i].at(t), angle_[i].rateAt(t), std::max(0.0, kp_[i].at(t)), std::max(0.0, kd_[i].at(t))};
  if (state.getSystemStage() < Stage::Velocity) return;  // initial pose only

  // The start: the shot gives every body the start speed, so the stance (left) foot slides
  // at first; a relaxed leg lets friction stop the foot instead of braking the whole body
  // (whose braking impulse below the COM pitches it forward).
  if (t < p_.startComplianceTime) {
    const double s = std::pow(t / p_.startComplianceTime, 2);
    for (int dof : {legs_[0].hipPitch, legs_[0].knee, legs_[0].ankle, legs_[0].toe})
      if (dof >= 0) { commands[dof].kp *= s; commands[dof].kd *= s; }
  }

  // Stance: the hip servos the body's attitude (pitch slightly forward, roll, yaw to the
  // desired heading), blended in over the first moments of stance.
  const Rotation headingFromWorld(-desiredHeading(t), ZAxis);
  const MobilizedBody& pelvis = actor_.bodies[0];
  const Vec3 tilt = attitude(headingFromWorld * pelvis.getBodyRotation(state));
  // Pitch and roll rates the stance hip damps: the pelvis's, blended with the whole body's
  // average angular velocity (I⁻¹L). Only the ground reaction changes L, and the stance hip's
  // torque is what tilts the ground reaction, so damping the body's L, not just the pelvis's
  // spin, is what leaves the next flight without a pitch the flight cannot undo.
  Vec3 rate = headingFromWorld * pelvis.getBodyAngularVelocity(state);
  // (Only a leg in stance uses it: in flight the whole-body sum is skipped.)
  if (p_.stanceMomentumGain > 0 && (stanceWeight_[0].value(t) > 0 || stanceWeight_[1].value(t) > 0)) {
    const Vec3 average = headingFromWorld * actorAverageAngularVelocity(matter_, actor_, state);
    for (int k = 0; k < 2; ++k) rate[k] = (1 - p_.stanceMomentumGain) * rate[k] + p_.stanceMomentumGain * average[k];
  }
  const auto q = [&](int dof) { return dofAngle(state, dof); };
  const auto u = [&](int dof) { return matter_.getMobilizedBody(actor_.dofs[dof].body).getOneU(state, actor_.dofs[dof].coordinate); };
  const bool inCurve = p_.curveVppWeight > 0 && inCurve_;  // (nearCurve() changes only at updates)
  for (int s = 0; s < 2; ++s) {
    const double w = stanceWeight_[s].value(t);
    if (w <= 0) continue;
    const LegDofs& leg = legs_[s];
    const auto blend = [&](int dof, double angle, double velocity) {
      if (dof < 0) return;
      commands[dof].angle = (1 - w) * commands[dof].angle + w * angle;
      commands[dof].velocity = (1 - w) * commands[dof].velocity + w * velocity;
    };
    // The stop's walking steps brake: the ground force behind the COM pitches the body
    // forward, so their pitch target leans back (stop_body_pitch).
    const double pitchTarget = finalStep_ ? p_.stopBodyPitch : jumpStopArmed_ ? p_.jumpStopStancePitch : p_.bodyPitch - stancePitchOffset_ + accelerationLean_;
    blend(leg.hipPitch, q(leg.hipPitch) + (tilt[0] - pitchTarget), u(leg.hipPitch) + rate[1]);
    {
      // Roll: the servo on the pelvis's roll, or near a curve in part the virtual pivot's torque
      // (as a set-point shift of the same servo: that share of its torque before the servo's
      // clamp; the swing hip's compensation below is added on top).
      double error = tilt[1] - desiredRoll_.at(t), damping = rate[0];
      const double vppWeight = inCurve && leg.hipRoll >= 0 && commands[leg.hipRoll].kp > 0 ? p_.curveVppWeight : 0.0;
      if (vppWeight > 0) {
        const double torque = vppRollTorque(state, s);
        if (std::isfinite(torque)) {
          const ServoCommand& c = commands[leg.hipRoll];
          error = (1 - vppWeight) * (error + c.kd / c.kp * damping) + vppWeight * torque / c.kp;
          damping = 0;
        }
      }
      blend(leg.hipRoll, q(leg.hipRoll) + error, u(leg.hipRoll) + damping);
    }
    // Yaw: in a curve the heading turns at v·κ (0.67 rad/s on a 6 m arc at 4 m/s); a servo that
    // damps the pelvis's yaw rate towards 0 brakes that turn and the pelvis lags by kd/kp × the
    // rate. yaw_rate_feedforward damps it towards the desired heading's rate instead.
    const double yawRateTarget = p_.yawRateFeedforward > 0 ? p_.yawRateFeedforward * desiredHeadingRate(t) : 0.0;
    blend(leg.hipYaw, q(leg.hipYaw) - wrapAngle(tilt[2]), u(leg.hipYaw) - (rate[2] - yawRateTarget));
    // The swing hip's torque reacts on the pelvis too: the stance hip takes it over, so the
    // pelvis feels only the attitude servo (the torque distribution of Yin et al.'s SIMBICON,
    // 2007: stance hip = −torso − swing hip). Added as a set-point shift of the stance servo.
    const double compensation = finalStep_ ? p_.stopSwingCompensation : p_.swingTorqueCompensation;
    if (compensation > 0) {
      const LegDofs& swing = legs_[1 - s];
      for (auto [stanceDof, swingDof] : {std::pair{leg.hipPitch, swing.hipPitch}, std::pair{leg.hipRoll, swing.hipRoll}}) {
        if (stanceDof < 0 || swingDof < 0 || commands[stanceDof].kp <= 0) continue;
        const ServoCommand& c = commands[swingDof];
        const double limit = actor_.dofs[swingDof].description->torqueLimit;
        const double swingTorque = std::clamp(c.kp * (c.angle - q(swingDof)) + c.kd * (c.velocity - u(swingDof)), -limit, limit);
        commands[stanceDof].angle -= w * compensation * swingTorque / commands[stanceDof].kp;
      }
    }
  }
}

void RunController::computeTargets(const SimTK::State& state) {
  const double t = state.getTime();
  const double mass = actor_.mass;
  const double heading = desiredHeading(t);
  const Rotation headingFromWorld(-heading, ZAxis);
  const CenterOfMass com = actorCenterOfMass(matter_, actor_, state);
  const Vec3 velocity = headingFromWorld * com.velocity;
  const Rotation R_HP = headingFromWorld * actor_.bodies[0].getBodyRotation(state);
  const double pelvisPitch = attitude(R_HP)[0];
  const auto q = [&](int dof) { return dofAngle(state, dof); };
  const auto setGains = [&](int dof, double kpPerKg, double kdPerKg) {
    if (dof < 0) return;
    targetKp_[dof] = kpPerKg * mass;
    targetKd_[dof] = kdPerKg * mass;
  };  // A leg in the air (the active leg in flight, the idle leg always): the swing gains.
  const auto setSwingGains = [&](const LegDofs& leg) {
    setGains(leg.hipPitch, p_.swingHipKp, p_.swingHipKd);
    setGains(leg.hipRoll, p_.swingHipKp, p_.swingHipKd);
    setGains(leg.hipYaw, p_.swingHipKp * 0.2, p_.swingHipKd * 0.2);
    setGains(leg.knee, p_.swingKneeKp, p_.swingKneeKd);
    setGains(leg.ankle, p_.swingAnkleKp, p_.swingAnkleKd);
    setGains(leg.toe, p_.toeKp * 0.2, p_.toeKd * 0.2);
  };


  const int a = active_, idle = 1 - active_;
  const double side[2] = {1, -1};  // +y is the left
  const LegDofs& A = legs_[a];
  const LegDofs& I = legs_[idle];
  const int st = machine_.current();
  const bool inCurve = path_ && nearCurve();  // what acts near a curve only (path_steer_gain, the curve_* keys)
  inCurve_ = inCurve;

  if (st == kFlight) {
    // Equations 2–3 in the heading frame (θ = 0 there), then the leg length at touchdown gives
    // z_hh and the leg's inverse kinematics the hip and knee.
    const Vec2 desiredVelocity = desiredSpeed(t) * Vec2(std::cos(steeringAngle_), std::sin(steeringAngle_));
    // Equation 2's t_s, no longer than placement_stance_max (docs/running.md, round 18). The
    // gait limps: left and right stances alternate by 10-20 % (docs/gait.md), and the previous
    // stance's duration fed that alternation back into the next placement; above 3 m/s the speed
    // integral then sat at its limit, and 3.5-4.25 m/s ran 2-10 % slow or surged. A standing
    // start's first stances are long (0.3 s) and its acceleration was tuned with them, so there
    // the bound comes in over placement_stance_fade after its ramp reaches the shot's speed.
    double boundWeight = 1;
    if (standingStart_)
      boundWeight = p_.placementStanceFade > 0
                        ? std::clamp((rampUpSpeed(t) - choreographySpeed(t)) / (schedule_.base.startAcceleration * p_.placementStanceFade), 0.0, 1.0)
                        : (rampUpSpeed(t) < choreographySpeed(t) ? 0.0 : 1.0);
    const double tsPlacement = stanceEstimate_ - boundWeight * std::max(0.0, stanceEstimate_ - p_.placementStanceMax);
    Vec2 hh = footPlacement(tsPlacement, Vec2(velocity[0], velocity[1]), desiredVelocity, 0, footLength_,
                            stopping_                                    ? p_.stopSpeedGain
                            : pinnedSpeedUp() && p_.speedupSpeedGain > 0 ? p_.speedupSpeedGain
                                                                         : p_.speedGain);
    // Equation 3's sideways term, optionally with its own gain and from the mean velocity of the
    // last step (liftoff to liftoff: a stance and a flight): the velocity of one flight swings
    // sideways with every step (the wide gait), and correcting that swing widens the next step
    // instead of steering the run.
    if (!stopping_ && (p_.lateralSpeedGain > 0 || p_.lateralStepMean > 0)) {
      double vy = velocity[1];
      if (p_.lateralStepMean > 0 && liftoffTimes_[0] >= 0 && liftoffTimes_[1] > liftoffTimes_[0]) {
        const Vec2 d = (comAtLiftoff_[1] - comAtLiftoff_[0]) / (liftoffTimes_[1] - liftoffTimes_[0]);
        const double stepVy = -std::sin(heading) * d[0] + std::cos(heading) * d[1];
        vy = (1 - p_.lateralStepMean) * vy + p_.lateralStepMean * stepVy;
      }
      const double ky = p_.lateralSpeedGain > 0 ? p_.lateralSpeedGain : p_.speedGain;
      hh[1] += ky * (vy - desiredVelocity[1]) - p_.speedGain * (velocity[1] - desiredVelocity[1]);
    }
    // On a path that steers by velocity, the turn of the desired velocity reaches the placement
    // only through equation 3's k (0.044 s at 3 m/s: a few cm per m/s), too little to hold a
    // curve's line; path_steer_gain adds to the correction alone, not to the stride's sideways
    // sway. It acts near a curve only: on the straights the steering holds the line without it,
    // and with it there the starts and stops re-rolled (the acceptance stop and track_run fell
    // in their stands; docs/running.md, round 25).
    if (!stopping_ && p_.pathSteerGain != 0 && inCurve) hh[1] -= p_.pathSteerGain * desiredVelocity[1];
    // Ground speed matching: reach further forward early in flight, back just before touchdown.
    const double height = com.position[2] - comTouchdownHeight_;
    const double vz = velocity[2];
    const double toTouchdown = (vz + std::sqrt(std::max(0.0, vz * vz + 2 * kGravity * height))) / kGravity;
    hh[0] += p_.groundSpeedMatch * std::clamp(toTouchdown / 0.1, 0.0, 1.0);
    // Pitch: a foot placed further forward moves the ground reaction ahead of the COM, whose
    // moment pitches the body back.
    const double pitchRate = (headingFromWorld * actor_.bodies[0].getBodyAngularVelocity(state))[1];
    hh[0] += std::clamp(p_.pitchPlacementGain * ((pelvisPitch - p_.bodyPitch) + 0.1 * pitchRate), -0.15, 0.15);
    // Integral action on the speed error: equation 2's proportional term leaves a steady-state
    // error (each stance loses energy the foot placement does not know about).
    hh[0] += speedIntegralShare();
    // A speed-up to 5 m/s asks for more speed than the runner has, and equation 2 answers with a
    // foot placed behind the hip; from about 0.1 m behind it the body pitches over the stance
    // foot, the flight collapses and the runner falls forward while "accelerating" (3 -> 5 m/s
    // traced: round 21). So in a pinned speed-up the foot lands no further back than
    // speedup_placement_min, that of the gait the speed-up starts from: the 4 m/s gait, pitched
    // 15° forward (3 m/s: 10°), fell the same way from 0.03 m behind and holds from 0.04 m ahead,
    // where the 3 m/s gait does not accelerate at all (round 22).
    if (pinnedSpeedUp()) hh[0] = std::max(hh[0], speedupPlacementMin_);
    // The stop's walking steps begin: the heel to the capture point (capturePlacement).
    if (stopping_ && Vec2(velocity[0], velocity[1]).norm() < p_.stopFinalSpeed) hh[0] = capturePlacement(velocity[0], com.position[2]);
    // A stopping runner's steps are narrower: each stance off the COM's line pushes it sideways,
    // and the stop's last landing cannot take out a sideways speed (docs/running.md, round 9).
    hh[1] -= side[a] * (stopping_ ? p_.stopLateralOffset : p_.lateralOffset);
    // In a curve the ground force must tilt into it by atan(v²κ/g): the heel lands outward
    // (curvePlacement), κ the path's curvature where the coming stance will be (half a stance
    // past the predicted touchdown). Equation 3's speed term alone supplies this only once the
    // velocity lags the desired heading, which is what made the runner cut into curves.
    if (path_ && p_.curvePlacementGain != 0) {
      const double v = Vec2(velocity[0], velocity[1]).norm();
      const double kappa = curvatureAt(pathS_ + v * (toTouchdown + 0.5 * stanceEstimate_));
      hh[1] += curvePlacement(p_.curvePlacementGain, v, kappa);
      // A stance that has to catch up a turn lands far outward, and the one leg cannot carry
      // both the turn's sideways impulse and the next flight's lift: at 4 m/s a stance that turns
      // the velocity 23° (the foot 0.33 m out) is followed by a flight of 0.02 s and a collapse
      // (docs/running.md, round 29). The bound spreads that catch-up over more stances.
      // And the inner heel, landing inside the outer one by the step's width, may land inward of
      // the COM at the arc's entry and turn the velocity by 1° (docs/running.md, round 30): the
      // lower bound, a share of the steady turn's h·v²κ/g, makes each stance take its part.
      if ((p_.curveOffsetMax > 0 || p_.curveOffsetMinGain > 0) && inCurve && kappa != 0 && A.hipRoll >= 0) {
        const MobilizedBody& thigh = matter_.getMobilizedBody(actor_.dofs[A.hipRoll].body);
        const Vec3 hipFromCom = headingFromWorld * (thigh.findStationLocationInGround(state, thigh.getOutboardFrame(state).p()) - com.position);
        const double outward = kappa > 0 ? -1.0 : 1.0;  // a left turn's outside is −y
        const double heelOut = outward * (hipFromCom[1] + hh[1]);
        const double bounded = boundedCurveOffset(heelOut, p_.curveOffsetMinGain, v, kappa, p_.curveOffsetMax);
        if (bounded != heelOut) hh[1] = outward * bounded - hipFromCom[1];
      }
    }
    // In the pelvis frame of the desired attitude, not the actual one: tying the swing leg to
    // the actual pitch feeds back positively in flight (the leg flexes as the body pitches
    // forward, which pitches the body further forward).
    // (placement_actual_attitude blends in the actual pitch: 1 puts the foot where equations
    // 2–3 ask in the world, as the paper's "projected onto the ground plane" reads.)
    const double placementPitch = (1 - p_.placementActualAttitude) * p_.bodyPitch + p_.placementActualAttitude * pelvisPitch;
    const Vec3 pelvisAttitude = attitude(R_HP);
    const LegPose pose = footPose(hh, p_.legLengthTouchdown, placementPitch, inCurve ? p_.curveActualRoll * pelvisAttitude[1] : 0.0,
                                  inCurve ? p_.curveActualYaw * wrapAngle(pelvisAttitude[2]) : 0.0);
    target_[A.hipPitch] = pose.hipPitch;
    if (A.hipRoll >= 0) target_[A.hipRoll] = pose.hipRoll;
    if (A.hipYaw >= 0) target_[A.hipYaw] = 0;
    // The knee unfolds to its touchdown angle only as the hip swings forward: extending it
    // while the thigh is still behind the body puts the foot on the ground behind the COM
    // (the toe stubs, the landing pitches the body forward).
    const double hipBehind = std::max(0.0, q(A.hipPitch) - target_[A.hipPitch]);
    const double folded = std::max(pose.knee, p_.idleKnee);
    double knee = pose.knee + p_.swingKneeHipCoupling * hipBehind;
    // Keep the foot up until the predicted (ballistic) touchdown is near, then unfold.
    if (p_.swingUnfoldTime > 0)
      knee = std::max(knee, pose.knee + (folded - pose.knee) * std::clamp(toTouchdown / p_.swingUnfoldTime - 1, 0.0, 1.0));
    target_[A.knee] = std::min(folded, knee);
    if (stub_) target_[A.knee] = folded;  // retract the stubbed foot
    // The toes must not land with the heel: the foot pitched up by footPitchTouchdown.
    target_[A.ankle] = p_.footPitchTouchdown - (p_.bodyPitch + target_[A.hipPitch] + target_[A.knee]);
    if (A.toe >= 0) target_[A.toe] = 0;
    setSwingGains(A);
  } else {
    // Stance: the hip's set point follows the joint (the attitude servo in command() takes
    // over); the knee a spring; the ankle compliant until toe contact, then thrust.
    for (int dof : {A.hipPitch, A.hipRoll, A.hipYaw})
      if (dof >= 0) target_[dof] = q(dof);
    setGains(A.hipPitch, p_.hipStanceKp, p_.hipStanceKd);
    setGains(A.hipRoll, p_.hipStanceKp, p_.hipStanceKd);
    const double yawScale = inCurve ? p_.curveYawGainScale : 1.0;
    setGains(A.hipYaw, yawScale * p_.hipYawStanceKp, yawScale * p_.hipYawStanceKd);
    const double kneeScale = inCurve ? p_.curveKneeScale : 1.0;
    setGains(A.knee, kneeScale * p_.kneeStanceKp, std::sqrt(std::max(0.0, kneeScale)) * p_.kneeStanceKd);
    // Walking steps: the knee holds the body rather than bouncing it.
    if (firstStance()) setGains(A.knee, p_.startKneeKp, p_.startKneeKd);
    if (finalStep_) setGains(A.knee, p_.stopKneeKp, p_.stopKneeKd);
    if (finalStep_) {  // braking: the hip holds the trunk against the braking force's pitch
      setGains(A.hipPitch, p_.stopHipKp, p_.stopHipKd);
      setGains(A.hipRoll, p_.stopHipKp, p_.stopHipKd);
    }
    if (st == kToe || st == kUnloading) {
      // Push-off: its strength regulated from the vertical-velocity error (stance to stance:
      // thrustScale_; within the stance: the current vz against the desired liftoff vz).
      // Vertical energy per kg relative to the previous liftoff height against the target.
      const double zRef = comLiftoffHeight_ > 0 ? comLiftoffHeight_ : comTouchdownHeight_;
      const double deficit = 0.5 * p_.liftoffVz * p_.liftoffVz - (0.5 * velocity[2] * velocity[2] * (velocity[2] > 0 ? 1 : -1) + kGravity * (com.position[2] - zRef));
      const double extra = std::clamp(p_.thrustVzGain * (p_.liftoffVz - velocity[2]) + p_.thrustEnergyGain * deficit, -0.2, 0.4);
      // The paper's knee stays a spring and the ankle adds the energy; knee_thrust_weight > 0
      // also extends the knee towards knee_thrust (an extra, less regular, push).
      target_[A.knee] = (1 - p_.kneeThrustWeight) * kneeRest_ + p_.kneeThrustWeight * p_.kneeThrust;
      target_[A.ankle] = std::min(0.9, p_.ankleThrust * thrustScale_ + extra);
      if (firstStance()) target_[A.ankle] = p_.startThrust;  // the first push from the stand
      if (p_.thrustEnergyCutoff > 0 && deficit <= 0) {  // enough energy for the flight: stop pushing
        target_[A.knee] = q(A.knee);
        target_[A.ankle] = q(A.ankle);
      }
      setGains(A.ankle, p_.ankleThrustKp * thrustScale_, p_.ankleThrustKd);
    } else {
      target_[A.knee] = kneeRest_;
      target_[A.ankle] = -(pelvisPitch + q(A.hipPitch) + q(A.knee));  // foot flat
      setGains(A.ankle, p_.ankleStanceKp, p_.ankleStanceKd);
    }
    if (A.toe >= 0) target_[A.toe] = 0;
    setGains(A.toe, p_.toeKp, p_.toeKd);
  }

  // Idle leg (equations 4–5): its hip mirrors the active hip's motion since liftoff; the leg
  // is shortened (knee bent) so the toe does not stub.
  const double beta = target_[A.hipPitch];
  target_[I.hipPitch] = std::max(p_.idleHipMax, alphaLo_[0] - (beta - betaLo_[0]));                      // (4)
  if (I.hipRoll >= 0) target_[I.hipRoll] = side[idle] * 0.03;  // (5) held: mirroring roll would cross the legs
  if (I.hipYaw >= 0) target_[I.hipYaw] = 0;
  target_[I.knee] = p_.idleKnee;
  target_[I.ankle] = p_.idleAnkle;
  if (I.toe >= 0) target_[I.toe] = 0;
  setSwingGains(I);
  if (finalStep_)  // a stop step's swing is slower: its hip's reaction pitches the trunk forward
    for (int dof : {I.hipPitch, I.hipRoll, I.knee})
      if (dof >= 0) { targetKp_[dof] *= p_.stopSwingGainScale; targetKd_[dof] *= p_.stopSwingGainScale; }
  // Walking steps, with no flight between the stances: the standing start's first step and
  // the stop's last ones. The idle leg swings through and comes down ahead (a longer leg than
  // running's) while the stance foot is still down; its load swaps the legs' roles (update()).
  // The start places it by equations 2–3 at the speed reached; the stop at the capture point
  // (capturePlacement), which a stiff stance leg brakes to.
  if (walkingStep() && st != kStart && st != kFlight) {
    Vec2 hh = firstStance()  ? footPlacement(stanceEstimate_, Vec2(velocity[0], velocity[1]), Vec2(desiredSpeed(t), 0), 0, footLength_, p_.speedGain)
              : closingStep_ ? Vec2(ankleAheadOfCom(state, a) - heelBehindAnkle_, 0)  // beside the stance foot
                             : Vec2(capturePlacement(velocity[0], com.position[2]), 0);
    // Sideways, a walking step also steps towards the capture point of the sideways fall.
    hh[1] += p_.stepLateralCapture * velocity[1] * std::sqrt(com.position[2] / kGravity) - side[idle] * p_.lateralOffset;
    const LegPose pose = footPose(hh, p_.stepLegLength, pelvisPitch);
    target_[I.hipPitch] = pose.hipPitch;
    if (I.hipRoll >= 0) target_[I.hipRoll] = pose.hipRoll;
    // The foot stays up (knee folded) until it may come down: in the start once the left foot
    // pushes (the body has fallen forward over it), in the stop once the thigh has swung
    // nearly to its place (so the toe does not catch the ground on the way) and the body has
    // come over the stance foot (stop_reach_com_behind: else the steps come too fast to brake).
    if (firstStance()) {
      const bool reach = st == kToe || st == kUnloading;
      target_[I.knee] = reach ? pose.knee : std::max(pose.knee, p_.idleKnee);
    } else {  // as in flight: the knee unfolds as the thigh swings forward to its place
      const double hipBehind = std::max(0.0, q(I.hipPitch) - pose.hipPitch);
      const bool reach = closingStep_ || ankleAheadOfCom(state, a) < p_.stopReachComBehind;
      target_[I.knee] = std::min(std::max(pose.knee, p_.idleKnee), pose.knee + p_.swingKneeHipCoupling * hipBehind + (reach ? 0.0 : 0.5));
    }
    target_[I.ankle] = p_.footPitchTouchdown - (pelvisPitch + target_[I.hipPitch] + target_[I.knee]);
  }
  if (jumpStop_ && st == kFlight) jumpStopTargets(state, com, headingFromWorld, (1 - p_.jumpStopActualPitch) * p_.bodyPitch + p_.jumpStopActualPitch * pelvisPitch);
  upperBodyTargets(state);
}

void RunController::jumpStopTargets(const SimTK::State& state, const CenterOfMass& com, const Rotation& headingFromWorld,
                                    double pelvisPitch) {
  // Both heels land ahead of the COM at (a share of) the capture point of the linear inverted
  // pendulum, x + v·√(h/g) (Pratt et al. 2006): two stiff legs there bring the body to rest over
  // the feet. Sideways they straddle the sideways capture point, so the braking forces of the
  // two feet cancel sideways (a single braking foot off the COM's line throws the body sideways:
  // docs/running.md, round 7). Placed from the COM, which the hips move with in the flight.
  const double T = std::sqrt(com.position[2] / kGravity);
  const Vec3 velocity = headingFromWorld * com.velocity;
  const double side[2] = {1, -1};  // +y is the left
  for (int s = 0; s < 2; ++s) {
    const LegDofs& leg = legs_[s];
    const Vec3 hipFromCom = headingFromWorld * (actor_.bodies[thighSegment_[s]].getBodyOriginLocation(state) - com.position);
    // The trailing leg (the one that just left the ground) lags its place at the landing: aimed further ahead.
    const double reach = s == active_ ? 0.0 : p_.jumpStopTrailingReach;
    const Vec2 heelFromCom(p_.jumpStopCapture * velocity[0] * T + reach, side[s] * p_.jumpStopHalfWidth + velocity[1] * T);
    const LegPose pose = footPose(heelFromCom - Vec2(hipFromCom[0], hipFromCom[1]), p_.jumpStopLegLength, pelvisPitch);
    target_[leg.hipPitch] = pose.hipPitch;
    if (leg.hipRoll >= 0) target_[leg.hipRoll] = pose.hipRoll;
    if (leg.hipYaw >= 0) target_[leg.hipYaw] = 0;
    // As in any swing: the knee stays folded while the thigh is still behind its place (the
    // trailing leg swings through under the body), and unfolds as it comes forward.
    const double hipBehind = std::max(0.0, dofAngle(state, leg.hipPitch) - pose.hipPitch);
    target_[leg.knee] = std::min(std::max(pose.knee, p_.idleKnee), pose.knee + p_.swingKneeHipCoupling * hipBehind);
    if (hipBehind > 0.15) target_[leg.knee] = std::max(target_[leg.knee], p_.jumpStopFoldKnee);
    target_[leg.ankle] = p_.footPitchTouchdown - (pelvisPitch + target_[leg.hipPitch] + target_[leg.knee]);
    if (leg.toe >= 0) target_[leg.toe] = 0;
    for (int dof : {leg.hipPitch, leg.hipRoll, leg.knee}) {
      if (dof < 0) continue;
      const double kp = (dof == leg.knee ? p_.swingKneeKp : p_.swingHipKp) * actor_.mass;
      const double kd = (dof == leg.knee ? p_.swingKneeKd : p_.swingHipKd) * actor_.mass;
      targetKp_[dof] = p_.jumpStopSwingGainScale * kp;
      targetKd_[dof] = p_.jumpStopSwingGainScale * kd;
    }
  }
}

double RunController::dofAngle(const SimTK::State& state, int dof) const {
  return matter_.getMobilizedBody(actor_.dofs[dof].body).getOneQ(state, actor_.dofs[dof].coordinate);
}

double RunController::capturePlacement(double forwardSpeed, double comHeight) const {
  // The capture point of the linear inverted pendulum, v·√(h/g) ahead of the COM (Pratt et
  // al. 2006): a stiff leg there brings the body to rest over the foot. Within a reach the
  // friction can hold; a faster body takes more steps.
  return std::min(p_.stopCaptureGain * forwardSpeed * std::sqrt(comHeight / kGravity), p_.stopMaxReach);
}

RunController::LegPose RunController::footPose(const Vec2& heelFromHip, double legLength, double pitch, double roll, double yaw) const {
  // The heel at heelFromHip (heading frame, on the ground plane) with the hip-to-ankle distance
  // legLength fixes the ankle's height below the hip (z_hh of equations 2–3).
  const Vec3 ankle(heelFromHip[0] + heelBehindAnkle_, heelFromHip[1], 0);
  const double L = legLength;
  const double z = std::sqrt(std::max(0.01 * L * L, L * L - ankle[0] * ankle[0] - ankle[1] * ankle[1]));
  return legInverseKinematics(~Rotation(roll, XAxis) * (~Rotation(yaw, ZAxis) * (ankle - Vec3(0, 0, z))), pitch);
}

RunController::LegPose RunController::legInverseKinematics(const Vec3& hipToAnkle, double pitch) const {
  const Vec3 legP = ~Rotation(pitch, YAxis) * hipToAnkle;  // pelvis frame
  const Vec3 d = legP / legP.norm();
  const TwoLinkSolution ik = solveTwoLink(thigh_, shank_, legP.norm());
  return {std::atan2(-d[0], -d[2]) - ik.upperOffset, std::asin(std::clamp(d[1], -1.0, 1.0)), ik.middleFlexion};
}

void RunController::upperBodyTargets(const SimTK::State& state) {
  const double side[2] = {1, -1};  // +y is the left
  const auto q = [&](int dof) { return dofAngle(state, dof); };

  // Arms (equation 6): each shoulder swings with the opposite hip; elbows with the shoulder.
  for (int s = 0; s < 2; ++s) {
    const double opposite = q(legs_[1 - s].hipPitch);
    const double gamma = p_.armScale * opposite + p_.armOffset;  // (6)
    if (shoulder_[s][0] >= 0) target_[shoulder_[s][0]] = gamma;
    if (shoulder_[s][1] >= 0) target_[shoulder_[s][1]] = side[s] * p_.shoulderRoll;
    if (elbow_[s] >= 0) target_[elbow_[s]] = p_.elbow + p_.elbowSwing * (gamma - p_.armOffset);
  }
  // The stop's walking steps: the upper trunk leans back over the braking legs.
  if (waist_[1] >= 0) target_[waist_[1]] = finalStep_ ? p_.stopWaistPitch : p_.waistPitch;
  if (neck_[1] >= 0) target_[neck_[1]] = -(p_.bodyPitch + p_.waistPitch);
  for (int k = 0; k < 3; ++k)
    if (waist_[k] >= 0) {
      targetKp_[waist_[k]] = actor_.dofs[waist_[k]].description->kp * p_.trunkKpScale;
      targetKd_[waist_[k]] = actor_.dofs[waist_[k]].description->kd * p_.trunkKpScale;
    }
}

void RunController::update(const SimTK::State& state) {
  const double t = state.getTime();
  const double dt = t - lastUpdate_;
  lastUpdate_ = t;
  if (state.getSystemStage() < Stage::Velocity) return;
  const double scheduleSpeed = desiredSpeed(t);
  p_ = schedule_.at(scheduleSpeed);  // the constants tuned for the speed asked for now
  // Near a tight arc, the by_speed sets' tight_curve keys (within the window those keys give).
  if (path_ && schedule_.base.tightCurveCurvature > 0) {
    RunParameters tight = schedule_.tightAt(scheduleSpeed);
    if (nearCurve(tight, schedule_.base.tightCurveCurvature)) p_ = tight;
  }
  const bool nowNearCurve = path_ && nearCurve();  // where the last update's followPath left the runner
  if (p_.curveLiftoffVzScale != 1 && nowNearCurve) p_.liftoffVz *= p_.curveLiftoffVzScale;
  const CenterOfMass com = actorCenterOfMass(matter_, actor_, state);
  {
    const Rotation headingFromWorld(-desiredHeading(t), ZAxis);
    const double forward = (headingFromWorld * com.velocity)[0];
    governSpeed(t, forward, dt);
    // Lean into a paced change of speed as into a curve: a point mass accelerating at a needs
    // its ground force tilted by atan(a/g) (the pitch counterpart of roll_gain's lean into
    // curves), a being the rate of the paced speed asked for (braking: a lean back).
    const double reference = desiredSpeed(t);
    if (dt > 0) {
      if (lastReference_ >= 0) referenceRate_ += ((reference - lastReference_) / dt - referenceRate_) * std::min(1.0, dt / 0.1);
      lastReference_ = reference;
    }
    // A paced change while the speed asked for is above pinned_pacing_above is "pinned" (below).
    const bool wasPinnedSpeedUp = pinnedSpeedUp();
    pinned_ = pacing_ && !schedule_.steadyShare.empty() &&
              (reference > schedule_.base.pinnedPacingAbove || (pinned_ && reference > schedule_.base.pinnedUntil));
    if (pinnedSpeedUp() && !wasPinnedSpeedUp) speedupPlacementMin_ = schedule_.at(forwardSpeedFiltered_).speedupPlacementMin;
    accelerationLean_ = pacing_ ? (pinned_ ? p_.pinnedAccelerationLeanGain : p_.accelerationLeanGain) * accelerationLean(referenceRate_) : 0.0;
    // While a change of speed is paced, a change of the speed integral's gain between the
    // by_speed sets rescales the integral so that its share of the placement (gain × integral,
    // m) is kept, not multiplied by the new gain (measured: 3 -> 4 -> 3 m/s held 3/5 without
    // this, 5/5 with it). A standing start's ramp, tuned without it, is not paced.
    if (pacing_ && p_.speedIntegralGain != integralGain_ && p_.speedIntegralGain > 0 && integralGain_ > 0)
      speedErrorIntegral_ *= integralGain_ / p_.speedIntegralGain;
    integralGain_ = p_.speedIntegralGain;
    if (!stopping_) speedErrorIntegral_ += (forward - reference) * dt;
    if (p_.speedIntegralGain > 0)  // anti-windup: no more than the offset's clamp
      speedErrorIntegral_ = std::clamp(speedErrorIntegral_, -p_.speedIntegralLimit / p_.speedIntegralGain, p_.speedIntegralLimit / p_.speedIntegralGain);
    // Near a curve the integral's share is held within curve_integral_limit (and so does not wind
    // up there): at the turn's entry the 4.0 set's share (-0.12 m, a foot landing that far back)
    // drove the runner to 5-6 m/s within a second of the arc, as both feet landed outward of the
    // COM (docs/running.md, round 27). curve_integral_hold centres the band on the share the
    // runner came into the curve with, or on the measured steady share (round 28), instead of 0.
    if (nowNearCurve && !wasNearCurve_) curveEntryShare_ = speedIntegralShare();
    wasNearCurve_ = nowNearCurve;
    // A runner that comes out of a tight curve slow (3.0–3.5 m/s after the arc at 4)
    // winds the integral free of its band, overshoots to 5.3 m/s and falls on the straight
    // (round 29): curve_integral_recovery keeps the band until the speed is back.
    curveBandHeld_ = nowNearCurve || (p_.curveIntegralRecovery > 0 && curveBandHeld_ &&
                                      std::abs(forwardSpeedFiltered_ - reference) > p_.curveIntegralRecovery);
    if (p_.curveIntegralLimit > 0 && p_.speedIntegralGain > 0 && curveBandHeld_ && !stopping_) {
      const double share = p_.curveIntegralHold > 1.5 && !schedule_.steadyShare.empty() ? schedule_.steadyShareAt(reference)
                           : p_.curveIntegralHold > 0                                  ? curveEntryShare_
                                                                                        : 0.0;
      const double centre = std::clamp(share, -p_.speedIntegralLimit, p_.speedIntegralLimit) / p_.speedIntegralGain;
      speedErrorIntegral_ = std::clamp(speedErrorIntegral_, centre - p_.curveIntegralLimit / p_.speedIntegralGain, centre + p_.curveIntegralLimit / p_.speedIntegralGain);
    }
    // A pinned change: the integral's share is the one steady running holds (steady_share,
    // measured) at the measured speed, in a speed-up at a speed speedup_share_lead of the way
    // from it to the speed asked for; equation 2's own term carries the change. Integrating the
    // error instead wound the share to its limit on the way from 3 to 5 m/s, and the runner
    // overshot 5 m/s by 0.5-1 m/s and fell; in the slow-down from there the share rose 0.12 m in
    // 1.3 s towards the 5.0 set's steady share, and a braking stance lost its flight (round 21).
    if (pinned_ && p_.speedIntegralGain > 0) {
      const double at = forwardSpeedFiltered_ + (pinnedSpeedUp() ? p_.speedupShareLead : 0.0) * (reference - forwardSpeedFiltered_);
      const double offset = pinnedSpeedUp() ? 0.0 : p_.slowdownShareOffset;
      speedErrorIntegral_ = std::clamp(schedule_.steadyShareAt(at) + offset, -p_.speedIntegralLimit, p_.speedIntegralLimit) / p_.speedIntegralGain;
    }
    // A slow-down from a pinned change brakes with a push-off no stronger than steady running's
    // at the speed asked for. The thrust scale adapts stance by stance to the liftoff's vertical
    // speed, and a speed-up to 5 m/s leaves it at its 2.0 limit; steady 3 m/s running holds 0.92.
    // Arriving at 3 m/s with 1.5-1.6, the runner surged forward after one weak push and fell in
    // 3 of 4 of round 21's falls (docs/running.md, round 22).
    slowingFromPinned_ = pacing_ && !pacingUp_ && (slowingFromPinned_ || pinned_);
    if (slowingFromPinned_ && p_.thrustScaleSteady > 0)
      thrustScale_ = std::clamp(thrustScale_, p_.thrustScaleMin, std::max(p_.thrustScaleMin, p_.thrustScaleSteady));
    // A paced slow-down: the integral's share of the placement rises at least at
    // descent_integral_rate towards the steady share of the speed asked for now. Steady running
    // holds the share near -0.11 m at 3.5-4.5 m/s and near 0 at 3 m/s; paced at
    // speed_trail_max (0.1 m/s of error), the integral alone climbed that 0.1 m at 0.01 m/s,
    // and 4 -> 3 m/s took 10 s (docs/running.md, round 19). The speed asked for falls only as
    // fast as the runner slows, so the steady share it gives follows the runner's deceleration.
    if (pacing_ && !pinned_ && p_.descentIntegralRate > 0 && p_.speedIntegralGain > 0 && choreographySpeed(t) < reference) {
      const double share = p_.speedIntegralGain * speedErrorIntegral_;
      const double floor = std::min(p_.speedIntegralSteady, share + p_.descentIntegralRate * dt);
      if (share < floor) speedErrorIntegral_ = floor / p_.speedIntegralGain;
    }
  }

  // Ground forces on the feet (Stage::Dynamics; realizing a const state fills its cache).
  sphereForce_.assign(actor_.contacts.size(), Vec3(0));
  if (contact_) {
    matter_.getSystem().realize(state, Stage::Dynamics);
    const ContactSnapshot& snapshot = contact_->getContactTrackerSubsystem().getActiveContacts(state);
    for (int i = 0; i < contact_->getNumContactForces(state); ++i) {
      const ContactForce& force = contact_->getContactForce(state, i);
      const Contact& contact = snapshot.getContactById(force.getContactId());
      for (std::size_t k = 0; k < actor_.contacts.size(); ++k) {
        if (contact.getSurface2() == actor_.contacts[k].surface) sphereForce_[k] += force.getForceOnSurface2()[1];
        if (contact.getSurface1() == actor_.contacts[k].surface) sphereForce_[k] -= force.getForceOnSurface2()[1];
      }
    }
  }

  checkStop(state, com);
  if (handoverTime_ >= 0) {  // stopped: the stand behaviour balances
    stand_.update(state);
    return;
  }

  // Figure 3, for the active leg.
  const Foot foot = measureFoot(state, active_);
  const double sinceTouchdown = t - touchdownTime_;
  const double timeInState = machine_.timeInState(t);
  stub_ = false;
  // Walking steps (the standing start's first, the stop's last): the idle foot's load, once it
  // has been lifted, ends the stance (no flight between them); the legs swap roles.
  bool stepLanded = false;
  if (walkingStep() && machine_.current() != kStart && machine_.current() != kFlight) {
    const double load = measureFoot(state, 1 - active_).force;
    if (load < p_.liftoffForce) swingLifted_ = true;
    // A real step forward, not the swinging toe brushing the ground behind the stance foot.
    const bool ahead = ankleAheadOfCom(state, 1 - active_) > ankleAheadOfCom(state, active_);
    if (swingLifted_ && load > p_.contactForce && (ahead || firstStance())) stepLanded = true;
  }
  if (stepLanded) {
    stanceDurations_.push_back(t - touchdownTime_);
    swingLifted_ = false;
    active_ = 1 - active_;
    touchdownTime_ = t;
    comTouchdownHeight_ = comLiftoffHeight_ = com.position[2];
    kneeRest_ = dofAngle(state, legs_[active_].knee);
    alphaLo_[0] = angle_[legs_[1 - active_].hipPitch].at(t);
    betaLo_[0] = angle_[legs_[active_].hipPitch].at(t);
    machine_.transition(kLoading, t);
    // A stop step that lands slow enough is followed by a closing step, the other foot beside
    // it; once that is down the stand behaviour balances on both feet.
    if (closingStep_) {
      handOverToStand(state);
      return;
    }
  }
  // A stop step that has brought the body (nearly) to rest is followed by the closing step,
  // whether or not the COM has come over the stance foot.
  if (finalStep_ && machine_.current() != kFlight && Vec2(com.velocity[0], com.velocity[1]).norm() <= p_.stopHandoverSpeed)
    closingStep_ = true;
  switch (machine_.current()) {
    case kStart:
      // The set phase: the stand behaviour balances the body while its COM target moves
      // forward and over the left foot (the weight shift of human gait initiation: without it
      // the body falls sideways towards the swinging leg), so the body leans over the feet. The first step,
      // once the COM is far enough ahead of the ankles: the left leg pushes off (toe contact),
      // the right becomes the idle leg and swings through. The set points start from the
      // stand's commands, so no servo torque jumps.
      {
        const double w = SmoothTransition{0, p_.startLeanTime, 0, 1}.value(t);
        stand_.setComShift(Vec2(w * p_.startComShift, w * p_.startComLateral));  // forward, and over the left foot
      }
      stand_.update(state);
      if (-0.5 * (ankleAheadOfCom(state, 0) + ankleAheadOfCom(state, 1)) >= p_.startStepComAhead) {
        std::vector<ServoCommand> standing;
        stand_.command(state, standing);
        for (std::size_t i = 0; i < angle_.size(); ++i) {
          angle_[i].reset(standing[i].angle, t);
          angle_[i].rate = standing[i].velocity;
          kp_[i].reset(standing[i].kp, t);
          kd_[i].reset(standing[i].kd, t);
        }
        firstStepTime_ = t;
        touchdownTime_ = t - 0.5 * stanceEstimate_;
        comLiftoffHeight_ = com.position[2];
        speedErrorIntegral_ = 0;
        alphaLo_[0] = angle_[legs_[1].hipPitch].at(t);
        betaLo_[0] = angle_[legs_[0].hipPitch].at(t);
        kneeRest_ = dofAngle(state, legs_[0].knee);
        machine_.transition(kHeelToe, t);
      }
      break;
    case kFlight:
      // The jump stop lands on both feet: the stand behaviour takes the body once both are
      // down, or jump_stop_second_foot_time after the first (the stand's hold pulls a foot
      // still in the air down where it is).
      if (jumpStop_) {
        const bool left = measureFoot(state, 0).force > p_.contactForce, right = measureFoot(state, 1).force > p_.contactForce;
        if ((left || right) && firstFootDown_ < 0) firstFootDown_ = t;
        if ((left && right) || (firstFootDown_ >= 0 && t - firstFootDown_ >= p_.jumpStopSecondFootTime)) {
          handOverToStand(state);
          return;
        }
      }
      // A load on the swing foot behind the COM is a stub, not a touchdown: the foot is
      // retracted (computeTargets) and the flight goes on.
      stub_ = foot.force > p_.contactForce && ankleAheadOfCom(state, active_) < -p_.touchdownBehindMax;
      if (foot.force > p_.contactForce && !stub_) {
        touchdownTime_ = t;
        comTouchdownHeight_ = com.position[2];
        if (stopping_ && p_.jumpStopArmSpeed > 0 && Vec2(com.velocity[0], com.velocity[1]).norm() < p_.jumpStopArmSpeed) jumpStopArmed_ = true;
        if (stopping_ && Vec2(com.velocity[0], com.velocity[1]).norm() < p_.stopFinalSpeed) {
          finalStep_ = true;  // from here on the stop walks
          swingLifted_ = true;
        }
        // The flight pitches the pelvis (the swing leg's reaction, which the idle leg's hip
        // range cannot fully mirror): integrate the pitch error found at touchdown into the
        // stance's attitude target, so the stance leaves the body pitched back by what the
        // flights take.
        {
          const Rotation headingFromWorld(-desiredHeading(t), ZAxis);
          const double pitch = attitude(headingFromWorld * actor_.bodies[0].getBodyRotation(state))[0];
          stancePitchOffset_ = std::clamp(stancePitchOffset_ + p_.touchdownPitchGain * (pitch - p_.bodyPitch), -0.3, 0.3);
        }
        // The knee is a spring whose rest angle is the touchdown angle: it stores the energy
        // of the landing rather than adding or removing it.
        kneeRest_ = dofAngle(state, legs_[active_].knee);
        machine_.transition(kLoading, t);
      }
      break;
    case kLoading:
      if (foot.force < p_.liftoffForce && !foot.any) {
        machine_.transition(kFlight, t);
      } else if (timeInState >= p_.loadingTime) {
        machine_.transition(foot.ball ? kHeelToe : kHeel, t);
      }
      break;
    case kHeel:
    case kHeelToe: {
      // The paper: at a fraction of the expected stance. Optionally as soon as the COM rises
      // again (the knee spring's rebound has begun): the push then adds to the rebound instead
      // of coming after it, when the body already vaults over a straight leg.
      const bool rebound = p_.toeOnRebound > 0 && sinceTouchdown > 2 * p_.loadingTime && com.velocity[2] > 0;
      if (machine_.current() == kHeel && foot.ball) machine_.transition(kHeelToe, t);
      // Never push while the foot is still ahead of the body: the push would brake the run
      // (the time fraction alone, with a stance estimate from a different step, can fire there).
      else if (firstStance())  // the standing start's first stance: push once the body has fallen far enough forward
        { if (ankleAheadOfCom(state, active_) <= -p_.startPushComAhead) machine_.transition(kToe, t); }
      else if ((sinceTouchdown >= p_.toeContactFraction * stanceEstimate_ || rebound) &&
               ankleAheadOfCom(state, active_) <= p_.thrustComAhead && !finalStep_)
        machine_.transition(kToe, t);
      break;
    }
    case kToe:
      if (foot.force < p_.unloadForce) machine_.transition(kUnloading, t);
      break;
    case kUnloading:
      if (foot.force > 2 * p_.unloadForce) {
        machine_.transition(kToe, t);
      } else if (timeInState >= p_.loadingTime && foot.force < p_.liftoffForce) {
        // Liftoff: the legs swap roles; the stance just ended is the next estimate of t_s.
        const double stance = t - touchdownTime_;
        stanceDurations_.push_back(stance);
        vzLiftoff_ = com.velocity[2];
        comLiftoffHeight_ = com.position[2];
        thrustScale_ = std::clamp(thrustScale_ + p_.thrustAdaptGain * (p_.liftoffVz - vzLiftoff_), p_.thrustScaleMin, p_.thrustScaleMax);
        // The start's stance began half way through (mid-stance): it says nothing about t_s.
        if (stanceDurations_.size() > 1)
          stanceEstimate_ = std::clamp(stance, 0.5 * p_.stanceDurationInitial, 2 * p_.stanceDurationInitial);
        liftoffTime_ = t;
        comAtLiftoff_[0] = comAtLiftoff_[1];
        liftoffTimes_[0] = liftoffTimes_[1];
        comAtLiftoff_[1] = Vec2(com.position[0], com.position[1]);
        liftoffTimes_[1] = t;
        if (trace_)  // ATHLETICS_RUN_TRACE (tools/tune_run/steady_share.py reads it)
          std::fprintf(stderr, "run-trace liftoff t %.4f forward %.4f desired %.4f share %.5f thrust %.4f\n", t, forwardSpeedFiltered_, desiredSpeed(t),
                       speedIntegralShare(), thrustScale_);
        const int leaving = active_;
        active_ = 1 - active_;
        alphaLo_[0] = angle_[legs_[leaving].hipPitch].at(t);
        betaLo_[0] = angle_[legs_[active_].hipPitch].at(t);
        // A slow enough stopping runner's next landing is the last one, on both feet; with
        // jump_stop_arm_speed set, only after the leaning-back stance (else the flight pikes).
        const bool slowEnough = stopping_ && p_.jumpStopSpeed > 0 && Vec2(com.velocity[0], com.velocity[1]).norm() < p_.jumpStopSpeed;
        if (jumpStopArmed_ || (slowEnough && p_.jumpStopArmSpeed <= 0)) jumpStop_ = true;
        machine_.transition(kFlight, t);
      }
      break;
  }

  // Stance/swing law blend per leg.
  for (int s = 0; s < 2; ++s) {
    const bool stance = (s == active_ && machine_.current() != kFlight) || machine_.current() == kStart;
    const double goal = stance ? 1.0 : 0.0;
    if (stanceWeight_[s].to != goal) {
      const double now = stanceWeight_[s].value(t);
      stanceWeight_[s] = {t, p_.gainBlendTime * std::abs(goal - now), now, goal};
    }
  }

  followPath(state);
  computeTargets(state);
  for (std::size_t i = 0; i < angle_.size(); ++i) {
    angle_[i].step(target_[i], t, p_.setPointBandwidth);
    kp_[i].step(targetKp_[i], t, 1 / p_.gainBlendTime);
    kd_[i].step(targetKd_[i], t, 1 / p_.gainBlendTime);
  }
}

}  // namespace athletics::sim
