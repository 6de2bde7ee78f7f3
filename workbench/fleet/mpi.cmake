# sensornoise::mpi_fleet (-DSN_MPI=ON): the fleet's work queue over MPI ranks.
# The only target that includes mpi.h; without it `fleet` runs in one process.
add_library(sn_mpi_fleet STATIC mpi_fleet.cc)
add_library(sensornoise::mpi_fleet ALIAS sn_mpi_fleet)
target_link_libraries(sn_mpi_fleet PUBLIC sensornoise::fleet MPI::MPI_CXX PRIVATE sn_warnings)
