// The cluster: N host nodes, N boards, the network and the display. Constructs and binds
// only; the frames' contents and each board's fidelity come from the caller.
#pragma once

#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "board.h"
#include "board_rtl.h"
#include "display_node.h"
#include "frame_scene.h"
#include "host_node.h"
#include "network.h"

namespace sepia {

struct ClusterConfig {
  NetworkConfig network;
  BoardTiming board;
  HostTiming host;
  std::vector<bool> board_is_rtl;  // by node id; the rest are the transaction model
  std::vector<BoardTrace> traces;  // by node id; a traced board is always rtl
};

class ClusterTop : public sc_core::sc_module {
 public:
  // frames[f].nodes.size() boards; every frame must have the same node count.
  ClusterTop(sc_core::sc_module_name name, const std::vector<FrameScene>& frames,
             const std::vector<PipelinePlan>& plans, const ClusterConfig& cfg);

  const DisplayNode& display() const { return *display_; }
  const Network& network() const { return *network_; }
  const std::vector<std::unique_ptr<Board>>& boards() const { return boards_; }
  const std::vector<std::unique_ptr<HostNode>>& hosts() const { return hosts_; }

 private:
  std::unique_ptr<Network> network_;
  std::vector<std::unique_ptr<Board>> boards_;
  std::vector<std::unique_ptr<HostNode>> hosts_;
  std::vector<std::unique_ptr<sc_core::sc_fifo<FrameConfigPtr>>> csr_links_;
  std::unique_ptr<DisplayNode> display_;
};

}  // namespace sepia
