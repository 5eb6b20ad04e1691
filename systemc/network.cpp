#include "network.h"

#include <algorithm>
#include <stdexcept>

#include "sepia_packet.h"
#include "window_sync.h"

namespace sepia {
namespace {

enum LinkKind { kEndpointUp, kEndpointDown, kSwitchUp, kSwitchDown, kCable, kCableBack };
// Fabric Y's links are fabric X's kinds plus this (X keeps the names it always had).
constexpr int kFabricY = 8;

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
  damaged_.resize(static_cast<size_t>(endpoints_));
  damaged_total_.assign(static_cast<size_t>(endpoints_), 0);
  rtl_rx_.assign(static_cast<size_t>(endpoints_), false);
  duplicates_total_.assign(static_cast<size_t>(endpoints_), 0);
  last_accepted_.resize(static_cast<size_t>(endpoints_));
  for (int e = 0; e < endpoints_; ++e) damaged_ev_.push_back(std::make_unique<sc_core::sc_event>());
}

void Network::queue_damaged(int dst, DamagedPacket d) {
  auto& q = damaged_[static_cast<size_t>(dst)];
  const sc_core::sc_time arrival = d.arrival;
  const auto at = std::upper_bound(
      q.begin(), q.end(), arrival,
      [](const sc_core::sc_time& t, const DamagedPacket& p) { return t < p.arrival; });
  q.insert(at, std::move(d));
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  damaged_ev_[static_cast<size_t>(dst)]->notify(arrival > now ? arrival - now
                                                              : sc_core::SC_ZERO_TIME);
}

// Endpoint p has n base-k digits d0..d(n-1); its leaf switch's word is d1..d(n-1). Going
// up from level l changes word digit l, chosen as the destination's digit l (D-mod-k);
// going down from level l sets word digit l-1 to the destination's digit l. Links below
// different destinations are disjoint above the leaf, so a permutation (each board sends
// one stream, each receives one) meets contention only where routes truly share links.
std::vector<Network::LinkKey> Network::route(int src, int dst, int fabric) const {
  std::vector<LinkKey> path = route(src, dst);
  if (fabric) {
    for (auto& key : path) std::get<0>(key) += kFabricY;
  }
  return path;
}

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

// A chain's cables are full duplex: an answer goes back on the cable's other direction.
std::vector<Network::LinkKey> Network::ack_route(int src, int dst, int fabric) const {
  if (!cfg_.switched) return {LinkKey(kCableBack + (fabric ? kFabricY : 0), 0, dst, 0)};
  return route(src, dst, fabric);
}

void Network::fail(const Failure& f) {
  if (f.kind == Failure::kSwitch && !cfg_.switched) {
    throw std::invalid_argument("--fail switch: a daisy chain has no switches");
  }
  if (f.kind == Failure::kLink && (f.index < 0 || f.index >= endpoints_)) {
    throw std::invalid_argument("--fail link: endpoint " + std::to_string(f.index) +
                                " does not exist (endpoints 0.." + std::to_string(endpoints_ - 1) +
                                ", the last the display)");
  }
  if (f.kind == Failure::kSwitch && (f.level >= levels_ || f.index < 0)) {
    throw std::invalid_argument("--fail switch: L" + std::to_string(f.level) + "." +
                                std::to_string(f.index) + " is not a switch of this network (" +
                                std::to_string(levels_) + " level(s))");
  }
  dead_.push_back(f);
}

// Whether a component on the path is dead for a packet of `frame`. A switch is on the path
// if a link leaves it (or, at the leaves, an endpoint's link meets it).
bool Network::path_dead(const std::vector<LinkKey>& path, int fabric, int frame) const {
  const int k = cfg_.ports_down;
  for (const Failure& f : dead_) {
    if (f.frame > frame || f.fabric != fabric) continue;
    if (f.kind == Failure::kFabric) return true;
    for (const auto& [kind_f, level, word, port] : path) {
      const int kind = kind_f % kFabricY;
      (void)port;
      if (f.kind == Failure::kLink &&
          (kind == kEndpointUp || kind == kEndpointDown || kind == kCable || kind == kCableBack) &&
          word == f.index) {
        return true;
      }
      if (f.kind == Failure::kSwitch) {
        const bool endpoint = kind == kEndpointUp || kind == kEndpointDown;
        const int l = endpoint ? 0 : level;
        const long w = endpoint ? word / k : word;
        if (l == f.level && w == f.index) return true;
      }
    }
  }
  return false;
}

sc_core::sc_time Network::reserve(const std::vector<LinkKey>& path, const sc_core::sc_time& at,
                                  const sc_core::sc_time& ser, const char* what, int frame,
                                  int tile, bool ack) {
  sc_core::sc_time start = at;
  for (const auto& key : path) {
    const Link& l = links_[key];
    if (!ack && l.free_at > start) start = l.free_at;
  }
  for (const auto& key : path) {
    Link& l = links_[key];
    if (!ack) l.free_at = start + ser;
    l.busy += ser;
    if (timeline_) {
      if (l.track < 0) l.track = timeline_->track(Timeline::kLinks, link_name(key));
      timeline_->span(l.track, what, start, start + ser, frame, tile);
    }
  }
  return start;
}

sc_core::sc_time Network::setup(const std::vector<LinkKey>& path) const {
  const int switches = static_cast<int>(path.size()) - 1;
  return cfg_.switched ? cfg_.switch_latency * static_cast<double>(switches) : cfg_.switch_latency;
}

// An answer is a packet of a header and the CRC trailer, no payload, in link words of the
// run's width.
sc_core::sc_time Network::ack_ser(unsigned bits) const {
  const double bytes = static_cast<double>(packet::word_bytes(bits) * (packet::kHeaderWords + 1));
  return sc_core::sc_time(bytes / cfg_.link_bytes_per_second, sc_core::SC_SEC);
}

sc_core::sc_time Network::lookahead(int min_tile_pixels) const {
  // A pixel is at least one word (two in a depth frame) of at least 8-bit channels.
  const double bytes =
      static_cast<double>(packet::word_bytes(8) * (packet::kHeaderWords + min_tile_pixels + 1));
  return sc_core::sc_time(bytes / cfg_.link_bytes_per_second, sc_core::SC_SEC);
}

void Network::send(int src, int dst, TilePtr tile) { transfer(src, dst, std::move(tile), 0); }

TransferResult Network::transfer(int src, int dst, TilePtr tile, int attempt) {
  if (src < 0 || src >= endpoints_ || dst < 0 || dst >= endpoints_ || src == dst) {
    throw std::logic_error("network: bad route " + std::to_string(src) + " -> " +
                           std::to_string(dst));
  }
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  // Windowed (window_sync.h): booked with every rank's sends of the window, at its end.
  Resolved r;
  if (window_) {
    r = window_->transfer(TransferRequest{now, src, dst, attempt, std::move(tile)});
  } else {
    r = resolve(TransferRequest{now, src, dst, attempt, std::move(tile)});
    sc_core::wait(r.leaves - now);  // the packet has left
  }
  return r.rtl_nack ? finish_rtl_nack(*r.rtl_nack) : r.result;
}

// Unanswered (the packet or its answer lost): the sender's timer fires, and the path
// moves to the other fabric.
void Network::time_out_on(int frame, int& fabric, const sc_core::sc_time& start,
                          TransferResult& r) {
  DeliveryCounts& faulty = faults_[frame];
  ++totals_.timeouts;
  ++faulty.timeouts;
  if (cfg_.fabrics == 2) {
    fabric ^= 1;
    ++totals_.failovers;
    ++faulty.failovers;
  }
  r.outcome = TransferResult::kTimeout;
  r.answer_at = start + cfg_.faults.ack_timeout;
}

// A damaged packet to an rtl receiver, once it has left: the sender acts on the answer its
// RTL gives, if it gives one by the sender's timeout.
TransferResult Network::finish_rtl_nack(const RtlNack& n) {
  DeliveryCounts& c = totals_;
  DeliveryCounts& faulty = faults_[n.frame];
  int& fabric = fabric_of_[{n.src, n.dst}];
  TransferResult r;
  auto time_out = [&]() { time_out_on(n.frame, fabric, n.start, r); };
  Waiter& w = *n.waiter;
  // The timer runs from the packet's start on its link, but not while the receiver's link
  // held it at the sender for want of a receive slot (flow control: ServerNet-II's link
  // holds a packet the next hop has no room for; the timer covers the answer). Not yet
  // taken by the deadline: the sender waits until it is, then gives its answer the rest.
  for (;;) {
    if (w.answered) break;
    sc_core::sc_time deadline = n.start + cfg_.faults.ack_timeout;
    if (w.taken && w.taken_at > n.arrival) deadline += w.taken_at - n.arrival;
    const sc_core::sc_time t = sc_core::sc_time_stamp();
    if (deadline > t) {
      sc_core::wait(deadline - t, w.answered_event);
    } else if (!w.taken && !stopped_.count(n.dst)) {
      sc_core::wait(w.answered_event);  // answered, taken, or its receiver stopped
    } else {
      break;
    }
  }
  if (!w.answered) {
    ++rtl_late_;  // the RTL said nothing in time: to the sender, a lost answer
    if (n.answer_lost) {
      ++c.nacks_lost;
      ++faulty.nacks_lost;
    }
    time_out();
    return r;
  }
  ++rtl_acted_on_;
  if (!w.nack && !n.answer_lost) {
    r.outcome = TransferResult::kAck;  // the RTL took it (against golden: a mismatch)
    r.answer_at = w.at;
    return r;
  }
  if (n.answer_lost) {
    ++c.nacks_lost;
    ++faulty.nacks_lost;
    time_out();
    return r;
  }
  r.outcome = TransferResult::kNack;
  if (cfg_.acks) {
    const auto back = ack_route(n.dst, n.src, fabric);
    const sc_core::sc_time a = reserve(back, w.at, ack_ser(n.bits), "nack", n.frame, n.tile, true);
    r.answer_at = a + ack_ser(n.bits) + setup(back);
  } else {
    r.answer_at = w.at;
  }
  return r;
}

bool Network::owns(int endpoint) const { return !window_ || window_->owns(endpoint); }

// Everything a send changes, computed as at q.at: the links it books, the answer, the
// delivery; the sender is held until `leaves` by the caller.
Network::Resolved Network::resolve(TransferRequest q) {
  const int src = q.src, dst = q.dst, attempt = q.attempt;
  TilePtr tile = std::move(q.tile);
  const sc_core::sc_time now = q.at;
  Resolved out;
  // The path's fabric: X, until a timeout on it moves the path to the other (ServerNet-II's
  // failover); the sender's packets follow in order, so the same at every fidelity level.
  int& fabric = fabric_of_[{src, dst}];
  const auto path = route(src, dst, fabric);
  const uint64_t bytes = wire_bytes(*tile);
  const sc_core::sc_time ser(static_cast<double>(bytes) / cfg_.link_bytes_per_second,
                             sc_core::SC_SEC);
  const sc_core::sc_time start = reserve(path, now, ser, "packet", tile->frame, tile->tile_id);
  out.leaves = start + ser;
  if (start > now) ++contention_waits_;
  // Totals for every packet; by frame only what went wrong (a long run keeps no per-frame
  // record of its clean frames).
  DeliveryCounts& c = totals_;
  const int frame = tile->frame;  // (tile is moved into the mailbox below)
  auto faulty = [&, frame]() -> DeliveryCounts& { return faults_[frame]; };
  ++c.attempts;
  if (attempt > 0) {
    ++c.retries;
    ++faulty().retries;
  }
  const sc_core::sc_time arrival = start + ser + setup(path);
  const LinkFault fault =
      link_fault(cfg_.faults, src, dst, tile->frame, tile->tile_id, attempt, bytes * 8);
  TransferResult r;
  auto time_out = [&]() { time_out_on(frame, fabric, start, r); };
  const auto st = stalled_.find(dst);
  const bool dead = !dead_.empty() && path_dead(path, fabric, tile->frame);
  if (fault.dropped || dead || (st != stalled_.end() && tile->frame >= st->second)) {
    time_out();
    out.result = r;
    return out;
  }
  const int seq = tile->seq & 0xff;
  const unsigned answer_words = packet::kHeaderWords + 1;
  const LinkFault af = answer_fault(cfg_.faults, dst, src, tile->frame, tile->tile_id, attempt,
                                    uint64_t{packet::word_bytes(tile->bits)} * answer_words * 8);
  const bool answer_lost = af.dropped || !af.flipped_bits.empty();
  const bool rtl = rtl_rx_[static_cast<size_t>(dst)];
  const auto key = std::make_tuple(dst, src, tile->frame, tile->tile_id, seq);
  ++c.acks;  // every packet that arrives is answered
  if (!fault.flipped_bits.empty()) {
    // The receiver checks the packet as the links left it.
    packet::Header h;
    h.source = static_cast<uint8_t>(src);
    h.destination = static_cast<uint8_t>(dst);
    h.frame = static_cast<uint32_t>(tile->frame);
    h.tile = static_cast<uint16_t>(tile->tile_id);
    const std::vector<uint64_t> payload = payload_words(*tile);  // a depth frame: 2 a pixel
    h.length = static_cast<uint16_t>(payload.size());
    h.seq = static_cast<uint8_t>(seq);
    std::vector<uint64_t> words = packet::build(h, payload, tile->bits);
    apply_flips(words, fault.flipped_bits, 4 * tile->bits);
    const packet::Parsed parsed = packet::parse(words, tile->bits);
    if (parsed.error != packet::Error::kNone) {
      ++c.crc_errors;
      ++faulty().crc_errors;
      ++c.nacks;
      ++faulty().nacks;
      if (owns(dst)) queue_damaged(dst, DamagedPacket{arrival, src, tile, fault.flipped_bits});
      ++damaged_total_[static_cast<size_t>(dst)];
      std::shared_ptr<Waiter> waiter;
      if (rtl) {
        waiter = std::make_shared<Waiter>();
        expect_[key].push_back(Expect{true, waiter});
      } else {
        if (cfg_.record_answers)
          answers_.push_back({dst, src, tile->frame, tile->tile_id, seq, true});
      }
      // The NACK leaves the receiver once the packet's trailer is checked: a model receiver
      // a word a clock after its arrival; an rtl one when its sepia_net_rx answers, which the
      // sender waits for up to its timeout, once the packet has left (finish_rtl_nack; the
      // wrapper clocks a receiver with a packet to answer whatever else the board is doing:
      // BoardRtl::serve_rx).
      if (waiter) {
        out.rtl_nack = std::make_shared<RtlNack>(
            RtlNack{waiter, src, dst, tile->frame, tile->tile_id, tile->bits, start, arrival,
                    answer_lost});
        return out;
      }
      const sc_core::sc_time leaves =
          arrival + cfg_.rx_word_time * static_cast<double>(words.size());
      if (answer_lost) {
        ++c.nacks_lost;
        ++faulty().nacks_lost;
        time_out();
        out.result = r;
        return out;
      }
      r.outcome = TransferResult::kNack;
      if (cfg_.acks) {
        const auto back = ack_route(dst, src, fabric);
        const sc_core::sc_time a =
            reserve(back, leaves, ack_ser(tile->bits), "nack", tile->frame, tile->tile_id, true);
        r.answer_at = a + ack_ser(tile->bits) + setup(back);
      } else {
        r.answer_at = leaves;
      }
      out.result = r;
      return out;
    }
    // CRC-32 missed it (about 2^-32 of multi-bit errors): delivered as the links left it.
    auto t = std::make_shared<Tile>(*tile);
    set_payload_words(*t, parsed.payload, !tile->z.empty());  // 4W-bit words, as the pixels
    tile = t;
  }
  // Intact: a new packet, or a resend of the last one this receiver accepted (its ACK was
  // lost), which it drops and ACKs again. Either way an ACK.
  Accepted& last = last_accepted_[static_cast<size_t>(dst)];
  const int frame24 = static_cast<int>(static_cast<uint32_t>(tile->frame) & packet::kFrameMask);
  const bool duplicate = last.valid && last.src == src && last.seq == seq &&
                         last.frame == frame24 && last.tile == tile->tile_id;
  if (rtl) {
    expect_[key].push_back(Expect{false, nullptr});
  } else {
    if (cfg_.record_answers) answers_.push_back({dst, src, tile->frame, tile->tile_id, seq, false});
  }
  // Queued with nothing, an ACK's time on the links is known now (it leaves at arrival).
  if (cfg_.acks)
    reserve(ack_route(dst, src, fabric), arrival, ack_ser(tile->bits), "ack", -1, -1, true);
  if (duplicate) {
    ++c.duplicates;
    ++faulty().duplicates;
    ++duplicates_total_[static_cast<size_t>(dst)];
    // An rtl receiver's net_rx must see it, drop it and ACK it again.
    if (owns(dst)) queue_damaged(dst, DamagedPacket{arrival, src, tile, {}});
  } else {
    ++c.packets;
    last = Accepted{true, src, seq, frame24, tile->tile_id};
    if (owns(dst)) mailboxes_[static_cast<size_t>(dst)]->post(std::move(tile), arrival);
  }
  if (answer_lost) {
    ++c.acks_lost;
    ++faulty().acks_lost;
    // The receiver has it: should the sender give it up, it is not absent (tile_absent).
    accepted_unacked_.insert(key);
    time_out();
    out.result = r;
    return out;
  }
  r.answer_at = arrival;
  out.result = r;
  return out;
}

void Network::tile_absent(int src, int dst, TilePtr tile, int retries) {
  if (!tile->absent) {
    // Given up: unless the receiver accepted it after all (only its ACKs were lost), the
    // tile will not come, and the receiver is told so in its place.
    if (accepted_unacked_.erase(std::make_tuple(dst, src, tile->frame, tile->tile_id, tile->seq))) {
      return;
    }
    auto m = std::make_shared<Tile>();
    m->frame = tile->frame;
    m->tile_id = tile->tile_id;
    m->bits = tile->bits;
    m->src = src;
    m->absent = true;
    m->absent_from = src;
    m->absent_to = dst;
    m->absent_retries = retries;
    tile = std::move(m);
  }
  if (!owns(dst)) {
    window_->absent(src, dst, std::move(tile));  // to the rank that owns dst
    return;
  }
  post_absent(dst, std::move(tile));
}

void Network::post_absent(int dst, TilePtr marker) {
  mailboxes_[static_cast<size_t>(dst)]->post(std::move(marker), sc_core::sc_time_stamp());
}

void Network::answers_from_rtl(int endpoint) { rtl_rx_.at(static_cast<size_t>(endpoint)) = true; }

void Network::rtl_answer(int endpoint, const RxAnswerAt& a) {
  if (cfg_.record_answers)
    answers_.push_back({endpoint, a.src, a.frame, a.tile, a.seq & 0xff, a.nack});
  const ExpectAt at = find_expect(endpoint, a, [](const Expect&) { return true; });
  if (!at.found) {
    ++answer_mismatches_;  // an answer to a packet the network never delivered
    return;
  }
  const Expect e = *at.attempt;
  at.packet->second.erase(at.attempt);
  if (at.packet->second.empty()) expect_.erase(at.packet);
  if (e.nack != a.nack) ++answer_mismatches_;
  if (e.waiter) {
    e.waiter->answered = true;
    e.waiter->nack = a.nack;
    e.waiter->at = a.at;
    e.waiter->answered_event.notify(sc_core::SC_ZERO_TIME);
  }
}

Network::ExpectAt Network::find_expect(int endpoint, const RxAnswerAt& a,
                                       bool (*pick)(const Expect&)) {
  ExpectAt at;
  at.packet = expect_.find(std::make_tuple(endpoint, a.src, a.frame, a.tile, a.seq & 0xff));
  if (at.packet == expect_.end()) return at;
  for (auto e = at.packet->second.begin(); e != at.packet->second.end(); ++e) {
    if (e->nack == a.damaged && pick(*e)) {
      at.attempt = e;
      at.found = true;
      return at;
    }
  }
  return at;
}

void Network::rtl_taken(int endpoint, const RxAnswerAt& a) {
  const ExpectAt at = find_expect(endpoint, a, [](const Expect& x) {
    return x.waiter && !x.waiter->taken && !x.waiter->answered;
  });
  if (!at.found) return;  // no sender waits for it
  Waiter& w = *at.attempt->waiter;
  w.taken = true;
  w.taken_at = a.at;
  w.answered_event.notify(sc_core::SC_ZERO_TIME);
}

void Network::stop_answering(int endpoint, int frame) {
  const auto it = stalled_.find(endpoint);
  if (it == stalled_.end() || it->second > frame) stalled_[endpoint] = frame;
  // A packet held for a slot of a board that hangs will never be taken: its timer runs
  // from its arrival after all (finish_rtl_nack).
  stopped_.insert(endpoint);
  for (auto& [key, q] : expect_) {
    if (std::get<0>(key) != endpoint) continue;
    for (Expect& e : q) {
      if (e.waiter) e.waiter->answered_event.notify(sc_core::SC_ZERO_TIME);
    }
  }
}

uint64_t Network::answers_pending() const {
  uint64_t n = 0;
  for (const auto& [key, q] : expect_) n += q.size();
  return n;
}

std::vector<Network::Answer> Network::answers() const {
  std::vector<Answer> a = answers_;
  std::sort(a.begin(), a.end());
  return a;
}

bool Network::next_damaged(int endpoint, sc_core::sc_time* at) const {
  const auto& q = damaged_.at(static_cast<size_t>(endpoint));
  if (q.empty()) return false;
  *at = q.front().arrival;
  return true;
}

std::vector<DamagedPacket> Network::take_damaged(int endpoint) {
  auto& q = damaged_.at(static_cast<size_t>(endpoint));
  std::vector<DamagedPacket> out;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  size_t n = 0;
  while (n < q.size() && q[n].arrival <= now) ++n;
  out.assign(q.begin(), q.begin() + static_cast<long>(n));
  q.erase(q.begin(), q.begin() + static_cast<long>(n));
  return out;
}

std::string Network::link_name(const LinkKey& key) {
  const auto& [kind_f, level, word, port] = key;
  if (kind_f >= kFabricY) {
    return "Y " + link_name(LinkKey(kind_f - kFabricY, level, word, port));
  }
  const int kind = kind_f;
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
    case kCableBack:
      return "cable " + std::to_string(word) + " back";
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
