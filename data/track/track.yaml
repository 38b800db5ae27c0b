# Tracker configuration for vsr-track --config (every field: libvsrover/track/tracker_yaml.h).
# This file states the default preset; change any field below it.
track:
  preset: default
