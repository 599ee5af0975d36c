# Materials of the athletes' segments: skin where the body is bare, a leotard on the trunk.
# Colours are linear RGB albedo (0-1); specular is the glossy layer's normal-incidence
# reflectance; roughness 0.02-1 (GGX alpha = roughness^2). Schema: docs/render.md.
# Object names are ACTOR/SEGMENT (segments of assets/models/MODEL/model.yaml); rules are tried
# in file-name order, then list order, and the first match wins.
materials:
  skin: {albedo: [0.62, 0.42, 0.33], specular: 0.03, roughness: 0.55}
  leotard: {albedo: [0.05, 0.12, 0.45], specular: 0.06, roughness: 0.35}
  shorts: {albedo: [0.08, 0.08, 0.09], specular: 0.04, roughness: 0.6}
  shoe: {albedo: [0.85, 0.85, 0.82], specular: 0.04, roughness: 0.5}
assign:
  - {objects: "*/torso", material: leotard}
  - {objects: "*/pelvis", material: shorts}
  - {objects: "*/foot_?", material: shoe}
  - {objects: "*/toes_?", material: shoe}
  - {objects: "*/*", material: skin}
