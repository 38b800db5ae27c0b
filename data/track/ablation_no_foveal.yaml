# Ablation: the default tracker without the foveal level (coarse 128x120 level only).
track: {preset: default, foveal: {enabled: false}}
