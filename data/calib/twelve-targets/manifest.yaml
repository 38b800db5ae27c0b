format: vsrover-capture-1
description: "Simulated capture (vsr-sim capture-calibration): 12 textured boards from 2 to 12 m and 1 distant, seed 8; right camera roll 0.3 deg, vertical 0.05 deg, noise sigma 1.5"
image_size: [640, 480]
camera: {baseline_m: 0.25, hfov_deg: 28, vfov_deg: 26}   # informative
targets:
  - name: t01
    left: t01_left.jpg
    right: t01_right.jpg
    pixel: [314.686, 300.023]
    distance_m: 1.9996    # true disparity 160.343 px
  - name: t02
    left: t02_left.jpg
    right: t02_right.jpg
    pixel: [337.863, 252.277]
    distance_m: 2.3556    # true disparity 136.150 px
  - name: t03
    left: t03_left.jpg
    right: t03_right.jpg
    pixel: [332.175, 279.096]
    distance_m: 2.7715    # true disparity 115.604 px
  - name: t04
    left: t04_left.jpg
    right: t04_right.jpg
    pixel: [374.282, 246.762]
    distance_m: 3.2656    # true disparity 98.295 px
  - name: t05
    left: t05_left.jpg
    right: t05_right.jpg
    pixel: [331.679, 198.443]
    distance_m: 3.8382    # true disparity 83.922 px
  - name: t06
    left: t06_left.jpg
    right: t06_right.jpg
    pixel: [281.524, 200.571]
    distance_m: 4.5122    # true disparity 71.432 px
  - name: t07
    left: t07_left.jpg
    right: t07_right.jpg
    pixel: [290.791, 215.387]
    distance_m: 5.3119    # true disparity 60.583 px
  - name: t08
    left: t08_left.jpg
    right: t08_right.jpg
    pixel: [288.471, 281.111]
    distance_m: 6.2519    # true disparity 51.105 px
  - name: t09
    left: t09_left.jpg
    right: t09_right.jpg
    pixel: [340.218, 278.319]
    distance_m: 7.3634    # true disparity 43.355 px
  - name: t10
    left: t10_left.jpg
    right: t10_right.jpg
    pixel: [301.979, 292.938]
    distance_m: 8.6620    # true disparity 36.745 px
  - name: t11
    left: t11_left.jpg
    right: t11_right.jpg
    pixel: [278.174, 205.931]
    distance_m: 10.1923    # true disparity 31.722 px
  - name: t12
    left: t12_left.jpg
    right: t12_right.jpg
    pixel: [280.335, 223.300]
    distance_m: 11.9962    # true disparity 26.860 px
  - name: far1
    left: far1_left.jpg
    right: far1_right.jpg
    pixel: [351.136, 275.353]
    distance_m: 150.0031    # true disparity 1.903 px
