// The network between the boards and the display: ServerNet-II-like links and switches.
//
// Endpoints 0..N-1 are the boards, endpoint N is the display. Topologies:
//  - chain: a fixed daisy chain of cables, endpoint i to i+1 only;
//  - switched: a fat tree (k-ary n-tree) of 12-port crossbars, 6 ports down and 6 up,
//    wormhole-routed with destination-digit (D-mod-k) routing.
// A packet occupies every link of its path for its serialisation time (wormhole: the
// worm spans the path), so packets that share a link wait for it: contention. Arrival =
// start + serialisation + per-switch path set-up. The sender's thread is held until its
// packet has left (link-level flow control back to the board's transmitter).
//
// Delivery (ServerNet-II style): every data packet carries its sender's sequence number and
// is answered by the receiving network interface with a short acknowledgement packet
// (header + CRC: 16 bytes) back to the sender, ACK if its check passed, NACK if not; the
// answers cost their bytes on the reverse path's links, and suffer faults there too (lost
// with --drop, damaged with --link-ber: the sender drops a damaged one), which the sender
// sees as a timeout. Who decides the answer:
//  - a model receiver: golden, parse() on the words as the links left them (fault_plan.h
//    decides the flips and drops), and a duplicate is a good packet equal in source,
//    sequence number, frame and tile to the last one the receiver accepted. Its NACK leaves
//    a word a clock (rx_word_time) after the packet's arrival, once its trailer is checked.
//  - an rtl board (answers_from_rtl): its Verilated sepia_net_rx. Damaged packets and
//    duplicates are queued for it (take_damaged, damaged_event), its wrapper feeds them to
//    the RTL with the good ones and hands each answer the RTL gives to rtl_answer(). The
//    sender of a damaged packet, once the packet has left (the booking, resolve(), does not
//    wait: finish_rtl_nack does, in the sender's thread), waits for that answer (a Waiter)
//    up to its timeout and acts on it: its time (the cycle the RTL answered; the sender hears of it once the batch that
//    clocked that cycle has synced, up to quantum_cycles later) and its kind (a NACK
//    resends; an ACK, which golden would not give, goes on). Its timer does not run while
//    the packet waits at the receiver for a receive slot (sepia_net_rx has 2, held by good
//    tiles the aligner has not taken yet): the RTL's link, as ServerNet-II's, holds a packet
//    at its sender until the next hop has room, so the timer covers the answer, not that
//    wait (rtl_taken: when the RTL's link began taking it; the wait past its arrival is
//    added to its deadline; a board that hangs takes nothing more, and its held packets
//    time out from their arrival). A model receiver has room for every packet and checks
//    it as it arrives, so nothing is held there. The wrapper clocks a board whose receiver has a damaged
//    packet to answer whatever else the board is doing: held in send() by a full queue, or
//    between frames (BoardRtl::serve_rx), as the hardware's receiver, which never stops,
//    would answer; it does so only then, so a fault-free board is clocked as before. An RTL
//    that does not answer in time is to the sender a lost answer (a timeout: rtl_late_, 0
//    after a sound run). Golden's answer to every packet is still computed and held against
//    the RTL's (answer_mismatches; answers(), with record_answers, lists the RTL's).
//  - an intact packet's ACK is not waited for at either level: the transmitter goes on as
//    one with a window of outstanding packets would, and golden's verdict stands for the
//    ACK that would reach it later (a lost ACK still times out). The RTL's ACK is held
//    against golden's all the same; an RTL that NACKed an intact packet would not get it
//    resent, but would fail the run (answer_mismatches).
// A packet lost whole is never answered: the sender's timeout fires. A packet whose ACK was
// lost is resent; its receiver drops the duplicate, counts it and ACKs again. The retry policy is
// the transmitter's (Board::transmit). An answer takes its bytes' time on the links of the
// way back (their busy time, the timeline) but is not queued with the data: it leaves as
// the packet's check ends, and no data packet waits for it. Queued, whether a 16-byte
// answer went before or after a board's next packet would turn on a clock's difference in
// when that board sends (the model is within a clock a hop of rtl, by design) or on the
// order of events at one simulated time, and results with them. The error: a NACK that
// meets a data packet on the way back arrives up to that packet's time (8.3 us for a 16x16
// tile) early; a data packet that meets an answer leaves up to 128 ns early.
//
// A channel: senders call network_if::send through an sc_port; endpoint e's receiver binds
// its sc_port<tile_inbox_if> to the export inbox[e].
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <systemc>
#include <tuple>
#include <vector>

#include "fault_plan.h"
#include "interfaces.h"
#include "tile.h"
#include "tile_mailbox.h"
#include "timeline.h"

namespace sepia {

struct NetworkConfig {
  bool switched = true;
  double link_bytes_per_second = 125e6;  // ServerNet-II payload rate, each way per port
  sc_core::sc_time switch_latency = sc_core::sc_time(300, sc_core::SC_NS);
  int ports_down = 6;  // of a 12-port switch
  FaultConfig faults;  // none by default
  // Acknowledgement packets on the links (header + CRC words); off: answers are free and
  // instant (the delivery before acknowledgements, for comparison).
  bool acks = true;
  // Fabrics: 2, X and Y, identical and unconnected, every endpoint on both (ServerNet-II);
  // a path uses X until a timeout on it, then moves to the other. 1: X alone, no failover.
  int fabrics = 2;
  // A model receiver checks a packet a word a clock (the board's 66 MHz): its NACK leaves
  // this long a word after the packet's arrival.
  sc_core::sc_time rx_word_time = sc_core::sc_time(15152, sc_core::SC_PS);
  // Keep every packet's answer for answers() (tests hold rtl's against model's, packet by
  // packet); off, as in sepia-sim, a run's memory does not grow with its packets.
  bool record_answers = false;
};

class WindowSync;

// One send as the sender made it (transfer's arguments and its time): what every rank's
// replica of the network books, in one order (window_sync.h).
struct TransferRequest {
  sc_core::sc_time at;
  int src = 0, dst = 0, attempt = 0;
  TilePtr tile;
};

class Network : public sc_core::sc_module, public network_if {
 public:
  // An rtl receiver's answer to one packet, as its sender waits for it (rtl_answer fills it).
  struct Waiter {
    sc_core::sc_event answered_event;
    bool answered = false, nack = false;
    sc_core::sc_time at;  // when the answer left the receiver
    // The receiver's link began taking the packet at `taken_at` (rtl_taken): the time it
    // was held at the sender before then, past its arrival, is not on the sender's timer.
    bool taken = false;
    sc_core::sc_time taken_at;
  };
  // What the sender of a damaged packet to an rtl receiver needs to act on its answer.
  struct RtlNack {
    std::shared_ptr<Waiter> waiter;
    int src, dst, frame, tile;
    unsigned bits;
    sc_core::sc_time start;    // of the packet on its link: the timeout counts from it
    sc_core::sc_time arrival;  // at the receiver: held there past it, the timer waits too
    bool answer_lost;        // the answer, whatever it is, is lost or damaged on its way back
  };
  struct Resolved {
    TransferResult result;
    sc_core::sc_time leaves;  // when the packet has left its sender
    // A damaged packet to an rtl receiver: its answer is the RTL's, awaited by the sender
    // once the packet has left (finish_rtl_nack); result is then not yet known.
    std::shared_ptr<RtlNack> rtl_nack;
  };
  sc_core::sc_vector<sc_core::sc_export<tile_inbox_if>> inbox;  // by endpoint

  Network(sc_core::sc_module_name name, int boards, const NetworkConfig& cfg);

  void send(int src, int dst, TilePtr tile) override;
  TransferResult transfer(int src, int dst, TilePtr tile, int attempt) override;
  std::vector<DamagedPacket> take_damaged(int endpoint) override;
  bool next_damaged(int endpoint, sc_core::sc_time* at) const override;
  const sc_core::sc_event* damaged_event(int endpoint) const override {
    return damaged_ev_.at(static_cast<size_t>(endpoint)).get();
  }
  void answers_from_rtl(int endpoint) override;
  void rtl_answer(int endpoint, const RxAnswerAt& a) override;
  void rtl_taken(int endpoint, const RxAnswerAt& a) override;
  void tile_absent(int src, int dst, TilePtr tile, int retries) override;
  // Every answer a receiver gave, sorted (the RTL's for rtl boards, golden's otherwise): the
  // same seed gives the same list at every fidelity level.
  struct Answer {
    int dst, src, frame, tile, seq;
    bool nack;
    auto key() const { return std::tie(dst, src, frame, tile, seq, nack); }
    bool operator<(const Answer& o) const { return key() < o.key(); }
    bool operator==(const Answer& o) const { return key() == o.key(); }
  };
  std::vector<Answer> answers() const;
  // RTL answers that differ from golden's (or answer no packet the network brought), and
  // packets an rtl board was sent that its RTL has not answered yet: 0 and 0 after a sound
  // run (BoardRtl::finish_answers).
  uint64_t answer_mismatches() const { return answer_mismatches_; }
  uint64_t answers_pending() const;
  // Damaged packets to rtl boards whose sender acted on the answer its RTL gave (a NACK, or
  // an ACK against golden's NACK), and those whose RTL gave none by the timeout (the sender
  // timed out: the wrapper failed to clock its receiver in time; 0 after a sound run).
  uint64_t rtl_answers_acted_on() const { return rtl_acted_on_; }
  uint64_t rtl_answers_late() const { return rtl_late_; }
  // A fabric, switch or link dead from a frame on (Failure::kFabric, kSwitch, kLink): a
  // packet on a path through it is lost (its sender times out and fails over).
  void fail(const Failure& f);
  // From frame f on, packets to `endpoint` are never answered (a stalled board, --stall).
  void stall_endpoint(int endpoint, int f) { stalled_[endpoint] = f; }
  void stop_answering(int endpoint, int frame) override;
  // Delivery counts in all, and by frame the frames where something went wrong (retries,
  // crc_errors, timeouts, failovers; the rest zero there).
  const DeliveryCounts& totals() const { return totals_; }
  const std::map<int, DeliveryCounts>& frame_faults() const { return faults_; }
  // Whether a packet's bits can be flipped on the way: then booking it reads its payload
  // (the CRC check), on every replica (window_sync.cpp).
  bool books_payload() const { return cfg_.faults.link_ber > 0; }
  // Damaged packets queued for each endpoint so far (what its net_rx must have dropped).
  uint64_t damaged_to(int endpoint) const {
    return damaged_total_.at(static_cast<size_t>(endpoint));
  }
  // Duplicates (resends of a packet it had accepted) brought to each endpoint so far.
  uint64_t duplicates_to(int endpoint) const {
    return duplicates_total_.at(static_cast<size_t>(endpoint));
  }

  int levels() const { return levels_; }
  // Busy time of the busiest link.
  sc_core::sc_time busiest_link_time() const;
  uint64_t packets_sent() const { return totals_.packets; }
  uint64_t contention_waits() const { return contention_waits_; }
  // Record each link's packets (--timeline); null: none.
  void set_timeline(Timeline* t) { timeline_ = t; }

  // Windowed (window_sync.h): transfer() hands each send to `w`, which books it here
  // (resolve) with the window's other sends, those of every rank, in one order; endpoints
  // `w` does not own get no deliveries on this replica. Null: each send booked as made.
  void set_window(WindowSync* w) { window_ = w; }
  // Books one send as at q.at and delivers what reaches an owned endpoint; no wait.
  Resolved resolve(TransferRequest q);
  // A frame-abort marker from another rank (tile_absent there): to its mailbox, now.
  void post_absent(int dst, TilePtr marker);
  // The smallest time from a send to anything it changes (its sender's release, a delivery,
  // an answer): the serialisation of the smallest packet (a header, a word a pixel of the
  // smallest tile sent, the CRC) at the narrowest width. The conservative windows' lookahead.
  sc_core::sc_time lookahead(int min_tile_pixels = 1) const;

 private:
  // (kind, level, switch word or endpoint, port)
  using LinkKey = std::tuple<int, int, long, int>;
  struct Link {
    sc_core::sc_time free_at;  // when the link is next free for a data packet
    sc_core::sc_time busy;
    int track = -1;  // its timeline track, made on its first packet
  };
  static std::string link_name(const LinkKey& key);
  std::vector<LinkKey> route(int src, int dst) const;
  std::vector<LinkKey> route(int src, int dst, int fabric) const;
  std::vector<LinkKey> ack_route(int src, int dst, int fabric) const;  // receiver src back to dst
  bool path_dead(const std::vector<LinkKey>& path, int fabric, int frame) const;
  // Books `path` for `ser` from the first time at or after `at` when all its links are free;
  // returns that start. An answer (ack) starts at `at` whatever is on its links, and no
  // data packet waits for it (see the class comment).
  sc_core::sc_time reserve(const std::vector<LinkKey>& path, const sc_core::sc_time& at,
                           const sc_core::sc_time& ser, const char* what, int frame, int tile,
                           bool ack = false);
  sc_core::sc_time setup(const std::vector<LinkKey>& path) const;
  bool owns(int endpoint) const;
  TransferResult finish_rtl_nack(const RtlNack& n);
  void time_out_on(int frame, int& fabric, const sc_core::sc_time& start, TransferResult& r);
  WindowSync* window_ = nullptr;
  sc_core::sc_time ack_ser(unsigned bits) const;

  NetworkConfig cfg_;
  int endpoints_;
  int levels_ = 1;
  std::vector<std::unique_ptr<TileMailbox>> mailboxes_;  // behind inbox[]
  std::map<LinkKey, Link> links_;
  uint64_t contention_waits_ = 0;
  Timeline* timeline_ = nullptr;
  DeliveryCounts totals_;
  std::map<int, DeliveryCounts> faults_;
  std::vector<std::vector<DamagedPacket>> damaged_;  // by endpoint, oldest first
  std::vector<uint64_t> damaged_total_, duplicates_total_;
  std::vector<std::unique_ptr<sc_core::sc_event>> damaged_ev_;  // by endpoint
  void queue_damaged(int dst, DamagedPacket d);  // in arrival order, its receiver notified
  std::map<int, int> stalled_;  // endpoint -> first frame it does not answer
  std::set<int> stopped_;       // endpoints whose board has hung (stop_answering)
  std::vector<Failure> dead_;
  std::map<std::pair<int, int>, int> fabric_of_;  // (src, dst) -> the path's fabric
  // Delivery: golden's answer to each packet an rtl board's net_rx was sent, by (receiver,
  // src, frame, tile, seq), oldest first, until the RTL gives its own (rtl_answer).
  // A sender waiting for an rtl receiver's answer to its damaged packet (rtl_answer fills it).
  struct Expect {
    bool nack = false;
    std::shared_ptr<Waiter> waiter;  // null: no sender waits for this answer
  };

  using ExpectMap = std::map<std::tuple<int, int, int, int, int>, std::deque<Expect>>;
  ExpectMap expect_;
  std::vector<bool> rtl_rx_;  // by endpoint: its answers come from its RTL
  struct Accepted {
    bool valid = false;
    int src = 0, seq = 0, frame = 0, tile = 0;
  };
  std::vector<Accepted> last_accepted_;
  // Packets accepted whose ACK was lost (dst, src, frame, tile, seq): a give-up of one of
  // them is no frame abort.
  std::set<std::tuple<int, int, int, int, int>>
      accepted_unacked_;  // by endpoint: golden's duplicate check
  std::vector<Answer> answers_;
  uint64_t answer_mismatches_ = 0;
  uint64_t rtl_acted_on_ = 0, rtl_late_ = 0;
  // The Expect a receiver's report names: the oldest attempt of its packet fed as it was
  // (damaged or intact: a resend may be fed before an earlier intact attempt still waiting
  // for its turn in tile order) for which `pick` holds. `found` false: none.
  struct ExpectAt {
    ExpectMap::iterator packet;
    std::deque<Expect>::iterator attempt;
    bool found = false;
  };
  ExpectAt find_expect(int endpoint, const RxAnswerAt& a, bool (*pick)(const Expect&));
};

}  // namespace sepia
