# Tests of the kalman layer.
sn_add_test(kalman_bias_model_test SOURCES bias_model_test.cc LIBS sensornoise::kalman)
sn_add_test(kalman_bias_filter_test SOURCES bias_filter_test.cc LIBS sensornoise::kalman)
sn_add_test(kalman_verdict_test SOURCES verdict_test.cc LIBS sensornoise::kalman)
sn_add_test(kalman_consistency_test SOURCES consistency_test.cc LIBS sensornoise::kalman)
sn_add_test(kalman_seed_paper_test SOURCES seed_paper_test.cc LIBS sensornoise::kalman LABELS slow)
sn_add_test(kalman_analyzers_interop_test SOURCES analyzers_interop_test.cc
            LIBS sensornoise::kalman sensornoise::analyzers)
