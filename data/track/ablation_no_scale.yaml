# Ablation: the default tracker without scale estimation (templates at the designation's scale).
track: {preset: default, scale: {enabled: false}}
