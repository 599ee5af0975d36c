# The man starts from a stand in lane 1 of a 400 m track, accelerates to 4 m/s along the last
# 22 m of the home straight, runs the whole first curve (radius 37.1 m, 180 degrees, turning
# left), slows down the back straight and stops at x 25 into a stand, followed by a tracking
# camera. Schema: shots/README.md;
# the runner and its limits: docs/running.md ("Round 13", "Round 14"); the track: docs/props.md.
#
# How robust it is, measured (docs/running.md, "Round 25"; `tools/tune_run/track.py --stop-at 25
# --seconds 64 --speeds ...`):
# - the start: from the stand the runner runs up to 3 m/s, holds it 2 s, then speeds up to 4 m/s
#   as a paced change (run.yaml start_stage_*);
# - the stop: from 4 m/s the runner first slows to 3 m/s (run.yaml stop_approach_speed), starting
#   41 m before the path's end, and brakes into the stand from there. This trial stands from
#   59.0 s to the end, 6 m past the last point (the jump stop's landing carries it on);
# - the same shot asked for 3.95-4.04 m/s (ten speeds, 0.01 apart): 8 run to the stop (3.98 falls
#   on the curve at 24.3 s, 4.02 in the slow-down at 52.2 s); of those 4 stand (3.95, 3.96, 3.97,
#   4.00) and 4 fall 1.7-2.0 s after the stand takes over. The stop is the runner's weakest part;
# - this trial stays within 0.42 m of the lane line after the first 3 s;
# - 1 536 frames: the default render takes about an hour on two cores (BENCHMARKS.md, ~2.6 s a
#   frame); `make -f Makefile.shots track_run-preview` or `athletics render --frames` for less.
# World frame: Z up, ground z = 0, metres, seconds; angles in degrees.

shot: track_run
frames: [1, 1536]            # 64 s at 24 fps: the stand from 59.0 s, and 5 s of it (the start runs at 3 m/s first: run.yaml start_stage_*)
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
    path:                    # lane 1: the straight, the curve about (84.39, 36.5), the back straight
      points: [[62, -0.6], [121.49, -0.6], [121.49, 73.6], [25, 73.6]]
      corner_radius: 37.1    # m: the kerb's 36.5 m + 0.6 m (both corners: one half circle)
      stop_at_end: true      # 59.4 m down the back straight
    choreography:
      - {time: 0.0, speed: 4.0, ramp: 0}

sim:
  sample_rate: 240           # Hz
  accuracy: 1.0e-3

camera:                      # follows his centre of mass: from his right and behind on the home straight (the offset is in the world frame: ahead and to his left on the back straight)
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
