// The cost of one window's exchange between ranks (systemc/rank_exchange.cpp), without the
// simulation around it: run under `mpirun -np 2`, it times, with MPI_Wtime, many rounds of
// each way a window's records could go and prints the median microseconds a round on rank 0.
//   slot S:        one MPI_Allgather of S bytes a rank (session 8's fixed slot: 16 KB; now
//                  3984 bytes, within OpenMPI's 4 KB eager limit)
//   two-phase P:   an MPI_Allgather of 16 bytes (next activity, size), then an
//                  MPI_Allgatherv of P bytes a rank when P > 0 (what the exchange does
//                  when a window's records overflow the slot)
// --thread sets the level MPI_Init_thread asks for, to see what MPI_THREAD_MULTIPLE's
// locking costs. Load-dependent (a round waits for the other rank to be scheduled): compare
// the lines of one run with each other, not runs across loads (bench/README.md).
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// `rounds` rounds of f, in blocks of `block`: the median block's microseconds a round
// (MPI_MAX over the ranks, so a rank's late start shows).
template <typename F>
double time_rounds(int rounds, int block, F f) {
  std::vector<double> per;
  for (int b = 0; b < rounds / block; ++b) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    for (int i = 0; i < block; ++i) f();
    double dt = (MPI_Wtime() - t0) / block * 1e6, mx = 0;
    MPI_Allreduce(&dt, &mx, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    per.push_back(mx);
  }
  return median(per);
}

}  // namespace

int main(int argc, char** argv) {
  int want = MPI_THREAD_MULTIPLE, rounds = 4000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--thread" && i + 1 < argc) {
      const std::string v = argv[++i];
      if (v == "single") want = MPI_THREAD_SINGLE;
      else if (v == "funneled") want = MPI_THREAD_FUNNELED;
      else if (v == "serialized") want = MPI_THREAD_SERIALIZED;
      else if (v == "multiple") want = MPI_THREAD_MULTIPLE;
      else {
        std::fprintf(stderr, "bench_collectives: --thread single|funneled|serialized|multiple, not %s\n",
                     v.c_str());
        return 2;
      }
    } else if (a == "--rounds" && i + 1 < argc) {
      rounds = std::atoi(argv[++i]);
      if (rounds < 100) {
        std::fprintf(stderr, "bench_collectives: --rounds at least 100\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: mpirun -np 2 bench_collectives [--thread LEVEL] [--rounds N]\n");
      return 2;
    }
  }
  int provided = 0, rank = 0, size = 1;
  MPI_Init_thread(&argc, &argv, want, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 64) {
    if (rank == 0) std::fprintf(stderr, "bench_collectives: at most 64 ranks\n");
    MPI_Finalize();
    return 2;
  }
  const int block = 100;
  const char* names[] = {"single", "funneled", "serialized", "multiple"};
  if (rank == 0) {
    std::printf("bench_collectives: %d ranks, thread level %s (asked %s), %d rounds, median of "
                "blocks of %d, us a round\n",
                size, names[provided], names[want], rounds, block);
  }
  const auto n = static_cast<size_t>(size);
  for (int slot : {16, 2048, 4000, 8192, 16400}) {
    std::vector<uint8_t> me(static_cast<size_t>(slot), 1), all(static_cast<size_t>(slot) * n);
    const double us = time_rounds(rounds, block, [&] {
      MPI_Allgather(me.data(), slot, MPI_BYTE, all.data(), slot, MPI_BYTE, MPI_COMM_WORLD);
    });
    if (rank == 0) std::printf("slot %6d B            %8.2f\n", slot, us);
  }
  for (int payload : {0, 2100, 4200, 8400}) {
    std::vector<uint8_t> me(static_cast<size_t>(payload), 1), flat(static_cast<size_t>(payload) * n);
    std::vector<int> counts(n), offsets(n);
    const double us = time_rounds(rounds, block, [&] {
      uint64_t head[2] = {0, static_cast<uint64_t>(payload)}, heads[2 * 64];
      MPI_Allgather(head, 2, MPI_UINT64_T, heads, 2, MPI_UINT64_T, MPI_COMM_WORLD);
      int total = 0;
      for (size_t r = 0; r < n; ++r) {
        counts[r] = static_cast<int>(heads[2 * r + 1]);
        offsets[r] = total;
        total += counts[r];
      }
      if (total > 0) {
        MPI_Allgatherv(me.data(), payload, MPI_BYTE, flat.data(), counts.data(), offsets.data(),
                       MPI_BYTE, MPI_COMM_WORLD);
      }
    });
    if (rank == 0) std::printf("two-phase %6d B        %8.2f\n", payload, us);
  }
  MPI_Finalize();
  return 0;
}
