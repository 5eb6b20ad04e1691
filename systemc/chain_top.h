// The cluster as a daisy chain: head source -> board 0 -> board 1 -> ... -> display.
// Node i's local layer is blended behind the stream (front-to-back order 0, 1, 2, ...).
// The top only constructs and binds.
#pragma once

#include <memory>
#include <systemc>
#include <vector>

#include "board_rtl.h"
#include "display_node.h"
#include "host_node.h"

namespace sepia {

struct ChainConfig {
  int frames = 1;
  TileGrid grid;
  sc_core::sc_time frame_period = sc_core::sc_time(1.0 / 30.0, sc_core::SC_SEC);
  BoardConfig board;
};

class ChainTop : public sc_core::sc_module {
 public:
  // node_frames[i][f]: node i's local SBP in frame f.
  ChainTop(sc_core::sc_module_name name, const std::vector<std::vector<ImageRgba8>>& node_frames,
           const ChainConfig& cfg);

  const DisplayNode& display() const { return *display_; }
  const std::vector<std::unique_ptr<BoardRtl>>& boards() const { return boards_; }

 private:
  std::unique_ptr<HostNode> head_;
  std::vector<std::unique_ptr<HostNode>> hosts_;
  std::vector<std::unique_ptr<BoardRtl>> boards_;
  std::unique_ptr<DisplayNode> display_;
  std::vector<std::unique_ptr<sc_core::sc_fifo<TilePtr>>> links_, local_links_;
};

}  // namespace sepia
