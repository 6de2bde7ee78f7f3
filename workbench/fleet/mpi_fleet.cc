#include "workbench/fleet/mpi_fleet.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>

namespace sn::mpi {
namespace {

constexpr int kRequestTag = 1;
constexpr int kReplyTag = 2;

// Open MPI's blocking calls spin on a core while they wait. A rank waits for
// a request, a reply or the final barrier while its own units (and the other
// ranks') need every core, so waits poll a completed request every millisecond
// and sleep in between instead.
void Wait(MPI_Request& request, MPI_Status* status = MPI_STATUS_IGNORE) {
  int done = 0;
  while (true) {
    MPI_Test(&request, &done, status);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

bool LaunchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

Expected<Session> Session::Start() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    return InputError("MPI_Init_thread failed");
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    return InputError("the MPI library does not offer MPI_THREAD_SERIALIZED");
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return Session(rank, size);
}

Session::~Session() {
  if (active_) MPI_Finalize();
}

void Session::Barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

int Session::Broadcast(int value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

std::string Session::Broadcast(const std::string& text) const {
  int length = Broadcast(static_cast<int>(text.size()));
  std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(length), '\0');
  if (length > 0) MPI_Bcast(out.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

std::vector<FleetUnitRecord> RunFleetOnRanks(const Session& session, const FleetOptions& options,
                                             const std::vector<FleetUnit>& units) {
  std::vector<FleetUnitRecord> records;
  const long long count = static_cast<long long>(units.size());
  if (session.size() == 1) {
    std::atomic<long long> next{0};
    records = RunFleetUnits(options, units, [&]() -> std::optional<std::size_t> {
      const long long i = next++;
      if (i >= count) return std::nullopt;
      return static_cast<std::size_t>(i);
    });
  } else if (session.rank() == 0) {
    std::atomic<long long> next{0};
    std::thread workers([&] {
      records = RunFleetUnits(options, units, [&]() -> std::optional<std::size_t> {
        const long long i = next++;
        if (i >= count) return std::nullopt;
        return static_cast<std::size_t>(i);
      });
    });
    // Answer the other ranks until each has been told "no more" once.
    int finished_ranks = 0;
    while (finished_ranks < session.size() - 1) {
      int request = 0;
      MPI_Status status;
      MPI_Request pending;
      MPI_Irecv(&request, 1, MPI_INT, MPI_ANY_SOURCE, kRequestTag, MPI_COMM_WORLD, &pending);
      Wait(pending, &status);
      long long reply = next++;
      if (reply >= count) {
        reply = -1;
        ++finished_ranks;
      }
      MPI_Send(&reply, 1, MPI_LONG_LONG, status.MPI_SOURCE, kReplyTag, MPI_COMM_WORLD);
    }
    workers.join();
  } else {
    bool exhausted = false;  // asked by one worker at a time (RunFleetUnits serialises the queue)
    records = RunFleetUnits(options, units, [&]() -> std::optional<std::size_t> {
      if (exhausted) return std::nullopt;
      int request = 1;
      long long reply = -1;
      MPI_Send(&request, 1, MPI_INT, 0, kRequestTag, MPI_COMM_WORLD);
      MPI_Request pending;
      MPI_Irecv(&reply, 1, MPI_LONG_LONG, 0, kReplyTag, MPI_COMM_WORLD, &pending);
      Wait(pending);
      if (reply < 0) {
        exhausted = true;
        return std::nullopt;
      }
      return static_cast<std::size_t>(reply);
    });
  }
  MPI_Request barrier;
  MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  Wait(barrier);
  return records;
}

}  // namespace sn::mpi
