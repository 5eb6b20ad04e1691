#include "tile_mailbox.h"

#include <string>

namespace sepia {

TileMailbox::TileMailbox(sc_core::sc_module_name name) : sc_module(name), arrived_("arrived") {}

void TileMailbox::post(TilePtr tile, const sc_core::sc_time& arrival) {
  const Key key{tile->frame, tile->tile_id};
  if (pending_.count(key)) {
    // Every sender posts a (frame, tile) once: a second one would be paired twice.
    SC_REPORT_ERROR(name(), ("tile " + std::to_string(key.second) + " of frame " +
                             std::to_string(key.first) + " posted twice")
                                .c_str());  // throws: SystemC's action for errors
  }
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const sc_core::sc_time at = arrival > now ? arrival : now;
  pending_.emplace(key, Entry{std::move(tile), at});
  arrived_.notify(at - now);
}

void TileMailbox::wake_at(const sc_core::sc_time& at) {
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  arrived_.notify(at > now ? at - now : sc_core::SC_ZERO_TIME);
}

TilePtr TileMailbox::try_take(int frame, int tile_id, sc_core::sc_time* arrival) {
  auto it = pending_.find(Key{frame, tile_id});
  if (it == pending_.end() || it->second.arrival > sc_core::sc_time_stamp()) return nullptr;
  if (arrival) *arrival = it->second.arrival;
  TilePtr t = std::move(it->second.tile);
  pending_.erase(it);
  return t;
}

TilePtr TileMailbox::take(int frame, int tile_id, sc_core::sc_time* arrival) {
  for (;;) {
    if (TilePtr t = try_take(frame, tile_id, arrival)) return t;
    sc_core::wait(arrived_.default_event());
  }
}

}  // namespace sepia
