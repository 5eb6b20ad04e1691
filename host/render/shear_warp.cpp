#include "shear_warp.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>

#include "shading.h"

namespace sepia {

FrameGeometry factorize(glm::ivec3 dims, glm::dvec3 spacing, const ViewParams& view,
                        int image_width, int image_height) {
  if (glm::any(glm::lessThanEqual(dims, glm::ivec3(0))))
    throw std::invalid_argument("factorize: empty volume");
  if (image_width <= 0 || image_height <= 0) throw std::invalid_argument("factorize: empty image");
  FrameGeometry g;
  g.dims = dims;
  g.spacing = normalized_spacing(spacing);
  g.image_width = image_width;
  g.image_height = image_height;

  const glm::dvec3 n(dims);
  const glm::dvec3 center = (n - 1.0) * 0.5;
  const double diag = glm::length((n + 1.0) * g.spacing);
  if (!(view.zoom > 0.0)) throw std::invalid_argument("factorize: zoom must be positive");
  g.pixel_size = diag / std::min(image_width, image_height) / view.zoom;

  glm::dmat4 obj_to_world =
      glm::scale(glm::dmat4(1.0), g.spacing) * glm::translate(glm::dmat4(1.0), -center);
  glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), glm::radians(view.pitch_deg), glm::dvec3(1, 0, 0)) *
                   glm::rotate(glm::dmat4(1.0), glm::radians(view.yaw_deg), glm::dvec3(0, 1, 0));
  glm::dmat4 eye_to_image =
      glm::translate(glm::dmat4(1.0), glm::dvec3(image_width * 0.5 + view.pan_x,
                                                 image_height * 0.5 + view.pan_y, 0.0)) *
      glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / g.pixel_size, -1.0 / g.pixel_size, 1.0));
  g.object_to_image = eye_to_image * rot * obj_to_world;
  g.world_to_eye = glm::dmat3(rot);

  const glm::dmat4 inv = glm::inverse(g.object_to_image);
  g.ray_dir_object = glm::dvec3(inv * glm::dvec4(0.0, 0.0, -1.0, 0.0));
  const glm::dvec3 ad = glm::abs(g.ray_dir_object);
  g.axis = (ad.x >= ad.y && ad.x >= ad.z) ? 0 : (ad.y >= ad.z ? 1 : 2);
  g.perm = glm::ivec3((g.axis + 1) % 3, (g.axis + 2) % 3, g.axis);
  g.nijk = glm::ivec3(dims[g.perm[0]], dims[g.perm[1]], dims[g.perm[2]]);
  const glm::dvec3 d = g.ray_dir_object;
  const double dk = d[g.perm[2]];
  g.k_increasing = dk > 0.0;
  g.shear_i = -d[g.perm[0]] / dk;
  g.shear_j = -d[g.perm[1]] / dk;
  // Fractional slices span (-1, nk); every sample's in-slice position lies in (-1, n):
  // choose trans so that position -1 maps to u >= 0 everywhere.
  const double kmax = g.nijk[2];
  g.trans_i = 1.0 - std::min(-g.shear_i, g.shear_i * kmax);
  g.trans_j = 1.0 - std::min(-g.shear_j, g.shear_j * kmax);
  const double off_i_max = g.trans_i + std::max(-g.shear_i, g.shear_i * kmax);
  const double off_j_max = g.trans_j + std::max(-g.shear_j, g.shear_j * kmax);
  g.sbp_width = static_cast<int>(std::ceil(g.nijk[0] + off_i_max)) + 1;
  g.sbp_height = static_cast<int>(std::ceil(g.nijk[1] + off_j_max)) + 1;
  g.slice_distance = glm::length(glm::dvec3(obj_to_world * glm::dvec4(d / std::abs(dk), 0.0)));

  const glm::dvec4 o = g.object_to_image * glm::dvec4(base_to_object(g, 0, 0, 0), 1.0);
  const glm::dvec4 ou = g.object_to_image * glm::dvec4(base_to_object(g, 1, 0, 0), 1.0);
  const glm::dvec4 ov = g.object_to_image * glm::dvec4(base_to_object(g, 0, 1, 0), 1.0);
  g.warp = glm::dmat3(glm::dvec3(ou.x - o.x, ou.y - o.y, 0.0),
                      glm::dvec3(ov.x - o.x, ov.y - o.y, 0.0), glm::dvec3(o.x, o.y, 1.0));
  g.inverse_warp = glm::inverse(g.warp);
  return g;
}

glm::dvec3 base_to_object(const FrameGeometry& g, double u, double v, double k) {
  glm::dvec3 p;
  p[g.perm[0]] = u - (g.shear_i * k + g.trans_i);
  p[g.perm[1]] = v - (g.shear_j * k + g.trans_j);
  p[g.perm[2]] = k;
  return p;
}

}  // namespace sepia
