// The shear-warp factorization of a parallel view (Lacroute & Levoy 1994), shared by
// every node of a frame: all subvolumes are sheared into one base-plane coordinate
// system, the Superimage Base Plane (SBP).
//
// Coordinates. Object space is voxel index space (voxel centres at integers, the field
// zero outside [0, n-1]). World space is object space centred on the volume and scaled
// by the normalized spacing. Eye space = rotate_x(pitch) * rotate_y(yaw) * world; the
// camera looks along -z_eye, image x to the right, image y down. The image covers the
// volume's bounding sphere: min(W, H) pixels span the diagonal of the (n+1)^3 support.
// Image pixel (px, py) has its centre at (px + 0.5, py + 0.5); base-plane pixel (u, v)
// at (u, v).
//
// Factorization. The principal axis c is the object axis most parallel to the rays; the
// permuted axes are i = (c+1)%3, j = (c+2)%3, k = c. A ray through base-plane pixel
// (u, v) meets the (possibly fractional) slice k at in-slice position
// (u - off_i(k), v - off_j(k)), off(k) = shear * k + trans. Slices are visited front to
// back (increasing k if k_increasing). The warp maps base-plane (u, v, 1) to image
// (x, y, 1): W = M * S^-1 restricted to the base plane.
#pragma once

#include <glm/glm.hpp>

namespace sepia {

struct ViewParams {
  double yaw_deg = 0.0;    // rotation about the world y axis
  double pitch_deg = 0.0;  // then about the world x axis
  double zoom = 1.0;       // > 1 magnifies (the bounding sphere no longer fits)
  double pan_x = 0.0;      // image-space shift of the volume's centre, in pixels
  double pan_y = 0.0;
};

struct FrameGeometry {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};  // normalized: smallest component 1
  int image_width = 0;
  int image_height = 0;
  double pixel_size = 1.0;          // world units per image pixel
  glm::dmat4 object_to_image{1.0};  // M: object (x, y, z, 1) -> image (x, y, z_eye, 1)
  glm::dmat3 world_to_eye{1.0};     // rotation, for normals
  glm::dvec3 ray_dir_object{0.0};   // front-to-back ray direction in object space
  int axis = 2;                     // principal axis c
  glm::ivec3 perm{0, 1, 2};         // object axes of (i, j, k)
  glm::ivec3 nijk{0};               // dims in (i, j, k) order
  bool k_increasing = true;
  double shear_i = 0.0, shear_j = 0.0;
  double trans_i = 0.0, trans_j = 0.0;
  int sbp_width = 0;
  int sbp_height = 0;
  double slice_distance = 1.0;  // world length of a ray between consecutive slices
  glm::dmat3 warp{1.0};         // base plane (u, v, 1) -> image (x, y, 1), column-major
  glm::dmat3 inverse_warp{1.0};
};

FrameGeometry factorize(glm::ivec3 dims, glm::dvec3 spacing, const ViewParams& view,
                        int image_width, int image_height);

// Object coordinates of base-plane pixel (u, v) on slice k (fractional k allowed).
glm::dvec3 base_to_object(const FrameGeometry& g, double u, double v, double k);

}  // namespace sepia
