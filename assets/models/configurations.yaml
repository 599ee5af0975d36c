# Controlled-DOF configurations of the paper's Figure 2, for any model in assets/models/.
# A shot picks one per actor (`configuration:`); without one, an actor uses its whole model:
# the man is the runner (17 segments, 30 DOF: two-part feet, a 1-DOF ankle and a 1-DOF joint at
# the ball of the foot), the woman the gymnast (15 segments, 30 DOF: 2-DOF ankles).
#
#   keep:  joint -> the DOF it keeps; the others are locked at 0 (a 3-DOF hip keeping only its
#          pitch becomes a pin). A joint that keeps none is welded.
#   weld:  segments welded rigidly to their parent: they stop being separate segments
#          (the toes of a two-part foot, for a one-piece foot).
configurations:
  runner:
    requires: [toes_l, toes_r]
  gymnast:
    weld: [toes_l, toes_r]
  bicyclist:               # 15 segments, 22 DOF: one DOF at the neck, the hips and the ankles
    weld: [toes_l, toes_r]
    keep:
      neck: [neck_pitch]
      hip_l: [hip_l_pitch]
      hip_r: [hip_r_pitch]
      ankle_l: [ankle_l_pitch]
      ankle_r: [ankle_r_pitch]
