# Input of assets/generator/make_human (see docs/models.md). Regenerate the committed models with
#   build/bin/make_human assets/generator/human_params.yaml assets/models
# Units: metres, kilograms, degrees, seconds. Model frame: Z up, X forward, Y left, origin on the
# ground midway between the ankles. Sided values are for the LEFT side; the right is its mirror.

reference_stature: 1.80   # m; shape tables below are in metres for a figure of this stature
reference_mass: 72.5      # kg; torque limits below are for this body mass and scale with mass

# PD gains are not typed in: for each DOF, I_eff = moment of inertia of all segments distal to
# the joint about the DOF axis through the joint (reference pose), kp = I_eff w^2,
# kd = 2 zeta sqrt(kp I_eff). w (rad/s) and zeta per joint group:
gains:
  trunk: {omega: 30, zeta: 1.0}
  legs:  {omega: 30, zeta: 1.0}
  arms:  {omega: 20, zeta: 1.0}
  neck:  {omega: 20, zeta: 1.0}

# DOFs in order (body-fixed rotations): 2 DOF perpendicular, 3 DOF with c = a x b.
# Ranges in degrees from the reference pose; signs are those of the LEFT side (the right side
# negates and swaps roll and yaw ranges). torque_limit in N m at reference_mass.
joints:
  waist:
    group: trunk
    dofs:
      - {axis: x, min: -35, max: 35, torque_limit: 300}
      - {axis: y, min: -30, max: 80, torque_limit: 300}   # positive = forward flexion
      - {axis: z, min: -45, max: 45, torque_limit: 300}
  neck:
    group: neck
    dofs:
      - {axis: x, min: -40, max: 40, torque_limit: 50}
      - {axis: y, min: -60, max: 70, torque_limit: 50}    # positive = chin down
      - {axis: z, min: -75, max: 75, torque_limit: 50}
  shoulder:
    group: arms
    dofs:
      - {axis: y, min: -180, max: 60, torque_limit: 100}  # negative = arm forward/up
      - {axis: x, min: -30, max: 170, torque_limit: 100}  # positive = abduction (left)
      - {axis: -z, min: -90, max: 90, torque_limit: 100}
  elbow:
    group: arms
    dofs:
      - {axis: y, min: -150, max: 0, torque_limit: 60}    # negative = flexion
  wrist:
    group: arms
    dofs:
      - {axis: y, min: -60, max: 60, torque_limit: 20}
      - {axis: x, min: -30, max: 30, torque_limit: 20}
  hip:
    group: legs
    dofs:
      - {axis: y, min: -120, max: 30, torque_limit: 250}  # negative = flexion
      - {axis: x, min: -30, max: 45, torque_limit: 250}   # positive = abduction (left)
      - {axis: -z, min: -45, max: 45, torque_limit: 250}
  knee:
    group: legs
    dofs:
      - {axis: y, min: 0, max: 150, torque_limit: 250}    # positive = flexion
  ankle:
    group: legs
    dofs:
      - {axis: y, min: -30, max: 50, torque_limit: 200}   # positive = plantarflexion
  toe:
    group: legs
    dofs:
      - {axis: y, min: -60, max: 40, torque_limit: 50}    # positive = toes down

# Cross-section tables, shared by the models (a model may override one under its own shapes:).
# Each segment is lofted along an axis: bottom to top for pelvis, torso, head; proximal to
# distal for limbs; heel to toe tip for the foot. u is forward (up for the foot), v is lateral.
# sections: [t, front(+u), back(-u), lateral(+v), medial(-v), centre u, centre v, exponent]
# radii in m for the reference stature; exponent 2 = ellipse, larger = boxier. The mass
# calibration then scales all radii of a segment by one factor to match de Leva's mass.
# caps: rounded-cap lengths (m) at t = 0 and t = 1. tessellation: [rings, points around].
# bumps: [t, angle from +u towards +v (deg), amplitude (m), sigma t, sigma angle (deg)].
shapes:
  pelvis:
    caps: [0.07, 0.03]
    tessellation: [48, 56]
    sections:
      - [0.00, 0.060, 0.070, 0.120, 0.120, -0.010, 0, 2.2]
      - [0.25, 0.085, 0.115, 0.160, 0.160, -0.010, 0, 2.4]
      - [0.50, 0.090, 0.105, 0.170, 0.170, 0.000, 0, 2.5]
      - [0.80, 0.090, 0.085, 0.155, 0.155, 0.000, 0, 2.5]
      - [1.00, 0.090, 0.080, 0.145, 0.145, 0.000, 0, 2.5]
  torso:
    caps: [0.03, 0.06]
    tessellation: [56, 64]
    sections:
      - [0.00, 0.095, 0.085, 0.140, 0.140, 0.000, 0, 2.4]
      - [0.15, 0.095, 0.080, 0.132, 0.132, 0.000, 0, 2.4]
      - [0.40, 0.110, 0.088, 0.140, 0.140, 0.000, 0, 2.4]
      - [0.60, 0.120, 0.100, 0.145, 0.145, 0.000, 0, 2.4]
      - [0.78, 0.100, 0.095, 0.165, 0.165, -0.005, 0, 2.7]
      - [0.88, 0.075, 0.080, 0.160, 0.160, -0.010, 0, 2.7]
      - [1.00, 0.050, 0.050, 0.080, 0.080, -0.015, 0, 2.0]
    bumps:
      - [0.62, 35, 0.012, 0.08, 25]    # chest (pectorals), left
      - [0.62, -35, 0.012, 0.08, 25]   # right
  head:
    caps: [0.02, 0.08]
    tessellation: [64, 56]
    sections:
      - [0.00, 0.055, 0.058, 0.058, 0.058, -0.010, 0, 2.0]
      - [0.22, 0.050, 0.052, 0.052, 0.052, 0.000, 0, 2.0]
      - [0.30, 0.070, 0.060, 0.060, 0.060, 0.020, 0, 2.0]
      - [0.42, 0.082, 0.080, 0.068, 0.068, 0.020, 0, 2.0]
      - [0.60, 0.090, 0.100, 0.077, 0.077, 0.005, 0, 2.0]
      - [0.80, 0.090, 0.100, 0.078, 0.078, 0.000, 0, 2.0]
      - [1.00, 0.070, 0.080, 0.062, 0.062, 0.000, 0, 2.0]
    bumps:
      - [0.55, 0, 0.018, 0.035, 12]    # nose
      - [0.33, 0, 0.010, 0.030, 25]    # chin
      - [0.56, 90, 0.010, 0.04, 12]    # ear, left
      - [0.56, -90, 0.010, 0.04, 12]   # ear, right
  upper_arm:
    caps: [0.05, 0.03]
    tessellation: [48, 48]
    sections:
      - [0.00, 0.045, 0.045, 0.050, 0.045, 0, 0, 2.0]
      - [0.20, 0.050, 0.048, 0.050, 0.045, 0, 0, 2.0]
      - [0.45, 0.046, 0.045, 0.042, 0.042, 0, 0, 2.0]
      - [0.85, 0.038, 0.040, 0.040, 0.040, 0, 0, 2.0]
      - [1.00, 0.035, 0.037, 0.037, 0.037, 0, 0, 2.0]
  forearm:
    caps: [0.03, 0.015]
    tessellation: [44, 48]
    sections:
      - [0.00, 0.038, 0.040, 0.040, 0.040, 0, 0, 2.0]
      - [0.25, 0.042, 0.042, 0.042, 0.040, 0, 0, 2.0]
      - [0.70, 0.031, 0.031, 0.027, 0.027, 0, 0, 2.0]
      - [1.00, 0.027, 0.027, 0.019, 0.019, 0, 0, 2.2]
  hand:                # palm faces medially (-v)
    caps: [0.01, 0.03]
    tessellation: [40, 48]
    sections:
      - [0.00, 0.028, 0.028, 0.018, 0.018, 0, 0, 2.2]
      - [0.25, 0.045, 0.045, 0.016, 0.017, 0, 0, 3.0]
      - [0.50, 0.046, 0.044, 0.014, 0.015, 0, 0, 3.0]
      - [0.80, 0.040, 0.038, 0.011, 0.011, 0, 0, 2.6]
      - [1.00, 0.035, 0.032, 0.008, 0.008, 0, 0, 2.4]
    bumps:
      - [0.25, 40, 0.010, 0.08, 30]    # thenar eminence (thumb side, front)
  thigh:
    caps: [0.05, 0.03]
    tessellation: [48, 48]
    sections:
      - [0.00, 0.085, 0.085, 0.095, 0.070, 0, 0.010, 2.0]
      - [0.15, 0.088, 0.088, 0.090, 0.072, 0, 0.008, 2.0]
      - [0.50, 0.076, 0.072, 0.070, 0.066, 0.004, 0, 2.0]
      - [0.85, 0.058, 0.055, 0.055, 0.055, 0.004, 0, 2.0]
      - [1.00, 0.055, 0.052, 0.053, 0.053, 0, 0, 2.0]
  shank:
    caps: [0.03, 0.02]
    tessellation: [48, 48]
    sections:
      - [0.00, 0.052, 0.048, 0.050, 0.050, 0, 0, 2.0]
      - [0.10, 0.048, 0.048, 0.046, 0.046, 0, 0, 2.0]
      - [0.30, 0.045, 0.065, 0.050, 0.052, 0, 0, 2.0]
      - [0.70, 0.036, 0.042, 0.035, 0.035, 0, 0, 2.0]
      - [1.00, 0.030, 0.032, 0.032, 0.032, 0, 0, 2.0]
    bumps:
      - [0.05, 0, 0.010, 0.04, 30]     # kneecap
  foot:                # u up, v lateral; the sole lies on z = 0 (front = top, back = below centre)
    caps: [0.045, 0.03]
    tessellation: [56, 48]
    sections:
      - [0.00, 0.030, 0.030, 0.030, 0.030, 0, 0.000, 2.2]
      - [0.12, 0.050, 0.035, 0.032, 0.032, 0, 0.000, 2.4]
      - [0.25, 0.060, 0.036, 0.035, 0.033, 0, 0.000, 2.6]
      - [0.45, 0.036, 0.030, 0.040, 0.038, 0, 0.000, 2.8]
      - [0.72, 0.016, 0.018, 0.045, 0.046, 0, -0.004, 3.0]
      - [0.85, 0.012, 0.013, 0.040, 0.044, 0, -0.006, 3.0]
      - [1.00, 0.008, 0.008, 0.028, 0.034, 0, -0.010, 2.6]

models:
  - name: man                # the runner
    stature: 1.80
    mass: 72.5
    two_part_feet: true      # foot + toes split at the ball
    # de Leva (1996) male mass fractions, %; trunk 43.46 split as lower trunk -> pelvis,
    # middle + upper trunk -> torso; foot covers foot + toes.
    mass_fractions: {pelvis: 11.17, torso: 32.29, head: 6.94, upper_arm: 2.71, forearm: 1.62,
                     hand: 0.61, thigh: 14.16, shank: 4.33, foot: 1.37}
    densities: {pelvis: 1010, torso: 920, head: 1110, upper_arm: 1070, forearm: 1130, hand: 1160,
                thigh: 1050, shank: 1090, foot: 1100, toes: 1100}   # kg/m^3, Dempster
    landmarks:               # fractions of stature (Drillis-Contini style); positions [x, y, z]
      waist: [-0.011, 0, 0.580]      # L4/L5, slightly behind the centre
      neck: [-0.010, 0, 0.830]       # C7 / base of the skull
      shoulder: [0, 0.100, 0.800]    # glenohumeral centre, left
      hip: [0, 0.050, 0.525]         # hip joint centre, left; feet at hip width
      knee_z: 0.285
      ankle_z: 0.039
      arm_abduction_deg: 11          # arms hang slightly away from the trunk and thighs
      upper_arm_length: 0.186
      forearm_length: 0.146
      hand_length: 0.108
      foot_length: 0.152
      heel_behind_ankle: 0.25        # fraction of foot length
      ball: 0.72                     # metatarsal heads, fraction of foot length from the heel
      heel_contact: 0.10            # contact sphere stations, fractions of foot length (heel sphere one radius inside the heel)
      ball_contact_back: 0.03
      toe_contact: 0.93
    extents:                 # pelvis/torso/head: [bottom z, top z] fractions of stature;
                             # limbs: [proximal, distal] overshoot past the joints, m (reference)
      pelvis: [0.470, 0.610]
      torso: [0.560, 0.842]
      head: [0.818, 1.0]
      upper_arm: [0.040, 0.020]
      forearm: [0.020, 0.010]
      hand: [0.010, 0.0]
      thigh: [0.040, 0.020]
      shank: [0.020, 0.005]
    contact_radii: {heel: 0.02, ball: 0.015, toe: 0.01, palm: 0.02, knee: 0.025, elbow: 0.025,
                    buttock: 0.05, back: 0.05, head: 0.07}   # m, reference stature

  - name: woman              # the gymnast
    stature: 1.58
    mass: 50.0
    two_part_feet: false
    mass_fractions: {pelvis: 12.47, torso: 30.10, head: 6.68, upper_arm: 2.55, forearm: 1.38,
                     hand: 0.56, thigh: 14.78, shank: 4.81, foot: 1.29}
    densities: {pelvis: 1010, torso: 920, head: 1110, upper_arm: 1070, forearm: 1130, hand: 1160,
                thigh: 1050, shank: 1090, foot: 1100}
    joints:                  # the gymnast's ankle has two DOF
      ankle:
        group: legs
        dofs:
          - {axis: y, min: -30, max: 50, torque_limit: 200}
          - {axis: x, min: -25, max: 25, torque_limit: 100}
    landmarks:
      waist: [-0.011, 0, 0.580]
      neck: [-0.010, 0, 0.830]
      shoulder: [0, 0.095, 0.800]
      hip: [0, 0.053, 0.525]
      knee_z: 0.285
      ankle_z: 0.039
      arm_abduction_deg: 12
      upper_arm_length: 0.186
      forearm_length: 0.146
      hand_length: 0.108
      foot_length: 0.150
      heel_behind_ankle: 0.25
      ball: 0.72
      heel_contact: 0.10
      ball_contact_back: 0.03
      toe_contact: 0.93
    extents:
      pelvis: [0.470, 0.610]
      torso: [0.560, 0.842]
      head: [0.818, 1.0]
      upper_arm: [0.040, 0.020]
      forearm: [0.020, 0.010]
      hand: [0.010, 0.0]
      thigh: [0.040, 0.020]
      shank: [0.020, 0.005]
    contact_radii: {heel: 0.02, ball: 0.015, toe: 0.01, palm: 0.02, knee: 0.025, elbow: 0.025,
                    buttock: 0.05, back: 0.05, head: 0.07}
