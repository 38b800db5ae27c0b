# Ablation: the default tracker with the refresh taken at the tracked position (no anchoring).
track: {preset: default, refresh: {anchored: false}}
