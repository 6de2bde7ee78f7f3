channels:
  gyro/x:
    units: deg/s
    quantization: {q: 1e-6}
    bias_instability: {b: 2.2e-4}
    rate_ramp: {r: 1e-8}
    sinusoid: [{amplitude: 9e-3, frequency_hz: 0.564}]
