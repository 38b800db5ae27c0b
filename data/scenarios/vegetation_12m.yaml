# The paper's second run: 12.3 m at 7 cm/s to low vegetation.
name: vegetation-12m
description: "Drive 12.3 m at 7 cm/s over rolling ground to a low bush; a second bush stands off to the side."
paper: "12.3 m at 7 cm/s to vegetation"
seed: 2
terrain:
  origin: [-6, -14]
  size: [34, 28]
  spacing: 0.25
  rolling: [{amplitude: 0.12, wavelength: 7}]
  random_rocks: {density: 0.04, height: [0.02, 0.05], radius: [0.08, 0.2],
                 keep_clear: [{x: 7, y: 0, radius: 8}]}
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: bush
    shape: dome
    position: [14.6, 0.4]
    size: [1.0, 1.3, 0.55]
    relief: 0.08
    relief_scale: 0.25
    texture: {file: grass.png, contrast: 1.3}
    texel_m: 0.003
  - name: bush-2
    shape: dome
    position: [11.5, -4.0]
    size: [0.8, 1.0, 0.45]
    relief: 0.07
    relief_scale: 0.25
    texture: {file: grass.png, contrast: 1.3, seed: 5}
    texel_m: 0.003
    distractor: true
target: {feature: bush, point: [0.0, 0.3]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
route: {speed: 0.07, stop_distance: 1.9}
