# The woman stands, raises her arms, lowers them, takes a bow and straightens up again; then
# a scripted push from behind tests her balance. Schema: shots/README.md.
# World frame: Z up, ground z = 0, metres, seconds; angles in degrees.

shot: stand                  # names the outputs: cache/stand/, renders/stand/
frames: [1, 240]             # first and last frame, inclusive: 240 frames = 10 s at 24 fps
fps: 24

environment:
  ground:                    # compliant contact (Hunt–Crossley): the defaults, spelt out
    stiffness: 1.0e6         # Pa: the ground's plane-strain modulus (Hertz contact)
    dissipation: 1.0         # s/m
    static_friction: 0.9
    dynamic_friction: 0.8    # ≤ static_friction
    viscous_friction: 0.0    # s/m
  # No prop assets exist yet; a prop would read:
  #   - {name: crate, asset: assets/props/crate/crate.obj, position: [2, 1, 0], heading: 30, scale: 1}
  props: []

actors:
  - name: woman
    model: woman             # assets/models/woman/model.yaml
    behaviour: stand
    start:
      position: [0, 0]       # m, pelvis over this ground point
      heading: 0             # deg about +Z; 0 faces +X
    allow_fall: false        # a fall is an error (the push below must not topple her)
    choreography:            # at `time` the pose starts to blend, over `ramp` seconds
      - {time: 0.0, pose: neutral, ramp: 0}
      - {time: 1.0, pose: arms_raised, ramp: 1.2}
      - {time: 3.2, pose: neutral, ramp: 1.0}
      - {time: 4.6, pose: bow, ramp: 1.2}     # a bow: waist and neck forward
      - {time: 6.6, pose: neutral, ramp: 1.2} # and straighten up again

disturbances:
  - actor: woman
    body: torso              # a segment of her model
    start: 8.5               # s, well after she has straightened up
    duration: 0.2            # s
    force: [60, 0, 0]        # N, world frame: from behind, she faces +X

sim:
  sample_rate: 240           # Hz, cache samples (10 per frame at 24 fps)
  accuracy: 1.0e-3

camera:                      # a fixed camera front-left of her, looking at her chest
  type: look_at              # or tracking {actor, offset, smoothing}, dolly {path, target}
  position: [4.0, 2.5, 1.3]  # m
  target: [0, 0, 1.0]        # m
  fov: 35                    # deg, vertical
  aperture: 0                # m, pinhole
  focus_distance: 0          # m, 0 = at the target

lights:
  - type: sun
    direction: [-0.6, -0.3, -1]  # the direction the light travels
    color: [1.0, 0.95, 0.9]
    intensity: 3
    angle: 0.5               # deg, angular diameter (soft shadow edge)
  - type: sky
    color: [0.6, 0.7, 1.0]
    intensity: 0.5

render:
  resolution: [1280, 720]    # px
  samples: 16                # per pixel
  max_bounces: 1
  shutter: 0.5               # fraction of a frame: motion blur
