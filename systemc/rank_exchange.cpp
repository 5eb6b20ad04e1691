#include "rank_exchange.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef SEPIA_HAVE_MPI
// The C API alone: MPI's C++ bindings are deprecated (and warn).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace sepia {

int owner_of(int endpoint, int boards, int ranks) {
  if (endpoint >= boards || ranks <= 1) return 0;
  return static_cast<int>(static_cast<long>(endpoint) * ranks / boards);
}

namespace {

// The ranks mpirun started, from its environment (OpenMPI, then MPICH's and PMIx's
// launchers): 0 when not launched by one.
int launcher_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* s = std::getenv(v)) return std::atoi(s);
  }
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

#ifdef SEPIA_HAVE_MPI
bool g_mpi_started = false;

class MpiExchange final : public RankExchange {
 public:
  MpiExchange() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  Gathered allgather(uint64_t head, const std::vector<uint8_t>& mine) override {
    const uint64_t me[2] = {head, mine.size()};
    std::vector<uint64_t> all_heads(2 * static_cast<size_t>(size_));
    MPI_Allgather(me, 2, MPI_UINT64_T, all_heads.data(), 2, MPI_UINT64_T, MPI_COMM_WORLD);
    Gathered g;
    std::vector<int> counts(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      g.heads.push_back(all_heads[2 * static_cast<size_t>(r)]);
      counts[static_cast<size_t>(r)] = static_cast<int>(all_heads[2 * static_cast<size_t>(r) + 1]);
      offsets[static_cast<size_t>(r)] = total;
      total += counts[static_cast<size_t>(r)];
    }
    g.bytes.resize(static_cast<size_t>(size_));
    if (total == 0) return g;  // the common window: nobody sent
    std::vector<uint8_t> all(static_cast<size_t>(total));
    MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_BYTE, all.data(),
                   counts.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
    for (int r = 0; r < size_; ++r) {
      const auto b = all.begin() + offsets[static_cast<size_t>(r)];
      g.bytes[static_cast<size_t>(r)].assign(b, b + counts[static_cast<size_t>(r)]);
    }
    return g;
  }
  uint64_t min(uint64_t v) override {
    uint64_t m = 0;
    MPI_Allreduce(&v, &m, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
    return m;
  }
  void sum(std::vector<uint64_t>& v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_SUM,
                  MPI_COMM_WORLD);
  }
  void max(std::vector<uint64_t>& v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_MAX,
                  MPI_COMM_WORLD);
  }
  void max(std::vector<double>& v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX,
                  MPI_COMM_WORLD);
  }
  void abort(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

 private:
  int rank_ = 0, size_ = 1;
};
#endif

}  // namespace

RankExchange* start_ranks(int* argc, char*** argv) {
  const int launched = launcher_size();
  if (launched == 0) return nullptr;
#ifdef SEPIA_HAVE_MPI
  MPI_Init(argc, argv);
  g_mpi_started = true;
  static MpiExchange ex;
  return ex.size() > 1 ? &ex : nullptr;
#else
  (void)argc;
  (void)argv;
  if (launched > 1) {
    throw std::runtime_error("launched by mpirun with " + std::to_string(launched) +
                             " ranks, but this sepia-sim was built without MPI (install "
                             "libopenmpi-dev and rebuild: scripts/setup.sh)");
  }
  return nullptr;
#endif
}

void finish_ranks() {
#ifdef SEPIA_HAVE_MPI
  if (g_mpi_started) {
    g_mpi_started = false;
    MPI_Finalize();
  }
#endif
}

}  // namespace sepia
