# vsr-calibrate --config for the full-resolution preset (RangeCorrelatorOptions::fullResolution():
# no subsampling, DoG 4/8, 48x48 template) with a texture test relaxed to 40 % strong pixels:
# board t02 of the shipped set (moon texture, magnified, JPEG) has 44 % at DoG 4/8.
# Used for data/calib/twelve-targets-full.yaml (docs/calibration.md).
correlator:
  front_end: {subsample: none, dog: [4, 8]}
  template: [48, 48]
  texture: {min_strong_fraction: 0.4}
