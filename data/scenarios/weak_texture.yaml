# Slow drift off a weak texture (one of the paper's failure modes): the target is a smooth,
# almost uniform boulder on fine sand.
name: weak-texture
description: "A smooth pale boulder with faint texture 10 m away on fine sand."
paper: "slow drift off weak texture"
seed: 6
terrain:
  origin: [-5, -10]
  size: [22, 20]
  spacing: 0.25
  rolling: [{amplitude: 0.05, wavelength: 6}]
ground: {texture: {procedural: fbm, size: 512, scale: 16, octaves: 4, seed: 61, contrast: 0.5}, texel_m: 0.003}
features:
  - name: smooth-boulder
    shape: dome
    position: [10.6, 0.4]
    size: [1.3, 1.5, 0.8]
    relief: 0.03
    relief_scale: 0.6
    texture: {procedural: fbm, size: 256, scale: 128, octaves: 3, seed: 62, mean: 175, contrast: 0.18}
    texel_m: 0.004
target: {feature: smooth-boulder, point: [0.0, 0.45]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
route: {speed: 0.07, stop_distance: 2.3}
