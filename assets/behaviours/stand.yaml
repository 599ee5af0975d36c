# Named upper-body poses the stand behaviour can blend to (shot key `pose:`).
# Angles in degrees, by DOF name of the model description (assets/models/*/model.yaml).
# A DOF not listed keeps its neutral value (0). Sign conventions: docs/models.md
# (pitch about +Y: positive bends the segment forward for the trunk and head, backward for
# a limb hanging down; so arm raised forward is negative shoulder pitch, elbow flexion is
# negative elbow pitch, knee flexion is positive knee pitch).
poses:
  neutral:
    elbow_l_pitch: -10
    elbow_r_pitch: -10
  arms_raised:
    shoulder_l_pitch: -165
    shoulder_r_pitch: -165
    elbow_l_pitch: -5
    elbow_r_pitch: -5
  bend_forward:
    waist_pitch: 30
    neck_pitch: 15
    elbow_l_pitch: -10
    elbow_r_pitch: -10
  bow:
    waist_pitch: 40
    neck_pitch: 25
    shoulder_l_pitch: -10
    shoulder_r_pitch: -10
    elbow_l_pitch: -15
    elbow_r_pitch: -15
  arms_back:
    shoulder_l_pitch: 45
    shoulder_r_pitch: 45
    shoulder_l_roll: 25
    shoulder_r_roll: -25
    neck_pitch: -15
    elbow_l_pitch: -5
    elbow_r_pitch: -5

# Balance constants of sim/src/stand/stand_controller.cpp. Tuned by hand on shots/stand.yaml
# and the push tests (tests/sim/stand_controller_test.cpp): raise each gain until the COM
# settles within 0.5 s after a 60 N, 0.2 s push, back off where the ankles hit their torque limit.
balance:
  knee_bend_deg: 5              # knee flexion while standing
  ankle_com_gain: 1.0           # rad/m: ankle set point per m of COM error (ankle strategy)
  ankle_com_velocity_gain: 0.3  # rad/(m/s)
  ankle_com_integral_gain: 0.5  # rad/(m s): removes the steady error a bow would leave
  com_target_forward: -0.02     # m: COM target ahead of the support polygon's centroid
  hip_strategy_gain: 2.0        # rad/m: pelvis pitch per m of capture-point excess
  hip_strategy_deadband: 0.03   # m
  hip_strategy_max_pitch_deg: 20
  recover_speed: 0.08           # m/s: COM speed that starts the recover state
  recover_hold: 0.4             # s: calm time before leaving recover
  cop_margin: 0.8               # ankle torque kept to what moves the COP this far to heel/toe
  feed_forward_lead: 0.3        # s: that lean starts this long before the pose
  stance_gains_per_kg:          # stance-leg servo gains, N m/rad and N m s/rad per kg of body mass
    hip:   {kp: 20.0, kd: 1.5}
    knee:  {kp: 20.0, kd: 1.5}
    ankle: {kp: 16.0, kd: 1.2}
    toe:   {kp: 4.0,  kd: 0.2}

# After a take-over (the runner's stop hands the body over wherever its feet landed) both legs
# hold one desired pelvis pose by inverse kinematics to the feet, and the pelvis's place over
# the feet holds the COM on its target: set point = target + (pelvis − COM) − com_velocity_gain·v
# − com_integral_gain·∫e (heading frame; e = COM − target, v the COM's velocity, pelvis − COM
# filtered over offset_time). Each leg's weight share is fed forward as joint torques
# (load_compensation). Chosen by hand on the runner's stop_3 trial (tools/tune_run/try.py with
# stand.KEY=VALUE overrides), every variant measured in docs/running.md "Round 9".
take_over:
  offset_time: 1.0        # s
  com_velocity_gain: 1.5  # s, forward
  com_lateral_velocity_gain: 3  # s, sideways
  com_integral_gain: 0.5  # 1/s
  integral_limit: 0.025   # m: bound of com_integral_gain·∫e
  # The ankles brake (the ankle strategy added to the hold's foot-flat set points, within the COP
  # bound): chosen on tools/tune_run/suite.py --only stop_3,stop_path_3 over three sets of eight
  # nudges (docs/running.md "Round 23"): 0 / 0 held 11 of 48, 1 / 0.3 4 of 16, 2 / 1 17 of 32,
  # 3 / 2 26 of 48 (stop_3 20 of 24).
  hold_ankle_com_gain: 3           # rad/m of COM error, forward
  hold_ankle_com_velocity_gain: 2  # rad/(m/s) of COM velocity, forward
  target_time: 0        # s: the COM target moves from where the COM arrived to between the feet
  stiffness_scale: 3    # x stance_gains_per_kg for the legs in the hold (not the toes)
  load_compensation: 1  # x each leg's weight share, fed forward as joint torques
  ankle_cop_margin: 0.8  # as balance.cop_margin, for the hold's ankles
