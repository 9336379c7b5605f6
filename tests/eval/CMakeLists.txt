# Tests are added here as they land.
