#include "rank_exchange.h"

#include <cstdlib>
#include <cstring>
#include <limits>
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
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  explicit MpiExchange(MPI_Comm comm) : comm_(comm) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
  Gathered allgather(uint64_t head, const std::vector<uint8_t>& mine) override {
    const auto n = static_cast<size_t>(size_);
    constexpr size_t kWords = 2 + kInlineBytes / sizeof(uint64_t);
    const bool fits = mine.size() <= kInlineBytes;
    std::vector<uint64_t> me(kWords, 0), all(kWords * n);
    me[0] = head;
    me[1] = mine.size();
    if (fits && !mine.empty()) std::memcpy(&me[2], mine.data(), mine.size());
    MPI_Allgather(me.data(), static_cast<int>(kWords), MPI_UINT64_T, all.data(),
                  static_cast<int>(kWords), MPI_UINT64_T, comm_);
    Gathered g;
    g.collectives = 1;
    g.sent = kWords * sizeof(uint64_t);
    g.bytes.resize(n);
    std::vector<int> counts(n), offsets(n);
    uint64_t total = 0;
    bool all_fit = true;
    for (size_t r = 0; r < n; ++r) {
      const uint64_t* slot = &all[kWords * r];
      g.heads.push_back(slot[0]);
      counts[r] = static_cast<int>(slot[1]);
      offsets[r] = static_cast<int>(total);
      total += slot[1];
      all_fit = all_fit && slot[1] <= kInlineBytes;
    }
    if (all_fit) {
      for (size_t r = 0; r < n; ++r) {
        const auto* b = reinterpret_cast<const uint8_t*>(&all[kWords * r + 2]);
        g.bytes[r].assign(b, b + counts[r]);
      }
      return g;
    }
    if (total > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
      throw std::runtime_error("rank exchange: " + std::to_string(total) +
                               " bytes in one exchange, more than MPI's int counts");
    }
    std::vector<uint8_t> flat(total);
    MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_BYTE, flat.data(),
                   counts.data(), offsets.data(), MPI_BYTE, comm_);
    ++g.collectives;
    g.sent += mine.size();
    for (size_t r = 0; r < n; ++r) {
      const auto b = flat.begin() + offsets[r];
      g.bytes[r].assign(b, b + counts[r]);
    }
    return g;
  }
  std::vector<std::vector<uint8_t>> gather(const std::vector<uint8_t>& mine) override {
    const int n = static_cast<int>(mine.size());
    std::vector<int> counts(rank_ == 0 ? static_cast<size_t>(size_) : 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
    std::vector<int> offsets(counts.size());
    int total = 0;
    for (size_t r = 0; r < counts.size(); ++r) {
      offsets[r] = total;
      total += counts[r];
    }
    std::vector<uint8_t> flat(static_cast<size_t>(total));
    MPI_Gatherv(mine.data(), n, MPI_BYTE, flat.data(), counts.data(), offsets.data(), MPI_BYTE, 0,
                comm_);
    std::vector<std::vector<uint8_t>> out(counts.size());
    for (size_t r = 0; r < counts.size(); ++r) {
      out[r].assign(flat.begin() + offsets[r], flat.begin() + offsets[r] + counts[r]);
    }
    return out;
  }
  std::unique_ptr<RankExchange> duplicate() override {
    MPI_Comm dup;
    MPI_Comm_dup(comm_, &dup);
    return std::make_unique<MpiExchange>(dup);
  }
  uint64_t min(uint64_t v) override {
    uint64_t m = 0;
    MPI_Allreduce(&v, &m, 1, MPI_UINT64_T, MPI_MIN, comm_);
    return m;
  }
  void sum(std::vector<uint64_t>& v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_SUM, comm_);
  }
  void max(std::vector<uint64_t>& v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_MAX, comm_);
  }
  void max(std::vector<double>& v) override {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, comm_);
  }
  void abort(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};
#endif

}  // namespace

RankExchange* start_ranks(int* argc, char*** argv) {
  const int launched = launcher_size();
  if (launched == 0) return nullptr;
#ifdef SEPIA_HAVE_MPI
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_MULTIPLE, &provided);
  g_mpi_started = true;
  if (provided < MPI_THREAD_MULTIPLE) {
    throw std::runtime_error(
        "this MPI gives no MPI_THREAD_MULTIPLE, which a run across ranks "
        "needs (the renderer's thread exchanges base planes)");
  }
  static MpiExchange ex(MPI_COMM_WORLD);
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
