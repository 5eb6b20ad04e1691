#include "window_sync.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include "byte_record.h"

namespace sepia {
namespace {

enum Kind : uint8_t { kSend, kAbsent };
constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

// A tile's pixels go only where something reads them: to the rank that owns its receiver
// (which posts it), and to every rank when booking reads them (Network::books_payload).
// Elsewhere a replica books a shell, its sizes alone (all wire_bytes needs), which it never
// posts (Network::resolve posts only to the endpoints it owns). Within one rank's blocks of
// boards most packets stay on their sender's rank: pixels to every rank made a window's
// records about 50 times larger (README, "Across processes and hosts").
void put_tile(ByteWriter& w, const Tile& t, bool pixels) {
  w.put<uint8_t>(pixels);
  w.put<int32_t>(t.frame);
  w.put<int32_t>(t.tile_id);
  w.put<uint32_t>(t.bits);
  w.put<int32_t>(t.src);
  w.put<int32_t>(t.seq);
  w.put<uint8_t>(t.absent);
  w.put<int32_t>(t.absent_from);
  w.put<int32_t>(t.absent_to);
  w.put<int32_t>(t.absent_retries);
  if (pixels) {
    w.put_vec(t.px);
    w.put_vec(t.z);
  } else {
    w.put<uint64_t>(t.px.size());
    w.put<uint64_t>(t.z.size());
  }
}

TilePtr get_tile(ByteReader& r) {
  const bool pixels = r.get<uint8_t>() != 0;
  auto t = std::make_shared<Tile>();
  t->frame = r.get<int32_t>();
  t->tile_id = r.get<int32_t>();
  t->bits = r.get<uint32_t>();
  t->src = r.get<int32_t>();
  t->seq = r.get<int32_t>();
  t->absent = r.get<uint8_t>() != 0;
  t->absent_from = r.get<int32_t>();
  t->absent_to = r.get<int32_t>();
  t->absent_retries = r.get<int32_t>();
  if (pixels) {
    t->px = r.get_vec<uint64_t>();
    t->z = r.get_vec<uint32_t>();
  } else {
    const auto px = r.get<uint64_t>(), z = r.get<uint64_t>();
    if (px > (uint64_t{1} << 24) || z > px) {
      throw std::runtime_error("rank exchange: a tile shell of " + std::to_string(px) + " pixels");
    }
    t->px.resize(px);
    t->z.resize(z);
  }
  return t;
}

}  // namespace

int smallest_active_tile(const ClusterFrame& cf) {
  int fewest = 0;
  for (int t : *cf.active) {
    const int n = cf.tile_pixels->at(static_cast<size_t>(t));
    if (fewest == 0 || n < fewest) fewest = n;
  }
  return fewest;
}

WindowSync::WindowSync(sc_core::sc_module_name name, Network& net, int boards, RankExchange& ranks,
                       int min_tile_pixels)
    : sc_module(name), net_(net), boards_(boards), ranks_(ranks) {
  if (min_tile_pixels < 1) {
    throw std::invalid_argument("window sync: a tile of " + std::to_string(min_tile_pixels) +
                                " pixels");
  }
  lookahead_ = net.lookahead(min_tile_pixels);
  if (lookahead_ == sc_core::SC_ZERO_TIME) {
    throw std::invalid_argument("window sync: the links are so fast that the lookahead is 0 ps");
  }
  SC_HAS_PROCESS(WindowSync);
  SC_THREAD(run);
  net_.set_window(this);
}

bool WindowSync::owns(int endpoint) const {
  return owner_of(endpoint, boards_, ranks_.size()) == ranks_.rank();
}

Network::Resolved WindowSync::transfer(TransferRequest q) {
  auto l = std::make_shared<Local>();
  l->q = std::move(q);
  pending_.push_back(l);
  sc_core::wait(l->done);
  return l->resolved;
}

void WindowSync::absent(int src, int dst, TilePtr marker) {
  absent_.push_back(Absent{sc_core::sc_time_stamp(), src, dst, std::move(marker)});
}

void WindowSync::bound_by(FrameSource& frames, const sc_core::sc_time& period) {
  frames_ = &frames;
  period_ = period;
  lookahead_ = sc_core::SC_ZERO_TIME;  // none yet: frame 0's tiles give the first
}

sc_core::sc_time WindowSync::length_from(const sc_core::sc_time& start) {
  if (!frames_) return lookahead_;
  // Every frame that can send before the window's end: those ticking by then. A longer
  // window than the last frame read allows can take in the next, which may shorten it.
  while (frames_read_ < frames_->frame_count() &&
         (lookahead_ == sc_core::SC_ZERO_TIME ||
          period_ * static_cast<double>(frames_read_) <= start + lookahead_)) {
    const int fewest = smallest_active_tile(*frames_->frame(frames_read_++));
    if (fewest == 0) continue;  // a frame with nothing to send
    const sc_core::sc_time l = net_.lookahead(fewest);
    if (lookahead_ == sc_core::SC_ZERO_TIME || l < lookahead_) lookahead_ = l;
  }
  if (lookahead_ == sc_core::SC_ZERO_TIME) return net_.lookahead();  // no frame sends at all
  return lookahead_;
}

void WindowSync::run() {
  using namespace sc_core;
  // Every rank starts at 0 with work to do; each window's exchange then says when the next
  // starts (exchange's return), so a window costs one collective (two with sends).
  uint64_t start = 0;
  while (start != kNever) {
    const sc_time s = sc_time::from_value(start);
    const sc_time end = s + length_from(s);
    wait(end - sc_time_stamp());
    start = exchange(end);
    ++windows_;
  }
  // Nothing left on any rank: the run ends.
}

uint64_t WindowSync::exchange(const sc_core::sc_time& end) {
  using namespace sc_core;
  using clock = std::chrono::steady_clock;
  const clock::time_point t0 = clock::now();
  // This window's records (a process that ran before this one at `end` belongs to the next).
  std::vector<std::shared_ptr<Local>> mine, later;
  for (auto& l : pending_) (l->q.at < end ? mine : later).push_back(std::move(l));
  pending_ = std::move(later);
  std::vector<Absent> markers, markers_later;
  for (auto& a : absent_) (a.at < end ? markers : markers_later).push_back(std::move(a));
  absent_ = std::move(markers_later);
  // This rank's next activity but for what this window's bookings wake (its blocked
  // senders): now if anything is runnable or already recorded, else its next timed event.
  uint64_t next = kNever;
  if (!pending_.empty() || !absent_.empty() || sc_pending_activity_at_current_time()) {
    next = end.value();
  } else if (sc_pending_activity()) {
    next = (end + sc_time_to_pending_activity()).value();
  }

  ByteWriter w;
  for (const auto& l : mine) {
    w.put<uint8_t>(kSend);
    w.put<uint64_t>(l->q.at.value());
    w.put<int32_t>(l->q.src);
    w.put<int32_t>(l->q.dst);
    w.put<int32_t>(l->q.attempt);
    put_tile(w, *l->q.tile, !owns(l->q.dst) || net_.books_payload());
  }
  for (const auto& a : markers) {
    w.put<uint8_t>(kAbsent);
    w.put<uint64_t>(a.at.value());
    w.put<int32_t>(a.src);
    w.put<int32_t>(a.dst);
    w.put<int32_t>(0);
    put_tile(w, *a.marker, true);  // to another rank's board
  }
  const clock::time_point t1 = clock::now();
  const RankExchange::Gathered g = ranks_.allgather(next, w.bytes);
  const clock::time_point t2 = clock::now();
  cost_.collectives += static_cast<uint64_t>(g.collectives);
  cost_.bytes_sent += g.sent;
  cost_.collective_seconds += std::chrono::duration<double>(t2 - t1).count();
  const std::vector<std::vector<uint8_t>>& all = g.bytes;
  // The next window starts at the earliest activity of any rank, or at the first release of
  // a sender booked now (every rank books every send: the same on all); a booking's other
  // effects (delivery, answer) come after its sender's release.
  uint64_t start = *std::min_element(g.heads.begin(), g.heads.end());

  // Every rank's records, in rank order and each rank's call order; this rank's keep their
  // senders (and their tiles, shared as an unwindowed run shares them).
  struct Entry {
    Kind kind;
    TransferRequest q;
    std::shared_ptr<Local> local;
  };
  std::vector<Entry> entries;
  for (int r = 0; r < static_cast<int>(all.size()); ++r) {
    if (r == ranks_.rank()) {
      for (auto& l : mine) entries.push_back(Entry{kSend, l->q, l});
      for (auto& a : markers) {
        entries.push_back(Entry{kAbsent, TransferRequest{a.at, a.src, a.dst, 0, a.marker}, {}});
      }
      continue;
    }
    ByteReader rd(all[static_cast<size_t>(r)]);
    while (!rd.done()) {
      Entry e;
      e.kind = static_cast<Kind>(rd.get<uint8_t>());
      e.q.at = sc_time::from_value(rd.get<uint64_t>());
      e.q.src = rd.get<int32_t>();
      e.q.dst = rd.get<int32_t>();
      e.q.attempt = rd.get<int32_t>();
      e.q.tile = get_tile(rd);
      entries.push_back(std::move(e));
    }
  }
  // The canonical order: time, then sender; a sender's own sends stay in its call order.
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.q.at != b.q.at) return a.q.at < b.q.at;
    return a.q.src < b.q.src;
  });
  const sc_time now = sc_time_stamp();
  for (Entry& e : entries) {
    if (e.kind == kAbsent) {
      start = std::min<uint64_t>(start, now.value());  // posted now
      if (owns(e.q.dst)) {
        ++remote_absent_;
        net_.post_absent(e.q.dst, std::move(e.q.tile));
      }
      continue;
    }
    const Network::Resolved r = net_.resolve(e.q);
    if (r.leaves < now) {
      throw std::logic_error("window sync: a packet of " + std::to_string(e.q.src) + " -> " +
                             std::to_string(e.q.dst) + " left at " + r.leaves.to_string() +
                             ", before its window's end " + now.to_string() +
                             " (the lookahead is too long)");
    }
    start = std::min<uint64_t>(start, r.leaves.value());
    if (e.local) {
      e.local->resolved = r;
      e.local->done.notify(r.leaves - now);
    }
  }
  cost_.booking_seconds += std::chrono::duration<double>(clock::now() - t2 + (t1 - t0)).count();
  return start;
}

}  // namespace sepia
