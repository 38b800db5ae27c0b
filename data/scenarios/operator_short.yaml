# A short approach for the operator console's browser test (tests/operator) and the
# screenshots (scripts/make-operator-screenshots.sh): the ledge of ledge_8m, 6 m ahead instead of
# 10.5 m; the rover stops 2 m short (about 4 m driven).
name: operator-short
description: "Approach a rock ledge 6 m ahead over gently rolling gravel; stop 2 m short (about 4 m driven)."
seed: 1
terrain:
  origin: [-6, -12]
  size: [22, 24]
  spacing: 0.25
  rolling: [{amplitude: 0.08, wavelength: 5}]
  random_rocks: {density: 0.05, height: [0.02, 0.06], radius: [0.08, 0.2],
                 keep_clear: [{x: 3, y: 0, radius: 3.5}]}
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: ledge
    shape: box
    position: [6.7, 0.2]
    yaw_deg: 180
    size: [1.4, 3.2, 0.8]
    relief: 0.04
    texture: {file: gravel.png, contrast: 1.2, seed: 3}
    texel_m: 0.003
  - name: boulder
    shape: dome
    position: [5.5, -2.6]
    size: [1.0, 1.2, 0.6]
    relief: 0.05
    texture: {procedural: cells, scale: 48, seed: 3}
    texel_m: 0.003
target: {feature: ledge, point: [0.3, 0.45]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
route: {speed: 0.06, stop_distance: 2.0, max_time_s: 400}
