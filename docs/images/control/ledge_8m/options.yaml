# vsr-sim run: controller options (preset default)
period: 0.10000000000000001
motion_hints: true
roll_from_attitude: true
scale_from_range: true
scale_hint_max_rel_sigma: 0.02
feed_forward_lead: 1
max_dropped_frames: 3
grab_timeout: 1
track:
  front_end:
    subsample: [128, 120]
    dog: [10, 14]
    weak_threshold: 0.5
    weak_mask: true
  template_size: [32, 32]
  texture:
    min_strong_fraction: 0.5
    min_sign_balance: 0.29999999999999999
  subpixel: equiangular
  accept:
    min_score: 0.65000000000000002
    weak_score: 0.71999999999999997
    max_ratio: 0.93000000000000005
    reacquire_score: 0.76000000000000001
    max_jump: 0
    prefer_near_margin: 0.029999999999999999
  search:
    predict: true
    velocity_smoothing: 0.69999999999999996
    radius: 6
    grow_per_miss: 4
    whole_image_fallback: true
    bank_decay: 0.90000000000000002
  refresh:
    policy: adaptive
    every_n: 5
    score_decay: 0.84999999999999998
    scale_change: 0.10000000000000001
    roll_change_deg: 4
    anchored: true
    anchor_min_score: 0.69999999999999996
    anchor_max_shift: 2
    anchor_weight: 0.69999999999999996
    anchor_min_strong_fraction: 0.29999999999999999
  roll:
    enabled: true
    range_deg: 10
    step_deg: 5
  scale:
    enabled: true
    step: 1.0600000000000001
    min_scale: 0.5
    max_scale: 40
  foveal:
    enabled: true
    template_size: [32, 32]
    dog: [6, 10]
    weak_threshold: 1.5
    min_strong_fraction: 0.34999999999999998
    radius: 5
    max_disagreement: 1.5
    anchor_max_scale: 2
    follow_scale: true
  loss:
    loss_count: 3
    pattern:
      step: 0.5
      rings: 3
      dwell_cycles: 4
range:
  front_end:
    subsample: [128, 120]
    dog: [10, 14]
    weak_threshold: 0.5
    weak_mask: true
  template: [32, 32]
  min_disparity: -8
  max_disparity: 256
  vertical_tolerance: 8
  min_score: 0.59999999999999998
  min_margin: 0.02
  require_texture: true
  texture: {min_strong_fraction: 0.5, min_sign_balance: 0.29999999999999999}
  subpixel: equiangular
  roll_deg: 0
gaze:
  lambda_near: 4
  lambda_far: 2
  lambda_slope: 30
  deadband_px: 1.5
  max_rate: 0.5
  offset: [0, 0]
  feed_forward: true
  feed_forward_attitude: true
  default_depth: 10
drive:
  pan_offset_deg: 0
  bearing_from_body_centre: true
  steer_gain: 0.80000000000000004
  turn_in_place_deg: 25
  turn_in_place_rate: 0.14999999999999999
  bands:
    - {min_range: 6, speed: 0.080000000000000002, max_turn_rate: 0.20000000000000001}
    - {min_range: 3.5, speed: 0.059999999999999998, max_turn_rate: 0.14999999999999999}
    - {min_range: 0, speed: 0.040000000000000001, max_turn_rate: 0.10000000000000001}
  no_range_speed: 0.040000000000000001
  stop_distance: 2
  stop_sigmas: 1
  stop_margin: 0.029999999999999999
  tilt_cue: {enabled: true, tolerance: 0.29999999999999999, min_drop: 0.25, learn_rate: 0.29999999999999999, learn_above: 1.3}
  range_period: 0.5
  range_median: 3
  predict_range: true
  weak_speed_factor: 0.5
supervisor:
  fixate_tolerance_px: 5
  fixate_cycles: 3
  fixate_timeout: 30
  auto_approach: true
  search_timeout: 90
  max_losses: 20
  max_time: 3600
limits:
  max_speed: 0.089999999999999997
  max_turn_rate: 0.25
  max_accel: 0.10000000000000001
  max_turn_accel: 0.5
  max_head_rate: 1
  max_head_accel: 8
head:
  mast: [0, 0.29999999999999999, 1.3]
  camera: [0.050000000000000003, 0.125, 0]
