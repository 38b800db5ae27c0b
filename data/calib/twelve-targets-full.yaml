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
roll_deg: 0.577018932945
preferred_model: inverse
models:
  inverse:
    params: [320.70070108, 1.04370603114]
    covariance:
      - [0.130546679523, -0.0284596785321]
      - [-0.0284596785321, 0.00861608253353]
    disparity_sigma_px: 0.170121007142
    calibrated_disparity_px: [1.08823529412, 161.387596899]
    extrapolation_margin: 0.1
    formula: "inverse: Z = 320.701 / (d - 1.04371)"
  poly4:
    params: [3.33558837787, -1.99672517568, 1.28329611608, -1.92007976674, 1.2973430685]
    covariance:
      - [0.000648571754455, 8.51621317108e-05, -0.00163397861354, -9.21550779244e-05, 0.000864815276303]
      - [8.51621317108e-05, 0.00540097279532, -0.00483942362953, -0.00699337309141, 0.00631449831533]
      - [-0.00163397861354, -0.00483942362953, 0.01014665413, 0.00629737312138, -0.00858650325834]
      - [-9.21550779244e-05, -0.00699337309141, 0.00629737312138, 0.0107166032986, -0.00943779580753]
      - [0.000864815276303, 0.00631449831533, -0.00858650325834, -0.00943779580753, 0.00979297623456]
    disparity_sigma_px: 0.86632965674
    calibrated_disparity_px: [33.0025380711, 161.387596899]
    normalisation: {centre: 97.1950674851, scale: 64.1925294141}
    extrapolation_margin: 0.1
    formula: "poly4: Z = 3.33559 - 1.99673 t + 1.2833 t^2 - 1.92008 t^3 + 1.29734 t^4, t = (d - 97.1951) / 64.1925"
report:
  roll:
    deg: 0.57701893
    estimated: true
    targets: [far]
    best_score: 0.82496094
    score_at_zero: 0.79429688
  targets:
    - {name: t01, distance_m: 2.003, pixel: [398.5, 182], disparity_px: 161.3876, vertical_px: 1.6138462, score: 0.90104167, margin: 0.296875}
    - {name: t02, distance_m: 2.499, pixel: [368, 246], disparity_px: 129.37376, vertical_px: 1.4448052, score: 0.81336806, margin: 0.14192708}
    - {name: t03, distance_m: 2.99, pixel: [365, 276], disparity_px: 107.95951, vertical_px: 1.4924623, score: 0.90625, margin: 0.32552083}
    - {name: t04, distance_m: 3.499, pixel: [358.5, 193], disparity_px: 92.740157, vertical_px: 1.4421875, score: 0.92057292, margin: 0.34375}
    - {name: t05, distance_m: 3.981, pixel: [371.5, 226.5], disparity_px: 81.345361, vertical_px: 1.5608696, score: 0.79166667, margin: 0.12934028}
    - {name: t06, distance_m: 5.007, pixel: [333.5, 213.5], disparity_px: 65.266949, vertical_px: 1.5292479, score: 0.90494792, margin: 0.33506944}
    - {name: t07, distance_m: 6.008, pixel: [347, 299.5], disparity_px: 54.467188, vertical_px: 1.5448029, score: 0.89279514, margin: 0.31076389}
    - {name: t08, distance_m: 7.002, pixel: [345, 267], disparity_px: 46.842975, vertical_px: 1.6173469, score: 0.81293403, margin: 0.15885417}
    - {name: t09, distance_m: 7.994, pixel: [327.5, 181], disparity_px: 41.239316, vertical_px: 1.5134831, score: 0.89149306, margin: 0.29991319}
    - {name: t10, distance_m: 8.991, pixel: [348.5, 269.5], disparity_px: 36.778723, vertical_px: 1.5412979, score: 0.90451389, margin: 0.32508681}
    - {name: t11, distance_m: 10.01, pixel: [326, 295], disparity_px: 33.002538, vertical_px: 1.5055249, score: 0.86762153, margin: 0.20529514}
    - {name: far, distance_m: .inf, pixel: [322.51066, 243.03211], disparity_px: 1.0882353, vertical_px: 1.4150198, score: 0.86935764, margin: 0.28211806}
  models:
    inverse:
      targets_used: 12
      loss: none
      rms_error_m: 0.012065018
      max_error_m: 0.024806675
      rms_relative: 0.0019994255
      max_relative: 0.0031983242
      loo_targets: 11
      loo_rms_error_m: 0.013885287
      loo_max_error_m: 0.029073026
      loo_rms_relative: 0.0023472191
      loo_max_relative: 0.0037380907
      disparity_sigma_px: 0.17012101
      residuals:
        - {name: t01, fitted_m: 2.0000806, error_m: -0.0029194273, loo_error_m: -0.0052171424}
        - {name: t02, fitted_m: 2.4990303, error_m: 3.0314592e-05, loo_error_m: 3.9523757e-05}
        - {name: t03, fitted_m: 2.999563, error_m: 0.0095629894, loo_error_m: 0.011176891}
        - {name: t04, fitted_m: 3.4974167, error_m: -0.0015832951, loo_error_m: -0.0017671813}
        - {name: t05, fitted_m: 3.9936998, error_m: 0.01269978, loo_error_m: 0.013932283}
        - {name: t06, fitted_m: 4.9935302, error_m: -0.013469847, loo_error_m: -0.014714207}
        - {name: t07, fitted_m: 6.0029914, error_m: -0.0050085763, loo_error_m: -0.0055356398}
        - {name: t08, fitted_m: 7.0023104, error_m: 0.00031044847, loo_error_m: 0.0003483646}
        - {name: t09, fitted_m: 7.9785006, error_m: -0.015499377, loo_error_m: -0.017651697}
        - {name: t10, fitted_m: 8.9744101, error_m: -0.016589893, loo_error_m: -0.01916619}
        - {name: t11, fitted_m: 10.034807, error_m: 0.024806675, loo_error_m: 0.029073026}
    poly4:
      targets_used: 11
      loss: none
      rms_error_m: 0.071954822
      max_error_m: 0.1769675
      rms_relative: 0.0099510652
      max_relative: 0.01767907
      loo_targets: 11
      loo_rms_error_m: 0.11276454
      loo_max_error_m: 0.29701708
      loo_rms_relative: 0.01684095
      loo_max_relative: 0.029672036
      disparity_sigma_px: 0.86632966
      residuals:
        - {name: t01, fitted_m: 1.9994226, error_m: -0.00357738, loo_error_m: -0.039879381}
        - {name: t02, fitted_m: 2.497192, error_m: -0.0018079818, loo_error_m: -0.011028751}
        - {name: t03, fitted_m: 3.0288155, error_m: 0.038815543, loo_error_m: 0.071361887}
        - {name: t04, fitted_m: 3.481012, error_m: -0.017987957, loo_error_m: -0.025426451}
        - {name: t05, fitted_m: 3.9405563, error_m: -0.040443717, loo_error_m: -0.057508557}
        - {name: t06, fitted_m: 4.9618478, error_m: -0.045152205, loo_error_m: -0.097074173}
        - {name: t07, fitted_m: 6.0541157, error_m: 0.046115692, loo_error_m: 0.060858902}
        - {name: t08, fitted_m: 7.1091523, error_m: 0.10715227, loo_error_m: 0.13147716}
        - {name: t09, fitted_m: 8.0719714, error_m: 0.077971421, loo_error_m: 0.098210845}
        - {name: t10, fitted_m: 8.970349, error_m: -0.020650959, loo_error_m: -0.028948792}
        - {name: t11, fitted_m: 9.8330325, error_m: -0.1769675, loo_error_m: -0.29701708}
