#include "host_node.h"

#include <algorithm>
#include <cstdio>

#include "board_regs.h"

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
  c->op = cf.plan.op;
  c->next_hop = st.next_hop < 0 ? display_id : st.next_hop;
  c->node = node;
  c->depth = cf.scene.depth;
  HostFrame hf;
  hf.samples = bp.samples;
  for (int t : c->local_tiles) {
    auto tile = std::make_shared<Tile>();
    tile->frame = cf.scene.frame;
    tile->tile_id = t;
    tile->px = bp_tile_words(bp, cf.scene.grid, t);
    tile->bits = cf.scene.channel_bits;
    if (c->depth) tile->z = bp_tile_depth(bp, cf.scene.grid, t);
    hf.local_tiles.push_back(tile);
  }
  hf.config = c;
  return hf;
}

HostNode::HostNode(sc_core::sc_module_name name, int node, const HostTiming& timing)
    : sc_module(name), board("board"), frames("frames"), node_(node), timing_(timing) {
  SC_HAS_PROCESS(HostNode);
  SC_THREAD(run);
  SC_THREAD(watch_handoffs);
}

void HostNode::watch_handoffs() {
  for (;;) {
    while (handoffs_.empty()) wait(handoff_event_);
    const auto [f, dma_end] = handoffs_.front();
    for (;;) {
      if (dma->took_local(f)) break;
      sc_core::sc_time since;
      if (!dma->between_frames(&since)) {
        wait(dma->dma_event());  // busy with an earlier frame: the timer has not started
        continue;
      }
      const sc_core::sc_time deadline = std::max(since, dma_end) + timing_.handoff_timeout;
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      if (now >= deadline) {
        health->board_unresponsive(node_, f);
        break;
      }
      wait(deadline - now, dma->dma_event());
    }
    handoffs_.pop_front();
  }
}

void HostNode::write(uint64_t addr, const uint32_t* words, size_t n, sc_core::sc_time& delay) {
  tlm::tlm_generic_payload p;
  p.set_command(tlm::TLM_WRITE_COMMAND);
  p.set_address(addr);
  // The payload only reads through the pointer on a write.
  p.set_data_ptr(reinterpret_cast<unsigned char*>(const_cast<uint32_t*>(words)));
  p.set_data_length(static_cast<unsigned>(4 * n));
  p.set_streaming_width(static_cast<unsigned>(4 * n));
  p.set_byte_enable_ptr(nullptr);
  p.set_dmi_allowed(false);
  p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  board->b_transport(p, delay);
  if (p.is_response_error()) {
    char a[32];
    std::snprintf(a, sizeof a, "0x%llx", static_cast<unsigned long long>(addr));
    SC_REPORT_ERROR(name(), ("the board answered a write to " + std::string(a) + " with " +
                             p.get_response_string())
                                .c_str());
  }
}

void HostNode::set_timeline(Timeline* t) {
  timeline_ = t;
  if (!t) return;
  render_track_ = t->track(Timeline::kHosts, "host " + std::to_string(node_) + " render");
  dma_track_ = t->track(Timeline::kHosts, "host " + std::to_string(node_) + " DMA");
}

void HostNode::run() {
  const int display_id = frames->node_count();
  for (int f = 0; f < frames->frame_count(); ++f) {
    const sc_core::sc_time tick = timing_.frame_period * static_cast<double>(f);
    if (sc_core::sc_time_stamp() < tick) wait(tick - sc_core::sc_time_stamp());
    const ClusterFramePtr cf = frames->frame(f);
    // A node out of the frame's pipeline (its board dead: --fail) has nothing to do.
    if (cf->stage_of_node.at(static_cast<size_t>(node_)) < 0) continue;
    const HostFrame hf = host_frame(*cf, node_, display_id);
    // The configuration's writes take csr_write in all (the board syncs to it before the
    // frame starts).
    sc_core::sc_time delay = timing_.csr_write;
    for (const regs::Write& w : regs::frame_writes(*hf.config)) {
      write(w.addr, w.words.data(), w.words.size(), delay);
    }
    if (delay > sc_core::SC_ZERO_TIME) wait(delay);
    // The base plane is complete only when the last slice is composited.
    const sc_core::sc_time render(static_cast<double>(hf.samples) / timing_.samples_per_second,
                                  sc_core::SC_SEC);
    render_busy_ += render;
    const sc_core::sc_time r0 = sc_core::sc_time_stamp();
    wait(render);
    if (timeline_) timeline_->span(render_track_, "render", r0, sc_core::sc_time_stamp(), f);
    const sc_core::sc_time d0 = sc_core::sc_time_stamp();
    for (const TilePtr& t : hf.local_tiles) {
      // The DMA's words: 32 bits a pixel at 8-bit channels, 64 above (board_regs.h); in a
      // depth frame two a pixel, its colour and its depth word.
      const std::vector<uint64_t> words = payload_words(*t);
      const size_t n32 = words.size() * regs::RegisterFile::dma_bytes_per_pixel(t->bits) / 4;
      sc_core::sc_time dma = dma_time(n32);
      if (t->bits == 8) {
        const std::vector<uint32_t> w(words.begin(), words.end());
        write(regs::local_tile_addr(t->tile_id), w.data(), n32, dma);
      } else {  // each 64-bit word as its two 32-bit halves, low first (little-endian)
        write(regs::local_tile_addr(t->tile_id), reinterpret_cast<const uint32_t*>(words.data()),
              n32, dma);
      }
      if (dma > sc_core::SC_ZERO_TIME) wait(dma);
    }
    if (timeline_ && !hf.local_tiles.empty()) {
      timeline_->span(dma_track_, "DMA", d0, sc_core::sc_time_stamp(), f);
    }
    if (health.size() > 0 && dma.size() > 0 && timing_.handoff_timeout > sc_core::SC_ZERO_TIME &&
        hf.config->net_tiles.empty() && !hf.local_tiles.empty()) {
      handoffs_.emplace_back(f, sc_core::sc_time_stamp());
      handoff_event_.notify(sc_core::SC_ZERO_TIME);
    }
  }
}

}  // namespace sepia
