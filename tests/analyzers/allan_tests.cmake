# Allan-family tests.
find_package(ZLIB REQUIRED)  # the reference files include gzip text (read in place)
sn_add_test(allan_stable32_test
  SOURCES allan_stable32_test.cc
  LIBS sensornoise::analyzers ZLIB::ZLIB)
