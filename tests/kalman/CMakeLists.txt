# Tests of the kalman layer.
