// A timeline of simulated time, in the Chrome trace-event format that Perfetto
// (ui.perfetto.dev) and chrome://tracing open: one track for each host's rendering and
// DMA, each board's frames and transmitted tiles, each network link, and the display;
// each busy interval a span on its track (`--timeline FILE.json`). A user sees where a
// frame's latency goes and which resource bounds the rate.
//
// Events are written as they come (the file is a JSON array of "X" events with microsecond
// timestamps, after "M" events naming each track), so a run keeps nothing in memory for it;
// the destructor closes the array. Tracks are grouped as processes: hosts, boards, network
// links, display.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <systemc>

namespace sepia {

class Timeline {
 public:
  // std::runtime_error naming the file if it cannot be written.
  explicit Timeline(const std::string& path);
  ~Timeline();
  Timeline(const Timeline&) = delete;
  Timeline& operator=(const Timeline&) = delete;

  enum Group { kHosts = 1, kBoards, kLinks, kDisplay };
  // The track named `name` in `group`, made on first use.
  int track(Group group, const std::string& name);
  // A busy interval on a track; frame, tile < 0: none.
  void span(int track, const char* name, const sc_core::sc_time& start, const sc_core::sc_time& end,
            int frame, int tile = -1);
  uint64_t spans() const { return spans_; }
  const std::string& path() const { return path_; }

 private:
  void event(const std::string& json);

  std::string path_;
  std::ofstream out_;
  std::map<std::pair<int, std::string>, int> tracks_;
  std::map<int, int> group_of_;  // track -> group
  bool first_ = true;
  uint64_t spans_ = 0;
};

}  // namespace sepia
