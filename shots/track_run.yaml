# The man starts from a stand in lane 1 of a 400 m track, accelerates to 4 m/s along the last
# 22 m of the home straight and runs into the first curve (radius 37.1 m, turning left),
# followed by a tracking camera. Schema: shots/README.md; the runner and its limits:
# docs/running.md; the track: docs/props.md.
#
# Issue 4 asks for more than this shot does yet, and it says so rather than pretend:
# - it does not stop: the stop into a stand holds only in the acceptance shot (3 m/s on a
#   straight) and its neighbouring constants fall (docs/running.md, "Round 9"), so the path has
#   stop_at_end: false and the shot ends running;
# - it ends 10 s in, about 7 m into the curve (the same run holds to at least 16 s, a quarter
#   of the way round; 10 s keeps the default render short);
# - it wanders up to ~0.2 m across the lane line.
# World frame: Z up, ground z = 0, metres, seconds; angles in degrees.

shot: track_run
frames: [1, 240]             # 10 s at 24 fps
fps: 24

environment:
  ground:                    # a polyurethane track is harder than the default ground
    stiffness: 1.0e6         # Pa (the runner's constants were tuned on this ground)
    dissipation: 1.0         # s/m
    static_friction: 0.9
    dynamic_friction: 0.8
    viscous_friction: 0.0
  props:                     # docs/props.md: origin on the kerb at the start of the home straight
    - {name: track, asset: assets/props/track/track.obj, position: [0, 0, 0], heading: 0, scale: 1}

actors:
  - name: man
    model: man               # assets/models/man/model.yaml
    configuration: runner    # assets/models/configurations.yaml (Figure 2)
    behaviour: run
    start:
      position: [62, -0.6]   # m: 0.6 m out from the kerb, 22.4 m before the curve
      speed: 0               # from a standing pose: leans, steps off, accelerates (run.yaml start_*)
    allow_fall: false
    path:                    # lane 1: along the straight, then the curve about (84.39, 36.5)
      points: [[62, -0.6], [121.49, -0.6], [121.49, 60]]
      corner_radius: 37.1    # m: the kerb's 36.5 m + 0.6 m
      stop_at_end: false
    choreography:
      - {time: 0.0, speed: 4.0, ramp: 0}

sim:
  sample_rate: 240           # Hz
  accuracy: 1.0e-3

camera:                      # follows the runner's centre of mass from his right and behind
  type: tracking
  actor: man
  offset: [-2.5, -6.0, 1.0]  # m, world frame, from the centre of mass
  smoothing: 0.5             # s
  fov: 35                    # deg, vertical
  aperture: 0
  focus_distance: 0

lights:
  - type: sun
    direction: [-0.4, 0.5, -1]
    color: [1.0, 0.95, 0.9]
    intensity: 3
    angle: 0.5
  - type: sky
    color: [0.6, 0.7, 1.0]
    intensity: 0.5

render:
  resolution: [1280, 720]
  samples: 16
  max_bounces: 1
  shutter: 0.5
