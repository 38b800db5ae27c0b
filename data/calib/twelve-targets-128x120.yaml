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
roll_deg: 0.610727589208
preferred_model: inverse
models:
  inverse:
    params: [320.50905289, 0.93833248832]
    covariance:
      - [0.53967150182, -0.117650464269]
      - [-0.117650464269, 0.0356183260857]
    disparity_sigma_px: 0.345891406811
    calibrated_disparity_px: [1, 161.24137931]
    extrapolation_margin: 0.1
    formula: "inverse: Z = 320.509 / (d - 0.938332)"
  poly4:
    params: [3.33798376945, -2.03082838086, 1.32963701666, -1.91106717343, 1.27593897132]
    covariance:
      - [0.000725100068052, 0.000105780368664, -0.00183460223616, -0.000115070921875, 0.000977159431778]
      - [0.000105780368664, 0.00616924510548, -0.00553671336893, -0.00803635092039, 0.00725330847577]
      - [-0.00183460223616, -0.00553671336893, 0.0114690557779, 0.00722512963375, -0.00976919930533]
      - [-0.000115070921875, -0.00803635092039, 0.00722512963375, 0.0123790460822, -0.0108877617197]
      - [0.000977159431778, 0.00725330847577, -0.00976919930533, -0.0108877617197, 0.011237096448]
    disparity_sigma_px: 0.999087920777
    calibrated_disparity_px: [32.5737704918, 161.24137931]
    normalisation: {centre: 96.9075749011, scale: 64.3338044093}
    extrapolation_margin: 0.1
    formula: "poly4: Z = 3.33798 + -2.03083 t + 1.32964 t^2 + -1.91107 t^3 + 1.27594 t^4, t = (d - 96.9076) / 64.3338"
report:
  roll:
    deg: 0.61072759
    estimated: true
    targets: [far]
    best_score: 0.90714844
    score_at_zero: 0.88335937
  targets:
    - {name: t01, distance_m: 2.003, pixel: [398.5, 182], disparity_px: 161.24138, vertical_px: 1.566879, score: 0.90234375, margin: 0.30371094}
    - {name: t02, distance_m: 2.499, pixel: [368, 246], disparity_px: 129.34091, vertical_px: 1.3442623, score: 0.92480469, margin: 0.21582031}
    - {name: t03, distance_m: 2.99, pixel: [365, 276], disparity_px: 107.38, vertical_px: 0.9245283, score: 0.89257812, margin: 0.30664062}
    - {name: t04, distance_m: 3.499, pixel: [358.5, 193], disparity_px: 92.420635, vertical_px: 1.5, score: 0.88769531, margin: 0.30078125}
    - {name: t05, distance_m: 3.981, pixel: [371.5, 226.5], disparity_px: 81.413352, vertical_px: 1.625, score: 0.86914062, margin: 0.18847656}
    - {name: t06, distance_m: 5.007, pixel: [333.5, 213.5], disparity_px: 65.456349, vertical_px: 1.4142857, score: 0.94140625, margin: 0.37890625}
    - {name: t07, distance_m: 6.008, pixel: [347, 299.5], disparity_px: 54.155844, vertical_px: 1.4942529, score: 0.90917969, margin: 0.33203125}
    - {name: t08, distance_m: 7.002, pixel: [345, 267], disparity_px: 46.806723, vertical_px: 1.4716981, score: 0.81933594, margin: 0.18164062}
    - {name: t09, distance_m: 7.994, pixel: [327.5, 181], disparity_px: 41.074766, vertical_px: 1.4842767, score: 0.91992188, margin: 0.31445312}
    - {name: t10, distance_m: 8.991, pixel: [348.5, 269.5], disparity_px: 36.862745, vertical_px: 1.5526316, score: 0.88867188, margin: 0.29980469}
    - {name: t11, distance_m: 10.01, pixel: [326, 295], disparity_px: 32.57377, vertical_px: 1.75, score: 0.80859375, margin: 0.109375}
    - {name: far, distance_m: .inf, pixel: [322.51066, 243.03211], disparity_px: 1, vertical_px: 1.4022989, score: 0.95019531, margin: 0.34472656}
  models:
    inverse:
      targets_used: 12
      loss: none
      rms_error_m: 0.044762761
      max_error_m: 0.12132971
      rms_relative: 0.0055210645
      max_relative: 0.01212085
      loo_targets: 11
      loo_rms_error_m: 0.052084827
      loo_max_error_m: 0.14251774
      loo_rms_relative: 0.0064103885
      loo_max_relative: 0.014237537
      disparity_sigma_px: 0.34589141
      residuals:
        - {name: t01, fitted_m: 1.9993946, error_m: -0.0036053581, loo_error_m: -0.0064436924}
        - {name: t02, fitted_m: 2.4961263, error_m: -0.0028736654, loo_error_m: -0.00374719}
        - {name: t03, fitted_m: 3.0111239, error_m: 0.021123937, loo_error_m: 0.024685449}
        - {name: t04, fitted_m: 3.5035088, error_m: 0.0045088139, loo_error_m: 0.0050326371}
        - {name: t05, fitted_m: 3.9827148, error_m: 0.001714807, loo_error_m: 0.0018809389}
        - {name: t06, fitted_m: 4.967745, error_m: -0.039255032, loo_error_m: -0.042857034}
        - {name: t07, fitted_m: 6.0226238, error_m: 0.01462381, loo_error_m: 0.016170534}
        - {name: t08, fitted_m: 6.9875802, error_m: -0.01441985, loo_error_m: -0.01617499}
        - {name: t09, fitted_m: 7.985489, error_m: -0.0085109565, loo_error_m: -0.009694516}
        - {name: t10, fitted_m: 8.9217618, error_m: -0.069238178, loo_error_m: -0.079888608}
        - {name: t11, fitted_m: 10.13133, error_m: 0.12132971, loo_error_m: 0.14251774}
    poly4:
      targets_used: 11
      loss: none
      rms_error_m: 0.068295431
      max_error_m: 0.12454469
      rms_relative: 0.010543423
      max_relative: 0.015145751
      loo_targets: 11
      loo_rms_error_m: 0.10458514
      loo_max_error_m: 0.21971107
      loo_rms_relative: 0.016831782
      loo_max_relative: 0.028871146
      disparity_sigma_px: 0.99908792
      residuals:
        - {name: t01, fitted_m: 2.0016642, error_m: -0.0013357969, loo_error_m: -0.014612308}
        - {name: t02, fitted_m: 2.4896504, error_m: -0.0093495634, loo_error_m: -0.015795875}
        - {name: t03, fitted_m: 3.0352858, error_m: 0.045285796, loo_error_m: 0.086324727}
        - {name: t04, fitted_m: 3.4867695, error_m: -0.012230456, loo_error_m: -0.01725173}
        - {name: t05, fitted_m: 3.9352057, error_m: -0.04579428, loo_error_m: -0.064718407}
        - {name: t06, fitted_m: 4.9447619, error_m: -0.062238106, loo_error_m: -0.11753766}
        - {name: t07, fitted_m: 6.0843334, error_m: 0.076333372, loo_error_m: 0.10094184}
        - {name: t08, fitted_m: 7.0978088, error_m: 0.095808807, loo_error_m: 0.11761312}
        - {name: t09, fitted_m: 8.0749259, error_m: 0.080925949, loo_error_m: 0.10195174}
        - {name: t10, fitted_m: 8.9136686, error_m: -0.077331368, loo_error_m: -0.10683247}
        - {name: t11, fitted_m: 9.8854553, error_m: -0.12454469, loo_error_m: -0.21971107}
