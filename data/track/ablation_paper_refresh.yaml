# Ablation: the default tracker with the paper's refresh policy (every 5 cycles, not anchored).
track: {preset: default, refresh: {policy: every_n, every_n: 5, anchored: false}}
