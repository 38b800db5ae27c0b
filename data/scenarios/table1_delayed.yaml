# The paper's Table 1 run (Wettergreen, Thomas, Bualat 1997): a long traverse operated with a
# 6-minute communication delay each way; the paper's rover lost the target after about 40 m.
# The world is long_traverse's (60 m over rolling rocky ground to an outcrop, boulders on the way,
# light fading 1.5 %/min); the delay is the operator's link, not the world's:
#
#   vsr-operator --launch data/scenarios/table1_delayed.yaml --delay 360 \
#                --script sequence --out table1-out          # scripts/make-table1.sh
#
# reports the Table 1 columns (time, X, Y, heading, distance) in table1-out/table.csv.
name: table1-delayed
description: "Table 1: 60 m to an outcrop with a 6-minute delay each way (one uploaded sequence)."
paper: "time-delayed run (6 min delay) lost the target after ~40 m"
seed: 5
terrain:
  origin: [-6, -16]
  size: [80, 32]
  spacing: 0.25
  rolling: [{amplitude: 0.25, wavelength: 12}, {amplitude: 0.05, wavelength: 2.5}]
  random_rocks: {density: 0.06, height: [0.02, 0.07], radius: [0.08, 0.25],
                 keep_clear: [{x: 0, y: 0, radius: 2}]}
ground: {texture: {file: gravel.png}, texel_m: 0.005}
features:
  - name: outcrop
    shape: box
    position: [63.0, 0.5]
    yaw_deg: 180
    size: [2.5, 4.0, 1.8]
    relief: 0.08
    relief_scale: 0.5
    texture: {procedural: cells, size: 512, scale: 48, seed: 21, contrast: 1.1}
    texel_m: 0.006
  - name: boulder-a
    shape: dome
    position: [22.0, -4.0]
    size: [1.4, 1.6, 0.9]
    relief: 0.08
    texture: {file: moon.png}
    texel_m: 0.003
  - name: boulder-b
    shape: dome
    position: [41.0, 5.0]
    size: [1.2, 1.0, 0.7]
    relief: 0.06
    texture: {procedural: cells, size: 256, scale: 32, seed: 22}
    texel_m: 0.003
target: {feature: outcrop, point: [0.4, 1.0]}
rover:
  start: {x: 0, y: 0, yaw_deg: 0}
lighting: {gain_drift_per_min: -0.015, gain_jitter: 0.01}
route: {speed: 0.07, stop_distance: 2.5, max_time_s: 3000}
