# The lamas CLI.
