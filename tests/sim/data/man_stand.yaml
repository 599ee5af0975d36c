# tests/sim/stand_controller_test.cpp: the man (two-part feet, one-DOF ankles) stands 5 s
# (120 frames at 24 fps), no choreography and no push.

shot: man_stand
frames: [1, 120]
fps: 24

actors:
  - name: man
    model: man
    behaviour: stand
    allow_fall: false

sim:
  sample_rate: 240
  accuracy: 1.0e-3
