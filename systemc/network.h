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
// Delivery (ServerNet-II style): every data packet is answered by the receiving network
// interface with a short acknowledgement packet (header + CRC: 16 bytes) back to the sender,
// ACK if its check passed, NACK if not; the answers cost their bytes on the reverse path's
// links. The check is golden/sepia_packet's parse() on the packet's words as the links
// left them (fault_plan.h decides the flips and drops); a damaged packet is also queued
// for its receiver (take_damaged), so an rtl board's Verilated net_rx sees and drops it.
// A packet lost whole is never answered: the sender's timeout fires. The retry policy is
// the transmitter's (Board::transmit).
//
// A channel: senders call network_if::send through an sc_port; endpoint e's receiver binds
// its sc_port<tile_inbox_if> to the export inbox[e].
#pragma once

#include <map>
#include <memory>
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
};

class Network : public sc_core::sc_module, public network_if {
 public:
  sc_core::sc_vector<sc_core::sc_export<tile_inbox_if>> inbox;  // by endpoint

  Network(sc_core::sc_module_name name, int boards, const NetworkConfig& cfg);

  void send(int src, int dst, TilePtr tile) override;
  TransferResult transfer(int src, int dst, TilePtr tile, int attempt) override;
  std::vector<DamagedPacket> take_damaged(int endpoint) override;
  // Delivery counts by frame (all zero but packets, attempts and acks without faults).
  const std::map<int, DeliveryCounts>& frame_counts() const { return counts_; }
  // Damaged packets queued for each endpoint so far (what its net_rx must have dropped).
  uint64_t damaged_to(int endpoint) const {
    return damaged_total_.at(static_cast<size_t>(endpoint));
  }

  int levels() const { return levels_; }
  // Busy time of the busiest link.
  sc_core::sc_time busiest_link_time() const;
  uint64_t packets_sent() const { return packets_; }
  uint64_t contention_waits() const { return contention_waits_; }
  // Record each link's packets (--timeline); null: none.
  void set_timeline(Timeline* t) { timeline_ = t; }

 private:
  // (kind, level, switch word or endpoint, port)
  using LinkKey = std::tuple<int, int, long, int>;
  struct Link {
    sc_core::sc_time free_at;
    sc_core::sc_time busy;
    int track = -1;  // its timeline track, made on its first packet
  };
  static std::string link_name(const LinkKey& key);
  std::vector<LinkKey> route(int src, int dst) const;
  std::vector<LinkKey> ack_route(int src, int dst) const;  // from the receiver src back to dst
  // Books `path` for `ser` from the first time at or after `at` when all its links are free;
  // returns that start.
  sc_core::sc_time reserve(const std::vector<LinkKey>& path, const sc_core::sc_time& at,
                           const sc_core::sc_time& ser, const char* what, int frame, int tile);
  sc_core::sc_time setup(const std::vector<LinkKey>& path) const;
  sc_core::sc_time ack_ser() const;
  void ack_loop();  // sends the ACKs of delivered packets at their times

  NetworkConfig cfg_;
  int endpoints_;
  int levels_ = 1;
  std::vector<std::unique_ptr<TileMailbox>> mailboxes_;  // behind inbox[]
  std::map<LinkKey, Link> links_;
  uint64_t packets_ = 0, contention_waits_ = 0;
  Timeline* timeline_ = nullptr;
  std::map<int, DeliveryCounts> counts_;
  std::vector<std::vector<DamagedPacket>> damaged_;  // by endpoint, oldest first
  std::vector<uint64_t> damaged_total_;
  std::multimap<sc_core::sc_time, std::pair<int, int>> pending_acks_;  // time -> (from, to)
  sc_core::sc_event ack_event_;
};

}  // namespace sepia
