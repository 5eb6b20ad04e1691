#include "cluster_top.h"

#include <stdexcept>

namespace sepia {

std::string ClusterConfig::board_model(int n) const {
  const size_t i = static_cast<size_t>(n);
  if (i < traces.size() && !traces[i].path.empty()) return "rtl";
  if (i < board_models.size() && !board_models[i].empty()) return board_models[i];
  return i < board_is_rtl.size() && board_is_rtl[i] ? "rtl" : "model";
}

ClusterTop::ClusterTop(sc_core::sc_module_name name, const std::vector<FrameScene>& frames,
                       const std::vector<PipelinePlan>& plans, const ClusterConfig& cfg)
    : sc_module(name) {
  if (frames.empty()) throw std::invalid_argument("cluster: no frames");
  const int nodes = static_cast<int>(frames[0].nodes.size());
  const int display_id = nodes;
  network_ = std::make_unique<Network>("network", nodes, cfg.network);

  for (int n = 0; n < nodes; ++n) {
    BoardSpec spec;
    spec.id = n;
    spec.timing = cfg.board;
    if (n < static_cast<int>(cfg.traces.size())) spec.trace = cfg.traces[static_cast<size_t>(n)];
    boards_.push_back(make_board(cfg.board_model(n), ("board" + std::to_string(n)).c_str(), spec));
    Board& b = *boards_.back();
    b.net(*network_);
    b.net_in(network_->inbox[static_cast<size_t>(n)]);
  }

  std::vector<std::vector<HostFrame>> host_frames(static_cast<size_t>(nodes));
  std::vector<DisplayFrame> display_frames;
  for (size_t f = 0; f < frames.size(); ++f) {
    const FrameScene& scene = frames[f];
    const PipelinePlan& plan = plans.at(f);
    if (static_cast<int>(scene.nodes.size()) != nodes) {
      throw std::invalid_argument("cluster: frames differ in node count");
    }
    auto pixels = std::make_shared<std::vector<int>>();
    for (int t = 0; t < scene.grid.count(); ++t) {
      pixels->push_back(scene.grid.tile_width(t) * scene.grid.tile_height(t));
    }
    for (const PipelineStage& st : plan_stages(scene, plan)) {
      const NodeBasePlane& bp = scene.nodes[static_cast<size_t>(st.node)];
      auto c = std::make_shared<FrameConfig>();
      c->frame = scene.frame;
      c->net_tiles = st.net_tiles;
      c->local_tiles = st.local_tiles;
      c->tile_pixels = pixels;
      c->tile_size = scene.grid.tile_size;
      c->local_front = plan.local_front;
      c->next_hop = st.next_hop < 0 ? display_id : st.next_hop;
      c->node = st.node;
      HostFrame hf;
      hf.samples = bp.samples;
      for (int t : c->local_tiles) {
        auto tile = std::make_shared<Tile>();
        tile->frame = scene.frame;
        tile->tile_id = t;
        tile->px = bp_tile_pixels(bp, scene.grid, t);
        hf.local_tiles.push_back(tile);
      }
      hf.config = c;
      host_frames[static_cast<size_t>(st.node)].push_back(std::move(hf));
    }
    // What the last stage sends: every tile some node touches (active_tiles()).
    auto active = std::make_shared<const std::vector<int>>(active_tiles(scene));
    display_frames.push_back(DisplayFrame{scene.frame, scene.grid, active,
                                          cfg.host.frame_period * static_cast<double>(f)});
  }

  for (int n = 0; n < nodes; ++n) {
    hosts_.push_back(std::make_unique<HostNode>(("host" + std::to_string(n)).c_str(),
                                                std::move(host_frames[static_cast<size_t>(n)]),
                                                cfg.host));
    hosts_.back()->board.bind(boards_[static_cast<size_t>(n)]->host);
  }
  display_ = std::make_unique<DisplayNode>("display", std::move(display_frames));
  display_->in(network_->inbox[static_cast<size_t>(display_id)]);
}

}  // namespace sepia
