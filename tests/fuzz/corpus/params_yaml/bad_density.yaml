channels:
  gyro/x: {white: {density: -1}}
