# Tests of the lib layer.
sn_add_test(simulator_test SOURCES simulator_test.cc LIBS sensornoise::core)
sn_add_test(units_test SOURCES units_test.cc LIBS sensornoise::core)
sn_add_test(sample_rate_test SOURCES sample_rate_test.cc LIBS sensornoise::core)
sn_add_test(drift_test SOURCES drift_test.cc LIBS sensornoise::core)
sn_add_test(text_file_test SOURCES text_file_test.cc LIBS sensornoise::core)
sn_add_test(recording_reader_test SOURCES recording_reader_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(recording_reader_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
# The model spec text, typed by a user or written with a fit.
sn_add_test(model_spec_test SOURCES model_spec_test.cc LIBS sensornoise::core)
sn_add_test(output_files_test SOURCES output_files_test.cc LIBS sensornoise::core)
sn_add_test(parallel_test SOURCES parallel_test.cc LIBS sensornoise::core)
sn_add_test(interrupt_test SOURCES interrupt_test.cc LIBS sensornoise::core)
sn_add_test(csv_import_test SOURCES csv_import_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(csv_import_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
sn_add_test(message_text_test SOURCES message_text_test.cc LIBS sensornoise::core)
# The direct chunk reader against the HDF5 library's own filter and reads.
sn_add_test(hdf5_direct_chunks_test SOURCES hdf5_direct_chunks_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(hdf5_direct_chunks_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
