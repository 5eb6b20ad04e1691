#include "sim_waves.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <systemc>

namespace sepia {
namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// NAME.fst -> NAME.VIEW.gtkw, in the trace's folder.
std::string save_path(const std::string& trace, const char* view) {
  const std::filesystem::path p(trace);
  return (p.parent_path() / (p.stem().string() + "." + view + ".gtkw")).string();
}

}  // namespace

bool trace_window(const SimOptions& opt, const ClusterResult& r, TraceWindow* w) {
  const int last = std::min(opt.trace_last, opt.frames - 1);
  if (opt.trace_first > last || r.latency_ms.size() <= static_cast<size_t>(last)) return false;
  // The host's tick, computed as host_node.cpp does, so the times agree to the ps.
  const sc_core::sc_time period(1.0 / opt.frame_hz, sc_core::SC_SEC);
  const sc_core::sc_time ps(1, sc_core::SC_PS);
  auto tick = [&](int f) {
    return static_cast<uint64_t>(std::llround(period * static_cast<double>(f) / ps));
  };
  w->first_frame = opt.trace_first;
  w->last_frame = last;
  w->ticks_ps.clear();
  for (int f = opt.trace_first; f <= last; ++f) w->ticks_ps.push_back(tick(f));
  w->start_ps = w->ticks_ps.front();
  w->end_ps =
      tick(last) + static_cast<uint64_t>(std::ceil(r.latency_ms[static_cast<size_t>(last)] * 1e9));
  return true;
}

std::string wave_save_text(const WaveView& view, const std::string& dump_path,
                           const std::string& save_path, const TraceWindow& w) {
  namespace fs = std::filesystem;
  const uint64_t width = std::max<uint64_t>(w.end_ps - w.start_ps, 1);
  const uint64_t lead = width / 32;
  const uint64_t start = w.start_ps > lead ? w.start_ps - lead : 0;
  // The smallest n with kWaveAreaPixels / 200 frames of 2^n ps covering the window.
  const uint64_t frames = kWaveAreaPixels / 200;
  int n = 0;
  while ((frames << n) < width + 2 * lead) ++n;

  std::ostringstream s;
  s << "[*] GTKWave save file written by sepia-sim for one run: the " << view.name
    << " view (waveforms/" << view.name << ".gtkw)\n"
    << "[*] of frames " << w.first_frame << " to " << w.last_frame
    << ", from the first one's tick to the display's last tile of the last one\n"
    << "[*] Open with: gtkwave " << save_path << "\n"
    << "[dumpfile] \"" << fs::absolute(dump_path).string() << "\"\n"
    << "[savefile] \"" << fs::absolute(save_path).string() << "\"\n"
    << "[timestart] " << start
    << "\n"
    // Zoom, primary marker (the mismatch's, if any), then the named markers A, B, ... at
    // the frame ticks, and the mismatch's.
    << "*-" << n << ".000000 " << (w.has_mismatch ? w.mismatch_ps : w.start_ps);
  const size_t named = std::min<size_t>(w.ticks_ps.size(), w.has_mismatch ? 25 : 26);
  for (size_t i = 0; i < named; ++i) s << " " << w.ticks_ps[i];
  if (w.has_mismatch) s << " " << w.mismatch_ps;
  s << "\n";
  for (size_t i = 0; i < named; ++i) {
    s << "[markername] " << static_cast<char>('A' + i) << "frame " << w.first_frame + i
      << " tick\n";
  }
  if (w.has_mismatch) {
    s << "[markername] " << static_cast<char>('A' + named) << w.mismatch_label << "\n";
  }
  // The view's own lines, less those the run's replace and its comments.
  std::istringstream in(view.text);
  for (std::string line; std::getline(in, line);) {
    if (starts_with(line, "[*]") || starts_with(line, "[dumpfile") ||
        starts_with(line, "[savefile]") || starts_with(line, "[timestart]") ||
        starts_with(line, "[pos]") || starts_with(line, "[markername") || starts_with(line, "*"))
      continue;
    s << line << "\n";
  }
  return s.str();
}

std::vector<std::string> write_wave_saves(const SimOptions& opt,
                                          const std::vector<std::string>& trace_paths,
                                          const ClusterResult& r,
                                          const std::optional<Mismatch>& mismatch) {
  std::vector<std::string> written;
  if (trace_paths.empty()) return written;
  TraceWindow w;
  if (!trace_window(opt, r, &w)) {
    std::cout << "  no frame traced: --trace-frames starts at frame " << opt.trace_first
              << ", the run has " << opt.frames << "\n";
    return written;
  }
  for (size_t i = 0; i < trace_paths.size(); ++i) {
    const std::string& trace = trace_paths[i];
    TraceWindow tw = w;
    if (mismatch && mismatch->board >= 0 && i < opt.trace_boards.size() &&
        opt.trace_boards[i] == mismatch->board && mismatch->frame >= w.first_frame &&
        mismatch->frame <= w.last_frame) {
      tw.has_mismatch = true;
      tw.mismatch_ps = mismatch->time_ps;
      tw.mismatch_label = "mismatch: tile " + std::to_string(mismatch->tile) + " out at cycle " +
                          std::to_string(mismatch->cycle);
    }
    std::ostringstream line;  // not std::cout's own format, which later output uses
    line << "  trace " << trace << ", frames " << w.first_frame << " to " << w.last_frame << " ("
         << std::fixed << std::setprecision(3) << w.start_ps * 1e-9 << " to " << w.end_ps * 1e-9
         << " ms simulated), one save file per view:\n";
    std::cout << line.str();
    for (const WaveView& v : wave_views()) {
      const std::string path = save_path(trace, v.name);
      std::ofstream f(path);
      f << wave_save_text(v, trace, path, tw);
      f.close();
      if (!f) throw std::runtime_error("cannot write the save file " + path);
      std::cout << "    gtkwave " << path << "\n";
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace sepia
