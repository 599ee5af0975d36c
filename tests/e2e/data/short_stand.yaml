# A short cut of shots/stand.yaml for tests/e2e/makefile_shots_test.cpp: 6 frames = 0.25 s, no
# push, so the four simulations the test runs stay cheap. The test edits the camera block (must
# not re-simulate) and the choreography (must).

shot: short_stand
frames: [1, 6]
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

sim:
  sample_rate: 240
  accuracy: 1.0e-3

camera:
  type: look_at
  position: [4.0, 2.5, 1.3]
  target: [0, 0, 1.0]
  fov: 35

render:
  resolution: [320, 180]
  samples: 4
