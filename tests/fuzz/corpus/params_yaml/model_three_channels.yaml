sample_rate_hz: 50
channels:
  gyro/x: {units: rad/s, white: {density: 0.001}, bias: {value: 0.5}}
  gyro/y: {units: rad/s, white: {density: 0.001}, gauss_markov: [{sigma: 0.01, tau_c_s: 5}]}
  accel/z: {units: m/s^2, white: {density: 0.002}, random_walk: {density: 0.0001}}
