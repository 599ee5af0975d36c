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
