# sensornoise::core — recording types, HDF5 I/O (the only files with hdf5.h),
# FFT plans (the only file with fftw3.h), units, the noise-model vocabulary and
# its closed forms, simulation.
add_library(sn_core
  sample_buffer.cc
  model_spec.cc
  random.cc
  chi_square.cc
  simulator.cc
  hdf5_direct_chunks.cc
  recording_reader.cc
  recording_blocks.cc
  upstream_parse_guard.cc
  recording_writer.cc
  atomic_file.cc
  cleanup_registry.cc
  child_process.cc
  temporary_folder.cc
  output_folder.cc
  csv_import.cc
  units.cc
  fft_plan.cc
  flicker_fit.cc
  sample_rate.cc
  text_file.cc
  drift.cc
  interrupt.cc
)
add_library(sensornoise::core ALIAS sn_core)
target_include_directories(sn_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(sn_core SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(sn_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE sn_warnings ${HDF5_C_LIBRARIES} PkgConfig::FFTW3 fftw3_threads)
target_compile_definitions(sn_core PRIVATE ${HDF5_DEFINITIONS})
