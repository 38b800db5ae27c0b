# vsrover stereo calibration (docs/calibration.md). Made by vsr-calibrate 0.1.0.
format: vsrover-stereo-calibration
version: 1
created_by: vsr-calibrate 0.1.0
capture_set: data/calib/twelve-targets/manifest.yaml
settings:
  image_size: [640, 480]
  subsample: [128, 120]
  dog: [10, 14]
  template: [32, 32]
  search: {min_disparity_px: -8, max_disparity_px: 256, vertical_tolerance_px: 8}
roll_deg: 0.61164259298
preferred_model: inverse
models:
  inverse:
    params: [320.475194343, 0.936496864508]
    covariance:
      - [0.527298674781, -0.114953140359]
      - [-0.114953140359, 0.0348017193414]
    disparity_sigma_px: 0.341903361036
    calibrated_disparity_px: [1, 161.223776224]
    extrapolation_margin: 0.1
    formula: "inverse: Z = 320.475 / (d - 0.936497)"
  poly4:
    params: [3.33757965694, -2.02935833006, 1.32941896115, -1.91285615896, 1.27702222528]
    covariance:
      - [0.000723666055147, 0.000108060935535, -0.00183342667307, -0.000118167738392, 0.000978324120703]
      - [0.000108060935535, 0.00614749347955, -0.00552428464573, -0.00800832047249, 0.00723150918664]
      - [-0.00183342667307, -0.00552428464573, 0.0114496487289, 0.00720924919624, -0.00975069262813]
      - [-0.000118167738392, -0.00800832047249, 0.00720924919624, 0.0123370705831, -0.0108553474904]
      - [0.000978324120703, 0.00723150918664, -0.00975069262813, -0.0108553474904, 0.011208982254]
    disparity_sigma_px: 0.986541484524
    calibrated_disparity_px: [32.5737704918, 161.223776224]
    normalisation: {centre: 96.8987733578, scale: 64.325002866}
    extrapolation_margin: 0.1
    formula: "poly4: Z = 3.33758 - 2.02936 t + 1.32942 t^2 - 1.91286 t^3 + 1.27702 t^4, t = (d - 96.8988) / 64.325"
report:
  roll:
    deg: 0.61164259
    estimated: true
    targets: [far]
    best_score: 0.90726562
    score_at_zero: 0.88335937
  targets:
    - {name: t01, distance_m: 2.003, pixel: [398.5, 182], disparity_px: 161.22378, vertical_px: 1.5897436, score: 0.90136719, margin: 0.30175781}
    - {name: t02, distance_m: 2.499, pixel: [368, 246], disparity_px: 129.34091, vertical_px: 1.3442623, score: 0.92480469, margin: 0.21582031}
    - {name: t03, distance_m: 2.99, pixel: [365, 276], disparity_px: 107.42, vertical_px: 0.96226415, score: 0.89160156, margin: 0.30566406}
    - {name: t04, distance_m: 3.499, pixel: [358.5, 193], disparity_px: 92.301587, vertical_px: 1.5128205, score: 0.890625, margin: 0.30273438}
    - {name: t05, distance_m: 3.981, pixel: [371.5, 226.5], disparity_px: 81.413352, vertical_px: 1.625, score: 0.86914062, margin: 0.18847656}
    - {name: t06, distance_m: 5.007, pixel: [333.5, 213.5], disparity_px: 65.456349, vertical_px: 1.4142857, score: 0.94140625, margin: 0.37890625}
    - {name: t07, distance_m: 6.008, pixel: [347, 299.5], disparity_px: 54.155844, vertical_px: 1.4942529, score: 0.90917969, margin: 0.33203125}
    - {name: t08, distance_m: 7.002, pixel: [345, 267], disparity_px: 46.786704, vertical_px: 1.4716981, score: 0.82128906, margin: 0.18554688}
    - {name: t09, distance_m: 7.994, pixel: [327.5, 181], disparity_px: 41.074766, vertical_px: 1.4842767, score: 0.91992188, margin: 0.31445312}
    - {name: t10, distance_m: 8.991, pixel: [348.5, 269.5], disparity_px: 36.868812, vertical_px: 1.6315789, score: 0.88476562, margin: 0.29492188}
    - {name: t11, distance_m: 10.01, pixel: [326, 295], disparity_px: 32.57377, vertical_px: 1.75, score: 0.80859375, margin: 0.109375}
    - {name: far, distance_m: .inf, pixel: [322.51066, 243.03211], disparity_px: 1, vertical_px: 1.4022989, score: 0.95117188, margin: 0.34277344}
  models:
    inverse:
      targets_used: 12
      loss: none
      rms_error_m: 0.044763584
      max_error_m: 0.11967167
      rms_relative: 0.0055175417
      max_relative: 0.011955212
      loo_targets: 11
      loo_rms_error_m: 0.052060382
      loo_max_error_m: 0.1405647
      loo_rms_relative: 0.0064005504
      loo_max_relative: 0.014042428
      disparity_sigma_px: 0.34190336
      residuals:
        - {name: t01, fitted_m: 1.9993801, error_m: -0.0036199143, loo_error_m: -0.0064697242}
        - {name: t02, fitted_m: 2.495827, error_m: -0.0031730359, loo_error_m: -0.0041376238}
        - {name: t03, fitted_m: 3.0096229, error_m: 0.019622945, loo_error_m: 0.022931809}
        - {name: t04, fitted_m: 3.5076329, error_m: 0.0086328695, loo_error_m: 0.0096360269}
        - {name: t05, fitted_m: 3.9822032, error_m: 0.0012032399, loo_error_m: 0.0013198013}
        - {name: t06, fitted_m: 4.9670789, error_m: -0.039921144, loo_error_m: -0.043583626}
        - {name: t07, fitted_m: 6.0217799, error_m: 0.013779872, loo_error_m: 0.015237017}
        - {name: t08, fitted_m: 6.9896129, error_m: -0.012387146, loo_error_m: -0.013895584}
        - {name: t09, fitted_m: 7.9842803, error_m: -0.0097197007, loo_error_m: -0.011071019}
        - {name: t10, fitted_m: 8.9188574, error_m: -0.072142582, loo_error_m: -0.083233933}
        - {name: t11, fitted_m: 10.129672, error_m: 0.11967167, loo_error_m: 0.1405647}
    poly4:
      targets_used: 11
      loss: none
      rms_error_m: 0.068482348
      max_error_m: 0.12376467
      rms_relative: 0.010527554
      max_relative: 0.014635536
      loo_targets: 11
      loo_rms_error_m: 0.10239556
      loo_max_error_m: 0.21960231
      loo_rms_relative: 0.016087493
      loo_max_relative: 0.027547331
      disparity_sigma_px: 0.98654148
      residuals:
        - {name: t01, fitted_m: 2.0018064, error_m: -0.0011936456, loo_error_m: -0.013057485}
        - {name: t02, fitted_m: 2.4894655, error_m: -0.0095344782, loo_error_m: -0.016662337}
        - {name: t03, fitted_m: 3.0337603, error_m: 0.043760254, loo_error_m: 0.082366519}
        - {name: t04, fitted_m: 3.4901359, error_m: -0.0088641102, loo_error_m: -0.012509289}
        - {name: t05, fitted_m: 3.9341443, error_m: -0.046855725, loo_error_m: -0.066185669}
        - {name: t06, fitted_m: 4.9434874, error_m: -0.063512567, loo_error_m: -0.0941415}
        - {name: t07, fitted_m: 6.0832329, error_m: 0.075232941, loo_error_m: 0.099470005}
        - {name: t08, fitted_m: 7.1001793, error_m: 0.098179261, loo_error_m: 0.12053326}
        - {name: t09, fitted_m: 8.0746488, error_m: 0.080648773, loo_error_m: 0.10159823}
        - {name: t10, fitted_m: 8.9125659, error_m: -0.078434065, loo_error_m: -0.10831167}
        - {name: t11, fitted_m: 9.8862353, error_m: -0.12376467, loo_error_m: -0.21960231}
