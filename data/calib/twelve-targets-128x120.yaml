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
roll_deg: 0.29943130233
preferred_model: inverse
models:
  inverse:
    params: [322.547130999, -0.258325394503]
    covariance:
      - [0.188124076921, -0.0414078379085]
      - [-0.0414078379085, 0.012744536574]
    disparity_sigma_px: 0.217241300558
    calibrated_disparity_px: [2.05882352941, 161.25]
    extrapolation_margin: 0.1
    formula: "inverse: Z = 322.547 / (d + 0.258325)"
  poly4:
    params: [3.39628895934, -1.97822019581, 1.57900224878, -2.81673564719, 1.81735565186]
    covariance:
      - [0.00331161985923, 0.00027478678413, -0.014691702111, -0.000851984646307, 0.01203822257]
      - [0.00027478678413, 0.0199075981721, -0.0177578632445, -0.0273910475553, 0.0243933109515]
      - [-0.014691702111, -0.0177578632445, 0.124702828676, 0.0300230121456, -0.123749444539]
      - [-0.000851984646307, -0.0273910475553, 0.0300230121456, 0.0468255508255, -0.0467633772222]
      - [0.01203822257, 0.0243933109515, -0.123749444539, -0.0467633772222, 0.137055466036]
    disparity_sigma_px: 1.78694132362
    calibrated_disparity_px: [26.8080357143, 161.25]
    normalisation: {centre: 94.0290178571, scale: 67.2209821429}
    extrapolation_margin: 0.1
    formula: "poly4: Z = 3.39629 - 1.97822 t + 1.579 t^2 - 2.81674 t^3 + 1.81736 t^4, t = (d - 94.029) / 67.221"
report:
  roll:
    deg: 0.2994313
    estimated: true
    targets: [far1]
    best_score: 0.93574219
    score_at_zero: 0.91414063
  targets:
    - {name: t01, distance_m: 1.9996, pixel: [314.686, 300.023], disparity_px: 161.25, vertical_px: 0.77669903, score: 0.93652344, margin: 0.35546875}
    - {name: t02, distance_m: 2.3556, pixel: [337.863, 252.277], disparity_px: 136.74107, vertical_px: 0.52631579, score: 0.953125, margin: 0.24804688}
    - {name: t03, distance_m: 2.7715, pixel: [332.175, 279.096], disparity_px: 115.94406, vertical_px: 0.79411765, score: 0.93652344, margin: 0.32617188}
    - {name: t04, distance_m: 3.2656, pixel: [374.282, 246.762], disparity_px: 98.38843, vertical_px: 1.2335329, score: 0.92773438, margin: 0.28417969}
    - {name: t05, distance_m: 3.8382, pixel: [331.679, 198.443], disparity_px: 83.65, vertical_px: 0.55299539, score: 0.9375, margin: 0.30664062}
    - {name: t06, distance_m: 4.5122, pixel: [281.524, 200.571], disparity_px: 71.597938, vertical_px: 1.0555556, score: 0.94433594, margin: 0.20019531}
    - {name: t07, distance_m: 5.3119, pixel: [290.791, 215.387], disparity_px: 60.231092, vertical_px: 0.25165563, score: 0.9296875, margin: 0.25976562}
    - {name: t08, distance_m: 6.2519, pixel: [288.471, 281.111], disparity_px: 50.961538, vertical_px: 0.20833333, score: 0.93554688, margin: 0.26855469}
    - {name: t09, distance_m: 7.3634, pixel: [340.218, 278.319], disparity_px: 43.65, vertical_px: 1.1851852, score: 0.90527344, margin: 0.19433594}
    - {name: t10, distance_m: 8.662, pixel: [301.979, 292.938], disparity_px: 37, vertical_px: 0.5, score: 0.94433594, margin: 0.25976562}
    - {name: t11, distance_m: 10.1923, pixel: [278.174, 205.931], disparity_px: 31.303419, vertical_px: 1.0057803, score: 0.90429688, margin: 0.27050781}
    - {name: t12, distance_m: 11.9962, pixel: [280.335, 223.3], disparity_px: 26.808036, vertical_px: 1.0218978, score: 0.92285156, margin: 0.31933594}
    - {name: far1, distance_m: 150.0031, pixel: [351.136, 275.353], disparity_px: 2.0588235, vertical_px: 0.73684211, score: 0.91015625, margin: 0.29394531}
  models:
    inverse:
      targets_used: 13
      loss: none
      rms_error_m: 0.029529864
      max_error_m: 0.079299546
      rms_relative: 0.0036436652
      max_relative: 0.0072626741
      loo_targets: 12
      loo_rms_error_m: 0.033987397
      loo_max_error_m: 0.09331171
      loo_rms_relative: 0.0041164823
      loo_max_relative: 0.0080011041
      disparity_sigma_px: 0.2172413
      residuals:
        - {name: t01, fitted_m: 1.9970929, error_m: -0.0025070934, loo_error_m: -0.0041075154}
        - {name: t02, fitted_m: 2.354369, error_m: -0.0012310139, loo_error_m: -0.001627326}
        - {name: t03, fitted_m: 2.775736, error_m: 0.0042359813, loo_error_m: 0.0050175788}
        - {name: t04, fitted_m: 3.2697186, error_m: 0.0041186088, loo_error_m: 0.0046094429}
        - {name: t05, fitted_m: 3.844042, error_m: 0.0058420481, loo_error_m: 0.006374315}
        - {name: t06, fitted_m: 4.4887824, error_m: -0.023417601, loo_error_m: -0.025358541}
        - {name: t07, fitted_m: 5.3322902, error_m: 0.020390218, loo_error_m: 0.022196334}
        - {name: t08, fitted_m: 6.2973055, error_m: 0.045405512, loo_error_m: 0.050022103}
        - {name: t09, fitted_m: 7.3459219, error_m: -0.017478057, loo_error_m: -0.019526252}
        - {name: t10, fitted_m: 8.6570485, error_m: -0.0049514724, loo_error_m: -0.0056298231}
        - {name: t11, fitted_m: 10.21956, error_m: 0.027259761, loo_error_m: 0.03157776}
        - {name: t12, fitted_m: 11.9169, error_m: -0.079299546, loo_error_m: -0.09331171}
    poly4:
      targets_used: 12
      loss: none
      rms_error_m: 0.15690047
      max_error_m: 0.4085973
      rms_relative: 0.020434726
      max_relative: 0.034060561
      loo_targets: 12
      loo_rms_error_m: 0.27720142
      loo_max_error_m: 0.83399102
      loo_rms_relative: 0.032710507
      loo_max_relative: 0.069521266
      disparity_sigma_px: 1.7869413
      residuals:
        - {name: t01, fitted_m: 1.997691, error_m: -0.001908983, loo_error_m: -0.035251181}
        - {name: t02, fitted_m: 2.3504738, error_m: -0.0051261598, loo_error_m: 0.040360571}
        - {name: t03, fitted_m: 2.8421133, error_m: 0.07061327, loo_error_m: 0.12624461}
        - {name: t04, fitted_m: 3.2739023, error_m: 0.0083023217, loo_error_m: 0.012667111}
        - {name: t05, fitted_m: 3.7507732, error_m: -0.08742684, loo_error_m: -0.086811244}
        - {name: t06, fitted_m: 4.35942, error_m: -0.15277999, loo_error_m: -0.2091205}
        - {name: t07, fitted_m: 5.2642357, error_m: -0.047664335, loo_error_m: -0.075646033}
        - {name: t08, fitted_m: 6.3588231, error_m: 0.10692307, loo_error_m: 0.1602062}
        - {name: t09, fitted_m: 7.5248341, error_m: 0.16143414, loo_error_m: 0.19497587}
        - {name: t10, fitted_m: 8.8724899, error_m: 0.21048991, loo_error_m: 0.26276616}
        - {name: t11, fitted_m: 10.283512, error_m: 0.091212111, loo_error_m: 0.13363811}
        - {name: t12, fitted_m: 11.587603, error_m: -0.4085973, loo_error_m: -0.83399102}
