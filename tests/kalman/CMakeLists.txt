# Tests of the kalman layer.
sn_add_test(kalman_bias_model_test SOURCES bias_model_test.cc LIBS sensornoise::kalman)
