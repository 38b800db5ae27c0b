# Ablation: the default tracker with the anchor's whole correction applied at every refresh
# (refresh.anchor_weight 1, the default before 0.6).
track: {preset: default, refresh: {anchor_weight: 1}}
