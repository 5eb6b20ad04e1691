#include "tile_mailbox.h"

namespace sepia {

TileMailbox::TileMailbox(sc_core::sc_module_name name) : sc_module(name), arrived_("arrived") {}

void TileMailbox::post(TilePtr tile, const sc_core::sc_time& arrival) {
  const Key key{tile->frame, tile->tile_id};
  if (pending_.count(key)) {
    ++duplicates_;  // flagged, never paired twice
    return;
  }
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const sc_core::sc_time at = arrival > now ? arrival : now;
  pending_.emplace(key, Entry{std::move(tile), at});
  arrived_.notify(at - now);
}

TilePtr TileMailbox::try_take(int frame, int tile_id) {
  auto it = pending_.find(Key{frame, tile_id});
  if (it == pending_.end() || it->second.arrival > sc_core::sc_time_stamp()) return nullptr;
  TilePtr t = std::move(it->second.tile);
  pending_.erase(it);
  return t;
}

TilePtr TileMailbox::take(int frame, int tile_id) {
  const Key key{frame, tile_id};
  for (;;) {
    auto it = pending_.find(key);
    if (it != pending_.end() && it->second.arrival <= sc_core::sc_time_stamp()) {
      TilePtr t = std::move(it->second.tile);
      pending_.erase(it);
      return t;
    }
    sc_core::wait(arrived_.default_event());
  }
}

}  // namespace sepia
