// The standing balance controller ("Vaulting and Balancing" section of the paper): keeps the
// centre of mass over the support polygon with the ankles (ankle strategy) and the stance
// hips (hip strategy: the pelvis is servoed upright in the world, and pitched when a push
// carries the capture point towards the edge of the feet), while choreographed upper-body
// poses (raise arms, bend forward, bow, arms thrown back) play.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "controller/body_state.hpp"
#include "controller/trajectory.hpp"
#include "model/human_system.hpp"

namespace athletics::sim {

// assets/behaviours/stand.yaml: poses and the balance constants (tuning procedure documented
// in that file).
struct StandParameters {
  std::map<std::string, std::map<std::string, double>> poses;  // pose -> DOF name -> rad
  double kneeBend = 0.08;            // rad, knee flexion while standing
  double ankleComGain = 1.0;         // rad/m     ankle set point per m of COM error
  double ankleComVelocityGain = 0.3; // rad/(m/s) ankle set point per m/s of COM velocity
  double ankleComIntegralGain = 0.5; // rad/(m·s)
  double comTargetForward = 0.02;    // m, COM target ahead of the support polygon's centroid
  double hipStrategyGain = 2.0;      // rad/m, pelvis pitch per m of capture-point excess
  double hipStrategyDeadband = 0.03; // m, capture point margin before the hip strategy acts
  double hipStrategyMaxPitch = 0.35; // rad
  double recoverSpeed = 0.08;        // m/s, COM speed that starts the recover state
  double recoverHold = 0.4;          // s, calm time before returning to balance
  double copMargin = 0.8;            // fraction of the foot the centre of pressure may use
  double feedForwardLead = 0.3;      // s, how far ahead of a pose the lean that balances it starts
  // Stance-leg servo gains per kg of body mass (the leg carries the body, not just the limb).
  std::map<std::string, std::pair<double, double>> stanceGainsPerKg;  // joint kind -> kp, kd
  // After a take-over (a runner's stop) the feet are wherever the stop put them, staggered or
  // wide: both legs hold the pelvis by inverse kinematics over a COM target between the feet
  // (stand.yaml `take_over`).
  struct TakeOver {
    double offsetTime = 1;        // s: the pelvis-to-COM offset the set point assumes follows the measured one this slowly
    double comVelocityGain = 0.2; // s: m of set point per m/s of COM velocity, forward
    double comLateralVelocityGain = 0.2; // s: the same sideways
    double comIntegralGain = 0.5; // 1/s
    double integralLimit = 0.025; // m: the integral term's share of the set point is bounded by this
    double targetTime = 1;        // s: the COM target moves from where the COM arrived to between the feet
    double stiffnessScale = 1;    // × the stance gains for the legs' servos in the hold
    double loadCompensation = 1;  // × each leg's weight share fed forward as joint torques (0: none)
    double copMargin = 0.8;       // the ankle torque bound, as balance.cop_margin, for the hold
    // The ankles brake: their set points add the ankle strategy, rad per m of COM error and per
    // m/s of COM velocity, forward (the COP bound above limits what they can do).
    double ankleComGain = 0;
    double ankleComVelocityGain = 0;
  } takeOver;
};
StandParameters loadStandParameters(const std::string& path);

class StandController : public ActorController {
 public:
  StandController(const ActorModel& actor, const SimTK::SimbodyMatterSubsystem& matter, StandParameters parameters);

  void command(const SimTK::State& state, std::vector<ServoCommand>& commands) const override;
  void update(const SimTK::State& state) override;
  // Recorded with the motion: the COM's error from its target over the feet (forward, left) and
  // the capture point's margin inside the support polygon.
  std::vector<Signal> signals() const override;
  void sampleSignals(const SimTK::State& state, std::vector<double>& values) const override;
  // Takes over an athlete that arrives in motion from another behaviour (the runner's stop):
  // balance about the heading the pelvis has now, from a fresh start of the feedback, with the
  // feet where they are. For landingTime (s) the legs give as the body comes down (a landing's
  // energy is absorbed, not stored to rebound with); then the pelvis rises from where it arrived
  // to the standing height over riseTime (s).
  void takeOver(const SimTK::State& state, double riseTime = 0, double landingTime = 0);
  // Moves the COM target (m, heading frame: forward, left) from its place over the feet: the
  // runner's standing start leans the body forward and over its first stance foot.
  void setComShift(const SimTK::Vec2& shift) { comShift_ = shift; }

 private:
  enum State { kBalance, kGesture, kRecover };
  struct PoseKey {
    SmoothTransition blend;        // progress 0..1 of this key
    std::vector<double> from, to;  // [dof] rad
  };
  struct Balance {
    SimTK::Vec2 error;             // m, COM − target in the heading frame (forward, left)
    SimTK::Vec2 velocity;          // m/s, heading frame
    SimTK::Vec2 captureError;      // m, capture point − target
    double margin = 0;             // m, capture point's distance inside the support polygon
    SimTK::Vec3 comInHeading;      // m, COM position in the heading frame
  };

  void upperBodyPose(double time, std::vector<ServoCommand>& commands) const;
  Balance measureBalance(const SimTK::State& state) const;
  std::vector<double> poseVector(const std::string& pose) const;
  void computePoseComShifts();
  double poseComShift(double time) const;  // m, forward, of the choreographed pose
  double feedForwardLean(double time) const;
  // The legs after a take-over: inverse kinematics from the desired pelvis to the feet.
  void holdCommand(const SimTK::State& state, const Balance& balance, std::vector<ServoCommand>& commands) const;
  double holdProgress(double time) const;  // 0 → 1: the rise after a take-over
  SimTK::Vec2 pelvisFromCom(const SimTK::State& state, const Balance& balance) const;  // m, heading frame

  const ActorModel& actor_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  StandParameters parameters_;
  SimTK::Rotation headingFromWorld_;
  std::vector<PoseKey> keys_;
  // Forward shift of the whole-body COM (m, heading frame) that each key's pose causes with the
  // legs held, so the ankles can lean the body back before the feedback sees an error.
  std::vector<double> keyFromShift_, keyToShift_;
  bool poseShiftsReady_ = false;
  std::vector<double> neutral_;                // [dof] rad
  double comHeight_ = 1;                       // m, for the capture point
  SimTK::Vec2 comShift_{0, 0};                 // m, forward and left: setComShift
  bool takenOver_ = false;                     // takeOver was called: holdCommand drives the legs
  double riseStart_ = 0, riseTime_ = 0;        // s
  double landingEnd_ = -1;                     // s: until then the legs give (takeOver)
  double risePelvisPitch_ = 0;                 // rad, the pelvis pitch at takeOver
  double risePelvisHeight_ = 0;                // m, the pelvis height the rise starts from
  SimTK::Vec2 arrivalOffset_{0, 0};            // m, heading frame: COM − target at takeOver
  SimTK::Vec2 pelvisFromCom_{0, 0};            // m, heading frame: pelvis − COM, filtered (holdCommand)
  SimTK::Vec3 hipInPelvis_[2];                 // m, hip joint centres in the pelvis frame
  double thigh_ = 0.43, shank_ = 0.44;         // m, hip to knee, knee to ankle
  double ankleHeight_ = 0.07;                  // m, above the ground with the foot flat
  double calmSince_ = 0;
  SimTK::Vec2 comErrorIntegral_{0, 0};         // m·s
  double lastUpdate_ = 0;
  // DOF indices, -1 where the model lacks the DOF.
  struct LegDofs { int hipPitch, hipRoll, hipYaw, knee, anklePitch, ankleRoll, toe; };
  LegDofs legs_[2];
  int footSegment_[2] = {-1, -1}, thighSegment_[2] = {-1, -1}, shankSegment_[2] = {-1, -1};
  double footHeel_ = 0, footToe_ = 0;          // m, ankle to heel / ball contact, along the foot
  std::vector<bool> isLegDof_;
};

}  // namespace athletics::sim
