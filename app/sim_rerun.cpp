#include "sim_rerun.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim_waves.h"

namespace sepia {
namespace {

// The boards the run had at rtl (as sepia_sim_main.cpp's cluster_config chooses them), so
// that the child, whose trace would change auto's choice, keeps them.
std::vector<int> rtl_boards_of(const SimOptions& opt) {
  std::vector<int> rtl;
  for (int b = 0; b < opt.nodes; ++b) {
    bool is = opt.fidelity == Fidelity::Rtl;
    for (int x : opt.rtl_boards) is = is || x == b;
    for (int x : opt.trace_boards) is = is || x == b;
    if (opt.fidelity == Fidelity::Auto && opt.rtl_boards.empty() && opt.trace_boards.empty())
      is = is || b == 0;
    if (is) rtl.push_back(b);
  }
  return rtl;
}

// Runs argv[0] with argv, its stdout and stderr into `log`; returns its exit status.
int run_child(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start the re-run: ") + strerror(errno));
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("lost the re-run's process");
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

MismatchTrace trace_mismatch(const SimOptions& opt, const Mismatch& m, const ClusterResult& r) {
  namespace fs = std::filesystem;
  MismatchTrace t;
  t.dir = (fs::path(opt.out_dir) / "mismatch").string();
  fs::create_directories(t.dir);
  const std::string stem = "frame" + std::to_string(m.frame) + ".board" + std::to_string(m.board);
  t.trace = (fs::path(t.dir) / (stem + ".fst")).string();
  t.log = (fs::path(t.dir) / "run.log").string();
  const std::string config = (fs::path(t.dir) / "run.toml").string();
  {
    std::ofstream f(config);
    f << opt.config_toml;
    f.close();
    if (!f) throw std::runtime_error("cannot write " + config);
  }
  // Frames up to the wrong one, and those after it whose tick comes before it completed.
  const double done_s =
      m.frame / opt.frame_hz + r.latency_ms.at(static_cast<size_t>(m.frame)) * 1e-3;
  t.frames = m.frame + 1;
  while (t.frames < opt.frames && t.frames / opt.frame_hz <= done_s) ++t.frames;

  std::vector<std::string> args = {"sepia-sim",
                                   "--config",
                                   config,
                                   "--out",
                                   t.dir,
                                   "--frames",
                                   std::to_string(t.frames),
                                   "--trace",
                                   t.trace,
                                   "--trace-boards",
                                   std::to_string(m.board),
                                   "--trace-frames",
                                   std::to_string(m.frame) + ":" + std::to_string(m.frame),
                                   "--trace-on-mismatch=false",
                                   "--save-frames",
                                   "none",
                                   "--no-reference",
                                   "--quiet"};
  const std::vector<int> rtl = rtl_boards_of(opt);
  if (!rtl.empty()) {
    std::string list;
    for (int b : rtl) list += (list.empty() ? "" : ",") + std::to_string(b);
    args.push_back("--rtl-boards");
    args.push_back(list);
  }
  std::cout << "  --trace-on-mismatch: running frames 0 to " << t.frames - 1 << " again with board "
            << m.board << " traced on frame " << m.frame << " (output: " << t.log << ")\n";
  const int rc = run_child(args, t.log);
  if (!fs::exists(t.trace)) {
    throw std::runtime_error("the re-run (exit " + std::to_string(rc) + ") wrote no trace; see " +
                             t.log);
  }
  for (const WaveView& v : wave_views()) {
    t.save_files.push_back((fs::path(t.dir) / (stem + "." + v.name + ".gtkw")).string());
  }
  // The child's first mismatch, from its report: the same board, tile, pixel and cycle.
  try {
    std::ifstream in(fs::path(t.dir) / "report.json");
    const nlohmann::json child = nlohmann::json::parse(in);
    t.same = child.at("first_mismatch") == to_json(m);
  } catch (const std::exception&) {
    t.same = false;
  }
  std::cout << "  trace " << t.trace << ", a marker at " << m.time_ps << " ps (board " << m.board
            << "'s cycle " << m.cycle << ", tile " << m.tile << " out)"
            << (t.same ? "" : "; WARNING: the re-run did not find the same first mismatch")
            << "; open it with one of:\n";
  for (const std::string& s : t.save_files) std::cout << "    gtkwave " << s << "\n";
  return t;
}

}  // namespace sepia
