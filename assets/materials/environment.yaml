# Materials of the set: the floor ("ground") and props ("prop:NAME" in the shot's
# environment.props). Schema: docs/render.md.
materials:
  gym_floor: {albedo: [0.55, 0.40, 0.25], specular: 0.05, roughness: 0.3}
  prop_wood: {albedo: [0.45, 0.30, 0.18], specular: 0.04, roughness: 0.5}
assign:
  - {objects: "ground", material: gym_floor}
  - {objects: "prop:*", material: prop_wood}
