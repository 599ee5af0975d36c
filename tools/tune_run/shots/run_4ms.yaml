# The man runs straight along +X at 4 m/s on flat ground, starting already running
# (start.speed: the paper's simulations also start from estimated initial conditions).
# Schema: shots/README.md; the controller: docs/running.md.
shot: run_4ms
frames: [1, 240]             # 10 s at 24 fps
fps: 24

actors:
  - name: man
    model: man
    behaviour: run
    start:
      position: [0, 0]
      heading: 0
      speed: 4.0             # m/s along the heading at t = 0
    allow_fall: false
    choreography:
      - {time: 0.0, speed: 4.0, heading: 0, ramp: 0}

sim:
  sample_rate: 240
  accuracy: 1.0e-3

camera:
  type: tracking
  actor: man
  offset: [0, -6, 0.5]
  smoothing: 0.5
  fov: 35
