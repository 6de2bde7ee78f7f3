// The fleet on MPI ranks (`mpirun -n K sensornoise fleet ...`, docs/fleet.md):
// a dynamic work queue so that a long recording does not stall the rest. Rank 0
// holds the counter of the next unit: its own worker threads take from it
// directly, and its main thread answers the other ranks' requests (point to
// point, MPI_THREAD_SERIALIZED: each rank's workers ask one at a time). A rank
// told "no more" stops asking, so rank 0 knows when every rank is out of work.
// Every rank writes its units' folders; rank 0 then writes the summary from
// the unit.json files. Only this target includes mpi.h; the build has it with
// -DSN_MPI=ON.
#pragma once

#include <vector>

#include "lib/error.h"
#include "workbench/fleet/fleet.h"

namespace sn::mpi {

/// True when the process was started by an MPI launcher (mpirun/mpiexec set
/// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK).
bool LaunchedByMpi();

/// MPI_Init_thread (SERIALIZED) on construction, MPI_Finalize at the end.
class Session {
 public:
  static Expected<Session> Start();
  Session(Session&& other) noexcept : rank_(other.rank_), size_(other.size_), active_(other.active_) {
    other.active_ = false;
  }
  Session& operator=(Session&&) = delete;
  ~Session();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  void Barrier() const;
  /// Rank 0's value on every rank.
  [[nodiscard]] int Broadcast(int value) const;
  /// Rank 0's one-line message (empty: none) on every rank.
  [[nodiscard]] std::string Broadcast(const std::string& text) const;

 private:
  Session(int rank, int size) : rank_(rank), size_(size), active_(true) {}
  int rank_ = 0;
  int size_ = 1;
  bool active_ = false;
};

/// Runs every unit once over all ranks (each with `options.jobs` threads) and
/// returns, on every rank, after all units are finished (a barrier).
std::vector<FleetUnitRecord> RunFleetOnRanks(const Session& session, const FleetOptions& options,
                                             const std::vector<FleetUnit>& units);

}  // namespace sn::mpi
