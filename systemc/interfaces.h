// The interfaces at which the SystemC modules meet, bound with sc_port/sc_export so that
// elaboration sees (and checks) every connection:
//  - network_if: the network channel a board sends its packets through;
//  - tile_inbox_if: an endpoint's buffer of arrived tiles, which its receiver (a board's
//    network input, the display) takes from by (frame, tile id).
// Host to board is TLM-2.0 instead (a board's `host` target socket: board_regs.h).
#pragma once

#include <systemc>
#include <vector>

#include "tile.h"

namespace sepia {

// What became of one attempt to deliver a packet (network.h: delivery).
struct TransferResult {
  enum Outcome { kAck, kNack, kTimeout } outcome = kAck;
  sc_core::sc_time answer_at;  // NACK: when it reached the sender; timeout: when it fires
};

// A packet that reached a receiver and is not a new tile (network.h): damaged (the bits the
// links flipped in its words; the receiver must NACK it) or a duplicate (a resend of the
// last packet it accepted, whose ACK was lost: it must drop it and ACK again).
struct DamagedPacket {
  sc_core::sc_time arrival;
  int src = 0;
  TilePtr tile;
  std::vector<uint64_t> flipped_bits;  // empty: a duplicate
  bool duplicate() const { return flipped_bits.empty(); }
};

// A receiving network interface's answer to one packet, as its RTL gave it (sepia_net_rx's
// ans_*): for the packet (src, frame, tile, seq) the receiver was fed.
struct RxAnswerAt {
  int src = 0, frame = 0, tile = 0, seq = 0;
  bool nack = false;
  sc_core::sc_time at;  // when it left the receiver
  // Fed as the links damaged it: the answer is to that attempt, not to an intact one of
  // the same packet the wrapper fed later or earlier (it feeds intact tiles in tile order).
  bool damaged = false;
};

class network_if : public virtual sc_core::sc_interface {
 public:
  // Called from the sender's thread: returns when the packet has left the sender (the
  // link's flow control holds a sender whose route is busy).
  virtual void send(int src, int dst, TilePtr tile) = 0;
  // One attempt (0 the first, then resends) to deliver a packet: returns when it has left
  // the sender, with the receiver's answer. A channel without faults delivers every one.
  virtual TransferResult transfer(int src, int dst, TilePtr tile, int attempt) {
    (void)attempt;
    send(src, dst, std::move(tile));
    return TransferResult{TransferResult::kAck, sc_core::sc_time_stamp()};
  }
  // Damaged packets that reached `endpoint` by now, oldest first (removed): an rtl
  // receiver feeds them to its net_rx, which must drop and count each.
  virtual std::vector<DamagedPacket> take_damaged(int endpoint) {
    (void)endpoint;
    return {};
  }
  // When the next damaged packet for `endpoint` arrives, if one is on its way.
  virtual bool next_damaged(int endpoint, sc_core::sc_time* at) const {
    (void)endpoint;
    (void)at;
    return false;
  }
  // Notified when a damaged packet or a duplicate reaches `endpoint` (at its arrival; a
  // later one's notice may be merged into an earlier one's: check next_damaged on waking).
  // Null: the channel brings none.
  virtual const sc_core::sc_event* damaged_event(int endpoint) const {
    (void)endpoint;
    return nullptr;
  }
  // Endpoint `endpoint`'s answers come from its RTL (an rtl board): a sender of a damaged
  // packet to it waits for the answer its RTL gives (rtl_answer), up to the timeout; golden's
  // is held against it.
  virtual void answers_from_rtl(int endpoint) { (void)endpoint; }
  virtual void rtl_answer(int endpoint, const RxAnswerAt& a) {
    (void)endpoint;
    (void)a;
  }
  // The receiving RTL's link began taking the packet `a` names (a.at): until then it was
  // held at its sender by the link's flow control, waiting for a receive slot, and its
  // sender's timer, which covers the answer, not that wait, had not started.
  virtual void rtl_taken(int endpoint, const RxAnswerAt& a) {
    (void)endpoint;
    (void)a;
  }
  // A stalled board (--stall board:N@F.T) stops now: from frame `frame` on, no packet to
  // `endpoint` is answered.
  virtual void stop_answering(int endpoint, int frame) {
    (void)endpoint;
    (void)frame;
  }
  // Frame abort: the sender's driver tells `dst`'s that `tile` will not come (given up
  // after `retries` resends, or a marker passed on: tile->absent). Out of band, at once; a
  // channel without faults gives nothing up.
  virtual void tile_absent(int src, int dst, TilePtr tile, int retries) {
    (void)src;
    (void)dst;
    (void)tile;
    (void)retries;
  }
};

// The cluster manager's view of its boards (ClusterTop): a board that stops answering is
// declared dead, as a ServerNet-II driver marks an unreachable node down, and the frames
// after it are remapped around it (degraded) instead of each waiting for the watchdog.
class board_health_if : public virtual sc_core::sc_interface {
 public:
  // A transmitter gave up a packet of `frame` to endpoint `dst` with no attempt answered
  // (on both fabrics).
  virtual void endpoint_unreachable(int dst, int frame) = 0;
  // The display's watchdog ended `frame` with tiles missing.
  virtual void frame_timed_out(int frame) = 0;
  // Host `board`'s driver: its board, between frames, did not take frame `frame`'s first
  // local tile off its DMA port in time (HostTiming::handoff_timeout).
  virtual void board_unresponsive(int board, int frame) = 0;
};

// The host driver's view of its board's local-tile DMA port: whether the board has taken
// a tile of a frame off it, and whether the board is between frames (has finished every
// frame it began), since when. HostNode's handoff watch reads it.
class local_dma_if : public virtual sc_core::sc_interface {
 public:
  virtual bool took_local(int frame) const = 0;
  virtual bool between_frames(sc_core::sc_time* since) const = 0;
  virtual const sc_core::sc_event& dma_event() const = 0;  // either may have changed
};

class tile_inbox_if : public virtual sc_core::sc_interface {
 public:
  // Blocks the calling thread until tile (frame, id) has arrived, then removes it; its
  // arrival time goes to *arrival if given (a taker that was busy may take it later).
  virtual TilePtr take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr) = 0;
  // The tile if it has arrived (and removes it), else null; never blocks.
  virtual TilePtr try_take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr) = 0;
  // Notified whenever a posted tile arrives.
  virtual const sc_core::sc_event& arrival_event() const = 0;
};

}  // namespace sepia
