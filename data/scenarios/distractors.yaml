# False positives (a paper failure mode): the target rock stands among look-alikes, two with
# exactly its texture and two with the same kind of texture (same statistics, other seed).
name: distractors
description: "A rock among four look-alikes (two identical, two of the same texture type) 1.5-3 m apart."
paper: "false positives"
seed: 7
terrain:
  origin: [-5, -12]
  size: [24, 24]
  spacing: 0.25
  rolling: [{amplitude: 0.06, wavelength: 6}]
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: rock
    shape: dome
    position: [11.0, 0.0]
    size: [0.9, 1.0, 0.6]
    relief: 0.04
    texture: {procedural: cells, size: 256, scale: 32, seed: 71, contrast: 1.2}
    texel_m: 0.003
  - name: twin-left
    shape: dome
    position: [11.2, 1.8]
    size: [0.9, 1.0, 0.6]
    relief: 0.04
    texture: {procedural: cells, size: 256, scale: 32, seed: 71, contrast: 1.2}
    texel_m: 0.003
    distractor: true
  - name: twin-right
    shape: dome
    position: [10.7, -2.2]
    size: [0.9, 1.0, 0.6]
    relief: 0.04
    texture: {procedural: cells, size: 256, scale: 32, seed: 71, contrast: 1.2}
    texel_m: 0.003
    distractor: true
  - name: cousin-near
    shape: dome
    position: [8.0, 1.2]
    size: [0.8, 0.9, 0.5]
    relief: 0.04
    texture: {procedural: cells, size: 256, scale: 32, seed: 72, contrast: 1.2}
    texel_m: 0.003
    distractor: true
  - name: cousin-far
    shape: dome
    position: [14.0, -0.6]
    size: [1.0, 1.1, 0.7]
    relief: 0.04
    texture: {procedural: cells, size: 256, scale: 32, seed: 73, contrast: 1.2}
    texel_m: 0.003
    distractor: true
target: {feature: rock, point: [0.0, 0.3]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
lighting: {right_gain: 1.04}
route: {speed: 0.07, stop_distance: 2.2}
