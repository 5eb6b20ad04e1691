#include "sim_frames.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "fog_column.h"
#include "layer_scene.h"
#include "sim_rank_frames.h"

namespace sepia {

RunScene::RunScene(const SimOptions& opt) : opt_(opt) {
  if (!renders_volume(opt)) {
    name_ = "layers";
    return;
  }
  rs_.image_width = opt.width;
  rs_.image_height = opt.height;
  rs_.mode = opt.render_mode;
  rs_.early_termination = opt.early_termination;
  rs_.shading = opt.shading;
  rs_.supersample = opt.supersample;
  rs_.empty_space_skipping = opt.skip;
  rs_.channel_bits = opt.channel_bits;
  if (opt.blend_op == golden::BlendOp::kMax) rs_.composite = Composite::Mip;
  if (opt.blend_op == golden::BlendOp::kMin) rs_.composite = Composite::Minip;
  if (opt.blend_op == golden::BlendOp::kDepth) rs_.composite = Composite::Iso;
  rs_.iso_threshold = opt.iso_threshold;
  // The volume is classified once, with --tf's table or the volume's own.
  const bool builtin = opt.volume_path.empty();
  name_ = builtin ? opt.scene : opt.volume_path;
  // fog-column: chart 2's scene (fog_column.h), its size fixed.
  const bool fog = builtin && opt.scene == "fog-column";
  Volume v = fog       ? fog_column_volume()
             : builtin ? make_builtin_volume(opt.scene, opt.volume_size)
                       : load_volume(opt.volume_path);
  const std::string tf_name =
      builtin ? opt.scene : std::filesystem::path(opt.volume_path).stem().string();
  TransferFunction tf =
      !opt.transfer_function.empty()
          ? load_transfer_function(opt.transfer_function)
          : (fog ? fog_column_transfer_function() : default_transfer_function(tf_name));
  prepared_ = std::make_unique<PreparedScene>(prepare_scene(std::move(v), tf, rs_));
  partition_ = make_partition(prepared_->volume.dims(), PartitionSpec{opt.partition, opt.nodes});
  // Said before anything runs: bricks cut along more than one axis have no monotone
  // visibility order for a chain to follow (plan_pipeline would refuse every frame).
  const glm::ivec3 g = partition_.grid;
  if (opt.topology == Topology::Chain && !order_free(opt.blend_op) &&
      (g.x > 1) + (g.y > 1) + (g.z > 1) > 1) {
    throw std::invalid_argument(
        "a daisy chain can only composite a monotone visibility order (slabs along one "
        "axis); use the switched topology for bricks");
  }
  orbit_.first_view.yaw_deg = opt.yaw_deg;
  orbit_.first_view.pitch_deg = opt.pitch_deg;
  orbit_.orbit_deg = opt.orbit_deg;
  orbit_.frames = opt.frames;
}

void RunScene::render_across(RankExchange* ranks) {
  ranks_ = ranks;
  if (ranks_) mine_ = nodes_of_rank(opt_.nodes, *ranks_);
}

RunScene::Frames RunScene::make_frames(int n) const {
  Frames fs;
  for (int f = 0; f < n; ++f) {
    const ClusterFramePtr cf = make_frame(f);
    fs.scenes.push_back(cf->scene);
    fs.plans.push_back(cf->plan);
  }
  return fs;
}

ClusterFramePtr RunScene::make_frame(int f) const {
  FrameScene scene;
  std::shared_ptr<const void> view;
  if (!prepared_) {
    scene = layer_frame_scene(opt_.nodes, opt_.width, opt_.height, opt_.tile_size, f);
  } else {
    VolumeFrame vf = render_volume_frame(*prepared_, partition_, orbit_view(orbit_, f), f, rs_,
                                         opt_.tile_size, ranks_ ? &mine_ : nullptr);
    scene = std::move(vf.scene);
    // The nodes render_volume_frame was told to render (a brick with nothing to sample
    // counts too: its samples say nothing of whether it was rendered).
    rendered_ += ranks_ ? static_cast<uint64_t>(std::count(mine_.begin(), mine_.end(), true))
                        : scene.nodes.size();
    view = std::make_shared<const VolumeView>(VolumeView{vf.view, vf.geometry});
  }
  if (ranks_ && prepared_) {
    // Each rank widens its own, and the shares come widened.
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
      if (mine_[n] && sends_full_sbp(opt_)) widen_to_full_sbp(scene.nodes[n], scene);
    }
    share_base_planes(scene, mine_, *ranks_);
  } else if (sends_full_sbp(opt_)) {
    widen_to_full_sbp(scene);
  }
  PipelinePlan plan;
  if (order_free(opt_.blend_op) && opt_.topology == Topology::Chain) {
    // max and min do not depend on the order: the chain streams 0 -> N-1, whatever the
    // visibility order (any BP side would do; the local one goes behind).
    for (int n = 0; n < static_cast<int>(scene.nodes.size()); ++n) plan.chain.push_back(n);
  } else {
    plan = plan_pipeline(scene, opt_.topology == Topology::Chain);
  }
  plan.op = opt_.blend_op;
  return make_cluster_frame(std::move(scene), std::move(plan), std::move(view));
}

void widen_to_full_sbp(FrameScene& s) {
  for (auto& bp : s.nodes) widen_to_full_sbp(bp, s);
}

void widen_to_full_sbp(NodeBasePlane& bp, const FrameScene& s) {
  // Filled with the BP's empty pixel (min's identity for MINIP), as its tiles are padded.
  ImageRgba8 full(s.grid.width, s.grid.height, to_rgba8(bp.empty, s.channel_bits));
  std::vector<uint64_t> wide(bp.wide.empty() ? 0 : full.px.size(), bp.empty);
  // A depth frame's: no surface off the BP; on it its depths (0 if it has none, as
  // bp_tile_depth has them).
  std::vector<uint32_t> depth(s.depth ? full.px.size() : 0, golden::kDepthFar);
  for (int y = 0; y < bp.img.height; ++y) {
    for (int x = 0; x < bp.img.width; ++x) {
      full.at(bp.x0 + x, bp.y0 + y) = bp.img.at(x, y);
      if (!wide.empty())
        wide[static_cast<size_t>(bp.y0 + y) * full.width + bp.x0 + x] = bp_pixel(bp, x, y);
      if (!depth.empty())
        depth[static_cast<size_t>(bp.y0 + y) * full.width + bp.x0 + x] =
            bp.depth.empty() ? 0u : bp.depth[static_cast<size_t>(y) * bp.img.width + x];
    }
  }
  bp.img = std::move(full);
  bp.wide = std::move(wide);
  bp.depth = std::move(depth);
  bp.x0 = bp.y0 = 0;
}

}  // namespace sepia
