# The paper's long run: 45.3 m continuous, including a 20 degree slope, to a truck bumper;
# stopped less than 2 m from the target.
name: bumper-45m
description: "Down a 20 deg slope and across a flat to a truck's rear bumper 47.3 m away (45.3 m driven)."
paper: "45.3 m continuous including a 20 deg slope, stopped < 2 m from a truck bumper"
seed: 3
terrain:
  origin: [-6, -14]
  size: [62, 28]
  spacing: 0.25
  rolling: [{amplitude: 0.06, wavelength: 6}]
  ramps: [{angle_deg: -20, direction_deg: 0, start: 10, length: 10, blend: 1.5}]
  random_rocks: {density: 0.03, height: [0.02, 0.05], radius: [0.08, 0.2],
                 keep_clear: [{x: 24, y: 0, radius: 25}]}
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: bumper
    shape: box
    position: [47.4, 0.0]
    z: 0.45
    yaw_deg: 180
    size: [0.2, 1.9, 0.26]
    texture: {procedural: stripes, size: 256, scale: 24, seed: 4}
    texel_m: 0.0025
    albedo: 1.2
  - name: truck-body
    shape: box
    position: [49.8, 0.0]
    z: 0.62
    yaw_deg: 180
    size: [4.5, 2.0, 1.7]
    texture: {procedural: fbm, size: 256, scale: 64, seed: 9, mean: 150, contrast: 0.6}
    texel_m: 0.01
  - name: wheel-rl
    shape: box
    position: [48.6, 0.8]
    yaw_deg: 180
    size: [0.8, 0.3, 0.75]
    texture: {procedural: fbm, size: 64, scale: 16, mean: 45, contrast: 0.5}
    texel_m: 0.01
  - name: wheel-rr
    shape: box
    position: [48.6, -0.8]
    yaw_deg: 180
    size: [0.8, 0.3, 0.75]
    texture: {procedural: fbm, size: 64, scale: 16, mean: 45, contrast: 0.5}
    texel_m: 0.01
target: {feature: bumper, point: [0.2, 0.13]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
route: {speed: 0.08, stop_distance: 2.0}
