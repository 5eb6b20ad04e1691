#include "chain_top.h"

#include <string>

namespace sepia {

ChainTop::ChainTop(sc_core::sc_module_name name,
                   const std::vector<std::vector<ImageRgba8>>& node_frames, const ChainConfig& cfg)
    : sc_module(name) {
  const int nodes = static_cast<int>(node_frames.size());
  const int depth = cfg.grid.count();  // a frame's worth of tiles may be in flight per link
  std::vector<ImageRgba8> empty(static_cast<size_t>(cfg.frames),
                                ImageRgba8(cfg.grid.width, cfg.grid.height, 0));
  head_ = std::make_unique<HostNode>("head", std::move(empty), cfg.grid, cfg.frame_period);
  for (int i = 0; i <= nodes; ++i) {
    links_.push_back(
        std::make_unique<sc_core::sc_fifo<TilePtr>>(("link" + std::to_string(i)).c_str(), depth));
  }
  head_->local_out(*links_[0]);
  for (int i = 0; i < nodes; ++i) {
    const std::string id = std::to_string(i);
    local_links_.push_back(
        std::make_unique<sc_core::sc_fifo<TilePtr>>(("pci" + id).c_str(), depth));
    hosts_.push_back(std::make_unique<HostNode>(("host" + id).c_str(),
                                                node_frames[static_cast<size_t>(i)], cfg.grid,
                                                cfg.frame_period));
    boards_.push_back(std::make_unique<BoardRtl>(("board" + id).c_str(), cfg.board));
    hosts_.back()->local_out(*local_links_.back());
    boards_.back()->local_in(*local_links_.back());
    boards_.back()->net_in(*links_[static_cast<size_t>(i)]);
    boards_.back()->net_out(*links_[static_cast<size_t>(i) + 1]);
  }
  display_ = std::make_unique<DisplayNode>("display", cfg.frames, cfg.grid);
  display_->net_in(*links_.back());
}

}  // namespace sepia
