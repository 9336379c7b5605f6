# fastddsgen targets are added here.
