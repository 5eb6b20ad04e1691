#include "cluster_top.h"

#include <stdexcept>

namespace sepia {

ClusterTop::ClusterTop(sc_core::sc_module_name name, const std::vector<FrameScene>& frames,
                       const std::vector<PipelinePlan>& plans, const ClusterConfig& cfg)
    : sc_module(name) {
  if (frames.empty()) throw std::invalid_argument("cluster: no frames");
  const int nodes = static_cast<int>(frames[0].nodes.size());
  const int display_id = nodes;
  network_ = std::make_unique<Network>("network", nodes, cfg.network);

  for (int n = 0; n < nodes; ++n) {
    const std::string id = std::to_string(n);
    const BoardTrace trace =
        n < static_cast<int>(cfg.traces.size()) ? cfg.traces[static_cast<size_t>(n)] : BoardTrace{};
    const bool rtl = !trace.path.empty() ||
                     (n < static_cast<int>(cfg.board_is_rtl.size()) && cfg.board_is_rtl[n]);
    if (rtl) {
      boards_.push_back(
          std::make_unique<BoardRtl>(("board" + id).c_str(), n, *network_, cfg.board, trace));
    } else {
      boards_.push_back(
          std::make_unique<BoardModel>(("board" + id).c_str(), n, *network_, cfg.board));
    }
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
    const std::string id = std::to_string(n);
    csr_links_.push_back(std::make_unique<sc_core::sc_fifo<FrameConfigPtr>>(
        ("csr" + id).c_str(), static_cast<int>(frames.size())));
    hosts_.push_back(std::make_unique<HostNode>(
        ("host" + id).c_str(), std::move(host_frames[static_cast<size_t>(n)]),
        boards_[static_cast<size_t>(n)]->local_inbox(), cfg.host));
    hosts_.back()->csr_out(*csr_links_.back());
    boards_[static_cast<size_t>(n)]->csr_in(*csr_links_.back());
  }
  display_ = std::make_unique<DisplayNode>("display", network_->inbox(display_id),
                                           std::move(display_frames));
}

}  // namespace sepia
