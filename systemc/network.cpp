#include "network.h"

#include <stdexcept>

namespace sepia {
namespace {

enum LinkKind { kEndpointUp, kEndpointDown, kSwitchUp, kSwitchDown, kCable };

int digit(long v, int i, int k) {
  for (int j = 0; j < i; ++j) v /= k;
  return static_cast<int>(v % k);
}

long set_digit(long v, int i, int k, int d) {
  long p = 1;
  for (int j = 0; j < i; ++j) p *= k;
  return v - digit(v, i, k) * p + d * p;
}

}  // namespace

Network::Network(sc_core::sc_module_name name, int boards, const NetworkConfig& cfg)
    : sc_module(name), inbox("inbox"), cfg_(cfg), endpoints_(boards + 1) {
  if (boards < 1) throw std::invalid_argument("network: need at least one board");
  if (cfg_.switched) {
    long capacity = cfg_.ports_down;
    while (capacity < endpoints_) {
      capacity *= cfg_.ports_down;
      ++levels_;
    }
  }
  inbox.init(static_cast<size_t>(endpoints_));
  for (int e = 0; e < endpoints_; ++e) {
    mailboxes_.push_back(std::make_unique<TileMailbox>(("mailbox" + std::to_string(e)).c_str()));
    inbox[static_cast<size_t>(e)].bind(*mailboxes_.back());
  }
}

// Endpoint p has n base-k digits d0..d(n-1); its leaf switch's word is d1..d(n-1). Going
// up from level l changes word digit l, chosen as the destination's digit l (D-mod-k);
// going down from level l sets word digit l-1 to the destination's digit l. Links below
// different destinations are disjoint above the leaf, so a permutation (each board sends
// one stream, each receives one) meets contention only where routes truly share links.
std::vector<Network::LinkKey> Network::route(int src, int dst) const {
  std::vector<LinkKey> path;
  if (!cfg_.switched) {
    if (dst != src + 1) {
      throw std::logic_error("chain topology: endpoint " + std::to_string(src) +
                             " has no cable to " + std::to_string(dst));
    }
    path.emplace_back(kCable, 0, src, 0);
    return path;
  }
  const int k = cfg_.ports_down;
  int top = 0;  // levels to climb: the highest differing digit above d0
  for (int i = 1; i < levels_; ++i) {
    if (digit(src, i, k) != digit(dst, i, k)) top = i;
  }
  long word = src / k;
  path.emplace_back(kEndpointUp, 0, src, 0);
  for (int l = 0; l < top; ++l) {
    const int port = digit(dst, l, k);
    path.emplace_back(kSwitchUp, l, word, port);
    word = set_digit(word, l, k, port);
  }
  for (int l = top; l > 0; --l) {
    path.emplace_back(kSwitchDown, l, word, digit(dst, l, k));
    word = set_digit(word, l - 1, k, digit(dst, l, k));
  }
  path.emplace_back(kEndpointDown, 0, dst, 0);
  return path;
}

void Network::send(int src, int dst, TilePtr tile) {
  if (src < 0 || src >= endpoints_ || dst < 0 || dst >= endpoints_ || src == dst) {
    throw std::logic_error("network: bad route " + std::to_string(src) + " -> " +
                           std::to_string(dst));
  }
  const auto path = route(src, dst);
  const uint64_t bytes = wire_bytes(*tile);
  const sc_core::sc_time ser(static_cast<double>(bytes) / cfg_.link_bytes_per_second,
                             sc_core::SC_SEC);
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  sc_core::sc_time start = now;
  for (const auto& key : path) {
    const Link& l = links_[key];
    if (l.free_at > start) start = l.free_at;
  }
  if (start > now) ++contention_waits_;
  for (const auto& key : path) {
    Link& l = links_[key];
    l.free_at = start + ser;
    l.busy += ser;
    if (timeline_) {
      if (l.track < 0) l.track = timeline_->track(Timeline::kLinks, link_name(key));
      timeline_->span(l.track, "packet", start, start + ser, tile->frame, tile->tile_id);
    }
  }
  ++packets_;
  const int switches = static_cast<int>(path.size()) - 1;
  const sc_core::sc_time setup =
      cfg_.switched ? cfg_.switch_latency * static_cast<double>(switches) : cfg_.switch_latency;
  mailboxes_[static_cast<size_t>(dst)]->post(std::move(tile), start + ser + setup);
  sc_core::wait(start + ser - now);
}

std::string Network::link_name(const LinkKey& key) {
  const auto& [kind, level, word, port] = key;
  switch (kind) {
    case kEndpointUp:
      return "endpoint " + std::to_string(word) + " up";
    case kEndpointDown:
      return "endpoint " + std::to_string(word) + " down";
    case kSwitchUp:
      return "switch L" + std::to_string(level) + "." + std::to_string(word) + " up port " +
             std::to_string(port);
    case kSwitchDown:
      return "switch L" + std::to_string(level) + "." + std::to_string(word) + " down port " +
             std::to_string(port);
    default:
      return "cable " + std::to_string(word);
  }
}

sc_core::sc_time Network::busiest_link_time() const {
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  for (const auto& [key, l] : links_) {
    if (l.busy > t) t = l.busy;
  }
  return t;
}

}  // namespace sepia
