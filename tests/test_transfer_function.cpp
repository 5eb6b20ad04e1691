// Transfer functions: tables, JSON files and their errors, and classification.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "classified_volume.h"
#include "procedural_volumes.h"
#include "shading.h"
#include "transfer_function.h"

using namespace sepia;

TEST_CASE("piecewise-linear table", "[transfer_function]") {
  const TransferFunction tf =
      make_piecewise_linear({{0.5, {1.0, 1.0, 1.0, 1.0}}, {0.0, {0.0, 0.0, 0.0, 0.0}}});
  CHECK(tf.lut.size() == 4096);
  CHECK(tf.lut[0].a == 0.0f);
  CHECK(tf.lut[4095].a == 1.0f);
  CHECK(tf.lut[1024].a == Approx(1024.0 / 4095.0 / 0.5).margin(1e-6));
  CHECK(tf_index(255, 8) == 4095);
  CHECK(tf_index(0, 8) == 0);
  CHECK(tf_index(1234, 12) == 1234);
  CHECK(tf_index(65535, 16) == 4095);
  CHECK_THROWS_AS(make_piecewise_linear({}), std::invalid_argument);
}

TEST_CASE("transfer function JSON and its errors", "[transfer_function]") {
  const TransferFunction tf = parse_transfer_function(
      R"({"points": [[0, 0, 0, 0, 0], [1, 1, 0.5, 0.25, 0.8]],
          "gradient_opacity": {"low": 0.01, "high": 0.1}, "min_opacity": 0.05})",
      "inline");
  CHECK(tf.lut[4095].g == Approx(0.5f));
  CHECK(tf.gradient_modulation);
  CHECK(tf.gradient_high == Approx(0.1f));
  CHECK(tf.min_opacity == Approx(0.05f));
  for (const char* bad :
       {"not json", R"({"pts": []})", R"({"points": []})", R"({"points": [[0, 1, 1]]})",
        R"({"points": [[0, 1, 1, 1, 2]]})", R"({"points": [[0, 1, 1, 1, "x"]]})",
        R"({"points": [[0, 1, 1, 1, 1]], "gradient_opacity": {"low": 1, "high": 0}})",
        R"({"points": [[0, 1, 1, 1, 1]], "min_opacity": 3})",
        // found by fuzz/fuzz_transfer_function: low < high as doubles, not as floats
        R"({"points": [[0, 1, 1, 1, 1]], "gradient_opacity": {"low": 1e-50, "high": 2e-50}})",
        R"({"points": [[0, 1, 1, 1, 1]], "gradient_opacity": {"low": 0, "high": 1e300}})"}) {
    INFO(bad);
    try {
      parse_transfer_function(bad, "tf.json");
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).find("tf.json") != std::string::npos);
    }
  }
  const auto path = std::filesystem::temp_directory_path() / "sepia_test_tf.json";
  {
    std::ofstream f(path);
    f << R"({"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]})";
  }
  CHECK(load_transfer_function(path.string()).lut[4095].a == Approx(0.5f));
  std::filesystem::remove(path);
  CHECK_THROWS_AS(load_transfer_function("/nonexistent/tf.json"), std::runtime_error);
}

namespace {

// The voxel slice order c stores for volume position p (transparent if no run holds it),
// found by walking its row's runs.
ClassifiedVoxel stored_voxel(const ClassifiedVolume& cv, int c, const glm::ivec3& p) {
  const ClassifiedAxis& ax = cv.axes[c];
  const int i = p[(c + 1) % 3], j = p[(c + 2) % 3], k = p[c];
  const size_t row = static_cast<size_t>(j) + static_cast<size_t>(ax.n.y) * k;
  uint64_t offset = ax.row_first_voxel[row];
  for (uint32_t q = ax.row_first_run[row]; q < ax.row_first_run[row + 1]; ++q) {
    const VoxelRun& r = ax.runs[q];
    if (i >= r.begin && i < r.end) return ax.packed[offset + static_cast<uint64_t>(i - r.begin)];
    offset += static_cast<uint64_t>(r.end - r.begin);
  }
  return ClassifiedVoxel{};
}

}  // namespace

TEST_CASE("default tables and classification", "[transfer_function]") {
  for (const char* name : {"phantom", "marschner-lobb", "brainsmall", "anything"}) {
    const TransferFunction tf = default_transfer_function(name);
    float mx = 0.0f;
    for (const auto& e : tf.lut) mx = std::max(mx, e.a);
    CHECK(mx > 0.0f);
  }
  const Volume v = make_phantom(24);
  TransferFunction tf = default_transfer_function("phantom");
  const ClassifiedVolume cv = classify(v, tf, 2);
  CHECK(cv.dims == v.dims());
  size_t opaque[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    const ClassifiedAxis& ax = cv.axes[c];
    size_t stored = 0;
    for (const VoxelRun& r : ax.runs) {
      REQUIRE(r.begin < r.end);
      stored += static_cast<size_t>(r.end - r.begin);
    }
    CHECK(stored == ax.packed.size());
    CHECK(stored > 0);
    CHECK(stored < v.voxel_count());  // the corners are empty
    // runs start and end on a non-transparent voxel, and the gaps between the runs of a
    // row are wider than what a run bridges
    const size_t rows = static_cast<size_t>(ax.n.y) * ax.n.z;
    // (a row's runs' voxels follow its first voxel, run by run), and each voxel is the one
    // the next slice order stores for the same place in the volume
    const glm::ivec3 perm((c + 1) % 3, (c + 2) % 3, c);
    REQUIRE(ax.row_first_voxel.size() == rows + 1);
    CHECK(ax.row_first_voxel[0] == 0);
    CHECK(ax.row_first_voxel[rows] == ax.packed.size());
    size_t compared = 0;
    for (size_t row = 0; row < rows; ++row) {
      uint64_t offset = ax.row_first_voxel[row];
      for (uint32_t q = ax.row_first_run[row]; q < ax.row_first_run[row + 1]; ++q) {
        const VoxelRun& r = ax.runs[q];
        REQUIRE(r.end <= ax.n.x);
        CHECK(ax.packed[offset].alpha != 0);
        CHECK(ax.packed[offset + static_cast<uint64_t>(r.end - r.begin) - 1].alpha != 0);
        if (q > ax.row_first_run[row]) CHECK(r.begin - ax.runs[q - 1].end > kRunBridge);
        for (int i = r.begin; i < r.end; ++i) {
          glm::ivec3 p(0);
          p[perm[0]] = i;
          p[perm[1]] = static_cast<int>(row % static_cast<size_t>(ax.n.y));
          p[perm[2]] = static_cast<int>(row / static_cast<size_t>(ax.n.y));
          const ClassifiedVoxel& a = ax.packed[offset + static_cast<uint64_t>(i - r.begin)];
          const ClassifiedVoxel b = stored_voxel(cv, (c + 1) % 3, p);
          CHECK(a.alpha == b.alpha);
          CHECK(a.normal == b.normal);
          CHECK((a.r == b.r && a.g == b.g && a.b == b.b));
          compared += a.alpha != 0;
        }
        offset += static_cast<uint64_t>(r.end - r.begin);
      }
      CHECK(offset == ax.row_first_voxel[row + 1]);
    }
    CHECK(compared > 0);
    for (const ClassifiedVoxel& x : ax.packed) opaque[c] += x.alpha != 0;
  }
  // every axis holds the same non-transparent voxels
  CHECK(opaque[0] == opaque[1]);
  CHECK(opaque[0] == opaque[2]);
  CHECK(opaque[0] < cv.axes[0].packed.size());  // some gaps were bridged
  // a voxel row longer than a 16-bit run end holds is refused, not wrapped
  CHECK_THROWS_AS(classify(Volume(kMaxRowVoxels + 1, 1, 1), tf, 1), std::length_error);
  // gradient modulation and minimum opacity
  tf.gradient_modulation = true;
  tf.gradient_low = 0.0f;
  tf.gradient_high = 1e6f;
  const glm::dvec3 g(0.3, 0.0, 0.0);
  CHECK(classified_alpha(v, tf, 12, 12, 12, g) ==
        Approx(tf.lut[tf_index(v.at(12, 12, 12), 12)].a * 0.3 / 1e6).margin(1e-9));
  tf.gradient_modulation = false;
  tf.min_opacity = 1.0f;
  CHECK(classified_alpha(v, tf, 12, 12, 12, g) == 0.0);
  // normals survive the 7+7-bit octahedral code to within about a degree
  for (const glm::dvec3 n :
       {glm::dvec3(1, 0, 0), glm::dvec3(0.3, -0.5, 0.8), glm::dvec3(-0.2, 0.1, -0.97)}) {
    const glm::dvec3 d = decode_normal(encode_normal(n));
    CHECK(glm::dot(d, glm::normalize(n)) > std::cos(glm::radians(1.5)));
  }
  CHECK(encode_normal(glm::dvec3(0.0)) == kNoNormal);
  ShadingParams sp;
  sp.enabled = false;
  CHECK(phong_factors(glm::dvec3(0, 0, 1), sp) == glm::dvec2(1.0, 0.0));
}
