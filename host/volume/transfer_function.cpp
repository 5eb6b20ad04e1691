#include "transfer_function.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace sepia {

TransferFunction make_piecewise_linear(std::vector<TfPoint> points) {
  if (points.empty()) throw std::invalid_argument("transfer function needs at least one point");
  std::stable_sort(points.begin(), points.end(),
                   [](const TfPoint& a, const TfPoint& b) { return a.t < b.t; });
  TransferFunction tf;
  for (int e = 0; e < TransferFunction::kSize; ++e) {
    const double t = e / 4095.0;
    glm::dvec4 v;
    if (t <= points.front().t) {
      v = points.front().rgba;
    } else if (t >= points.back().t) {
      v = points.back().rgba;
    } else {
      size_t k = 1;
      while (points[k].t < t) ++k;
      const TfPoint& a = points[k - 1];
      const TfPoint& b = points[k];
      const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
      v = a.rgba * (1.0 - w) + b.rgba * w;
    }
    tf.lut[e] = glm::vec4(glm::clamp(v, 0.0, 1.0));
  }
  return tf;
}

TransferFunction parse_transfer_function(const std::string& text, const std::string& what) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(what + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array() || j["points"].empty())
    throw std::runtime_error(what + ": transfer function needs a non-empty \"points\" array");
  std::vector<TfPoint> pts;
  for (const auto& p : j["points"]) {
    if (!p.is_array() || p.size() != 5)
      throw std::runtime_error(what + ": each point must be [t, r, g, b, a]");
    double v[5];
    for (int i = 0; i < 5; ++i) {
      if (!p[i].is_number()) throw std::runtime_error(what + ": point values must be numbers");
      v[i] = p[i].get<double>();
      if (!(v[i] >= 0.0 && v[i] <= 1.0))
        throw std::runtime_error(what + ": point values must be in [0, 1]");
    }
    pts.push_back({v[0], glm::dvec4(v[1], v[2], v[3], v[4])});
  }
  TransferFunction tf = make_piecewise_linear(pts);
  if (j.contains("gradient_opacity")) {
    const auto& g = j["gradient_opacity"];
    // Checked as stored, in float (classification divides by high - low): 1e-50 < 2e-50
    // both round to 0, and 1e300 does not fit.
    auto as_float = [](const nlohmann::json& x, float* f) {
      if (!x.is_number() || !(std::fabs(x.get<double>()) <= std::numeric_limits<float>::max()))
        return false;
      *f = static_cast<float>(x.get<double>());
      return true;
    };
    if (!g.is_object() || !g.contains("low") || !g.contains("high") ||
        !as_float(g["low"], &tf.gradient_low) || !as_float(g["high"], &tf.gradient_high) ||
        !(tf.gradient_high > tf.gradient_low))
      throw std::runtime_error(what + ": gradient_opacity needs numbers low < high");
    tf.gradient_modulation = true;
  }
  if (j.contains("min_opacity")) {
    const auto& m = j["min_opacity"];
    if (!m.is_number() || !(m.get<double>() >= 0.0 && m.get<double>() <= 1.0))
      throw std::runtime_error(what + ": min_opacity must be a number in [0, 1]");
    tf.min_opacity = m.get<float>();
  }
  return tf;
}

TransferFunction load_transfer_function(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open transfer function file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_transfer_function(ss.str(), path);
}

TransferFunction default_transfer_function(const std::string& name) {
  if (name == "phantom") {
    // shell 0.25 faint blue, ball 0.45 (0.70 with core) orange, small spheres bright
    return make_piecewise_linear({{0.00, {0.0, 0.0, 0.0, 0.0}},
                                  {0.08, {0.3, 0.5, 1.0, 0.0}},
                                  {0.25, {0.4, 0.6, 1.0, 0.05}},
                                  {0.35, {0.9, 0.6, 0.3, 0.03}},
                                  {0.45, {1.0, 0.6, 0.2, 0.08}},
                                  {0.70, {1.0, 0.9, 0.8, 0.35}},
                                  {1.00, {1.0, 1.0, 1.0, 0.6}}});
  }
  if (name == "marschner-lobb" || name == "ml") {
    // a soft isosurface around 0.5
    return make_piecewise_linear({{0.00, {0.0, 0.0, 0.0, 0.0}},
                                  {0.42, {0.9, 0.8, 0.6, 0.0}},
                                  {0.50, {0.9, 0.8, 0.6, 0.25}},
                                  {0.58, {0.9, 0.8, 0.6, 0.25}},
                                  {1.00, {0.9, 0.8, 0.6, 0.25}}});
  }
  if (name.find("brainsmall") != std::string::npos) {
    // VolPack's examples/volume.h: opacity ramps 0 at density 0 to 1 at 24 (of 255),
    // times 0 below gradient 5, 1 above 20 (of 221 = VP_GRAD_MAX).
    TransferFunction tf = make_piecewise_linear({{0.0, {1.0, 1.0, 1.0, 0.0}},
                                                 {24.0 / 255.0, {1.0, 1.0, 1.0, 1.0}},
                                                 {1.0, {1.0, 1.0, 1.0, 1.0}}});
    tf.gradient_modulation = true;
    tf.gradient_low = 5.0f / 255.0f;
    tf.gradient_high = 20.0f / 255.0f;
    tf.min_opacity = 0.05f;
    return tf;
  }
  return make_piecewise_linear({{0.00, {1.0, 1.0, 1.0, 0.0}},
                                {0.15, {1.0, 0.9, 0.8, 0.0}},
                                {0.40, {1.0, 0.9, 0.8, 0.3}},
                                {1.00, {1.0, 1.0, 1.0, 0.8}}});
}

}  // namespace sepia
