// Classification: scalar -> RGBA through a 4096-entry lookup table (the VolumePro 500's
// table size), with optional opacity modulation by gradient magnitude.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "volume.h"

namespace sepia {

struct TransferFunction {
  static constexpr int kSize = 4096;
  // Entry t covers the normalized scalar t / 4095 (scalar / volume max). rgb is the
  // unpremultiplied colour in [0, 1]; a is the opacity of one unit of length (the
  // smallest voxel spacing), in [0, 1].
  std::vector<glm::vec4> lut = std::vector<glm::vec4>(kSize, glm::vec4(0.0f));
  // If set, opacity is multiplied by clamp((|g| - low) / (high - low), 0, 1), |g| the
  // central-difference gradient magnitude in normalized scalar units per unit length.
  bool gradient_modulation = false;
  float gradient_low = 0.0f;
  float gradient_high = 1.0f;
  // Opacities (after modulation) below this are set to 0, as VolPack's
  // VP_MIN_VOXEL_OPACITY: such voxels are empty space.
  float min_opacity = 0.0f;
};

struct TfPoint {
  double t;         // normalized scalar in [0, 1]
  glm::dvec4 rgba;  // unpremultiplied colour and opacity per unit length
};

// Piecewise-linear table through the points (sorted by t; held constant outside).
TransferFunction make_piecewise_linear(std::vector<TfPoint> points);

// JSON: {"points": [[t, r, g, b, a], ...], "gradient_opacity": {"low": L, "high": H},
// "min_opacity": m} ("gradient_opacity" and "min_opacity" optional). Throws std::runtime_error
// naming the file on error.
TransferFunction load_transfer_function(const std::string& path);
TransferFunction parse_transfer_function(const std::string& json_text, const std::string& what);

// A sensible table for "phantom", "marschner-lobb", "brainsmall" (VolPack's example
// ramps: opacity from density 0..24 and gradient 5..20 of 255) or anything else (a
// generic ramp).
TransferFunction default_transfer_function(const std::string& volume_name);

// The lookup-table index of each possible scalar of a volume with `bits` bits.
inline int tf_index(uint32_t scalar, int bits) {
  const uint32_t maxv = (1u << bits) - 1u;
  return static_cast<int>((static_cast<uint64_t>(scalar) * 4095u + maxv / 2) / maxv);
}

}  // namespace sepia
