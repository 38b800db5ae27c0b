# vsrover stereo calibration (docs/calibration.md). Made by vsr-calibrate 0.1.0.
format: vsrover-stereo-calibration
version: 1
created_by: vsr-calibrate 0.1.0
capture_set: data/calib/twelve-targets/manifest.yaml
settings:
  image_size: [640, 480]
  subsample: none
  dog: [4, 8]
  template: [48, 48]
  search: {min_disparity_px: -8, max_disparity_px: 256, vertical_tolerance_px: 8}
roll_deg: 0.283382532529
preferred_model: inverse
models:
  inverse:
    params: [321.307696781, 0.00341300251131]
    covariance:
      - [0.0385360296932, -0.00848213422378]
      - [-0.00848213422378, 0.00261063787198]
    disparity_sigma_px: 0.0983226753406
    calibrated_disparity_px: [2.09032258065, 160.676470588]
    extrapolation_margin: 0.1
    formula: "inverse: Z = 321.308 / (d - 0.003413)"
  poly4:
    params: [3.4074301594, -2.00890853731, 1.5971733535, -2.80209330665, 1.8049604543]
    covariance:
      - [0.00228954994026, 0.000242478732513, -0.0058985136211, -0.000152840843007, 0.00300326851813]
      - [0.000242478732513, 0.0180209486084, -0.0161208722871, -0.0248718409284, 0.0222090796933]
      - [-0.0058985136211, -0.0161208722871, 0.0352501896283, 0.0208813750567, -0.0292559159979]
      - [-0.000152840843007, -0.0248718409284, 0.0208813750567, 0.0421550146229, -0.0358389889291]
      - [0.00300326851813, 0.0222090796933, -0.0292559159979, -0.0358389889291, 0.0359549382796]
    disparity_sigma_px: 1.69140817639
    calibrated_disparity_px: [26.8091872792, 160.676470588]
    normalisation: {centre: 93.7428289337, scale: 66.9336416545}
    extrapolation_margin: 0.1
    formula: "poly4: Z = 3.40743 - 2.00891 t + 1.59717 t^2 - 2.80209 t^3 + 1.80496 t^4, t = (d - 93.7428) / 66.9336"
report:
  roll:
    deg: 0.28338253
    estimated: true
    targets: [far1]
    best_score: 0.90460938
    score_at_zero: 0.87601562
  targets:
    - {name: t01, distance_m: 1.9996, pixel: [314.686, 300.023], disparity_px: 160.67647, vertical_px: 0.75451807, score: 0.91623264, margin: 0.32682292}
    - {name: t02, distance_m: 2.3556, pixel: [337.863, 252.277], disparity_px: 136.44444, vertical_px: 0.59756098, score: 0.69140625, margin: 0.10243056}
    - {name: t03, distance_m: 2.7715, pixel: [332.175, 279.096], disparity_px: 115.81804, vertical_px: 0.86917563, score: 0.93315972, margin: 0.34331597}
    - {name: t04, distance_m: 3.2656, pixel: [374.282, 246.762], disparity_px: 98.393258, vertical_px: 0.90248963, score: 0.93532986, margin: 0.34548611}
    - {name: t05, distance_m: 3.8382, pixel: [331.679, 198.443], disparity_px: 83.751825, vertical_px: 0.86363636, score: 0.94184028, margin: 0.32074653}
    - {name: t06, distance_m: 4.5122, pixel: [281.524, 200.571], disparity_px: 71.412281, vertical_px: 0.85514019, score: 0.77864583, margin: 0.20833333}
    - {name: t07, distance_m: 5.3119, pixel: [290.791, 215.387], disparity_px: 60.479275, vertical_px: 0.80102041, score: 0.890625, margin: 0.31510417}
    - {name: t08, distance_m: 6.2519, pixel: [288.471, 281.111], disparity_px: 51.278157, vertical_px: 0.9347079, score: 0.94921875, margin: 0.36284722}
    - {name: t09, distance_m: 7.3634, pixel: [340.218, 278.319], disparity_px: 43.508475, vertical_px: 0.83240997, score: 0.91276042, margin: 0.34027778}
    - {name: t10, distance_m: 8.662, pixel: [301.979, 292.938], disparity_px: 37.210714, vertical_px: 0.78440367, score: 0.76258681, margin: 0.17925347}
    - {name: t11, distance_m: 10.1923, pixel: [278.174, 205.931], disparity_px: 31.56801, vertical_px: 0.81748466, score: 0.90407986, margin: 0.32465278}
    - {name: t12, distance_m: 11.9962, pixel: [280.335, 223.3], disparity_px: 26.809187, vertical_px: 0.87011173, score: 0.96310764, margin: 0.36545139}
    - {name: far1, distance_m: 150.0031, pixel: [351.136, 275.353], disparity_px: 2.0903226, vertical_px: 0.8824228, score: 0.95789931, margin: 0.37847222}
  models:
    inverse:
      targets_used: 13
      loss: none
      rms_error_m: 0.012347268
      max_error_m: 0.026391243
      rms_relative: 0.0017116815
      max_relative: 0.003046784
      loo_targets: 12
      loo_rms_error_m: 0.01391905
      loo_max_error_m: 0.029992594
      loo_rms_relative: 0.0019139657
      loo_max_relative: 0.0034625484
      disparity_sigma_px: 0.098322675
      residuals:
        - {name: t01, fitted_m: 1.9997609, error_m: 0.0001608909, loo_error_m: 0.00026349962}
        - {name: t02, fitted_m: 2.3549199, error_m: -0.00068012446, loo_error_m: -0.00089905498}
        - {name: t03, fitted_m: 2.7743274, error_m: 0.0028273653, loo_error_m: 0.0033491473}
        - {name: t04, fitted_m: 3.2656591, error_m: 5.9127678e-05, loo_error_m: 6.6174078e-05}
        - {name: t05, fitted_m: 3.8365826, error_m: -0.001617433, loo_error_m: -0.0017646417}
        - {name: t06, fitted_m: 4.499549, error_m: -0.012651035, loo_error_m: -0.013702276}
        - {name: t07, fitted_m: 5.3129908, error_m: 0.0010908071, loo_error_m: 0.0011869358}
        - {name: t08, fitted_m: 6.266393, error_m: 0.014492999, loo_error_m: 0.015955297}
        - {name: t09, fitted_m: 7.3855245, error_m: 0.022124469, loo_error_m: 0.024739591}
        - {name: t10, fitted_m: 8.6356088, error_m: -0.026391243, loo_error_m: -0.029992594}
        - {name: t11, fitted_m: 10.17937, error_m: -0.012930498, loo_error_m: -0.014966138}
        - {name: t12, fitted_m: 11.986511, error_m: -0.0096894271, loo_error_m: -0.011416891}
    poly4:
      targets_used: 12
      loss: none
      rms_error_m: 0.14756559
      max_error_m: 0.37563419
      rms_relative: 0.01938857
      max_relative: 0.031312765
      loo_targets: 12
      loo_rms_error_m: 0.25771436
      loo_max_error_m: 0.77245277
      loo_rms_relative: 0.029971579
      loo_max_relative: 0.064391455
      disparity_sigma_px: 1.6914082
      residuals:
        - {name: t01, fitted_m: 1.9985621, error_m: -0.0010378767, loo_error_m: -0.029107661}
        - {name: t02, fitted_m: 2.3472803, error_m: -0.0083196985, loo_error_m: -0.012562343}
        - {name: t03, fitted_m: 2.8394392, error_m: 0.067939245, loo_error_m: 0.11204458}
        - {name: t04, fitted_m: 3.274667, error_m: 0.0090669776, loo_error_m: 0.014069669}
        - {name: t05, fitted_m: 3.7530959, error_m: -0.085104103, loo_error_m: -0.087600291}
        - {name: t06, fitted_m: 4.3818301, error_m: -0.13036989, loo_error_m: -0.1797429}
        - {name: t07, fitted_m: 5.2542539, error_m: -0.057646148, loo_error_m: -0.091906977}
        - {name: t08, fitted_m: 6.3327579, error_m: 0.080857879, loo_error_m: 0.12348477}
        - {name: t09, fitted_m: 7.571968, error_m: 0.20856805, loo_error_m: 0.25134378}
        - {name: t10, fitted_m: 8.850219, error_m: 0.18821901, loo_error_m: 0.23410954}
        - {name: t11, fitted_m: 10.2414, error_m: 0.049100209, loo_error_m: 0.070016718}
        - {name: t12, fitted_m: 11.620566, error_m: -0.37563419, loo_error_m: -0.77245277}
