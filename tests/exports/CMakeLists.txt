# Tests of the filter-parameter exports (exports/).
sn_add_test(exports_filter_export_test SOURCES filter_export_test.cc LIBS sensornoise::exports)
sn_add_test(exports_inflation_test SOURCES inflation_test.cc LIBS sensornoise::exports)
