# Stereo pair with a small relative roll and vertical misalignment (for the roll calibration):
# `vsr-sim capture-calibration --scenario` takes its cameras from here for the shipped capture set.
name: misaligned-cameras
description: "A short approach to a rock face with the right camera rolled 0.3 deg and tilted 0.05 deg."
seed: 8
terrain:
  origin: [-5, -10]
  size: [20, 20]
  spacing: 0.25
  rolling: [{amplitude: 0.04, wavelength: 5}]
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: face
    shape: patch
    position: [8.0, 0.3]
    tilt_deg: 15
    size: [2.4, 1.6]
    relief: 0.04
    texture: {file: moon.png, contrast: 1.3}
    texel_m: 0.005
target: {feature: face, point: [0.0, 0.8]}
cameras: {right_roll_deg: 0.3, right_vertical_deg: 0.05, noise_sigma: 1.5}
lighting: {right_gain: 1.03, right_offset: -2}
route: {speed: 0.07, stop_distance: 2.0}
