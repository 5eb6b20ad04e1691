// Gradients and Phong illumination with directional lights.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <vector>

#include "volume.h"

namespace sepia {

struct DirectionalLight {
  glm::dvec3 direction_eye{0.3, 0.4, 1.0};  // towards the light, eye space (z to the viewer)
  double intensity = 1.0;
};

// colour = base * (ambient + diffuse * sum |n.l| I) + specular * sum |n.h|^shininess I,
// two-sided (a volume's gradient sign says nothing about which side is lit).
struct ShadingParams {
  bool enabled = true;
  double ambient = 0.3;
  double diffuse = 0.6;
  double specular = 0.25;
  double shininess = 20.0;
  std::vector<DirectionalLight> lights = {DirectionalLight{}};
};

// Central-difference gradient of the scalar field at voxel (x, y, z), in normalized
// scalar units (scalar / max) per unit of length, indices clamped at the border.
// `inv_spacing` is 1 / (voxel spacing in units of the smallest spacing).
glm::dvec3 central_difference_gradient(const Volume& v, int x, int y, int z,
                                       const glm::dvec3& inv_spacing);

// The two Phong factors for a unit normal in eye space: out.x multiplies the base colour
// (ambient + diffuse), out.y is added (specular). Shading off gives (1, 0).
glm::dvec2 phong_factors(const glm::dvec3& normal_eye, const ShadingParams& p);

// Whether x^e is computed by repeated squaring: e a whole number in [0, 1024], as the
// usual shininess is.
inline bool whole_exponent(double e) { return e >= 0.0 && e <= 1024.0 && e == std::floor(e); }

// The Blinn half vector of a unit light direction in eye space (the viewer is at +z).
inline glm::dvec3 half_vector(const glm::dvec3& light_dir) {
  return glm::normalize(light_dir + glm::dvec3(0.0, 0.0, 1.0));
}

// Spacing normalized so that its smallest component is 1.
glm::dvec3 normalized_spacing(const glm::dvec3& spacing);

}  // namespace sepia
