# Suites that cross layers (sequence, closed-loop, multi-process) and the consumer test.
# tests/support is added from the top level, before the layers whose unit tests use it.
