# Ablation: the foveal level at full resolution only (its resolution does not follow the scale).
track: {preset: default, foveal: {follow_scale: false}}
