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
};
StandParameters loadStandParameters(const std::string& path);

class StandController : public ActorController {
 public:
  StandController(const ActorModel& actor, const SimTK::SimbodyMatterSubsystem& matter, StandParameters parameters);

  void command(const SimTK::State& state, std::vector<ServoCommand>& commands) const override;
  void update(const SimTK::State& state) override;
  // Takes over an athlete that arrives in motion from another behaviour (the runner's stop):
  // balance about the heading the pelvis has now, from a fresh start of the feedback.
  // Its legs rise from their pose at the take-over to the standing pose over riseTime (s).
  void takeOver(const SimTK::State& state, double riseTime = 0);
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
  std::vector<double> riseFrom_;               // [dof] rad, the pose at takeOver (empty: none)
  double riseStart_ = 0, riseTime_ = 0;        // s
  double risePelvisPitch_ = 0;                 // rad, the pelvis pitch at takeOver
  double legNeutral(int dof, double time) const;  // a leg DOF's standing angle, rising after takeOver
  double calmSince_ = 0;
  SimTK::Vec2 comErrorIntegral_{0, 0};         // m·s
  double lastUpdate_ = 0;
  // DOF indices, -1 where the model lacks the DOF.
  struct LegDofs { int hipPitch, hipRoll, hipYaw, knee, anklePitch, ankleRoll, toe; };
  LegDofs legs_[2];
  int footSegment_[2] = {-1, -1};
  double footHeel_ = 0, footToe_ = 0;          // m, ankle to heel / ball contact, along the foot
  std::vector<bool> isLegDof_;
};

}  // namespace athletics::sim
