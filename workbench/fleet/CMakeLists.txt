# sensornoise::fleet — many units through the pipeline (fleet.h), the fleet summary
# files and report, and the simulated fleet with each unit's truth.
add_library(sn_fleet STATIC
  fleet_simulation.cc
  fleet.cc
  fleet_summary.cc
)
add_library(sensornoise::fleet ALIAS sn_fleet)
target_link_libraries(sn_fleet
  PUBLIC sensornoise::workbench
  PRIVATE sensornoise::report fmt::fmt nlohmann_json::nlohmann_json sn_warnings)
if(SN_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  include(mpi.cmake)
endif()
