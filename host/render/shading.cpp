#include "shading.h"

#include <algorithm>
#include <cmath>

namespace sepia {

glm::dvec3 normalized_spacing(const glm::dvec3& s) {
  const double m = std::min(s.x, std::min(s.y, s.z));
  return m > 0.0 ? s / m : glm::dvec3(1.0);
}

glm::dvec3 central_difference_gradient(const Volume& v, int x, int y, int z,
                                       const glm::dvec3& inv_spacing) {
  const double scale = 0.5 / v.max_value();
  auto s = [&](int a, int b, int c) {
    return static_cast<double>(
        v.at(std::clamp(a, 0, v.nx - 1), std::clamp(b, 0, v.ny - 1), std::clamp(c, 0, v.nz - 1)));
  };
  return glm::dvec3((s(x + 1, y, z) - s(x - 1, y, z)) * inv_spacing.x,
                    (s(x, y + 1, z) - s(x, y - 1, z)) * inv_spacing.y,
                    (s(x, y, z + 1) - s(x, y, z - 1)) * inv_spacing.z) *
         scale;
}

namespace {

// x^e, by repeated squaring when e is a small whole number (the usual shininess).
double power(double x, double e) {
  if (whole_exponent(e)) {
    double r = 1.0, b = x;
    for (unsigned n = static_cast<unsigned>(e); n; n >>= 1, b *= b)
      if (n & 1u) r *= b;
    return r;
  }
  return std::pow(x, e);
}

}  // namespace

glm::dvec2 phong_factors(const glm::dvec3& n, const ShadingParams& p) {
  if (!p.enabled) return {1.0, 0.0};
  double diff = 0.0, spec = 0.0;
  for (const auto& l : p.lights) {
    const double len = glm::length(l.direction_eye);
    if (!(len > 0.0)) continue;
    const glm::dvec3 ld = l.direction_eye / len;
    const glm::dvec3 h = half_vector(ld);
    diff += std::abs(glm::dot(n, ld)) * l.intensity;
    spec += power(std::abs(glm::dot(n, h)), p.shininess) * l.intensity;
  }
  return {p.ambient + p.diffuse * diff, p.specular * spec};
}

}  // namespace sepia
