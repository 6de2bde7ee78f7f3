# Hostile-input regression harness (tests/hostile/README.md): one ctest test per case,
# label "hostile". Needs a Python 3 with numpy and h5py (Debian's /usr/bin/python3);
# a case exits 77 (skipped) when they are missing.
find_program(SN_HOSTILE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SN_HOSTILE_PYTHON)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    set(SN_HOSTILE_PYTHON "${Python3_EXECUTABLE}")
  endif()
endif()
if(NOT SN_HOSTILE_PYTHON)
  message(STATUS "hostile tests: no python3 found, not registered")
  return()
endif()

set(SN_HOSTILE_CASES
  backquote_units demo_outdir_quote full_disk_simulate full_disk_import extreme_rate
  worker_bad_alloc concurrent_outputs output_is_input full_disk_figures stdout_errors
  checksums huge_attribute declared_size csv_no_newlines corrupted_metadata_cost
  signals rerun_after_interrupt data_exit_codes one_stderr_line messages
  import_default_units names_with_newlines accepted_but_wrong long_names libhdf5_crash campaign_findings)

foreach(case IN LISTS SN_HOSTILE_CASES)
  add_test(NAME Hostile.${case}
           COMMAND ${SN_HOSTILE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_probe.py
                   --case ${case} --exe $<TARGET_FILE:sensornoise>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(Hostile.${case} PROPERTIES
    SKIP_RETURN_CODE 77 LABELS hostile TIMEOUT 120
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# The resource-hungry cases must not run beside each other under ctest -j.
set_tests_properties(Hostile.worker_bad_alloc Hostile.signals Hostile.concurrent_outputs
                     Hostile.corrupted_metadata_cost PROPERTIES RUN_SERIAL TRUE)
