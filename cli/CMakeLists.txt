# The sensornoise executable: a thin front end, one file per subcommand. It
# parses flags and calls the libraries (workbench holds the jobs).
add_library(sn_cli_flags STATIC
  analysis_flags.cc
)
target_link_libraries(sn_cli_flags PUBLIC sensornoise::workbench PRIVATE sn_warnings)
target_include_directories(sn_cli_flags SYSTEM PUBLIC ${CLI11_INCLUDE_DIR})

add_executable(sensornoise
  main.cc
  process_setup.cc
  simulate_command.cc
  info_command.cc
  plan_command.cc
  import_command.cc
  analyze_command.cc
  fit_command.cc
  validate_command.cc
  export_command.cc
  report_command.cc
  run_command.cc
  fleet_command.cc
)
target_link_libraries(sensornoise PRIVATE sn_cli_flags sensornoise::fleet sensornoise::workbench sensornoise::bag sensornoise::report
  sensornoise::core sn_warnings fmt::fmt)
target_include_directories(sensornoise SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
if(SN_MPI)
  target_link_libraries(sensornoise PRIVATE sensornoise::mpi_fleet)
  target_compile_definitions(sensornoise PRIVATE SN_WITH_MPI)
endif()
