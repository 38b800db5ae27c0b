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
roll_deg: 0.577196144261
preferred_model: inverse
models:
  inverse:
    params: [320.707685724, 1.0401800671]
    covariance:
      - [0.133474065629, -0.0290978599689]
      - [-0.0290978599689, 0.00880929005427]
    disparity_sigma_px: 0.172017833987
    calibrated_disparity_px: [1.08447488584, 161.391472868]
    extrapolation_margin: 0.1
    formula: "inverse: Z = 320.708 / (d - 1.04018)"
  poly4:
    params: [3.33135749479, -1.96893232953, 1.27549332601, -1.96091517313, 1.32492281355]
    covariance:
      - [0.000673709715465, 8.82232042251e-05, -0.00169708198254, -9.54040996927e-05, 0.000898038466515]
      - [8.82232042251e-05, 0.00561256485782, -0.00502806059085, -0.00726794505927, 0.00656184775161]
      - [-0.00169708198254, -0.00502806059085, 0.0105406168552, 0.00654332661034, -0.00892079058541]
      - [-9.54040996927e-05, -0.00726794505927, 0.00654332661034, 0.0111380379354, -0.00980820553959]
      - [0.000898038466515, 0.00656184775161, -0.00892079058541, -0.00980820553959, 0.0101760899289]
    disparity_sigma_px: 0.921149293654
    calibrated_disparity_px: [32.9974489796, 161.391472868]
    normalisation: {centre: 97.1944609239, scale: 64.1970119443}
    extrapolation_margin: 0.1
    formula: "poly4: Z = 3.33136 + -1.96893 t + 1.27549 t^2 + -1.96092 t^3 + 1.32492 t^4, t = (d - 97.1945) / 64.197"
report:
  roll:
    deg: 0.57719614
    estimated: true
    targets: [far]
    best_score: 0.82476562
    score_at_zero: 0.79429688
  targets:
    - {name: t01, distance_m: 2.003, pixel: [398.5, 182], disparity_px: 161.39147, vertical_px: 1.6138462, score: 0.90017361, margin: 0.29644097}
    - {name: t02, distance_m: 2.499, pixel: [368, 246], disparity_px: 129.367, vertical_px: 1.4415584, score: 0.81380208, margin: 0.14192708}
    - {name: t03, distance_m: 2.99, pixel: [365, 276], disparity_px: 107.95547, vertical_px: 1.4924623, score: 0.90625, margin: 0.32465278}
    - {name: t04, distance_m: 3.499, pixel: [358.5, 193], disparity_px: 92.742063, vertical_px: 1.4453125, score: 0.92013889, margin: 0.34331597}
    - {name: t05, distance_m: 3.981, pixel: [371.5, 226.5], disparity_px: 81.345361, vertical_px: 1.5434783, score: 0.79079861, margin: 0.12847222}
    - {name: t06, distance_m: 5.007, pixel: [333.5, 213.5], disparity_px: 65.266949, vertical_px: 1.5250696, score: 0.90451389, margin: 0.33506944}
    - {name: t07, distance_m: 6.008, pixel: [347, 299.5], disparity_px: 54.465625, vertical_px: 1.546595, score: 0.89366319, margin: 0.31119792}
    - {name: t08, distance_m: 7.002, pixel: [345, 267], disparity_px: 46.827935, vertical_px: 1.6237113, score: 0.81076389, margin: 0.15538194}
    - {name: t09, distance_m: 7.994, pixel: [327.5, 181], disparity_px: 41.245763, vertical_px: 1.511236, score: 0.89105903, margin: 0.29991319}
    - {name: t10, distance_m: 8.991, pixel: [348.5, 269.5], disparity_px: 36.778723, vertical_px: 1.5412979, score: 0.90451389, margin: 0.32552083}
    - {name: t11, distance_m: 10.01, pixel: [326, 295], disparity_px: 32.997449, vertical_px: 1.5055866, score: 0.8671875, margin: 0.20616319}
    - {name: far, distance_m: .inf, pixel: [322.51066, 243.03211], disparity_px: 1.0844749, vertical_px: 1.4143426, score: 0.86935764, margin: 0.28255208}
  models:
    inverse:
      targets_used: 12
      loss: none
      rms_error_m: 0.012540038
      max_error_m: 0.02551607
      rms_relative: 0.0020447397
      max_relative: 0.0032250771
      loo_targets: 11
      loo_rms_error_m: 0.014432564
      loo_max_error_m: 0.029904921
      loo_rms_relative: 0.002400611
      loo_max_relative: 0.0037693549
      disparity_sigma_px: 0.17201783
      residuals:
        - {name: t01, fitted_m: 2.0000318, error_m: -0.0029681941, loo_error_m: -0.0053043353}
        - {name: t02, fitted_m: 2.4991479, error_m: 0.00014786483, loo_error_m: 0.00019278303}
        - {name: t03, fitted_m: 2.999643, error_m: 0.0096429806, loo_error_m: 0.011270371}
        - {name: t04, fitted_m: 3.4972857, error_m: -0.0017142983, loo_error_m: -0.001913398}
        - {name: t05, fitted_m: 3.9936114, error_m: 0.012611405, loo_error_m: 0.013835314}
        - {name: t06, fitted_m: 4.9933648, error_m: -0.013635235, loo_error_m: -0.01489482}
        - {name: t07, fitted_m: 6.0029015, error_m: -0.0050984589, loo_error_m: -0.0056349683}
        - {name: t08, fitted_m: 7.0042238, error_m: 0.0022238287, loo_error_m: 0.0024955529}
        - {name: t09, fitted_m: 7.9766954, error_m: -0.01730461, loo_error_m: -0.019706728}
        - {name: t10, fitted_m: 8.9737201, error_m: -0.017279871, loo_error_m: -0.019962984}
        - {name: t11, fitted_m: 10.035516, error_m: 0.02551607, loo_error_m: 0.029904921}
    poly4:
      targets_used: 11
      loss: none
      rms_error_m: 0.067719476
      max_error_m: 0.14837886
      rms_relative: 0.010143129
      max_relative: 0.015451905
      loo_targets: 11
      loo_rms_error_m: 0.1128001
      loo_max_error_m: 0.29630141
      loo_rms_relative: 0.016906962
      loo_max_relative: 0.029600541
      disparity_sigma_px: 0.92114929
      residuals:
        - {name: t01, fitted_m: 2.0019261, error_m: -0.0010738683, loo_error_m: -0.040463942}
        - {name: t02, fitted_m: 2.5017267, error_m: 0.0027267397, loo_error_m: -0.010835277}
        - {name: t03, fitted_m: 3.0289649, error_m: 0.038964934, loo_error_m: 0.071566949}
        - {name: t04, fitted_m: 3.4747334, error_m: -0.024266642, loo_error_m: -0.025623878}
        - {name: t05, fitted_m: 3.9296235, error_m: -0.051376467, loo_error_m: -0.057623929}
        - {name: t06, fitted_m: 4.9483394, error_m: -0.058660631, loo_error_m: -0.097791154}
        - {name: t07, fitted_m: 6.045137, error_m: 0.03713704, loo_error_m: 0.060802922}
        - {name: t08, fitted_m: 7.1101942, error_m: 0.10819424, loo_error_m: 0.13394039}
        - {name: t09, fitted_m: 8.0784773, error_m: 0.084477291, loo_error_m: 0.096048041}
        - {name: t10, fitted_m: 8.9876814, error_m: -0.0033185852, loo_error_m: -0.029815185}
        - {name: t11, fitted_m: 9.8616211, error_m: -0.14837886, loo_error_m: -0.29630141}
