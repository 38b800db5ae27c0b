# The paper's failure mode: a wheel over a rock rolls the chassis by ~2 degrees and breaks the
# correlation. One rock lies on the path of the left wheels.
name: roll-jolt
description: "A 5.6 cm rock under the left wheels 3 m out rolls the mast by up to 2 deg (front, middle, rear wheel in turn) on the way to an outcrop."
paper: "2 deg of roll from one wheel on a rock broke correlation"
seed: 4
terrain:
  origin: [-5, -10]
  size: [22, 20]
  spacing: 0.2
  rocks: [{x: 3.0, y: 0.49, height: 0.056, radius: 0.18}]
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: outcrop
    shape: box
    position: [9.6, 0.3]
    yaw_deg: 185
    tilt_deg: 8
    size: [1.2, 2.2, 1.0]
    relief: 0.05
    texture: {procedural: cells, size: 256, scale: 40, seed: 11, contrast: 1.2}
    texel_m: 0.004
target: {feature: outcrop, point: [0.0, 0.55]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
route: {speed: 0.07, stop_distance: 2.0}
