# tests/sim/simulation_test.cpp: the woman stands 3 s (72 frames at 24 fps) and is pushed
# from behind, 60 N at the torso for 0.2 s from t = 1.0 s. The test edits the force (a fall),
# allow_fall, the choreography and the camera on the loaded Shot.

shot: push_stand
frames: [1, 72]
fps: 24

environment:
  ground:
    stiffness: 1.0e6
    dissipation: 1.0
    static_friction: 0.9
    dynamic_friction: 0.8
    viscous_friction: 0.0
  props: []

actors:
  - name: woman
    model: woman
    behaviour: stand
    start:
      position: [0, 0]
      heading: 0
    allow_fall: false
    choreography:
      - {time: 0.0, pose: neutral, ramp: 0}

disturbances:
  - actor: woman
    body: torso
    start: 1.0
    duration: 0.2
    force: [60, 0, 0]

sim:
  sample_rate: 240
  accuracy: 1.0e-3

camera:
  type: look_at
  position: [4.0, 2.5, 1.3]
  target: [0, 0, 1.0]
  fov: 35
