# Ablation: the default tracker without roll estimation (no roll bank, no roll refinement).
track: {preset: default, roll: {enabled: false}}
