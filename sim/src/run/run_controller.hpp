// The runner of the paper's "Running" section (Hodgins et al. 1995): the state machine of
// Figure 3 (flight, loading, heel contact, heel and toe contact, toe contact, unloading),
// computed for the active leg, with the active and idle legs swapping roles at liftoff; foot
// placement by equations 2–3, the idle leg mirroring the active one by equations 4–5, the arms
// following the opposite hip by equation 6, and PD servos on every DOF (equation 7) whose set
// points move along smooth trajectories.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "athletics/path.hpp"

#include "controller/body_state.hpp"
#include "controller/trajectory.hpp"
#include "model/human_system.hpp"
#include "stand/stand_controller.hpp"

namespace athletics::sim {

// assets/behaviours/run.yaml (the procedure that produced the numbers is written there and in
// docs/running.md). Angles in rad here, degrees in the file.
struct RunParameters {
  // Foot placement (equations 2–3).
  double speedGain = 0.06;           // k, s: hip-to-heel offset per m/s of speed error
  double speedIntegralLimit = 0.15;  // m, the integral's share of the placement is clamped to ± this (anti-windup)
  double speedIntegralGain = 0;      // 1/s: hip-to-heel offset per m of accumulated speed error (∫(ẋ − ẋd) dt), not in the paper
  double speedIntegralStart = 0;     // m: the integral's share of the placement a running start begins with (4.0 set: its steady share)
  double speedIntegralSteady = 0;    // m: the integral's share that steady running at this set's speed holds (measured)
  double descentIntegralRate = 0;    // m/s: while a slow-down is paced, the share rises at least this fast towards speed_integral_steady (0: off)
  // A change of speed paced while the speed asked for is above pinned_pacing_above is pinned
  // until it is below pinned_until (both read from the base set): the speed integral's share
  // is held at steady_share's (docs/running.md, round 21). In a pinned speed-up, equation 2's k
  // is speedup_speed_gain and the foot lands no further behind the hip than speedup_placement_min.
  double pinnedPacingAbove = 10;         // m/s (10: never)
  double pinnedUntil = 10;               // m/s: once pinned, a change stays pinned until the speed asked for is below this
  double speedupShareLead = 0;           // 0-1: a pinned speed-up's share is steady_share's this far from the measured speed to the asked
  double speedupSpeedGain = 0;           // s (0: speed_gain)
  double speedupPlacementMin = -1;       // m (<= -1: off); the set's at the speed a pinned speed-up starts from
  double pinnedAccelerationLeanGain = 0; // acceleration_lean_gain while pinned
  // A pinned slow-down's share is steady_share's plus slowdown_share_offset (the foot further
  // forward: braking). From its start until its pacing ends (below pinned_until too), the push-off's
  // thrust scale is at most thrust_scale_steady, what steady running at the speed asked for holds.
  double slowdownShareOffset = 0;        // m
  double thrustScaleSteady = 0;          // (measured per set; 0: no bound)
  double speedLeadMax = 10;          // m/s: while a change of speed is paced, the speed asked for is at most this above the measured one (10: off)
  double speedTrailMax = 10;         // m/s: ... and at most this below it (10: off)
  double accelerationLeanGain = 0;   // × atan(a/g), a the rate of the paced speed asked for: the stance pitch target leans into it
  double pitchPlacementGain = 0;     // m per rad of pelvis pitch error (+0.1 s x pitch rate): land further forward when pitching forward
  double curveSmoothing = 0;         // m: the curvature the lean and the curve placement read is the path's averaged over this length (0: the path's own)
  double tightCurveCurvature = 0;    // 1/m: near an arc at least this curved the by_speed sets' tight_curve keys apply (0: never; read from the base set)
  double curveOffsetMax = 0;         // m: near a curve the heel lands at most this far outward of the COM, across the heading (0: no bound)
  double curveOffsetMinGain = 0;     // s²: near a curve the heel lands at least this x v²|κ| outward of the COM (κ as the curve placement's; <= 0: no bound; needs curve_placement_gain != 0; curve_offset_max wins)
  double curveLeanPreview = 0;       // m: the desired lean alone reads the curvature this much further ahead again, so the lean builds before the turn does
  double curveHeadingSmoothing = 0;  // 0–1: the desired heading (and with it equation 3's desired velocity) turns along the path the smoothed curvature draws (1) or the path's own (0)
  double curvePreview = 0;           // m: the lean and the curve placement read the (smoothed) curvature this much further along the path, so they lead the arc instead of straddling its ends
  double curveActualRoll = 0;        // 0–1: near a curve the swing leg's IK in the pelvis's actual roll (1) or the heading frame's (0)
  double curveActualYaw = 0;         // 0–1: the same for the pelvis's yaw off the desired heading
  double curveYawGainScale = 1;      // near a curve the stance hip's yaw gains × this
  double yawRateFeedforward = 0;     // 0–1: the stance hip's yaw servo damps the pelvis's yaw rate towards this × the desired heading's rate (0: towards 0)
  double curveIntegralLimit = 0;     // m: near a curve the speed integral's share of the placement is within ± this of curve_integral_hold's centre (0: the set's limit alone)
  double curveLiftoffVzScale = 1;    // near a curve liftoff_vz × this: lower flights land softer on a leaned leg
  double curveKneeScale = 1;         // near a curve the stance knee's spring × this (its damping × √this): a leaned leg carries more
  double curveVppWeight = 0;         // 0-1: near a curve the stance hip's roll torque is this share the virtual pivot's (vppRollTorque), the rest the roll servo's
  double vppHeight = 0.3;            // m: the virtual pivot point, this far above the COM along the pelvis's axis
  double vppLeanGain = 0;            // the pivot's axis is the pelvis's tilted out of the curve by this × (pelvis roll − desired lean): an under-leaned body gets more lean torque and less sideways force (0: the pelvis's axis)
  double curveIntegralRecovery = 0;  // m/s: after a curve the band stays until the filtered speed is within this of the speed asked for (0: it ends with the curve)
  double curveIntegralHold = 0;      // where curve_integral_limit's band is centred: 0 on 0, 1 on the share when the runner came near the curve, 2 on steady_share's at the speed asked for (1 without that table)
  double placementActualAttitude = 0;// 0–1: the swing leg's IK in the desired (0) or actual (1) pelvis pitch frame
  double legLengthTouchdown = 0.84;  // m, hip to ankle at touchdown (gives z_hh)
  double lateralOffset = 0.04;       // m, the heel lands this much inward of the hip
  double stopLateralOffset = 0.04;   // m, the same while stopping (narrower steps)
  double lateralSpeedGain = 0;       // s, equation 3's k for the sideways speed error (0: speed_gain's)
  double lateralStepMean = 0;        // 0-1: equation 3's sideways error from the mean velocity between the last two liftoffs (1) or the current one (0)
  double curvePlacementGain = 0;     // s², on a path: the heel lands outward by this × v²κ (κ where the coming stance is; h/g ≈ 0.1 leans the ground force into the curve)
  double groundSpeedMatch = 0.08;    // m, extra forward reach of the swing foot early in flight
  double footPitchTouchdown = -0.15; // rad, foot angle to the ground at touchdown (< 0: toes up)
  double stanceDurationInitial = 0.22; // s, t_s before the first stance has been measured
  double placementStanceMax = 10;      // s, equation 2's t_s is the previous stance's duration, but no longer than this
  double placementStanceFade = 0;     // s: after a standing start's ramp, that bound comes in over this long (0: at once)
  // Stance.
  double toeContactFraction = 0.4;   // of the expected stance duration: heel-and-toe → toe
  double thrustComAhead = 10;        // m: heel-and-toe → toe only once the stance ankle is at most this far ahead of the COM (10: off)
  double toeOnRebound = 0;           // 1: heel-and-toe → toe also as soon as the COM rises again (vz > 0, the bottom of the bounce)
  double kneeTouchdown = 0.2;        // rad, knee set point at touchdown (the spring's rest)
  double kneeStartCompression = 0.3; // rad, extra knee flexion of the mid-stance start pose
  double startComplianceTime = 0;    // s: the start gives every body the start speed, so the stance foot slides; its leg's servos are relaxed (gains × (t/T)²) for this long so the friction stops the foot, not the body
  double startFootAhead = 0;         // rad, extra stance-hip flexion of the start pose (foot ahead of the hip: more braking, less forward pitch)
  double kneeStanceKp = 8, kneeStanceKd = 0.3;   // N·m/rad, N·m·s/rad per kg
  double hipStanceKp = 20, hipStanceKd = 1.5;    // per kg, attitude servo
  double stanceMomentumGain = 0;     // 0–1: the stance hip damps this share of the whole body's average pitch/roll rate instead of the pelvis's
  double swingTorqueCompensation = 0;// 0–1: the stance hip also takes this share of the swing hip's reaction on the pelvis (SIMBICON)
  double hipYawStanceKp = 4, hipYawStanceKd = 0.3;
  double ankleStanceKp = 6, ankleStanceKd = 0.2; // per kg, heel / heel-and-toe
  double ankleThrust = 0.5;          // rad, plantarflexion set point after → toe contact
  double ankleThrustKp = 12, ankleThrustKd = 0.3;// per kg
  double kneeThrust = 0.05;          // rad, knee set point in toe contact
  double kneeThrustWeight = 1;       // 0: the knee stays a spring (rest: its touchdown angle) in toe contact; 1: it extends to kneeThrust
  // Push-off regulation (not in the paper's text, which only says the ankle adds the energy):
  // the thrust is scaled from the error between the desired and measured vertical COM
  // velocity, within the stance (proportional, on the current vz) and from stance to stance
  // (integral, on vz at liftoff).
  double liftoffVz = 0.55;           // m/s, desired vertical COM velocity at liftoff (flight ≈ 2 vz / g)
  double thrustVzGain = 0.0;         // rad of extra ankle extension per m/s of (liftoffVz − vz) in toe contact
  double thrustAdaptGain = 0.0;      // per m/s: thrust scale += gain × (liftoffVz − vz at liftoff), per stance
  double thrustScaleMin = 0.5, thrustScaleMax = 2.0;
  double thrustEnergyCutoff = 0;     // 1: in toe contact the thrust stops (ankle, knee hold their angle) once the vertical energy ½vz² + g(z − z_liftoff,prev) reaches ½ liftoffVz²
  double thrustEnergyGain = 0;       // rad of extra ankle extension per J/kg of vertical-energy deficit
  double startThrustScale = 1.0;     // the thrust scale of the start's half stance
  double touchdownBehindMax = 10;    // m: a load on the swing foot is a touchdown only if its ankle is at most this far behind the COM (else a stub: retract)
  double swingUnfoldTime = 0.0;      // s: the swing knee stays folded until the predicted touchdown is this close
  double toeKp = 1, toeKd = 0.05;    // per kg
  double bodyPitch = 0.08;           // rad, desired forward lean of the pelvis
  double touchdownPitchGain = 0;     // per stance: the stance pitch target moves back by this × the pitch error at touchdown (integral)
  double rollGain = 0.0;             // × the lean of a point mass in the curve, atan(v²κ/g): roll into curves
  double pathLookahead = 3.0;        // m: on a path, steer towards the point this far ahead (lateral error → heading)
  double pathSteerByVelocity = 0;    // 0-1: on a path, the lateral error turns the desired velocity (1) instead of the heading (0)
  double pathSteerGain = 0;          // s: near a curve (nearCurve()), extra sideways placement per m/s of the steering's turn of the desired velocity (0: equation 3's k alone)
  double headingBandwidth = 4.0;     // rad/s: the desired heading follows the path's through this filter
  // Swing and idle legs.
  double swingHipKp = 6, swingHipKd = 0.4;       // per kg
  double swingKneeKp = 2, swingKneeKd = 0.12;
  double swingAnkleKp = 0.5, swingAnkleKd = 0.03;
  double swingKneeHipCoupling = 1.5; // knee flexion per rad of the swing hip behind its target (no stubbing)
  double idleKnee = 1.6;             // rad, the idle leg's knee is bent this much ("shortened")
  double idleAnkle = -0.1;           // rad
  double idleHipMax = -0.9;          // rad, most forward the mirrored idle hip may go
  // Upper body.
  double armScale = 0.8;             // equation 6: k
  double armOffset = -0.1;           // equation 6: γ0, rad
  double elbow = -1.4;               // rad
  double elbowSwing = 0.2;           // rad, elbow oscillation amplitude with the arm swing
  double shoulderRoll = 0.12;        // rad, abduction
  double waistPitch = 0.05;          // rad
  double trunkKpScale = 1.0;         // × the model's waist gains
  // Trajectories (equation 7): set points follow targets through a critically damped filter.
  double setPointBandwidth = 60;     // rad/s
  double gainBlendTime = 0.03;       // s, gains and stance/swing laws blend over this time
  // Stop (a `stop` key, or the end of a path with stop_at_end): slow down, then hand over to
  // the stand behaviour.
  double stopDeceleration = 2.0;     // m/s², the desired speed's ramp down to 0
  // A stop from faster than stopApproachSpeed + kStopApproachMargin first slows to it, paced as
  // a shot's own slow-down; the stop's braking steps were tuned from 3 m/s, and from 4 m/s they
  // fell while braking (docs/running.md, round 20).
  double stopApproachSpeed = 0;         // m/s (0: off, a stop brakes from any speed)
  double stopApproachDeceleration = 0.1;  // m/s², that slow-down's measured rate: a path's end starts it (v² − approach²)/(2 × this) before the stop
  double stopSpeedGain = 0.15;       // s: equation 2's k while stopping (each step brakes harder)
  double stopFinalSpeed = 1.6;       // m/s: a touchdown slower than this is the last step (no push-off; the other foot comes down beside it)
  double stopHandoverSpeed = 1.0;    // m/s: with both feet loaded and the COM this slow, the stand controller takes over
  double stopHandoverTime = 0.3;     // s, the servo commands blend from the runner's to the stand's
  double stopRiseTime = 1.0;         // s, the stand behaviour straightens the legs from the stop's crouch over this time
  double stopCaptureGain = 1.0;      // the stop's walking steps put the heel this × the capture point offset v·√(h/g) ahead of the hip
  double stopBodyPitch = -0.1;       // rad, the pelvis pitch target of the stop's walking steps (< 0: lean back against the braking)
  double stopHipKp = 20, stopHipKd = 3;  // per kg, their stance hip (the attitude servo)
  double stopSwingCompensation = 0;  // 0–1: their stance hip takes this share of the swing hip's reaction (swing_torque_compensation's)
  double stopWaistPitch = 0;         // rad, their waist pitch (< 0: the upper trunk leans back)
  double stopSwingGainScale = 1;     // × the swing gains of their idle leg
  double stopMaxReach = 0.35;        // m, but no further ahead (the friction must hold the braking leg)
  double stopReachComBehind = 0.05;  // m: a stop step's idle foot comes down once the stance ankle is at most this far ahead of the COM
  double stopKneeKp = 20, stopKneeKd = 1.5;     // per kg: the knee in the stop's walking steps (stiff: it holds the body, not a spring)
  // The jump stop (a basketball player's two-footed stop): a stopping runner whose liftoff is
  // slower than jumpStopSpeed swings the trailing leg forward too and lands that flight on both
  // feet, side by side ahead of the COM; the stand behaviour takes over at the landing.
  double jumpStopSpeed = 0;          // m/s (0: off, the stop walks)
  double jumpStopCapture = 1;        // the heels land this × the capture offset v·√(h/g) ahead of the COM
  double jumpStopHalfWidth = 0.1;    // m: each heel this far to its side of the COM (plus the sideways capture offset)
  double jumpStopLegLength = 0.85;   // m, hip to ankle at the landing
  double jumpStopSwingGainScale = 1; // × the swing gains of both legs in that flight (the trailing leg must come through)
  double jumpStopLandingTime = 0;    // s: after the jump stop's landing the stand's knees give for this long before it rises (0: no give)
  double jumpStopTrailingReach = 0;  // m: the trailing leg (just off the ground) is aimed this much further ahead, as it lags its place at the landing
  double jumpStopArmSpeed = 0;       // m/s: a stopping touchdown slower than this makes its stance the last: it leans to jumpStopStancePitch and its liftoff begins the jump stop (0: jumpStopSpeed at the liftoff decides)
  double jumpStopStancePitch = 0;    // rad, that stance's pitch target (< 0: back, so the flight starts pitching back against the legs' swing)
  double jumpStopFoldKnee = 0;       // rad: in the jump stop's flight a leg still > 0.15 rad behind its place folds its knee at least this much (a shorter leg swings through with less reaction on the trunk; 0: idle_knee only)
  double jumpStopActualPitch = 0;    // 0–1: the legs' inverse kinematics in that flight in the pelvis's actual pitch (1) or body_pitch (0)
  double jumpStopSecondFootTime = 0; // s: the stand takes over when both feet are down, or this long after the first
  // Standing start (start.speed 0): both feet down, the ankles tip the body forward ("set");
  // once the COM is start_step_com_ahead in front of the ankles the left leg pushes off and the
  // right one swings through: the first step. The desired speed then ramps up from 0.
  double startLeanTime = 0.6;        // s, the set phase moves the stand's COM target forward over this time
  double startComShift = 0.1;        // m, by this much
  double startComLateral = 0.0;      // m, and this much towards the left (first stance) foot
  double startStepComAhead = 0.08;   // m, COM ahead of the ankles that starts the first step
  double startAcceleration = 2.0;    // m/s², the desired speed's ramp up from 0 after the first step
  // A standing start to faster than startStageSpeed + kStartStageMargin first runs at it for
  // startStageHold after its ramp up, then changes speed as a shot's paced key at startStageRate:
  // ramped straight to 4 m/s, the constants were the 4.0 set's while the runner lagged at
  // 2.8 m/s; it stalled there, the speed integral wound to its limit, and it surged to 5.2 m/s
  // and fell (docs/running.md, round 25).
  double startStageSpeed = 0;        // m/s (0: off, the ramp up goes straight to the shot's speed)
  double startStageHold = 2.0;       // s
  double startStageRate = 0.5;       // m/s², the mean rate of the change from there (a key's smooth ramp)
  double startThrust = 0.3;          // rad, the first push-off's ankle plantarflexion set point
  double stepLateralCapture = 0;     // × the sideways capture point offset vy·√(h/g) added to a walking step's placement
  double stepLegLength = 0.88;       // m, hip to ankle at a walking step's touchdown (the start's first, the stop's last; longer than running's)
  double startKneeKp = 20, startKneeKd = 1.5;   // per kg: the knee in the first (walking) stance
  double startPushComAhead = 0.2;    // m: the first stance pushes (→ toe) once the COM is this far ahead of its ankle
  // Contact detection.
  double contactForce = 20;          // N, a foot carries load above this
  double liftoffForce = 10;          // N, below this the foot is unloaded
  double unloadForce = 150;          // N, toe contact → unloading when the load falls below this
  double loadingTime = 0.01;         // s, minimum time in loading / unloading
};
// The constants as a function of the desired speed (the paper: "30–50 % depending on forward
// speed"): run.yaml's `run` map is the base set; its optional `by_speed` list gives sets at
// some speeds (base + the keys listed), interpolated linearly in between, held beyond the ends.
//
// A by_speed entry may carry a `tight_curve` map: keys that replace the entry's own near an arc
// whose curvature is at least the base set's tight_curve_curvature (1/m; 0: never). A 6 m arc at
// 4 m/s needs a lean built before it and a pivot that drives it (docs/running.md, round 29); the
// same keys on a track's 36 m curve re-rolled `track_run`.
struct RunSchedule {
  RunParameters base;
  std::vector<std::pair<double, RunParameters>> points;  // increasing speed (m/s); empty: base at every speed
  std::vector<std::pair<double, RunParameters>> tightPoints;  // the same speeds, each with its tight_curve keys
  RunParameters at(double speed) const;
  RunParameters tightAt(double speed) const;  // near a tight arc
  // run.yaml's `steady_share`: the integral's share of the placement that steady running holds,
  // measured at increasing speeds (m/s, m), interpolated linearly, held beyond the ends.
  std::vector<std::pair<double, double>> steadyShare;
  double steadyShareAt(double speed) const;  // 0 if the table is empty
};
RunSchedule loadRunSchedule(const std::string& path);
RunParameters loadRunParameters(const std::string& path);  // the base set

// Steering onto a path: the heading towards the path point `lookahead` metres ahead of the
// closest point, from the path's heading there and the runner's lateral offset (> 0: left of it).
double pathSteeringHeading(double pathHeading, double lateralError, double lookahead);

// The same steering split between the heading and the desired velocity (path_steer_by_velocity,
// w in 0-1): the heading takes (1 - w) of the lateral error, and the desired velocity of
// equations 2-3 turns from that heading by the rest (w = 1: the body keeps facing along the
// path and corrects by stepping sideways, as Raibert's hoppers do).
struct PathSteering {
  double heading;        // rad, the desired heading's target
  double velocityAngle;  // rad, the desired velocity's direction from that heading
};
PathSteering pathSteering(double pathHeading, double lateralError, double lookahead, double byVelocity);

// The heel's sideways offset (m, heading frame, > 0 to the left) that leans the ground force
// into a curve of signed curvature κ (> 0 turns left) at speed v: -gain v²κ, outward; for an
// inverted pendulum of height h the balanced offset is h v²κ/g (gain h/g ≈ 0.1 s²).
double curvePlacement(double gain, double speed, double curvature);

// The heel's offset outward of the COM (m) near a curve, bounded: at least minGain v²|κ| (minGain
// <= 0: no floor), at most maxOut (<= 0: no ceiling), the ceiling winning where the two cross.
double boundedCurveOffset(double heelOut, double minGain, double speed, double curvature, double maxOut);

// The path's curvature averaged over `length` (m) about arc length s (length <= 0: the path's own).
// A fillet's curvature steps from 0 to 1/r at the arc's start; the average begins half the length
// before it and reaches 1/r half the length after, so the lean and the curve placement that read
// it build up over several steps instead of in one (docs/running.md, round 27). 0 on a straight
// further than length/2 from an arc.
double smoothedCurvature(const GroundPath& path, double s, double length);

// The heading change (rad) from arc length s0 to the path that smoothedCurvature(path, ·, length)
// draws, at s: the path's heading averaged over `length` about s (averaging the curvature over a
// window averages its integral, the heading, over the same window), relative to the heading at s0.
// A runner that leans by the smoothed curvature turns along that path, not the fillet's.
double smoothedHeadingChange(const GroundPath& path, double s0, double s, double length);

// The torque about `axis` (a hip's roll axis, unit, ground frame) with which the hip at `hip`
// holds a massless leg whose foot pushes at `pressure` with `force` turned sideways (along the
// horizontal unit `across`, keeping its vertical and forward parts) to point at `pivot`:
// ((hip − pressure) × force′) · axis. With the pivot above the COM the ground force then
// hangs the body from it like a pendulum (RunParameters::curveVppWeight).
double virtualPivotHipTorque(const SimTK::Vec3& pressure, const SimTK::Vec3& force, const SimTK::Vec3& pivot, const SimTK::Vec3& hip,
                             const SimTK::Vec3& across, const SimTK::Vec3& axis);

// The virtual pivot's axis (heading frame) for a pelvis whose axis is `axis` and whose roll is
// `roll` (rad, < 0 leans left) where the lean asked for is `desiredRoll`: `axis` turned about the
// heading's x axis by gain × (roll − desiredRoll), out of the curve while the body leans too
// little (RunParameters::vppLeanGain). Aimed at a pivot tilted out, the ground force passes
// further inside the COM: more roll torque into the curve, less sideways force.
SimTK::Vec3 leanTiltedPivotAxis(const SimTK::Vec3& axis, double roll, double desiredRoll, double gain);

// The roll (rad, about the heading's x axis; < 0 leans left) of a point mass balanced in a
// curve of signed curvature κ (> 0 turns left) at speed v: tan φ = v²κ/g, into the curve.
double curveLean(double speed, double curvature);

// The pitch (rad, > 0 leans forward) of a point mass whose ground force accelerates it at a
// (m/s², along the heading) without turning it: tan θ = a/g (braking, a < 0: a lean back).
double accelerationLean(double acceleration);

// A paced change of speed: the speed asked for, kept within `lead` above and `trail` below the
// measured speed (a reference governor).
double pacedSpeed(double asked, double measured, double lead, double trail);

// Equations 2–3: the desired hip-to-heel offset on the ground at touchdown, m, world axes.
// ts: expected stance time (s); velocity, desired: m/s on the ground plane; heading θ (rad);
// footLength l_f (m, heel to ball); k (s).
Vec2 footPlacement(double ts, const Vec2& velocity, const Vec2& desired, double heading, double footLength, double k);

class RunController : public ActorController {
 public:
  enum State { kFlight, kLoading, kHeel, kHeelToe, kToe, kUnloading, kStand, kStart };

  RunController(const ActorModel& actor, const SimTK::SimbodyMatterSubsystem& matter, RunSchedule schedule,
                StandParameters standParameters);

  void command(const SimTK::State& state, std::vector<ServoCommand>& commands) const override;
  void update(const SimTK::State& state) override;

  int activeLeg() const { return active_; }            // 0 left, 1 right
  double expectedStance() const { return stanceEstimate_; }
  const std::vector<double>& stanceDurations() const { return stanceDurations_; }
  double thrustScale() const { return thrustScale_; }
  // Recorded with the motion (the sim cache's actors/NAME/controller/): the speeds asked for and
  // aimed at, the heading and lean, the speed integral's share, the thrust scale, t_s, the
  // active leg, the pacing and the stop's phase (and, on a path, the arc length along it and the
  // distance from it); then the stand behaviour's, prefixed stand_.
  std::vector<Signal> signals() const override;
  void sampleSignals(const SimTK::State& state, std::vector<double>& values) const override;

 private:
  struct LegDofs { int hipPitch, hipRoll, hipYaw, knee, ankle, toe; };
  // A set point that follows a target with a critically damped second-order filter. Between
  // updates its value is the exact constant-acceleration path, so commands are continuous.
  struct Filtered {
    double value = 0, rate = 0, acceleration = 0, since = 0;
    double at(double t) const { const double s = t - since; return value + rate * s + 0.5 * acceleration * s * s; }
    double rateAt(double t) const { return rate + acceleration * (t - since); }
    void reset(double v, double t) { value = v; rate = 0; acceleration = 0; since = t; }
    void step(double target, double t, double omega);
  };
  struct Foot { double force = 0; bool heel = false, ball = false, any = false; };

  Foot measureFoot(const SimTK::State& state, int leg) const;
  // The stance hip's roll torque that points the foot's ground force at the virtual pivot point,
  // vpp_height above the COM along the pelvis's axis (NaN with the foot unloaded).
  double vppRollTorque(const SimTK::State& state, int leg) const;
  // Set points that put a leg's ankle at hipToAnkle (m, heading frame) from its hip, for the
  // pelvis pitched by `pitch` (rad): two-link inverse kinematics. Approximate (the knee's
  // offset added to the hip pitch, no thigh yaw); the exact athletics::sim::legInverseKinematics
  // (body_state) would change the motion the run constants were tuned for.
  struct LegPose { double hipPitch, hipRoll, knee; };
  LegPose legInverseKinematics(const SimTK::Vec3& hipToAnkle, double pitch) const;
  // Heel placed, leg length fixed; roll and yaw: the pelvis's about the heading frame, the leg's
  // direction is solved in (0: the heading frame's, as equations 2–3 are written).
  LegPose footPose(const SimTK::Vec2& heelFromHip, double legLength, double pitch, double roll = 0, double yaw = 0) const;
  void runCommand(const SimTK::State& state, std::vector<ServoCommand>& commands) const;  // the runner's own
  double ankleAheadOfCom(const SimTK::State& state, int leg) const;  // m, along the desired heading
  // m: the speed integral's share of the foot placement ahead of the hip, within its limit.
  double speedIntegralShare() const {
    return std::clamp(p_.speedIntegralGain * speedErrorIntegral_, -p_.speedIntegralLimit, p_.speedIntegralLimit);
  }
  bool firstStance() const { return standingStart_ && stanceDurations_.empty(); }  // the standing start's first (left) stance
  bool walkingStep() const { return firstStance() || finalStep_; }  // a stance whose idle foot comes down before it ends
  double dofAngle(const SimTK::State& state, int dof) const;  // rad, the DOF's coordinate
  double capturePlacement(double forwardSpeed, double comHeight) const;  // m, the stop's heel ahead of the hip
  void computeTargets(const SimTK::State& state);
  // The jump stop's flight: both legs to their landing beside each other (jump_stop_*).
  void jumpStopTargets(const SimTK::State& state, const CenterOfMass& com, const SimTK::Rotation& headingFromWorld, double pelvisPitch);
  void upperBodyTargets(const SimTK::State& state);  // computeTargets(): arms (equation 6), trunk, head
  double desiredSpeed(double t) const;
  double choreographySpeed(double t) const;  // m/s, the shot's speed keys (ramped), before the governor, start and stop
  double rampUpSpeed(double t) const;        // m/s, a standing start's bound: 0 until the first step, then start_acceleration (else ∞)
  double startStageSpeed(double t, double asked) const;  // m/s, a fast standing start's bound: its stage speed, then a ramp to `asked` (else ∞)
  void governSpeed(double t, double forwardSpeed, double dt);  // update(): filters the speed, starts and ends the pacing of a change
  double desiredHeading(double t) const;
  double desiredHeadingRate(double t) const;  // rad/s: the rate of desiredHeading()
  void followPath(const SimTK::State& state);  // update(): the heading and lean from the path
  double curvatureAt(double s) const;  // the path's at arc length s + curve_preview, averaged over curve_smoothing
  bool nearCurve() const { return nearCurve(p_, 0.0); }
  // The path has an arc at least minCurvature curved within p's window of the runner: path_lookahead
  // (or half curve_smoothing) behind, that plus the previews ahead.
  bool nearCurve(const RunParameters& p, double minCurvature) const;
  void checkStop(const SimTK::State& state, const CenterOfMass& com);  // update(): start stopping, hand over to stand
  void handOverToStand(const SimTK::State& state);

  const ActorModel& actor_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  RunSchedule schedule_;
  RunParameters p_;                    // schedule_ at the desired speed of the last update
  LegDofs legs_[2];
  int footSegment_[2], toesSegment_[2], thighSegment_[2];
  int waist_[3], neck_[3], shoulder_[2][3], elbow_[2], wrist_[2][2];
  double thigh_ = 0.43, shank_ = 0.44;   // m
  double heelBehindAnkle_ = 0.03, ankleHeight_ = 0.07, footLength_ = 0.15;  // m
  std::vector<int> heelContacts_[2], ballContacts_[2];  // contact indices per foot

  int active_ = 0;
  double touchdownTime_ = -1, liftoffTime_ = 0, stanceEstimate_ = 0.22;
  std::vector<double> stanceDurations_;
  double alphaLo_[2] = {0, 0}, betaLo_[2] = {0, 0};   // idle / active hip pitch, roll at liftoff
  std::vector<Filtered> angle_, kp_, kd_;              // [dof]
  std::vector<double> target_, targetKp_, targetKd_;   // [dof]
  SmoothTransition stanceWeight_[2];                   // 1: the leg's hip servos the body attitude
  double lastUpdate_ = 0;
  double kneeRest_ = 0.2;              // rad, the stance knee spring's rest angle
  double comTouchdownHeight_ = 0.95;  // m, COM height at the last touchdown
  double thrustScale_ = 1.0;          // push-off regulation: × ankle thrust angle and stiffness
  double vzLiftoff_ = 0;              // m/s, at the last liftoff
  Vec2 comAtLiftoff_[2];              // m, the COM's ground-plane place at the last two liftoffs ([1] the latest)
  double liftoffTimes_[2] = {-1, -1}; // s, their times (< 0: none yet)
  double comLiftoffHeight_ = -1;      // m, COM height at the last liftoff (< 0: not yet)
  StandController stand_;             // takes over at the end of a stop
  bool standingStart_ = false;        // start.speed 0: the set phase (kStart) comes first
  double firstStepTime_ = -1;         // s, the standing start's first push-off (< 0: not yet)
  bool swingLifted_ = false;          // a walking step's idle foot has left the ground
  bool stopping_ = false;
  bool closingStep_ = false;          // the stop's last step: the idle foot comes down beside the stance foot
  bool jumpStopArmed_ = false;        // the last stance before the jump stop (jump_stop_arm_speed)
  bool jumpStop_ = false;             // the stop's last flight lands on both feet (jump_stop_speed)
  double firstFootDown_ = -1;         // s, the jump stop's first foot on the ground (< 0: not yet)
  bool finalStep_ = false;            // the stop walks: no push-off, each idle foot comes down ahead (capturePlacement)
  double stopStart_ = 0, stopFromSpeed_ = 0;  // s, m/s
  bool trace_ = false;                // ATHLETICS_RUN_TRACE set: print each liftoff's speeds and share to stderr
  bool pacingUp_ = false;             // the paced change's ramp is to a higher speed (governSpeed())
  bool pinned_ = false;               // a pinned change (pinned_pacing_above; update())
  bool pinnedSpeedUp() const { return pinned_ && pacingUp_; }
  double speedupPlacementMin_ = -1;   // a pinned speed-up's speedup_placement_min: the set's at its start's speed
  bool slowingFromPinned_ = false;    // a paced slow-down that was pinned, until its pacing ends (update())
  double approachStart_ = -1;         // s, a stop's slow-down to stop_approach_speed began (< 0: none)
  double approachFromSpeed_ = 0;      // m/s, the shot's speed then
  double handoverTime_ = -1;          // s, when stand_ took over (< 0: not yet)
  std::optional<GroundPath> path_;   // the shot's path, if any
  double pathS_ = 0;                  // m, arc length of the runner's projection on it
  double pathLateralError_ = 0;       // m, the COM's offset across the path there (> 0: left), at the last update
  Filtered pathHeading_;              // rad, desired heading on a path (continuous, unwrapped)
  double steeringAngle_ = 0;          // rad, the desired velocity's direction from the desired heading (path_steer_by_velocity)
  double speedErrorIntegral_ = 0;     // m, ∫(ẋ − ẋd) dt along the heading
  bool wasNearCurve_ = false;         // nearCurve() at the last update
  bool curveBandHeld_ = false;        // curve_integral_limit's band still held after the curve (curve_integral_recovery)
  bool inCurve_ = false;              // nearCurve() after the last update's followPath: the commands between updates read it
  double curveEntryShare_ = 0;        // m, the speed integral's share when the runner last came near a curve
  double forwardSpeedFiltered_ = 0;   // m/s, the COM's forward speed through a first-order low-pass (a stride's ripple out)
  double lastReference_ = -1, referenceRate_ = 0;  // m/s, m/s²: desiredSpeed at the last update, its filtered rate
  double accelerationLean_ = 0;       // rad, acceleration_lean_gain's pitch
  bool pacing_ = false;               // a change of speed is on: desiredSpeed is bounded around forwardSpeedFiltered_
  double integralGain_ = 0;           // 1/s, the speed integral's gain at the last update (while pacing, a change rescales the integral)
  double stancePitchOffset_ = 0;      // rad, integral of the touchdown pitch errors (touchdownPitchGain)
  Filtered desiredRoll_;              // rad, lean into the curve (heading frame)
  bool stub_ = false;                 // flight: the swing foot touched the ground behind the COM
  const SimTK::CompliantContactSubsystem* contact_ = nullptr;
  std::vector<SimTK::Vec3> sphereForce_;  // [contact] N, at the last update
};

}  // namespace athletics::sim
