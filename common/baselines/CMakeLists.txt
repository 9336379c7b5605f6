# Sources are added here as they land.
