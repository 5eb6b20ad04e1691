#include "board.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include "golden_blend.h"

namespace sepia {

Board::Board(sc_core::sc_module_name name, int id, const BoardTiming& timing)
    : sc_module(name),
      host("host"),
      net("net"),
      net_in("net_in"),
      tap("tap"),
      health("health"),
      timing_(timing),
      id_(id),
      regs_(id, timing.channel_bits),
      local_("local"),
      tx_("tx", kTxCredits) {
  SC_HAS_PROCESS(Board);
  SC_THREAD(run);
  SC_THREAD(transmit);
  host.register_b_transport(this, &Board::b_transport);
}

void Board::b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  if (delay > sc_core::SC_ZERO_TIME) {
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
  }
  regs::RegisterFile::Result r = regs_.transport(p);
  p.set_response_status(r.status);
  if (r.status != tlm::TLM_OK_RESPONSE) {
    last_error_ = std::move(r.error);
    return;
  }
  if (r.started) {
    started_.emplace_back(std::move(r.started), sc_core::sc_delta_count());
    started_event_.notify(sc_core::SC_ZERO_TIME);
  }
  if (r.local_tile) local_.post(std::move(r.local_tile), sc_core::sc_time_stamp());
}

void Board::set_timeline(Timeline* t) {
  timeline_ = t;
  if (!t) return;
  frame_track_ = t->track(Timeline::kBoards, "board " + std::to_string(id_));
  tx_track_ = t->track(Timeline::kBoards, "board " + std::to_string(id_) + " tx");
}

void Board::send(const FrameConfig& cfg, TilePtr t, const TileLeft& left,
                 const sc_core::sc_time& ready) {
  count_sent(cfg, t->tile_id);
  // The packet's sequence number: the transmitter's count of packets sent, mod 256. An rtl
  // board's sepia_net_tx stamped it (the wrapper read it off the packet): it must be this.
  const int seq = static_cast<int>(tx_seq_++ & 0xff);
  if (t->src == id_ && t->seq != seq) {
    SC_REPORT_ERROR(name(), ("the transmitter stamped sequence number " + std::to_string(t->seq) +
                             ", the driver expected " + std::to_string(seq))
                                .c_str());  // throws: SystemC's action for errors
  }
  if (t.use_count() == 1) {
    // Ours alone (made non-const by make_shared<Tile>): stamped in place, no pixel copy.
    Tile* own = const_cast<Tile*>(t.get());
    own->src = id_;
    own->seq = seq;
  } else {
    auto c = std::make_shared<Tile>(*t);
    c->src = id_;
    c->seq = seq;
    t = std::move(c);
  }
  if (tap.size() > 0) tap->tile_sent(id_, t, left);
  if (timeline_) {
    // The packet's words leave one a clock, the last at `ready` (or now).
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    const sc_core::sc_time end = ready > now ? ready : now;
    const uint64_t words =
        (cfg.depth ? 2u : 1u) * static_cast<uint64_t>(cfg.tile_size) * cfg.tile_size +
        timing_.packet_overhead_cycles;
    const sc_core::sc_time len = timing_.clock_period * static_cast<double>(words);
    timeline_->span(tx_track_, "packet out", end > len ? end - len : sc_core::SC_ZERO_TIME, end,
                    cfg.frame, t->tile_id);
  }
  // A full queue holds the board (its next hop is back-pressured); the fidelity level may
  // use the time (BoardRtl: its receiver still answers).
  const bool held = tx_.num_free() == 0;
  if (held) tx_held(true);
  tx_.write({cfg.next_hop, std::move(t), ready});
  if (held) tx_held(false);
}

void Board::pass_absent(const FrameConfig& cfg, const TilePtr& marker) {
  net->tile_absent(id_, cfg.next_hop, marker, marker->absent_retries);
}

void Board::count_sent(const FrameConfig& cfg, int tile_id) {
  if (cfg.frame == stall_from_ && stall_tiles_ > 0 &&
      static_cast<int>(sent_ids_.size()) >= stall_tiles_) {
    // Its pipeline hangs; its network interface answers the rest of this frame's packets
    // (which packets those are must not turn on when, to a clock, it hung: rtl = model).
    stop(cfg.frame + 1);
  }
  sent_ids_.push_back(tile_id);
}

void Board::stop(int first_unanswered) {
  net->stop_answering(id_, first_unanswered);
  wait(never_);  // stuck: the cluster manager works around it
}

void Board::drop_tainted(const FrameConfig& cfg, const TilePtr& marker) {
  count_sent(cfg, marker->tile_id);
  ++tx_seq_;  // the board transmitted it (an rtl board's net_tx numbered it)
  pass_absent(cfg, marker);
}

void Board::transmit() {
  for (;;) {
    Outgoing o = tx_.read();
    if (o.ready > sc_core::sc_time_stamp()) wait(o.ready - sc_core::sc_time_stamp());
    // The retransmit buffer: the packet stays here until it is acknowledged, and is sent
    // again on a NACK or a timeout, up to max_retries times (then its tile is lost: the
    // receiver is told, and the frame is aborted, marked lost, down the chain).
    int unanswered = 0;  // attempts that timed out
    for (int attempt = 0;; ++attempt) {
      const TransferResult r = net->transfer(id_, o.dst, o.tile, attempt);
      if (r.outcome == TransferResult::kAck) break;
      if (r.outcome == TransferResult::kTimeout) ++unanswered;
      if (attempt >= timing_.max_retries) {
        ++lost_tiles_[o.tile->frame];
        net->tile_absent(id_, o.dst, o.tile, attempt);  // frame abort: the receiver goes on
        // Never an answer, on either fabric (a timeout moves the path): the receiver is
        // unreachable, which the cluster manager hears of. One attempt alone proves nothing.
        if (unanswered == attempt + 1 && attempt >= 1 && health.size() > 0) {
          health->endpoint_unreachable(o.dst, o.tile->frame);
        }
        break;
      }
      if (r.answer_at > sc_core::sc_time_stamp()) wait(r.answer_at - sc_core::sc_time_stamp());
    }
  }
}

void Board::run() {
  for (;;) {
    while (started_.empty() || started_.front().second == sc_core::sc_delta_count()) {
      wait(started_event_);
    }
    const FrameConfigPtr cfg = std::move(started_.front().first);
    started_.pop_front();
    if (cfg->frame > stall_from_ || (cfg->frame == stall_from_ && stall_tiles_ == 0)) {
      stop(cfg->frame);
    }
    last_begun_ = cfg->frame;
    sent_ids_.clear();
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    run_frame(*cfg);
    if (timeline_) timeline_->span(frame_track_, "frame", t0, sc_core::sc_time_stamp(), cfg->frame);
    regs_.frame_done();
    last_done_ = cfg->frame;
    done_at_ = sc_core::sc_time_stamp();
    dma_event_.notify(sc_core::SC_ZERO_TIME);
  }
}

sc_core::sc_time BoardModel::board_time(const sc_core::sc_time& t) const {
  // t less the board clock's stops before it (a time inside a stop maps to its start).
  sc_core::sc_time before = stopped_;
  for (auto it = stops_.rbegin(); it != stops_.rend(); ++it) {
    if (it->at + it->length <= t) break;
    before -= it->at >= t ? it->length : it->at + it->length - t;
  }
  return t - before;
}

void BoardModel::run_frame(const FrameConfig& cfg) {
  using sc_core::sc_time;
  // A full tile (edge tiles are padded), framed as a packet on the links; a depth frame's
  // has two words a pixel, which the core takes a word a clock.
  const uint64_t tile_words =
      (cfg.depth ? 2u : 1u) * static_cast<uint64_t>(cfg.tile_size) * cfg.tile_size;
  const uint64_t words = tile_words + timing_.packet_overhead_cycles;
  // The host's CSR writes clock the board before any tile of the frame can go in.
  wait(cycles(timing_.csr_config_cycles));
  busy_ += cycles(timing_.csr_config_cycles);
  const sc_time frame_real = sc_core::sc_time_stamp();
  const sc_time frame_start = board_time(frame_real);
  std::vector<std::pair<sc_time, sc_time>> spans;  // each tile's, in board time
  // Stops that ended before this frame began map no tile of it.
  while (!stops_.empty() && stops_.front().at + stops_.front().length <= frame_real) {
    stops_.erase(stops_.begin());
  }
  // The head of each stream, taken as soon as it arrives: the aligner merges by the
  // heads' ids, so a tile only one stream has waits for the other stream's next head (or
  // for that stream to be finished) before it can pass.
  struct Head {
    TilePtr tile;
    sc_time present;  // board time: in the board and (network) its CRC checked
    sc_time fed;      // board time: the first word went in
  };
  Head net, loc;
  size_t i = 0, j = 0;  // tiles of each stream taken
  const size_t nn = cfg.net_tiles.size(), nl = cfg.local_tiles.size();
  std::map<int, TilePtr> absent;  // network tiles that will not come, by id: their markers
  for (;;) {
    while (!net.tile && i < nn) {
      sc_time at;
      net.tile = take_net(cfg.frame, cfg.net_tiles[i++], &at);
      if (net.tile->absent) {
        // Frame abort: the stream goes on without it (as the RTL's aligner after
        // CTRL.net_end); without a local tile of that id the marker goes on now.
        const int id = net.tile->tile_id;
        if (!std::binary_search(cfg.local_tiles.begin(), cfg.local_tiles.end(), id)) {
          pass_absent(cfg, net.tile);
        } else {
          absent[id] = net.tile;
        }
        net.tile = nullptr;
        continue;
      }
      net.fed = std::max(board_time(at), frame_start);
      net.present = std::max(net.fed, rx_free_) + cycles(words);  // receive
      rx_free_ = net.present;
    }
    if (!loc.tile && j < nl) {
      sc_time at;
      loc.tile = take_local(cfg.frame, cfg.local_tiles[j++], &at);
      loc.fed = loc.present = std::max(board_time(at), frame_start);
    }
    if (!net.tile && !loc.tile) break;
    // Both heads (the ones present) decide; the tile goes with whichever it takes.
    sc_time heads = frame_start, first_in;
    for (const Head* h : {&net, &loc}) {
      if (h->tile) {
        heads = std::max(heads, h->present);
      }
    }
    const int id_net = net.tile ? net.tile->tile_id : INT32_MAX;
    const int id_loc = loc.tile ? loc.tile->tile_id : INT32_MAX;
    TilePtr out;
    if (id_net == id_loc) {
      const bool z_ok = !cfg.depth || (net.tile->z.size() == net.tile->px.size() &&
                                       loc.tile->z.size() == loc.tile->px.size());
      if (net.tile->px.size() != loc.tile->px.size() || net.tile->bits != timing_.channel_bits ||
          loc.tile->bits != timing_.channel_bits || !z_ok) {
        SC_REPORT_ERROR(
            name(), ("tile " + std::to_string(id_net) + " of frame " + std::to_string(cfg.frame) +
                     ": network and local tiles differ in size, channel width or depth")
                        .c_str());  // throws: SystemC's action for errors
      }
      const auto& front = cfg.local_front ? loc.tile->px : net.tile->px;
      const auto& back = cfg.local_front ? net.tile->px : loc.tile->px;
      auto t = std::make_shared<Tile>();
      t->frame = cfg.frame;
      t->tile_id = id_net;
      t->bits = timing_.channel_bits;
      t->px.resize(front.size());
      if (cfg.depth) {  // each pixel with its depth: the nearer wins, on a tie the front
        const auto& front_z = cfg.local_front ? loc.tile->z : net.tile->z;
        const auto& back_z = cfg.local_front ? net.tile->z : loc.tile->z;
        t->z.resize(front.size());
        for (size_t k = 0; k < front.size(); ++k) {
          const golden::DepthPixel o = golden::blend_depth(
              cfg.op, {front[k], front_z[k]}, {back[k], back_z[k]}, timing_.channel_bits);
          t->px[k] = o.rgba;
          t->z[k] = o.depth;
        }
      } else {
        for (size_t k = 0; k < front.size(); ++k) {
          t->px[k] = golden::blend(cfg.op, front[k], back[k], timing_.channel_bits);
        }
      }
      out = t;
      first_in = std::min(net.fed, loc.fed);
      net = Head{};
      loc = Head{};
    } else if (id_net < id_loc) {
      out = net.tile;
      first_in = net.fed;
      net = Head{};
    } else {
      out = loc.tile;
      first_in = loc.fed;
      loc = Head{};
    }
    const sc_time decision = std::max(heads, next_decision_);
    const sc_time blend_end =  // the last pixel out of the core
        decision + cycles(timing_.decision_cycles + timing_.pipeline_latency_cycles + tile_words);
    const sc_time tx_end = blend_end + cycles(1);  // the CRC trailer: the packet is out
    next_decision_ = decision + cycles(words + timing_.decision_cycles);  // transmit rate
    spans.emplace_back(first_in, tx_end);  // in the board: first input fed to packet out
    // Out at tx_end on the board clock; if the next hop cannot take the packet, the board
    // clock stops until it can.
    const sc_time out_real = tx_end + stopped_;
    if (out_real > sc_core::sc_time_stamp()) wait(out_real - sc_core::sc_time_stamp());
    const sc_time call = sc_core::sc_time_stamp();
    const auto tainted = absent.find(out->tile_id);
    if (tainted != absent.end()) {
      drop_tainted(cfg, tainted->second);
      continue;
    }
    send(cfg, std::move(out),
         TileLeft{static_cast<uint64_t>(tx_end / timing_.clock_period + 0.5), call});
    const sc_time held = sc_core::sc_time_stamp() - call;
    if (held > sc_core::SC_ZERO_TIME) {
      stops_.push_back({call, held});
      stopped_ += held;
    }
  }
  // Busy: the union of the spans (a later tile's local input may be fed before an earlier
  // tile's network one).
  std::sort(spans.begin(), spans.end());
  sc_time covered;  // the end of the union so far
  for (const auto& [from, to] : spans) {
    const sc_time start = std::max(from, covered);
    if (to > start) busy_ += to - start;
    covered = std::max(covered, to);
  }
  busy_cycles_ = static_cast<uint64_t>(busy_ / timing_.clock_period + 0.5);
  cycles_ = busy_cycles_;
}

}  // namespace sepia
