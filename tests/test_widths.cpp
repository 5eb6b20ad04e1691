// --channel-bits 8|12|16 through the whole cluster: a phantom's frames made as sepia-sim
// makes them (RunScene: the float render quantized to the width), on an odd node count,
// as slabs (daisy chain) and bricks (switched network), over a 3-frame orbit, with over
// and with mip and minip. In one SystemC run two clusters in lockstep, every board at rtl (the
// board top verilated at that width, quantum 1) and every board at model level: every frame of both
// equals the golden composition at that width, and the golden board path, word for word;
// the model's frame latency is within a clock a node (plus one) of the rtl's, which holds
// the model's core latency (width + 2) to the RTL's at each width. MINIP's nodes send only
// the tiles they touch, padded with min's identity (NodeBasePlane::empty), so the cropped
// base planes and that padding are what the boards compose.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "channel_bits_auto.h"
#include "cluster_run.h"
#include "sim_display.h"
#include "sim_frames.h"
#include "sim_options.h"

using namespace sepia;

namespace {

constexpr double kClockMs = 15.152e-6;  // a board clock at 66 MHz

SimOptions options(unsigned bits, const std::string& blend, bool bricks) {
  SimOptions o;
  o.scene = "phantom";
  o.volume_size = 32;
  o.width = o.height = 64;
  o.nodes = bricks ? 5 : 3;
  o.partition = bricks ? PartitionKind::Bricks : PartitionKind::Slabs;
  o.topology = bricks ? Topology::Switched : Topology::Chain;
  o.frames = 3;
  o.orbit_deg = 40.0;
  o.tile_size = 16;
  o.channel_bits = bits;
  o.blend = blend;
  for (const auto& [name, op] : blend_modes())
    if (name == blend) o.blend_op = op;
  o.threads = 1;
  return o;
}

void check_width(unsigned bits, const std::string& blend, bool bricks) {
  const SimOptions opt = options(bits, blend, bricks);
  const RunScene scene(opt);
  const bool minip = blend == "minip";
  REQUIRE(opt.blend_op == (minip            ? golden::BlendOp::kMin
                           : blend == "mip" ? golden::BlendOp::kMax
                                            : golden::BlendOp::kOver));
  const auto [scenes, plans] = scene.make_frames(opt.frames);
  // The base planes are at the width: at 12 and 16 bits some channel is above 255 and
  // not the 8-bit value scaled (a wide word is not an 8-bit one in disguise).
  size_t above_255 = 0, off_8bit_grid = 0;
  for (const FrameScene& s : scenes) {
    REQUIRE(s.channel_bits == bits);
    for (const NodeBasePlane& bp : s.nodes) {
      REQUIRE(bp.wide.size() == (bits == 8 ? 0 : bp.img.px.size()));
      for (uint64_t w : bp.wide) {
        for (int c = 0; c < 4; ++c) {
          const uint32_t v = golden::channel(w, c, bits);
          above_255 += v > 255;
          const uint32_t m = golden::channel_max(bits);
          const uint32_t back = (golden::channel(to_rgba8(w, bits), c, 8) * m + 127) / 255;
          off_8bit_grid += v != back;
        }
      }
    }
  }
  if (bits > 8) {
    CHECK(above_255 > 0);
    CHECK(off_8bit_grid > 0);
  }
  if (minip) {
    // The touched tiles only, each BP cropped and padded with min's identity: some tile a
    // node sends holds padding (a pixel outside its BP), so the padding is composed.
    CHECK_FALSE(sends_full_sbp(opt));
    const uint64_t identity = composite_identity(Composite::Minip, bits);
    size_t padded = 0;
    for (const FrameScene& s : scenes) {
      for (const NodeBasePlane& bp : s.nodes) {
        CHECK(bp.empty == identity);
        for (int id : tiles_touched(bp, s.grid)) {
          const TileGrid& g = s.grid;
          for (int y = g.y0(id); y < g.y0(id) + g.tile_height(id); ++y)
            for (int x = g.x0(id); x < g.x0(id) + g.tile_width(id); ++x)
              padded +=
                  x < bp.x0 || y < bp.y0 || x >= bp.x0 + bp.img.width || y >= bp.y0 + bp.img.height;
        }
      }
    }
    CHECK(padded > 0);
  }
  ClusterConfig rtl, model;
  rtl.network.switched = model.network.switched = bricks;
  rtl.board.set_channel_bits(bits);
  model.board.set_channel_bits(bits);
  rtl.board_ops = model.board_ops = board_ops(opt.blend_op);
  rtl.board_is_rtl.assign(static_cast<size_t>(opt.nodes), true);
  rtl.board.quantum_cycles = 1;  // cycle-exact: the timing the model is held against
  const auto results = run_clusters_lockstep(scenes, plans, {rtl, model}, false);
  const ClusterResult& r = results[0];
  const ClusterResult& m = results[1];
  CHECK(r.rtl_board_cycles == r.board_cycles);
  CHECK(r.rtl_board_cycles > 0);
  CHECK(r.handshake_violations == 0);
  REQUIRE(r.sbps.size() == scenes.size());
  REQUIRE(m.sbps.size() == scenes.size());
  REQUIRE(r.wide_sbps.size() == (bits == 8 ? 0 : scenes.size()));
  REQUIRE(m.wide_sbps.size() == r.wide_sbps.size());
  for (size_t f = 0; f < scenes.size(); ++f) {
    INFO("frame " << f);
    const ImageWide golden = golden_compose_sbp_wide(scenes[f], plans[f]);
    REQUIRE(golden.bits == bits);
    CHECK(golden_board_pipeline_wide(scenes[f], plans[f]).px == golden.px);
    if (bits == 8) {
      CHECK(r.sbps[f].px == golden_compose_sbp(scenes[f], plans[f]).px);
      CHECK(m.sbps[f].px == golden_compose_sbp(scenes[f], plans[f]).px);
    } else {
      CHECK(r.wide_sbps[f].bits == bits);
      CHECK(r.wide_sbps[f].px == golden.px);
      CHECK(m.wide_sbps[f].px == golden.px);
      CHECK(r.sbps[f].px == to_rgba8(golden).px);  // the display's 8-bit image of it
    }
    CHECK(std::abs(r.latency_ms[f] - m.latency_ms[f]) <= (opt.nodes + 1) * kClockMs);
  }
}

}  // namespace

// One SystemC simulation per process: one test case per width, mode and partition.
#define WIDTH_CASE(bits, mode, kind, bricks)                                                    \
  TEST_CASE("widths: " #bits " bits, " #mode ", " #kind ": rtl = model = golden", "[widths]") { \
    check_width(bits, #mode, bricks);                                                           \
  }
WIDTH_CASE(8, over, slabs, false)
WIDTH_CASE(8, over, bricks, true)
WIDTH_CASE(8, mip, slabs, false)
WIDTH_CASE(8, mip, bricks, true)
WIDTH_CASE(8, minip, slabs, false)
WIDTH_CASE(8, minip, bricks, true)
WIDTH_CASE(12, over, slabs, false)
WIDTH_CASE(12, over, bricks, true)
WIDTH_CASE(12, mip, slabs, false)
WIDTH_CASE(12, mip, bricks, true)
WIDTH_CASE(12, minip, slabs, false)
WIDTH_CASE(12, minip, bricks, true)
WIDTH_CASE(16, over, slabs, false)
WIDTH_CASE(16, over, bricks, true)
WIDTH_CASE(16, mip, slabs, false)
WIDTH_CASE(16, mip, bricks, true)
WIDTH_CASE(16, minip, slabs, false)
WIDTH_CASE(16, minip, bricks, true)

// The display's check works at the width: a wide SBP equal to golden passes, one that
// differs from it by one LSB of the width in one channel of one pixel (invisible at 8 bits
// once rounded, for most values) fails the run.
TEST_CASE("widths: the display checks a 16-bit SBP against golden at 16 bits", "[widths]") {
  SimOptions opt = options(16, "over", true);
  opt.frames = 1;
  opt.reference = false;
  opt.save_first = 1;  // no PNGs
  opt.save_last = 0;
  const RunScene scene(opt);
  const ClusterFramePtr cf = scene.make_frame(0);
  const ImageWide golden = golden_compose_sbp_wide(cf->scene, cf->plan);
  FrameDisplay good(opt, scene);
  good.frame_done_wide(*cf, golden, sc_core::SC_ZERO_TIME);
  CHECK(good.result().bitexact);
  ImageWide off = golden;
  size_t i = 0;
  while (i < off.px.size() && golden::channel(off.px[i], 0, 16) == 0) ++i;  // some red
  REQUIRE(i < off.px.size());
  off.px[i] -= 1;  // red one LSB lower: still a valid premultiplied pixel
  FrameDisplay bad(opt, scene);
  bad.frame_done_wide(*cf, off, sc_core::SC_ZERO_TIME);
  CHECK_FALSE(bad.result().bitexact);
}

// The display finishes a minip SBP before the warp: pixels no sample reached (still min's
// identity, white) end transparent, so its image is the one-volume image (render_final)
// and its PSNR against the reference is that image's, to the last bit.
TEST_CASE("widths: the display's minip image is the one-volume image", "[widths]") {
  SimOptions opt = options(8, "minip", true);
  opt.frames = 1;
  opt.save_first = 1;  // no PNGs
  opt.save_last = 0;
  const RunScene scene(opt);
  const ClusterFramePtr cf = scene.make_frame(0);
  const auto& vv = *std::static_pointer_cast<const VolumeView>(cf->host_data);
  const ImageRgba8 golden = golden_compose_sbp(cf->scene, cf->plan);
  REQUIRE(std::count(golden.px.begin(), golden.px.end(), 0xFFFFFFFFu) > 0);  // some empty ray
  FrameDisplay display(opt, scene);
  display.frame_done(*cf, golden, sc_core::SC_ZERO_TIME);
  CHECK(display.result().bitexact);
  REQUIRE(display.result().psnr_db.size() == 1);
  const ImageRgba8 one_volume = render_final(scene.prepared(), vv.view, scene.settings());
  const ImageRgba8 truth = reference_image(scene.prepared(), vv.view, scene.settings());
  CHECK(display.result().psnr_db[0] == psnr(one_volume, truth));
}

// At 16 bits the display finishes the SBP at 16 bits (identity: all ones at 16), then
// rounds it to 8: its PSNR against the reference is the 8-bit one-volume image's within
// kDb (the two may differ by the double rounding of the float render, 16 then 8 bits,
// against one rounding to 8; measured equal, 58.24 dB, on this phantom). Unfinished, the
// empty rays stay white: 4.1 dB.
TEST_CASE("widths: the display finishes a 16-bit minip SBP at 16 bits", "[widths]") {
  constexpr double kDb = 0.5;
  SimOptions opt = options(16, "minip", true);
  opt.frames = 1;
  opt.save_first = 1;  // no PNGs
  opt.save_last = 0;
  const RunScene scene(opt);
  const ClusterFramePtr cf = scene.make_frame(0);
  const auto& vv = *std::static_pointer_cast<const VolumeView>(cf->host_data);
  FrameDisplay display(opt, scene);
  display.frame_done_wide(*cf, golden_compose_sbp_wide(cf->scene, cf->plan), sc_core::SC_ZERO_TIME);
  CHECK(display.result().bitexact);
  REQUIRE(display.result().psnr_db.size() == 1);
  RenderSettings rs8 = scene.settings();
  rs8.channel_bits = 8;
  const double one_volume_db = psnr(render_final(scene.prepared(), vv.view, rs8),
                                    reference_image(scene.prepared(), vv.view, scene.settings()));
  INFO("display " << display.result().psnr_db[0] << " dB, 8-bit one-volume " << one_volume_db
                  << " dB");
  CHECK(std::abs(display.result().psnr_db[0] - one_volume_db) <= kDb);
}

// On the links a pixel is one payload word of 4W bits: a tile's packet (3 header words,
// its pixels, the CRC word) takes 4, 6 or 8 bytes a word, which the network's link time
// charges (systemc/network.cpp).
TEST_CASE("widths: a tile's packet on the wire is 4W bits a word", "[widths]") {
  for (unsigned bits : {8u, 12u, 16u}) {
    Tile t;
    t.bits = bits;
    t.px.assign(256, 0);
    CHECK(wire_bytes(t) == uint64_t{bits / 2} * (packet::kHeaderWords + 256 + 1));
  }
}
