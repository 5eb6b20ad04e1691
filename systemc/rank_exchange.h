// The message layer between the ranks of a run spread over processes (mpirun): the few
// collectives the conservative windows (window_sync.h), the frames' base planes
// (app/sim_rank_frames.h) and the run's reductions (cluster_run.cpp) need. MPI's
// (MpiExchange in rank_exchange.cpp, built where CMake finds MPI) or, in one process,
// LocalExchange: one rank through the same windows, which tests hold against the
// unwindowed run.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace sepia {

class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every rank's `head` and bytes, by rank: one MPI_Allgather of a slot a rank (its head,
  // its size and, if they fit in kInlineBytes, its bytes), then, only if some rank's bytes
  // did not fit, an MPI_Allgatherv of the bytes alone. The slot stays within OpenMPI's
  // 4 KB eager limit (its shared-memory transport's btl_vader_eager_limit): a 16 KB slot
  // gathered alone took 20 times as long as 16 bytes, a 4000-byte one 3 times
  // (bench/bench_collectives.cpp), and every collective a window is one more wait for
  // the other ranks. A window's records are usually a few dozen packets' sizes and
  // times (window_sync.cpp sends pixels only where they are posted), about 800 bytes.
  static constexpr size_t kInlineBytes = 3968;
  struct Gathered {
    std::vector<uint64_t> heads;
    std::vector<std::vector<uint8_t>> bytes;
    int collectives = 0;    // the MPI collectives this call took (0 in one process)
    uint64_t sent = 0;      // bytes this rank put into them
  };
  virtual Gathered allgather(uint64_t head, const std::vector<uint8_t>& mine) = 0;
  // Every rank's bytes on rank 0, by rank (one collective); the other ranks get none.
  virtual std::vector<std::vector<uint8_t>> gather(const std::vector<uint8_t>& mine) = 0;
  // The same ranks on a channel of their own, for another thread: its collectives never
  // meet this one's (MPI_Comm_dup), so each thread keeps its own order of them.
  virtual std::unique_ptr<RankExchange> duplicate() = 0;
  virtual uint64_t min(uint64_t v) = 0;
  // Element-wise over the ranks, the result on every rank.
  virtual void sum(std::vector<uint64_t>& v) = 0;
  virtual void max(std::vector<uint64_t>& v) = 0;
  virtual void max(std::vector<double>& v) = 0;
  // Every rank's `mine` (at least 0), by rank, on every rank.
  template <class T>
  std::vector<T> by_rank(T mine) {
    std::vector<T> v(static_cast<size_t>(size()), T{});
    v[static_cast<size_t>(rank())] = mine;
    max(v);  // the others' entries are 0 here
    return v;
  }
  // Ends every rank of the run (an error on one would leave the others waiting).
  virtual void abort(int code) = 0;
};

class LocalExchange final : public RankExchange {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  Gathered allgather(uint64_t head, const std::vector<uint8_t>& mine) override {
    return {{head}, {mine}};
  }
  std::vector<std::vector<uint8_t>> gather(const std::vector<uint8_t>& mine) override {
    return {mine};
  }
  std::unique_ptr<RankExchange> duplicate() override { return std::make_unique<LocalExchange>(); }
  uint64_t min(uint64_t v) override { return v; }
  void sum(std::vector<uint64_t>&) override {}
  void max(std::vector<uint64_t>&) override {}
  void max(std::vector<double>&) override {}
  void abort(int) override {}
};

// The rank that owns endpoint e of a network of `boards` boards and the display (endpoint
// `boards`): boards in contiguous blocks, so a chain crosses ranks K - 1 times; the display
// on rank 0, which writes the run's output.
int owner_of(int endpoint, int boards, int ranks);

// Launched by mpirun with more than one rank: MPI initialised, its exchange returned (one
// for the process). Otherwise null, and MPI is not touched, so a plain run needs no MPI
// runtime. MPI is initialised for threads (MPI_THREAD_MULTIPLE: the renderer's thread
// exchanges base planes on a duplicate, app/sim_rank_frames.h); an MPI without it throws.
// Under mpirun in a build without MPI: throws, saying so.
RankExchange* start_ranks(int* argc, char*** argv);
// MPI_Finalize, if start_ranks initialised it.
void finish_ranks();

}  // namespace sepia
