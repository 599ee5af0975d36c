# Constants of the runner, sim/src/run/run_controller.cpp (the paper's "Running" section).
# Gains are per kg of body mass (N m/rad and N m s/rad per kg) unless the key says otherwise;
# angles in degrees; sign conventions of docs/models.md. How these were tuned: docs/running.md
# ("Round 4"): tools/tune_run/cmaes.py (separable CMA-ES, run b: 3/4/5 m/s for 5 s; log and best
# file tools/tune_run/results/s2_cmaes_b_*), then speed_integral_gain 0.1 by hand. Values outside
# a key's nominal range are what the search chose (see each comment). The standing start's
# constants (start_*, step_*) and the by_speed 1.5 m/s set: cmaes.py runs s3_start_a/b on a
# standing-start trial (docs/running.md "Round 5"); the stop's (stop_*): run s3_stop_e's best
# (the stop still falls, docs/running.md "Stop, round 5").
run:
  # Foot placement at touchdown (equations 2-3)
  speed_integral_gain: 0.1         # 1/s: hip-to-heel offset per m of accumulated speed error (integral; not in the paper)
  speed_integral_limit: 0.15     # m: the integral's share of the placement is clamped to +- this (anti-windup)
  # A running start (start.speed > 0) begins with the integral's share of the placement at
  # this (m). The 4.0 set's is its steady share, measured as the mean over 10-20 s of a 20 s run
  # started from 0 (-0.1625 m, at that set's limit): from 0 a 4 m/s start fell to 3.1 m/s. The
  # base set's steady share (-0.115 m at 3 m/s) makes a 3 m/s start fall at 1.3 s, so it starts
  # from 0 as before. docs/running.md, round 17.
  speed_integral_start: 0
  # The share steady running holds the integral at, this set's speed (m): the mean over 10-20 s
  # of a 20 s running start, at the liftoffs (round 19, a private build's trace; 3.0 m/s:
  # -0.008, 3.25: -0.076, 3.5: -0.115, 3.75: -0.129, 4.0: -0.111, 4.5: -0.132, 5.0: +0.002).
  # While a slow-down is paced, the share rises at least at descent_integral_rate (m/s) towards
  # the steady share of the speed asked for now (interpolated between the sets), so the
  # placement brakes as the speed comes down instead of waiting for the integral (0: off).
  # Chosen by hand with tools/tune_run/change.py 4 on eight nudges (docs/running.md, round 19):
  # 0.02: 7 of 8 hold, 0.05: 8 of 8 (last 3 s 2.81-3.08 m/s), 0.1: 7 of 8, at once: 6 of 8;
  # off: 8 of 8 hold but none comes down (3.31-3.59 m/s over the last 3 s).
  speed_integral_steady: -0.008
  descent_integral_rate: 0.05
  # A change of speed (a ramp of the shot's speed keys) is paced: until the runner is within
  # 0.05 m/s of the new speed, the speed asked for stays within speed_lead_max above and
  # speed_trail_max below the measured one (filtered over 0.3 s), and the stance pitch target
  # leans by acceleration_lean_gain x atan(a/g), a the rate of that paced speed. Chosen by hand
  # from 5-trial ensembles (start speed 2.98-3.02, docs/running.md round 7): 3 -> 4 -> 3 m/s
  # held 0/5 unpaced, 5/5 with these; 4 -> 3 m/s 1/5 unpaced, 5/5.
  speed_lead_max: 10             # m/s (10: off; 0.3-0.8 stalled the runner below the new speed)
  speed_trail_max: 0.1           # m/s (0.15: 4 -> 3 held 4/5; 0.3: 2/5)
  acceleration_lean_gain: 0.5    # x atan(a/g) (1: 3/5 in 4 -> 3; 2: 0/5)
  # A change of speed paced while the speed asked for is above pinned_pacing_above is pinned,
  # and stays pinned until the speed asked for is below pinned_until: the speed integral's
  # share of the placement is held at steady_share's value (below) for the measured speed, in a
  # speed-up for the speed speedup_share_lead of the way from it to the speed asked for. In a
  # pinned speed-up equation 2's k is speedup_speed_gain and the foot lands no further behind
  # the hip than speedup_placement_min; the acceleration lean's gain is
  # pinned_acceleration_lean_gain. Chosen by hand with tools/tune_run/change.py 5 on eight
  # nudges, 22 s; the variants tried and their counts are in docs/running.md, round 21.
  # Changes that stay below 4.5 m/s (3 -> 4 -> 3, a stop's slow-down from 4) are not pinned.
  pinned_pacing_above: 4.5       # m/s (10: never)
  pinned_until: 4.0              # m/s
  speedup_share_lead: 0.5        # 0-1
  speedup_speed_gain: 0.08       # s (0: speed_gain)
  speedup_placement_min: -0.03   # m (<= -1: off); by_speed: the set's at the speed the speed-up starts from
  pinned_acceleration_lean_gain: 0.25
  # A pinned slow-down's share is steady_share's + slowdown_share_offset (braking), and from its
  # start until its pacing ends the thrust scale is at most thrust_scale_steady (by_speed: what
  # steady running holds, measured by tools/tune_run/steady_share.py; 0: no bound). Chosen with
  # change.py 5 and 5 -> 3 m/s ensembles (docs/running.md, round 22).
  slowdown_share_offset: 0.03    # m
  thrust_scale_steady: 0.92      # the base set's, at 3 m/s
  speed_gain: 0.0473595               # k, s: hip-to-heel offset per m/s of speed error
  pitch_placement_gain: 0.0      # m/rad: heel further forward by this x (pelvis pitch error + 0.1 s x pitch rate)
  placement_actual_attitude: 0.226339   # 0-1: swing-leg IK in the desired (0) or actual (1) pelvis pitch frame
  leg_length_touchdown: 0.845837     # m, hip to ankle at touchdown (fixes z_hh)
  lateral_offset: 0.04           # m, heel lands this far inward of the hip
  stop_lateral_offset: 0.04      # m, the same while stopping (larger: narrower steps)
  lateral_speed_gain: 0          # s: equation 3's k for the sideways speed error (0: speed_gain's)
  lateral_step_mean: 0           # 0-1: that error from the mean velocity between the last two liftoffs (1) or the current one (0)
  curve_placement_gain: 0.08     # s^2: on a path, the heel lands outward by this x v^2 kappa (0: off); round 14 by hand on the suite's corners, 7 nudges each: 0.05/0.065/0.08/0.09 hold 10/11/12/11 of 21 (docs/running.md)
  curve_smoothing: 0              # m: the lean and the curve placement read the path's curvature averaged over this length (0: the path's own; round 27)
  curve_preview: 0                # m: the lean and the curve placement read that curvature this much further along the path (round 29)
  curve_heading_smoothing: 0      # 0-1: the desired heading turns along the path that smoothed curvature draws (1) or the path's own (0; round 29)
  curve_lean_preview: 0           # m: the desired lean alone reads that curvature this much further ahead again (round 29)
  curve_offset_max: 0             # m: near a curve the heel lands at most this far outward of the COM, across the heading (0: no bound; round 29)
  curve_offset_min_gain: 0        # s^2: near a curve the heel lands at least this x v^2|curvature| outward of the COM (<= 0: no bound; needs curve_placement_gain; curve_offset_max wins; round 30)
  tight_curve_curvature: 0.1      # 1/m: near an arc at least this curved, the by_speed sets' tight_curve keys apply (0: never; round 29)
  curve_actual_roll: 0            # 0-1: near a curve the swing leg's IK in the pelvis's actual roll (0: the heading frame's; round 27)
  curve_actual_yaw: 0             # 0-1: the same for the pelvis's yaw off the desired heading (round 27)
  curve_yaw_gain_scale: 1         # near a curve the stance hip's yaw gains x this (round 27)
  yaw_rate_feedforward: 0         # 0-1: the stance hip's yaw servo damps the pelvis's yaw rate towards this x the desired heading's rate (0: towards 0; round 29)
  curve_integral_limit: 0         # m: near a curve the speed integral's share of the placement within +- this of curve_integral_hold's centre (0: off; round 27)
  curve_integral_hold: 0          # that band centred on 0 (0), on the share when the runner comes near the curve (1), or on steady_share's at the speed asked for (2; round 28)
  curve_integral_recovery: 0      # m/s: after a curve that band stays until the speed is within this of the speed asked for (0: it ends with the curve; round 29)
  curve_vpp_weight: 0             # 0-1: near a curve this share of the stance hip's roll torque is the virtual pivot's: the ground force aimed vpp_height above the COM (round 28)
  vpp_height: 0.3                 # m: that pivot above the COM along the pelvis's axis
  vpp_lean_gain: 0                # that pivot's axis tilted out of the curve by this x (pelvis roll - desired lean) (0: the pelvis's axis; round 29)
  curve_knee_scale: 1             # near a curve the stance knee's spring x this, its damping x sqrt(this) (round 28)
  curve_liftoff_vz_scale: 1       # near a curve liftoff_vz x this (round 28)
  ground_speed_match: -0.103765       # m, extra forward reach early in flight, removed before touchdown (< 0, the search's choice: the foot starts behind and swings forward into the touchdown point)
  foot_pitch_touchdown_deg: -8   # foot to ground at touchdown (< 0: toes up, heel lands first)
  stance_duration_initial: 0.141109  # s, t_s before a stance has been measured
  # Equation 2's t_s is the previous stance's duration, but no longer than this (s). The gait
  # limps (left and right stances alternate, docs/gait.md) and the previous stance fed that
  # into the next placement: 20 s runs at 3.5 / 3.75 / 4.25 m/s were 7 / 6 / 10 % slow, the
  # speed integral at its limit. With 0.14 (by hand, docs/running.md round 18) every speed
  # 2.5-5 m/s in 0.25 steps is within 1 %. (The 5.0 set's t_s is held lower still, at twice
  # its stance_duration_initial, by the estimate's clamp.)
  placement_stance_max: 0.14
  placement_stance_fade: 3        # s: a standing start's first stances are long (0.3 s); the bound comes in over this long after its ramp (0: at once, the standing starts fall at 3.4 s)
  # Stance
  toe_contact_fraction: 0.377438      # heel-and-toe -> toe at this fraction of the expected stance
  thrust_com_ahead: 0.0421092           # m: -> toe only once the stance ankle is at most this far ahead of the COM (10: off)
  toe_on_rebound: 0              # 1: also -> toe as soon as the COM rises again (bottom of the bounce)
  knee_touchdown_deg: 20         # start pose (the spring's rest is the measured touchdown angle)
  knee_start_compression_deg: 15 # the start pose: mid-stance, knee this much past touchdown
  start_compliance_time: 0       # s: stance leg relaxed at the start (the start speed makes its foot slide)
  start_foot_ahead_deg: 0        # the start pose: stance hip flexed this much more (foot ahead of the hip)
  knee_stance_kp: 6.40147           # tools/tune_run/tune.py (docs/running.md)
  knee_stance_kd: 0.3
  hip_stance_kp: 13.6889            # stance hip: body attitude servo
  hip_stance_kd: 5.87288             # tune.py
  stance_momentum_gain: 1.04903        # 0-1 (nominal): stance hip damps this share of the whole body's pitch/roll rate (I^-1 L) instead of the pelvis's
  swing_torque_compensation: -0.391409   # share of the swing hip's reaction on the pelvis the stance hip cancels (SIMBICON: 1); the search chose < 0, which the controller applies as 0 (off)
  hip_yaw_stance_kp: 4.0
  hip_yaw_stance_kd: 0.3
  ankle_stance_kp: 6.0           # heel / heel-and-toe: compliant, foot towards flat
  ankle_stance_kd: 0.2
  ankle_thrust_deg: 33.989           # plantarflexion set point after heel-and-toe -> toe
  ankle_thrust_kp: 26.3707
  ankle_thrust_kd: 0.3
  knee_thrust_deg: 25.4554
  knee_thrust_weight: 1.18143          # 0: the knee stays a spring in toe contact; 1: it extends to knee_thrust_deg (> 1: beyond it)
  # Push-off regulation (docs/running.md, round 3)
  liftoff_vz: 0.753918               # m/s, desired vertical COM velocity at liftoff
  thrust_vz_gain_deg: 0          # extra ankle extension per m/s of (liftoff_vz - vz) in toe contact
  thrust_adapt_gain: 0.25           # thrust scale += this x (liftoff_vz - vz at liftoff), per stance
  thrust_scale_min: 0.5
  thrust_scale_max: 2.0
  thrust_energy_cutoff: 1        # 1: stop the push once the vertical energy reaches 1/2 liftoff_vz^2
  thrust_energy_gain_deg: 0      # extra ankle extension per J/kg of vertical-energy deficit
  start_thrust_scale: 1.0        # thrust scale of the start's half stance
  toe_kp: 1.0
  toe_kd: 0.05
  touchdown_pitch_gain: 0.0784076        # per stance: stance pitch target moves back by this x the pitch error at touchdown
  body_pitch_deg: 5.87374              # desired forward lean of the pelvis
  roll_gain: 1.0                 # x the lean of a point mass in the curve, atan(v^2 k / g)
  path_lookahead: 3.0            # m: on a path, steer towards the path point this far ahead
  heading_bandwidth: 4.0         # rad/s: desired heading and lean follow the path through this filter
  path_steer_gain: 0.15          # s: near a curve (an arc within path_lookahead), extra sideways placement per m/s of the steering's
                                 # turn of the desired velocity (0: off). Round 25 by hand (0.1/0.15/0.2 measured): a 3 m/s corner at
                                 # check's limit (r 18 m) runs within 0.38-0.46 m at 13 of 13 nudges (0: 1.41-1.71 m) (docs/running.md)
  path_steer_by_velocity: 1      # 0-1: on a path, the lateral error turns the desired velocity (1) instead of the heading (0);
                                 # round 24: 1 here too (was 0 below 4 m/s): from a stand onto a straight path at 3 m/s 21 of 24
                                 # nudged starts hold (was 14), the acceptance stop stands in 19 of 24 (was 6) (docs/running.md)
  # Swing (active leg in flight) and idle leg
  swing_hip_kp: 12.0132             # tune.py
  swing_hip_kd: 0.736039
  swing_knee_kp: 4.0
  swing_knee_kd: 0.2
  swing_ankle_kp: 0.5
  swing_ankle_kd: 0.03
  swing_knee_hip_coupling: 2.11671   # swing knee stays folded by this x (hip behind its target, rad)
  touchdown_behind_max: 10       # m: swing-foot load with the ankle further behind the COM is a stub (retract), not a touchdown
  swing_unfold_time: 0.0791948           # s: swing knee folded until the predicted touchdown is this close (0: off)
  idle_knee_deg: 62.3912              # the idle leg is shortened
  idle_ankle_deg: -6
  idle_hip_max_deg: -50          # most forward the mirrored idle hip may go
  # Upper body (equation 6 and the cyclic patterns)
  arm_scale: 0.8                 # k
  arm_offset_deg: -6             # gamma_0
  elbow_deg: -80
  elbow_swing: 0.2
  shoulder_roll_deg: 7
  waist_pitch_deg: 3
  trunk_kp_scale: 1.0
  # Stop (a stop key, or the end of a path with stop_at_end): slow down, then hand over to stand
  stop_deceleration: 1         # m/s^2, the desired speed ramps down to 0 at this rate
  stop_approach_speed: 3.0     # m/s: a stop from faster than this + 0.2 first slows to it, paced (its steps were tuned from 3; 0: off)
  stop_approach_deceleration: 0.1  # m/s^2: that slow-down's rate as measured (4 -> 3 m/s in ~10 s): a path's end starts it this far ahead
  stop_speed_gain: 0.04205         # s: equation 2's k while stopping (each step brakes harder)
  stop_final_speed: 0.71063          # m/s: a slower touchdown is the last step (no push-off; the other foot comes down beside it)
  stop_handover_speed: 0.46978       # m/s: both feet loaded and the COM this slow -> the stand behaviour takes over
  stop_handover_time: 0.05        # s, servo commands blend from the runner's to the stand's
  stop_rise_time: 0.93937            # s: the stand behaviour raises the pelvis from the landing to standing height over this time
  stop_capture_gain: 0.84929         # the stop's walking steps put the heel this x the capture point offset v sqrt(h/g) ahead of the hip
  stop_body_pitch_deg: -8.16507        # the pelvis pitch target of the stop's walking steps (< 0: lean back against the braking)
  stop_hip_kp: 18.9493              # their stance hip (attitude servo)
  stop_hip_kd: 2.94637
  stop_swing_compensation: -0.0393   # 0-1: their stance hip takes this share of the swing hip's reaction on the pelvis
  stop_waist_pitch_deg: -1.09934        # their waist pitch (< 0: the upper trunk leans back)
  stop_swing_gain_scale: 0.74989     # x the swing gains of their idle leg (its hip's reaction pitches the trunk forward)
  stop_max_reach: 0.36891           # m, but no further (the friction must hold the braking leg)
  stop_reach_com_behind: 0.07458    # m: a stop step's idle foot comes down once the stance ankle is at most this far ahead of the COM
  step_lateral_capture: 0.97891      # x the sideways capture point offset vy sqrt(h/g) added to a walking step's placement
  step_leg_length: 0.86657          # m, hip to ankle at a walking step's touchdown (the start's first, the stop's)
  stop_knee_kp: 23.9192             # the knee in the stop's walking steps: stiff, it holds the body
  stop_knee_kd: 0.79042
  # The jump stop's values: by hand on stop_3 trials (docs/running.md "Round 8 ... the stop" and
  # "Round 9"), with the stand's take-over hold (stand.yaml take_over).
  jump_stop_speed: 1.3              # m/s: with jump_stop_arm_speed 0, a stopping runner's liftoff slower than this lands on both feet, the stand takes over there (0 and arm speed 0: off, the stop walks)
  jump_stop_capture: 0          # its heels land this x the capture offset v sqrt(h/g) ahead of the COM
  jump_stop_half_width: 0.15       # m: each heel this far to its side of the COM (plus the sideways capture offset)
  jump_stop_leg_length: 0.85      # m, hip to ankle at that landing
  jump_stop_swing_gain_scale: 1.0 # x the swing gains of both legs in that flight
  jump_stop_landing_time: 0.3       # s: after its landing the stand's knees give for this long, then it rises (0: no give)
  jump_stop_trailing_reach: 0     # m: the trailing leg is aimed this much further ahead (it lags its place at the landing)
  jump_stop_arm_speed: 1.5          # m/s: a stopping touchdown slower than this makes its stance the last (leaning back); its liftoff starts the jump stop (0: jump_stop_speed at the liftoff decides)
  jump_stop_stance_pitch_deg: -18   # that stance's pitch target (< 0: back)
  jump_stop_fold_knee_deg: 0      # in the jump stop's flight a leg still behind its place folds its knee at least this much
  jump_stop_actual_pitch: 1       # 0-1: their inverse kinematics in the pelvis's actual pitch (1) or body_pitch_deg (0)
  jump_stop_second_foot_time: 0   # s: the stand takes over once both feet are down, or this long after the first
  # Standing start (start.speed 0): the stand behaviour leans the body forward, then the left
  # leg pushes off and the right swings through; the desired speed ramps up from 0
  start_lean_time: 0.83805           # s: the set phase moves the stand behaviour's COM target forward over this time
  start_com_shift: 0.04575           # m: by this much
  start_com_lateral: 0.0433         # m: and this much towards the left (first stance) foot
  start_step_com_ahead: 0.07654     # m: COM this far ahead of the ankles starts the first step
  start_acceleration: 1.76938        # m/s^2: the desired speed's ramp up from 0 after the first step
  # A standing start to faster than start_stage_speed + 0.2 runs first at it, start_stage_hold s after
  # the ramp up reaches it, then changes up as a paced key at start_stage_rate (0: off; round 25 by
  # hand: ramped straight to 4 m/s the runner stalled at 2.8 m/s in the 4.0 set's gait, wound up the
  # speed integral and surged to 5.2 m/s; docs/running.md)
  start_stage_speed: 3.0
  start_stage_hold: 2.0
  start_stage_rate: 0.5
  start_thrust_deg: 13.2341            # the first push-off's ankle plantarflexion set point
  start_knee_kp: 26.6317            # the knee in the first (walking) stance: stiff
  start_knee_kd: 1.5
  start_push_com_ahead: 0.28051      # m: the first stance pushes once the COM is this far ahead of its ankle (behind it, the push brakes)
  # Set points (equation 7 trajectories) and contact detection
  set_point_bandwidth: 60        # rad/s, critically damped set-point follower
  gain_blend_time: 0.03          # s
  contact_force: 20              # N: flight -> loading
  liftoff_force: 10              # N: unloading -> flight
  unload_force: 150              # N: toe -> unloading
  loading_time: 0.01             # s

# Sets at some speeds (RunSchedule: base + these keys, interpolated linearly in the desired
# speed, held beyond the ends). 4.0: tools/tune_run/cmaes.py run f4 (4 m/s only, 20 s trials,
# speed weight 3, from run e4's best; log tools/tune_run/results/s2_cmaes_f4_*), generation 1.
# 5.0: cmaes.py run s4_run5_a (5 m/s only, 12 s trials, speed weight 3, population 8, sigma 0.5,
# started from the 4.0 set; log tools/tune_run/results/s4_run5_a_*), its best (generation 14).
by_speed:
  - speed: 1.5                 # jogging: the standing start's acceleration and the stop's last steps
    leg_length_touchdown: 0.8453
    stance_duration_initial: 0.12919
    liftoff_vz: 0.72798
    idle_knee_deg: 60.8352
    swing_unfold_time: 0.07811
    hip_stance_kp: 15.8717
    hip_stance_kd: 5.34907
    knee_stance_kp: 9.78126
    ankle_thrust_deg: 32.5723
    body_pitch_deg: 14.5825
    speed_gain: 0.04203
  - speed: 2.5                 # the base set, as tuned for 2.5-3 m/s
  - speed: 3.0                 # the base set
  - speed: 4.0
    thrust_scale_steady: 1.40      # round 22: measured
    speedup_placement_min: 0.04    # round 22: 4 -> 5 m/s held 4 of 4 nudges (-0.03: 0 of 3; 0.02: 1 of 3; 0.06: 4 of 4)
    thrust_energy_gain_deg: 30   # round 19 by hand: with thrust_vz_gain_deg 15, 3 -> 4 -> 3 m/s reaches 4 m/s at 4 of 4 nudges (0: 2 of 4; docs/running.md)
    thrust_vz_gain_deg: 15
    speed_integral_steady: -0.111  # round 19: measured, as the base set's
    speed_integral_gain: 0.1       # round 18 by hand (CMA-ES: 0.170924): with placement_stance_max the speed swung +-0.5 m/s with a ~4 s period on track_run's curve, 3 of 5 starts fell
    speed_integral_limit: 0.163929
    speed_integral_start: -0.164 # round 17: its steady share, at this set's limit
    speed_gain: 0.0435741
    placement_actual_attitude: 0.414921
    leg_length_touchdown: 0.852994
    ground_speed_match: 0.08     # round 13 by hand: 40 s runs at 3.97-4.02 m/s hold 6/6 (the CMA-ES's -0.085: 1/6; docs/running.md)
    stance_duration_initial: 0.108886
    toe_contact_fraction: 0.328871
    thrust_com_ahead: 0.0410287
    knee_stance_kp: 5.76152
    hip_stance_kp: 15.7366
    hip_stance_kd: 8.02631
    stance_momentum_gain: 0.99557
    swing_torque_compensation: -0.349391
    ankle_thrust_deg: 27.4261
    ankle_thrust_kp: 26.6619
    knee_thrust_deg: 22.8541
    knee_thrust_weight: 1.35868
    liftoff_vz: 0.790061
    touchdown_pitch_gain: 0      # round 14 by hand: the CMA-ES's -0.0082 integrated the pitch error the wrong way (12 -> 33 deg over 51 s, then a fall); 0.01-0.03 slow the run to 3.2-3.6 m/s (docs/running.md)
    body_pitch_deg: 8.93448
    swing_hip_kp: 9.81688
    swing_hip_kd: 1.21374
    swing_knee_hip_coupling: 1.56783
    swing_unfold_time: 0.112215
    idle_knee_deg: 67.9424
    path_lookahead: 2.32493      # on a path: run s3_path4_a (cmaes.py, 16 s from a stand onto a straight path at 4 m/s)
    heading_bandwidth: 3.99271
    roll_gain: 0.65544
    path_steer_by_velocity: 1    # round 13 by hand, on the suite's path scenarios (docs/running.md)
    path_steer_gain: 0           # round 25: the 4 m/s corners held their line without it (0.21-0.44 m at check's limit)
    # Near an arc of r <= 10 m (tight_curve_curvature): tools/tune_run/cmaes.py run s29_turn_t,
    # generation 14, on the issue's turn at 3.98-4.02 m/s, from run s29_turn_s's generation 6 with
    # curve_offset_min_gain 0.05 (docs/running.md, round 30): the virtual pivot tilted by the lean's
    # shortfall, the lean read ahead, the heading along the smoothed path, the yaw servo damping
    # towards the heading's rate, a floor under each heel's outward landing.
    tight_curve:
      heading_bandwidth: 6.28375
      roll_gain: 0.264909
      path_steer_gain: -0.0836848
      curve_placement_gain: 0.0439785
      curve_smoothing: 4.00007
      curve_preview: 0.16342
      curve_lean_preview: 1.47165
      curve_heading_smoothing: 0.858848
      curve_actual_roll: 1.07526
      curve_actual_yaw: -0.153599
      curve_yaw_gain_scale: 5.18045
      curve_integral_limit: 0.00460041
      curve_integral_hold: 2
      curve_vpp_weight: 0.685909
      vpp_height: 0.641643
      vpp_lean_gain: 1.13854
      yaw_rate_feedforward: 0.737661
      curve_offset_min_gain: 0.027309
    lateral_speed_gain: 0.1      # round 13: the standing start at 4 m/s within 0.26 m of its path
    lateral_step_mean: 1
  - speed: 5.0                 # tools/tune_run/cmaes.py run s4_run5_a (5 m/s, 12 s trials, from the 4.0 set), generation 14
    thrust_scale_steady: 2.0       # round 22: measured (thrust_scale_max)
    speedup_placement_min: 0.04    # as the 4.0 set's (a speed-up from 4-5 m/s)
    speed_integral_steady: 0.002   # round 19: measured, as the base set's
    speed_integral_gain: 0.157831
    speed_integral_limit: 0.151724
    speed_gain: 0.0617142
    placement_actual_attitude: 0.448214
    leg_length_touchdown: 0.852814
    ground_speed_match: -0.0575265
    stance_duration_initial: 0.0387945
    toe_contact_fraction: 0.300839
    thrust_com_ahead: 0.0244942
    knee_stance_kp: 8.34599
    hip_stance_kp: 26.6743
    hip_stance_kd: 8.44231
    stance_momentum_gain: 0.881348
    swing_torque_compensation: -0.349391
    ankle_thrust_deg: 28.3122
    ankle_thrust_kp: 18.9287
    knee_thrust_deg: 18.2197
    knee_thrust_weight: 1.11082
    liftoff_vz: 0.84475
    touchdown_pitch_gain: 0.024465
    body_pitch_deg: 8.30637
    swing_hip_kp: 10.1721
    swing_hip_kd: 2.04483
    swing_knee_hip_coupling: 2.79996
    swing_unfold_time: 0.103827
    idle_knee_deg: 70.4528
    path_lookahead: 2.32493      # on a path: the 4.0 set's
    heading_bandwidth: 3.99271
    roll_gain: 0.65544
    path_steer_by_velocity: 1    # round 13 (the lateral keys of the 4.0 set fail the 5 m/s run here)
    path_steer_gain: 0           # as the 4.0 set's
# The speed integral's share of the placement that steady running holds (m), by speed (m/s):
# the mean over 10-20 s of a 20 s running start, at the liftoffs (tools/tune_run/steady_share.py).
# A pinned change of speed holds the share at this (pinned_pacing_above).
steady_share: [[2.5, 0.028], [3, -0.008], [3.25, -0.072], [3.5, -0.109], [3.75, -0.124], [4, -0.106], [4.25, -0.116], [4.5, -0.133], [4.75, -0.079], [4.9, -0.028], [5, 0.002]]
