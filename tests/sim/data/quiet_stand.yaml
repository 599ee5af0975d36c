# tests/sim/stand_controller_test.cpp: 10 s (240 frames at 24 fps) of quiet standing, no
# choreography and no push: balance must hold on its own.

shot: quiet_stand
frames: [1, 240]
fps: 24

actors:
  - name: woman
    model: woman
    behaviour: stand
    allow_fall: false

sim:
  sample_rate: 240
  accuracy: 1.0e-3
