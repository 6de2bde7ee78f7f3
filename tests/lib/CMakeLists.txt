# Tests of the lib layer.
sn_add_test(simulator_test SOURCES simulator_test.cc LIBS sensornoise::core)
sn_add_test(units_test SOURCES units_test.cc LIBS sensornoise::core)
sn_add_test(recording_reader_test SOURCES recording_reader_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(recording_reader_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
include(noise_theory_tests.cmake OPTIONAL)
sn_add_test(csv_import_test SOURCES csv_import_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(csv_import_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
