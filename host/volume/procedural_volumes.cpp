#include "procedural_volumes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sepia {
namespace {

constexpr double kPi = 3.14159265358979323846;

double coord(int i, int n) { return -1.0 + 2.0 * (i + 0.5) / n; }

// 0 outside radius r, 1 inside, a smooth (C1) ramp of half-width w across the edge.
double soft_ball(double dist, double r, double w) {
  const double t = std::clamp((r + w - dist) / (2.0 * w), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

Volume make_marschner_lobb(int n) {
  check_volume_dims(n, n, n, "marschner-lobb");
  Volume v(n, n, n, 12);
  v.name = "marschner-lobb";
  constexpr double kFm = 6.0, kAlpha = 0.25;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double px = coord(x, n), py = coord(y, n), pz = coord(z, n);
        const double r = std::sqrt(px * px + py * py);
        const double rho_r = std::cos(2.0 * kPi * kFm * std::cos(kPi * r / 2.0));
        const double f =
            (1.0 - std::sin(kPi * pz / 2.0) + kAlpha * (1.0 + rho_r)) / (2.0 * (1.0 + kAlpha));
        v.at(x, y, z) = static_cast<uint16_t>(std::lround(std::clamp(f, 0.0, 1.0) * 4095.0));
      }
  return v;
}

Volume make_phantom(int n) {
  check_volume_dims(n, n, n, "phantom");
  Volume v(n, n, n, 12);
  v.name = "phantom";
  const double w = std::max(1.5 / n, 0.02);  // 1.5 voxels in [-1, 1] units
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::dvec3 p(coord(x, n), coord(y, n), coord(z, n));
        const double r = glm::length(p);
        double f = 0.25 * (soft_ball(r, 0.85, w) - soft_ball(r, 0.75, w));  // shell
        f += 0.45 * soft_ball(r, 0.55, w);                                  // ball
        f += 0.30 * soft_ball(r, 0.25, w);                                  // core
        f += 0.60 * soft_ball(glm::length(p - glm::dvec3(0.45, 0.35, 0.0)), 0.15, w);
        f += 0.35 * soft_ball(glm::length(p - glm::dvec3(-0.30, -0.20, 0.55)), 0.12, w);
        v.at(x, y, z) = static_cast<uint16_t>(std::lround(std::clamp(f, 0.0, 1.0) * 4095.0));
      }
  return v;
}

std::vector<std::string> builtin_volume_names() { return {"phantom", "marschner-lobb"}; }

Volume make_builtin_volume(const std::string& name, int n) {
  if (n < 4 || n > 1024) {
    throw std::invalid_argument("built-in volume size " + std::to_string(n) +
                                " is out of range (4..1024)");
  }
  if (name == "phantom") return make_phantom(n);
  if (name == "marschner-lobb" || name == "ml") return make_marschner_lobb(n);
  std::string names;
  for (const auto& s : builtin_volume_names()) names += (names.empty() ? "" : ", ") + s;
  throw std::invalid_argument("unknown built-in volume '" + name + "' (valid: " + names + ")");
}

}  // namespace sepia
