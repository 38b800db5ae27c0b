format: vsrover-capture-1
description: "Interim synthetic twelve-target set: real-texture boards placed by the pinhole stereo relation (28 deg HFOV at 640 px, 0.25 m baseline), sensor noise, relative roll, one distant target. Made by vsr-make-captures."
image_size: [640, 480]
camera: {baseline_m: 0.25, hfov_deg: 28, vfov_deg: 26}
targets:
  - name: t01
    left: t01_left.jpg
    right: t01_right.jpg
    pixel: [398.5, 182]
    distance_m: 2.003
  - name: t02
    left: t02_left.jpg
    right: t02_right.jpg
    pixel: [368, 246]
    distance_m: 2.499
  - name: t03
    left: t03_left.jpg
    right: t03_right.jpg
    pixel: [365, 276]
    distance_m: 2.99
  - name: t04
    left: t04_left.jpg
    right: t04_right.jpg
    pixel: [358.5, 193]
    distance_m: 3.499
  - name: t05
    left: t05_left.jpg
    right: t05_right.jpg
    pixel: [371.5, 226.5]
    distance_m: 3.981
  - name: t06
    left: t06_left.jpg
    right: t06_right.jpg
    pixel: [333.5, 213.5]
    distance_m: 5.007
  - name: t07
    left: t07_left.jpg
    right: t07_right.jpg
    pixel: [347, 299.5]
    distance_m: 6.008
  - name: t08
    left: t08_left.jpg
    right: t08_right.jpg
    pixel: [345, 267]
    distance_m: 7.002
  - name: t09
    left: t09_left.jpg
    right: t09_right.jpg
    pixel: [327.5, 181]
    distance_m: 7.994
  - name: t10
    left: t10_left.jpg
    right: t10_right.jpg
    pixel: [348.5, 269.5]
    distance_m: 8.991
  - name: t11
    left: t11_left.jpg
    right: t11_right.jpg
    pixel: [326, 295]
    distance_m: 10.01
  - name: far
    left: far_left.jpg
    right: far_right.jpg
    pixel: [322.5106585, 243.0321109]
    distance_m: .inf
