#include "timeline.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace sepia {

namespace {

const char* group_name(Timeline::Group g) {
  switch (g) {
    case Timeline::kHosts:
      return "hosts (render, DMA)";
    case Timeline::kBoards:
      return "boards (frame, tiles transmitted)";
    case Timeline::kLinks:
      return "network links";
    case Timeline::kDisplay:
      return "display";
  }
  return "?";
}

double us(const sc_core::sc_time& t) { return t.to_seconds() * 1e6; }

// A metadata ("M") event naming or ordering a process (tid < 0) or a track.
std::string metadata(const char* name, int pid, int tid, nlohmann::json args) {
  nlohmann::json e{{"ph", "M"}, {"name", name}, {"pid", pid}, {"args", std::move(args)}};
  if (tid >= 0) e["tid"] = tid;
  return e.dump();
}

}  // namespace

Timeline::Timeline(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw std::runtime_error("cannot write timeline " + path);
  out_ << "[";
  for (const Group g : {kHosts, kBoards, kLinks, kDisplay}) {
    const int pid = static_cast<int>(g);
    event(metadata("process_name", pid, -1, {{"name", group_name(g)}}));
    event(metadata("process_sort_index", pid, -1, {{"sort_index", pid}}));
  }
}

Timeline::~Timeline() {
  out_ << "\n]\n";
  out_.close();
}

void Timeline::event(const std::string& json) {
  out_ << (first_ ? "\n" : ",\n") << json;
  first_ = false;
}

int Timeline::track(Group group, const std::string& name) {
  const auto key = std::make_pair(static_cast<int>(group), name);
  const auto it = tracks_.find(key);
  if (it != tracks_.end()) return it->second;
  const int id = static_cast<int>(tracks_.size()) + 1;
  tracks_.emplace(key, id);
  group_of_[id] = static_cast<int>(group);
  event(metadata("thread_name", static_cast<int>(group), id, {{"name", name}}));
  event(metadata("thread_sort_index", static_cast<int>(group), id, {{"sort_index", id}}));
  return id;
}

void Timeline::span(int track, const char* name, const sc_core::sc_time& start,
                    const sc_core::sc_time& end, int frame, int tile) {
  nlohmann::json e{{"ph", "X"},
                   {"name", name},
                   {"pid", group_of_.at(track)},
                   {"tid", track},
                   {"ts", us(start)},
                   {"dur", us(end > start ? end - start : sc_core::SC_ZERO_TIME)}};
  if (frame >= 0) e["args"]["frame"] = frame;
  if (tile >= 0) e["args"]["tile"] = tile;
  event(e.dump());
  ++spans_;
}

}  // namespace sepia
