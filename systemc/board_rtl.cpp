#include "board_rtl.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <stdexcept>

#include "fault_plan.h"
#include "sepia_packet.h"

namespace sepia {
namespace {

// The board top takes every frame with the depth operator as a depth frame (two words a
// pixel, rtl/README.md). A frame with that operator but no depths (FrameConfig::depth
// false: a scene without depth, whose tiles have no Tile::z) goes to it with every depth 0,
// its padding's too: every pixel ties and src wins, golden::blend's depth operator on
// colours alone, word for word (the board's cycles are then a depth frame's, not the
// model's).
bool paired(const FrameConfig& cfg) { return cfg.depth || cfg.op == golden::BlendOp::kDepth; }

// The tile's words padded to the full tile the board expects: transparent pixels (at
// depth kDepthFar in a depth frame, its words then the colour and depth of each pixel in
// turn); the padding is cut off on the way out.
std::vector<uint64_t> padded(const Tile& t, const FrameConfig& cfg) {
  const size_t n = static_cast<size_t>(cfg.tile_size) * cfg.tile_size;
  std::vector<uint64_t> w(n, 0);
  std::copy(t.px.begin(), t.px.end(), w.begin());
  if (!paired(cfg)) return w;
  std::vector<uint32_t> z(n, cfg.depth ? golden::kDepthFar : 0u);
  std::copy(t.z.begin(), t.z.end(), z.begin());
  return golden::depth_words(w, z);
}

// A network tile as the board's receiver gets it: its packet, padded to the configured
// tile, at the board's width (a damaged one is this with the links' flips applied).
std::vector<uint64_t> rx_packet(const Tile& t, const FrameConfig& cfg,
                                const golden::BoardFrameConfig& bc, unsigned width) {
  packet::Header h;
  h.source = static_cast<uint8_t>(t.src < 0 ? 0 : t.src);
  h.seq = static_cast<uint8_t>(t.seq < 0 ? 0 : t.seq);
  h.destination = bc.node;
  h.frame = static_cast<uint32_t>(t.frame);
  h.tile = static_cast<uint16_t>(t.tile_id);
  h.length = bc.tile_words;
  return packet::build(h, padded(t, cfg), width);
}

}  // namespace

BoardRtl::BoardRtl(sc_core::sc_module_name name, int id, const BoardTiming& timing,
                   const BoardTrace& trace, uint32_t ops)
    : Board(name, id, timing),
      trace_(trace),
      board_(!trace.path.empty(), untraced_build(ops, timing.channel_bits), timing.channel_bits) {
  SC_HAS_PROCESS(BoardRtl);
  SC_THREAD(serve_rx);
  board_.set_tx_auto_credit(true);  // the wrapper's tx queue holds the board's credits
  if (!trace_.path.empty()) {
    board_.open_trace(trace_.path);
    board_.trace(false);
  }
}

// The trace's time is SystemC's: the cycles about to be clocked start now. A stretch
// the board is not clocked (gated, waiting for tiles) thus shows as a gap in the trace.
void BoardRtl::sync_trace_time() {
  if (trace_.path.empty()) return;
  const sc_core::sc_time ps(1, sc_core::SC_PS);
  board_.set_trace_time(static_cast<uint64_t>(sc_core::sc_time_stamp() / ps),
                        static_cast<uint64_t>(timing_.clock_period / ps));
}

void BoardRtl::advance(uint64_t k) {
  if (!k) return;  // a sync with no local time would still cost a delta
  qk_.inc(timing_.clock_period * static_cast<double>(k));
  qk_.sync();
}

BoardRtl::~BoardRtl() {
  if (!batch_) return;
  try {
    pool_->join(batch_);
  } catch (...) {
    // The run already stopped on an error; this batch's does not matter any more.
  }
}

void BoardRtl::clock(uint64_t max_cycles) {
  // A board at rest clocks nothing: no batch and no delta (run_frame gates it instead).
  if (max_cycles == 0 || board_.at_rest()) return;
  sync_trace_time();
  mark_batch();
  batch_ =
      pool_->submit([this, max_cycles] { return batch_cycles_ = board_.run_to_rest(max_cycles); });
  wait(sc_core::SC_ZERO_TIME);  // the other boards due now submit theirs
  const BatchPool::Ticket t = std::move(batch_);
  worker_batches_ += pool_->join(t);
  cycles_ += batch_cycles_;
  advance(batch_cycles_);
}

uint64_t BoardRtl::rx_errors() {
  const BoardStatus s = board_.status();
  return uint64_t{s.crc_errors} + s.header_errors + s.length_errors;
}

// The packet as the wrapper builds a good one (rx_packet), with the links' flips applied: a
// flip past the unpadded packet's end lands in the padding, which the trailer's CRC covers
// just the same.
// A duplicate (a resend whose ACK was lost) goes in only after the packet it repeats, as
// on the link: one of a later frame, or of this frame's tiles not yet fed, waits.
void BoardRtl::feed_damaged(const FrameConfig& cfg, const golden::BoardFrameConfig& bc,
                            size_t fed_net) {
  for (DamagedPacket& d : net->take_damaged(id())) held_.push_back(std::move(d));
  for (auto it = held_.begin(); it != held_.end();) {
    const Tile& t = *it->tile;
    if (it->duplicate()) {
      const bool after_original =
          t.frame < cfg.frame ||
          (t.frame == cfg.frame &&
           std::find(cfg.net_tiles.begin(), cfg.net_tiles.begin() + static_cast<long>(fed_net),
                     t.tile_id) != cfg.net_tiles.begin() + static_cast<long>(fed_net));
      if (!after_original) {
        ++it;
        continue;
      }
    }
    auto pkt = rx_packet(t, cfg, bc, board_.width());
    apply_flips(pkt, it->flipped_bits, 4 * board_.width());
    board_.push_rx_packet(std::move(pkt));  // ends rest
    fed_.push_back(
        Fed{RxAnswerAt{t.src, t.frame, t.tile_id, t.seq, false, {}, !it->duplicate()}, !it->duplicate()});
    if (!it->duplicate()) {
      ++damaged_fed_;
      ++awaited_;
    }
    it = held_.erase(it);
  }
}

// The receiver's answers since the last call, each to the packet fed in that order, to the
// network (which holds them against golden's and wakes a sender waiting for a NACK).
void BoardRtl::post_answers() {
  // First when each packet began to go in: a damaged one's sender, its timer stopped while
  // the packet waited for a receive slot, hears when it went (Network::rtl_taken).
  uint64_t cycle;
  while (board_.pop_rx_start(&cycle)) {
    if (started_ >= fed_.size()) {
      SC_REPORT_ERROR(name(), "a packet began that was never fed");  // throws
    }
    const Fed& f = fed_[started_++];
    if (!f.awaited) continue;
    RxAnswerAt r = f.answer;
    r.at = std::min(time_of(cycle), sc_core::sc_time_stamp());
    net->rtl_taken(id(), r);
  }
  RxAnswer a;
  while (board_.pop_rx_answer(&a)) {
    if (fed_.empty() || started_ == 0) {
      SC_REPORT_ERROR(name(), "the receiver answered a packet it was never fed");  // throws
    }
    --started_;
    RxAnswerAt r = fed_.front().answer;  // its `damaged` set as it was fed
    if (fed_.front().awaited) --awaited_;
    if (serving_) ++served_answers_;
    fed_.pop_front();
    r.nack = a.nack;
    r.at = time_of(a.cycle);
    if (r.at > sc_core::sc_time_stamp()) r.at = sc_core::sc_time_stamp();
    net->rtl_answer(id(), r);
  }
}

Board::AnswerCounts BoardRtl::rx_answer_counts() {
  const BoardStatus s = board_.status();
  return {s.acks_sent, s.nacks_sent, s.duplicates};
}

void BoardRtl::finish_answers() {
  for (DamagedPacket& d : net->take_damaged(id())) held_.push_back(std::move(d));
  for (const DamagedPacket& d : held_) {
    auto pkt = rx_packet(*d.tile, last_cfg_, last_bc_, board_.width());
    apply_flips(pkt, d.flipped_bits, 4 * board_.width());
    board_.push_rx_packet(std::move(pkt));
    fed_.push_back(Fed{RxAnswerAt{d.tile->src, d.tile->frame, d.tile->tile_id, d.tile->seq, false,
                                  {}, !d.duplicate()},
                       false});  // after the simulation: no sender waits any more
    if (!d.duplicate()) ++damaged_fed_;
  }
  held_.clear();
  if (fed_.empty()) return;
  mark_batch();
  cycles_ += board_.run_to_rest(kFrameCycleLimit);
  post_answers();
}

void BoardRtl::start_of_simulation() { net->answers_from_rtl(id()); }

void BoardRtl::mark_batch() { batch_base_[board_.cycles()] = sc_core::sc_time_stamp(); }

// Once every answer and every packet out of the cycles clocked so far is read, the next
// cycles read are the latest batch's or later: the older bases can go. Not before: a frame
// held in send() lets serve() clock many batches while its packets out wait (it once kept
// the last 64, which a run at link BER 3e-4 outlived).
void BoardRtl::forget_batches() {
  if (board_.tx_packets() > 0 || batch_base_.size() < 2) return;
  batch_base_.erase(batch_base_.begin(), std::prev(batch_base_.end()));
}

sc_core::sc_time BoardRtl::time_of(uint64_t cycle) const {
  auto it = batch_base_.upper_bound(cycle);
  if (it == batch_base_.begin()) {
    SC_REPORT_ERROR(name(), "a packet or answer from a cycle before any batch");  // throws
  }
  --it;
  return it->second + timing_.clock_period * (static_cast<double>(cycle - it->first) + 0.5);
}

void BoardRtl::serve_rx() {
  const sc_core::sc_event* damaged = net->damaged_event(id());
  if (!damaged) return;  // a channel that damages nothing
  for (;;) {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    sc_core::sc_time at;
    if (net->next_damaged(id(), &at) && at > now) {
      wait(at - now, *damaged | serve_event_);
    } else {
      wait(*damaged | serve_event_);
    }
    serve();
  }
}

void BoardRtl::serve() {
  if (!may_serve()) return;
  serving_ = true;
  feed_damaged(last_cfg_, last_bc_, fed_net_);
  uint64_t spent = 0;
  // At rest with a packet unanswered, it waits for a receive slot the frame's thread frees.
  while (awaited_ > 0 && may_serve() && !board_.at_rest() && spent <= kFrameCycleLimit) {
    const uint64_t b0 = board_.cycles();
    clock(timing_.quantum_cycles);
    spent += board_.cycles() - b0;
    post_answers();
    forget_batches();
    feed_damaged(last_cfg_, last_bc_, fed_net_);
  }
  serving_ = false;
  board_free_event_.notify(sc_core::SC_ZERO_TIME);
}

void BoardRtl::take_board() {
  frame_waits_ = true;
  while (serving_) wait(board_free_event_);
  frame_waits_ = false;
}

void BoardRtl::tx_held(bool held) {
  if (held) {
    tx_held_ = true;
    serve_event_.notify(sc_core::SC_ZERO_TIME);
    return;
  }
  take_board();
  tx_held_ = false;
}

void BoardRtl::run_frame(const FrameConfig& cfg) {
  take_board();
  in_frame_ = true;
  frame(cfg);
  in_frame_ = false;
  serve_event_.notify(sc_core::SC_ZERO_TIME);  // between frames the receiver still answers
}

void BoardRtl::frame(const FrameConfig& cfg) {
  // A full tile's words: its pixels, twice that in a depth frame (TILE_WORDS).
  const size_t words = (paired(cfg) ? 2u : 1u) * static_cast<size_t>(cfg.tile_size) * cfg.tile_size;
  if (words > BoardDriver::kSlotWords) {
    SC_REPORT_ERROR(name(), ("tile of " + std::to_string(words) + " words exceeds the board's " +
                             std::to_string(BoardDriver::kSlotWords) + "-word receive slot")
                                .c_str());  // throws: SystemC's action for errors
  }
  if (!trace_.path.empty()) {
    board_.trace(cfg.frame >= trace_.first_frame && cfg.frame <= trace_.last_frame);
  }
  golden::BoardFrameConfig bc;
  bc.op = cfg.op;
  bc.local_front = cfg.local_front;
  bc.depth = paired(cfg);
  bc.node = static_cast<uint8_t>(id() & 0xff);
  bc.next_hop = static_cast<uint8_t>(cfg.next_hop & 0xff);
  bc.frame = static_cast<uint32_t>(cfg.frame);
  bc.tile_words = static_cast<uint16_t>(words);
  bc.tile_ids = static_cast<uint16_t>(cfg.tile_pixels->size());
  bc.net_tiles = static_cast<uint16_t>(cfg.net_tiles.size());
  bc.local_tiles = static_cast<uint16_t>(cfg.local_tiles.size());
  last_cfg_ = cfg;
  last_bc_ = bc;
  have_cfg_ = true;
  fed_net_ = 0;
  const uint64_t c0 = board_.cycles();
  mark_batch();  // the answers of the CSR writes' cycles, if any
  sync_trace_time();
  board_.configure_frame(bc);
  post_answers();
  cycles_ += board_.cycles() - c0;
  busy_cycles_ += board_.cycles() - c0;
  advance(board_.cycles() - c0);

  // The tiles out: the union of both ascending streams.
  std::vector<int> out_tiles;
  std::set_union(cfg.net_tiles.begin(), cfg.net_tiles.end(), cfg.local_tiles.begin(),
                 cfg.local_tiles.end(), std::back_inserter(out_tiles));
  size_t expected = out_tiles.size();
  size_t& fed_net = fed_net_;  // serve() feeds duplicates by it too
  size_t fed_local = 0, sent = 0;
  // Frame abort: network tiles that will not come (their markers) with a local tile of that
  // id, whose output is dropped; once every other network tile is in, CTRL.net_end.
  std::map<int, TilePtr> absent;
  bool net_short = false, net_ended = false;
  size_t sent_net = 0, sent_local = 0;  // of the tiles sent, those with a network / local input
  uint64_t spent = 0;                   // cycles clocked this frame
  while (sent < expected || (net_short && !net_ended)) {
    feed_damaged(cfg, bc, fed_net);
    while (fed_net < cfg.net_tiles.size()) {
      const TilePtr t = net_inbox().try_take(cfg.frame, cfg.net_tiles[fed_net]);
      if (!t) break;
      if (t->absent) {
        ++fed_net;
        net_short = true;
        if (std::binary_search(cfg.local_tiles.begin(), cfg.local_tiles.end(), t->tile_id)) {
          absent[t->tile_id] = t;  // the local tile passes alone: its output is dropped
        } else {
          // The board will not send that tile at all.
          out_tiles.erase(std::find(out_tiles.begin() + static_cast<std::ptrdiff_t>(sent),
                                    out_tiles.end(), t->tile_id));
          expected = out_tiles.size();
          pass_absent(cfg, t);
        }
        continue;
      }
      board_.push_rx_packet(rx_packet(*t, cfg, bc, board_.width()));  // ends rest
      fed_.push_back(Fed{RxAnswerAt{t->src, t->frame, t->tile_id, t->seq, false, {}}, false});
      ++fed_net;
      feed_damaged(cfg, bc, fed_net);  // a duplicate of it right behind it
    }
    while (fed_local < cfg.local_tiles.size()) {
      const TilePtr t = take_local_if_arrived(cfg.frame, cfg.local_tiles[fed_local]);
      if (!t) break;
      board_.push_local_tile(static_cast<uint16_t>(t->tile_id), padded(*t, cfg));
      ++fed_local;
    }
    // Busy: a tile is in the board (fed, not yet wholly sent), as BoardModel counts.
    const bool in_flight = fed_net > sent_net || fed_local > sent_local;
    if (net_short && !net_ended && fed_net == cfg.net_tiles.size() && board_.at_rest()) {
      // Every network tile that will come is in and through net_rx (at rest): the stream
      // is closed (the aligner would wait for its count), tiles received still count.
      if (sent_local < cfg.local_tiles.size()) ++net_end_local_pending_;
      const uint64_t e0 = board_.cycles();
      board_.end_network();
      cycles_ += board_.cycles() - e0;
      busy_cycles_ += board_.cycles() - e0;
      advance(board_.cycles() - e0);
      net_ended = true;
      continue;
    }
    if (board_.at_rest()) {
      // Nothing can change in the board before more input arrives: gate its clock until
      // then. The gap's cycles are skipped (gate_idle_clock) or clocked at rest, which
      // changes nothing but the CYCLES counter (run_at_rest checks it), at the same
      // SystemC time either way.
      const sc_core::sc_time t0 = sc_core::sc_time_stamp();
      sc_core::sc_time damaged_at;  // a damaged packet wakes the board as a good one does
      sc_core::sc_event_or_list wake;
      wake |= net_inbox().arrival_event();
      wake |= local_inbox().arrival_event();
      if (const sc_core::sc_event* d = net->damaged_event(id())) wake |= *d;
      if (net->next_damaged(id(), &damaged_at) && damaged_at > t0) {
        wait(damaged_at - t0, wake);
      } else {
        wait(wake);
      }
      const auto gap =
          static_cast<uint64_t>((sc_core::sc_time_stamp() - t0) / timing_.clock_period);
      if (in_flight) busy_cycles_ += gap;
      if (timing_.gate_idle_clock) {
        gated_cycles_ += gap;
      } else {
        board_.run_at_rest(gap);
        cycles_ += gap;
      }
      continue;
    }
    // A batch stops early once the board is at rest: what the quantum has left would be
    // idle cycles, and its packets go now.
    const uint64_t before = board_.cycles();
    clock(timing_.quantum_cycles);
    const uint64_t clocked = board_.cycles() - before;
    post_answers();
    spent += clocked;
    if (in_flight) busy_cycles_ += clocked;
    TxPacket p;
    while (board_.pop_tx_packet(&p)) {
      const packet::Parsed parsed = packet::parse(p.words, board_.width());
      if (parsed.error != packet::Error::kNone ||
          parsed.header.frame != (bc.frame & packet::kFrameMask) || sent >= expected ||
          parsed.header.tile != out_tiles[sent]) {
        // A board that sends a broken packet is a bug the run must stop on.
        SC_REPORT_ERROR(
            name(),
            (std::string("board sent a bad packet: ") + packet::error_name(parsed.error))
                .c_str());  // throws: SystemC's action for errors
      }
      auto t = std::make_shared<Tile>();
      t->frame = cfg.frame;
      t->tile_id = parsed.header.tile;
      const size_t n = static_cast<size_t>((*cfg.tile_pixels)[t->tile_id]);
      t->bits = board_.width();
      const size_t nw = paired(cfg) ? 2 * n : n;  // a depth frame: colour and depth words
      set_payload_words(
          *t,
          std::vector<uint64_t>(parsed.payload.begin(),
                                parsed.payload.begin() + static_cast<std::ptrdiff_t>(nw)),
          paired(cfg));
      if (!cfg.depth) t->z.clear();  // the depths 0 it was given: the frame has none
      t->src = id();
      t->seq = parsed.header.seq;  // sepia_net_tx's number (Board::send checks it)
      sent_net += std::binary_search(cfg.net_tiles.begin(), cfg.net_tiles.end(), t->tile_id);
      sent_local += std::binary_search(cfg.local_tiles.begin(), cfg.local_tiles.end(), t->tile_id);
      const auto tainted = absent.find(t->tile_id);
      if (tainted != absent.end()) {
        drop_tainted(cfg, tainted->second);
        ++sent;
        continue;
      }
      send(cfg, std::move(t), TileLeft{p.cycle, time_of(p.cycle)});
      ++sent;
    }
    forget_batches();
    if (sent == expected && !fed_.empty()) {
      // Every tile is out, but a damaged packet or a duplicate fed to net_rx is not yet
      // answered (a sender may be waiting for the NACK): clock on until it is.
      while (!fed_.empty() && spent <= kFrameCycleLimit) {
        const uint64_t b0 = board_.cycles();
        clock(timing_.quantum_cycles);
        spent += board_.cycles() - b0;
        post_answers();
        if (board_.cycles() == b0) break;  // at rest: nothing more will come
      }
    }
    if (spent > kFrameCycleLimit) {
      SC_REPORT_ERROR(
          name(),
          "board hung: a frame did not finish within the cycle limit");  // throws: SystemC's action
                                                                         // for errors
    }
  }
}

}  // namespace sepia
