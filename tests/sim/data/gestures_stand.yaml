# The stand behaviour's other gestures (the stand shot has the arms raised and the bow): bend
# forward, arms thrown back; then pushes of 40 N for 0.2 s at the torso from the front (she is
# pushed backwards) and from her right, each followed by at least 2.5 s in which a slow fall
# would show. After the push from the front she keeps rocking heel-to-toe at about 0.1 m/s
# (the heel bound of the ankle torque saturates each cycle): bounded, not yet damped.
# Measured limits without stepping (this controller, the woman): 80 N from behind (100 N falls),
# 40 N from the front (50 N falls: the heels give the ankles less to work with than the toes),
# 40 N from the side (50 N tips her over the outer edge of one foot).
shot: gestures_stand
frames: [1, 360]
fps: 24
actors:
  - name: woman
    model: woman
    behaviour: stand
    choreography:
      - {time: 1.0, pose: bend_forward, ramp: 1.0}
      - {time: 3.0, pose: neutral, ramp: 1.0}
      - {time: 4.5, pose: arms_back, ramp: 0.8}
      - {time: 6.0, pose: neutral, ramp: 1.0}
disturbances:
  - {actor: woman, body: torso, start: 8.5, duration: 0.2, force: [-40, 0, 0]}
  - {actor: woman, body: torso, start: 12.0, duration: 0.2, force: [0, -40, 0]}
