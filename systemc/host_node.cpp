#include "host_node.h"

namespace sepia {

HostFrame host_frame(const ClusterFrame& cf, int node, int display_id) {
  const PipelineStage& st =
      cf.stages.at(static_cast<size_t>(cf.stage_of_node.at(static_cast<size_t>(node))));
  const NodeBasePlane& bp = cf.scene.nodes[static_cast<size_t>(node)];
  auto c = std::make_shared<FrameConfig>();
  c->frame = cf.scene.frame;
  c->net_tiles = st.net_tiles;
  c->local_tiles = st.local_tiles;
  c->tile_pixels = cf.tile_pixels;
  c->tile_size = cf.scene.grid.tile_size;
  c->local_front = cf.plan.local_front;
  c->next_hop = st.next_hop < 0 ? display_id : st.next_hop;
  HostFrame hf;
  hf.samples = bp.samples;
  for (int t : c->local_tiles) {
    auto tile = std::make_shared<Tile>();
    tile->frame = cf.scene.frame;
    tile->tile_id = t;
    tile->px = bp_tile_pixels(bp, cf.scene.grid, t);
    hf.local_tiles.push_back(tile);
  }
  hf.config = c;
  return hf;
}

HostNode::HostNode(sc_core::sc_module_name name, int node, TileMailbox& board_local,
                   const HostTiming& timing)
    : sc_module(name),
      csr_out("csr_out"),
      frames("frames"),
      node_(node),
      board_local_(board_local),
      timing_(timing) {
  SC_HAS_PROCESS(HostNode);
  SC_THREAD(run);
}

void HostNode::run() {
  const int display_id = frames->node_count();
  for (int f = 0; f < frames->frame_count(); ++f) {
    const sc_core::sc_time tick = timing_.frame_period * static_cast<double>(f);
    if (sc_core::sc_time_stamp() < tick) wait(tick - sc_core::sc_time_stamp());
    HostFrame hf = host_frame(*frames->frame(f), node_, display_id);
    wait(timing_.csr_write);
    csr_out.write(hf.config);
    // The base plane is complete only when the last slice is composited.
    const sc_core::sc_time render(static_cast<double>(hf.samples) / timing_.samples_per_second,
                                  sc_core::SC_SEC);
    render_busy_ += render;
    wait(render);
    for (TilePtr& t : hf.local_tiles) {
      const sc_core::sc_time dma =
          timing_.dma_setup +
          sc_core::sc_time(4.0 * static_cast<double>(t->px.size()) / timing_.pci_bytes_per_second,
                           sc_core::SC_SEC);
      wait(dma);
      board_local_.post(std::move(t), sc_core::sc_time_stamp());
    }
  }
}

}  // namespace sepia
