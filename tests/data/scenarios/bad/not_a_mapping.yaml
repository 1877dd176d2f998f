# The top level is a list.
- world  # expect: - | mapping
- robot
