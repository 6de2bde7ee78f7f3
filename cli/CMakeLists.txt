# The sensornoise executable: a thin front end, one file per subcommand.
add_executable(sensornoise
  main.cc
)
target_link_libraries(sensornoise PRIVATE sensornoise::core sn_warnings fmt::fmt)
target_include_directories(sensornoise SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
