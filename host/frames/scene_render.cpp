#include "scene_render.h"

#include <algorithm>
#include <stdexcept>

namespace sepia {

PreparedScene prepare_scene(Volume v, TransferFunction tf, const RenderSettings& rs) {
  PreparedScene s;
  s.volume = std::move(v);
  s.tf = std::move(tf);
  s.shading.enabled = rs.shading;
  s.classified = classify(s.volume, s.tf, rs.threads);
  const int threads = resolve_threads(rs.threads);
  if (threads > 1) s.pool = std::make_shared<WorkerPool>(threads);
  return s;
}

PreparedScene prepare_builtin_scene(const std::string& name, int size, const RenderSettings& rs) {
  return prepare_scene(make_builtin_volume(name, size), default_transfer_function(name), rs);
}

FrameGeometry factorize(const PreparedScene& scene, const ViewParams& view,
                        const RenderSettings& rs) {
  return factorize(scene.volume.dims(), scene.volume.spacing, view, rs.image_width,
                   rs.image_height);
}

ShearWarpOptions shear_warp_options(const RenderSettings& rs) {
  ShearWarpOptions o;
  o.mode = rs.mode;
  o.composite = rs.composite;
  o.minip_threshold = rs.minip_threshold;
  o.iso_threshold = rs.iso_threshold;
  o.early_termination = rs.early_termination;
  o.supersample = rs.supersample;
  o.empty_space_skipping = rs.empty_space_skipping;
  o.threads = rs.threads;
  return o;
}

ShearWarpOptions shear_warp_options(const RenderSettings& rs, const PreparedScene& scene) {
  ShearWarpOptions o = shear_warp_options(rs);
  o.pool = scene.pool.get();  // parallel_tasks uses it when it has threads enough
  return o;
}

std::vector<ImageRgba8> render_node_sbps(const PreparedScene& scene, const ViewParams& view,
                                         const PartitionSpec& partition, const RenderSettings& rs,
                                         std::vector<int>* visibility_order) {
  const FrameGeometry g = factorize(scene, view, rs);
  const Partition p = make_partition(scene.volume.dims(), partition);
  if (visibility_order) *visibility_order = sepia::visibility_order(p, g);
  return render_node_sbps(scene, g, p, rs);
}

std::vector<ImageRgba8> render_node_sbps(const PreparedScene& scene, const FrameGeometry& g,
                                         const Partition& p, const RenderSettings& rs) {
  const ShearWarpOptions opt = shear_warp_options(rs, scene);
  std::vector<ImageRgba8> out;
  out.reserve(p.boxes.size());
  for (const VoxelBox& b : p.boxes)
    out.push_back(render_sbp(scene.classified, g, b, scene.shading, opt));
  return out;
}

ImageWide quantize_sbp(const ImageRgbaF& img, unsigned bits) {
  ImageWide out(img.width, img.height, bits);
  const float m = static_cast<float>(golden::channel_max(bits));
  for (size_t i = 0; i < img.px.size(); ++i) {
    const glm::vec4 p = glm::clamp(img.px[i], 0.0f, 1.0f) * m + 0.5f;
    const uint32_t a = static_cast<uint32_t>(p.a);
    auto q = [&](float c) { return std::min(a, static_cast<uint32_t>(c)); };
    out.px[i] = golden::pack(q(p.r), q(p.g), q(p.b), a, bits);
  }
  return out;
}

std::vector<ImageWide> render_node_sbps_wide(const PreparedScene& scene, const FrameGeometry& g,
                                             const Partition& p, const RenderSettings& rs) {
  if (rs.mode != RenderMode::Float) {
    throw std::invalid_argument("base planes wider than 8 bits need the float renderer");
  }
  const ShearWarpOptions opt = shear_warp_options(rs, scene);
  std::vector<ImageWide> out;
  out.reserve(p.boxes.size());
  for (const VoxelBox& b : p.boxes) {
    out.push_back(quantize_sbp(render_sbp_float(scene.classified, g, b, scene.shading, opt),
                               rs.channel_bits));
  }
  return out;
}

uint64_t composite_identity(Composite c, unsigned bits) {
  const uint32_t m = golden::channel_max(bits);
  return c == Composite::Minip ? golden::pack(m, m, m, m, bits) : 0;
}

golden::BlendOp board_op(Composite c) {
  switch (c) {
    case Composite::Mip:
      return golden::BlendOp::kMax;
    case Composite::Minip:
      return golden::BlendOp::kMin;
    case Composite::Iso:
      return golden::BlendOp::kDepth;
    case Composite::Over:
      break;
  }
  return golden::BlendOp::kOver;
}

uint32_t composite_identity(Composite c) { return c == Composite::Minip ? 0xFFFFFFFFu : 0u; }

ImageRgba8 compose_sbps(const std::vector<ImageRgba8>& sbps, const std::vector<int>& order,
                        Composite c) {
  if (c == Composite::Over) return compose_front_to_back(sbps, order);
  if (c == Composite::Iso)
    throw std::invalid_argument("compose_sbps: iso planes need depths (compose_isos)");
  if (sbps.empty()) throw std::invalid_argument("compose_sbps: no layers");
  std::vector<int> seq = order;
  if (seq.empty())
    for (size_t n = 0; n < sbps.size(); ++n) seq.push_back(static_cast<int>(n));
  ImageRgba8 out(sbps[0].width, sbps[0].height, composite_identity(c));
  const golden::BlendOp op = board_op(c);
  for (int n : seq) {
    if (n < 0 || static_cast<size_t>(n) >= sbps.size())
      throw std::invalid_argument("compose_sbps: order names a missing layer");
    const ImageRgba8& l = sbps[static_cast<size_t>(n)];
    if (l.width != out.width || l.height != out.height)
      throw std::invalid_argument("compose_sbps: layers differ in size");
    for (size_t i = 0; i < out.px.size(); ++i)
      out.px[i] = static_cast<uint32_t>(golden::blend(op, l.px[i], out.px[i], 8));
  }
  return out;
}

std::vector<IsoPlane> render_node_isos(const PreparedScene& scene, const FrameGeometry& g,
                                       const Partition& p, const RenderSettings& rs) {
  RenderSettings r = rs;
  r.composite = Composite::Iso;
  const ShearWarpOptions opt = shear_warp_options(r, scene);
  std::vector<IsoPlane> out(p.boxes.size());
  for (size_t n = 0; n < p.boxes.size(); ++n) {
    if (rs.channel_bits == 8) {
      out[n].rgba = render_sbp(scene.classified, g, p.boxes[n], scene.shading, opt, &out[n].depth);
      continue;
    }
    if (rs.mode != RenderMode::Float) {
      throw std::invalid_argument("iso planes wider than 8 bits need the float renderer");
    }
    // The hit's colour is opaque, so quantizing it keeps it a valid pixel at any width.
    ImageWide w = quantize_sbp(
        render_sbp_float(scene.classified, g, p.boxes[n], scene.shading, opt, &out[n].depth),
        rs.channel_bits);
    out[n].rgba = to_rgba8(w);
    out[n].wide = std::move(w.px);
  }
  return out;
}

IsoPlane compose_isos(const std::vector<IsoPlane>& planes, const std::vector<int>& order) {
  // golden's z-composite of whole images, on the 8-bit colours.
  std::vector<DepthImage> layers;
  layers.reserve(planes.size());
  for (const IsoPlane& l : planes) layers.push_back({to_wide(l.rgba), l.depth});
  DepthImage z = compose_depth(layers, order);
  return {to_rgba8(z.rgba), std::move(z.depth), {}};
}

void finish_sbp(ImageRgba8& sbp, Composite c) {
  if (c != Composite::Minip) return;
  for (uint32_t& p : sbp.px)
    if (p == composite_identity(c)) p = 0;
}

void finish_sbp(ImageWide& sbp, Composite c) {
  if (c != Composite::Minip) return;
  const uint64_t identity = composite_identity(c, sbp.bits);
  for (uint64_t& p : sbp.px)
    if (p == identity) p = 0;
}

ImageRgba8 render_final(const PreparedScene& scene, const ViewParams& view,
                        const RenderSettings& rs) {
  const FrameGeometry g = factorize(scene, view, rs);
  const ShearWarpOptions opt = shear_warp_options(rs, scene);
  if (rs.composite != Composite::Over) {
    // through the 8-bit SBP, as the boards see it: the image 1 node and N nodes give
    ImageRgba8 sbp = render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, opt);
    finish_sbp(sbp, rs.composite);
    return warp_to_final(sbp, g, rs.image_width, rs.image_height, rs.threads, opt.pool);
  }
  if (rs.mode == RenderMode::Float) {
    RowSpans spans;
    const ImageRgbaF sbp = render_sbp_float(scene.classified, g, whole_volume(g.dims),
                                            scene.shading, opt, nullptr, &spans);
    return warp_to_final_rgba8(sbp, g, rs.image_width, rs.image_height, rs.threads, opt.pool,
                               true, &spans);
  }
  return warp_to_final(render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, opt), g,
                       rs.image_width, rs.image_height, rs.threads, opt.pool);
}

ImageRgba8 reference_image(const PreparedScene& scene, const ViewParams& view,
                           const RenderSettings& rs) {
  ReferenceOptions ro;
  ro.step = rs.reference_step;
  ro.threads = rs.threads;
  ro.composite = rs.composite;
  ro.minip_threshold = rs.minip_threshold;
  ro.iso_threshold = rs.iso_threshold;
  ro.supersample = rs.supersample;
  return to_rgba8(reference_render(scene.volume, scene.tf, scene.shading, view, rs.image_width,
                                   rs.image_height, ro));
}

}  // namespace sepia
