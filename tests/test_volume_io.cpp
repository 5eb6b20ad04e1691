// Volume files: every format read correctly from small files built here byte by byte,
// and every kind of bad file rejected with a std::runtime_error naming the file. Also the
// PNG writer: what it writes reads back, and a failed write throws naming the file.
#include <nifti/nifti1.h>
#include <png.h>
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "png_io.h"
#include "procedural_volumes.h"
#include "volume_io.h"

using namespace sepia;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("sepia_test_volume_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write_bytes(const fs::path& p, const std::vector<uint8_t>& b) {
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

void write_gz(const fs::path& p, const std::vector<uint8_t>& b) {
  gzFile f = gzopen(p.string().c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(gzwrite(f, b.data(), static_cast<unsigned>(b.size())) == static_cast<int>(b.size()));
  gzclose(f);
}

template <typename T>
void append(std::vector<uint8_t>& b, T v, bool big_endian = false) {
  uint8_t x[sizeof(T)];
  std::memcpy(x, &v, sizeof(T));
  if (big_endian) std::reverse(x, x + sizeof(T));
  b.insert(b.end(), x, x + sizeof(T));
}

// A NIfTI-1 single file, header built from the library's own struct definition.
std::vector<uint8_t> nifti_bytes(int nx, int ny, int nz, short datatype, short bitpix,
                                 const std::vector<uint8_t>& payload, float slope = 0.f,
                                 float inter = 0.f) {
  nifti_1_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = 348;
  h.dim[0] = 3;
  h.dim[1] = static_cast<short>(nx);
  h.dim[2] = static_cast<short>(ny);
  h.dim[3] = static_cast<short>(nz);
  for (int i = 4; i < 8; ++i) h.dim[i] = 1;
  h.datatype = datatype;
  h.bitpix = bitpix;
  h.pixdim[0] = 1.f;
  h.pixdim[1] = 1.f;
  h.pixdim[2] = 2.f;
  h.pixdim[3] = 0.5f;
  h.vox_offset = 352.f;
  h.scl_slope = slope;
  h.scl_inter = inter;
  std::memcpy(h.magic, "n+1", 4);
  std::vector<uint8_t> b(352, 0);
  std::memcpy(b.data(), &h, sizeof h);
  b.insert(b.end(), payload.begin(), payload.end());
  return b;
}

// A VolPack .den file as examples/denfile.c writes it (native byte order).
std::vector<uint8_t> den_bytes(int nx, int ny, int nz, const std::vector<uint8_t>& payload,
                               int32_t map_length_override = -1) {
  std::vector<uint8_t> b;
  append<int16_t>(b, 1);  // map_version
  for (int arr = 0; arr < 9; ++arr) {
    const int kind = arr % 3;  // min, max, len
    const int16_t vals[3] = {static_cast<int16_t>(kind == 0 ? 0 : (kind == 1 ? nx - 1 : nx)),
                             static_cast<int16_t>(kind == 0 ? 0 : (kind == 1 ? ny - 1 : ny)),
                             static_cast<int16_t>(kind == 0 ? 0 : (kind == 1 ? nz - 1 : nz))};
    for (int16_t v : vals) append<int16_t>(b, v);
  }
  append<int16_t>(b, 0);  // map_warps
  append<int32_t>(b, map_length_override >= 0 ? map_length_override : nx * ny * nz);
  REQUIRE(b.size() == 62);
  b.insert(b.end(), payload.begin(), payload.end());
  return b;
}

std::vector<uint8_t> ramp8(size_t n) {
  std::vector<uint8_t> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = static_cast<uint8_t>((i * 7 + 3) & 0xff);
  return p;
}

void expect_error(const fs::path& p, const std::string& fragment) {
  INFO("file " << p << " expecting '" << fragment << "'");
  try {
    load_volume(p.string());
    FAIL("no exception");
  } catch (const VolumeFileError& e) {  // volume_io.h's contract, not just any runtime_error
    const std::string msg = e.what();
    INFO("message: " << msg);
    CHECK(msg.find(p.string()) != std::string::npos);
    CHECK(msg.find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("NIfTI-1 uint8, int16, float32, .nii and .nii.gz", "[volume_io]") {
  const fs::path d = temp_dir();
  const int nx = 5, ny = 4, nz = 3;
  const auto p8 = ramp8(nx * ny * nz);
  write_bytes(d / "u8.nii", nifti_bytes(nx, ny, nz, NIFTI_TYPE_UINT8, 8, p8));
  write_gz(d / "u8.nii.gz", nifti_bytes(nx, ny, nz, NIFTI_TYPE_UINT8, 8, p8));
  for (const char* name : {"u8.nii", "u8.nii.gz"}) {
    const Volume v = load_volume((d / name).string());
    CHECK(v.nx == nx);
    CHECK(v.ny == ny);
    CHECK(v.nz == nz);
    CHECK(v.bits == 8);
    CHECK(v.spacing.y == Approx(2.0));
    CHECK(v.spacing.z == Approx(0.5));
    for (size_t i = 0; i < p8.size(); ++i) REQUIRE(v.data[i] == p8[i]);
    CHECK(v.at(4, 3, 2) == p8[4 + 5 * (3 + 4 * 2)]);
  }
  // int16 with values up to 3000: kept as 12-bit integers.
  std::vector<uint8_t> p16;
  for (int i = 0; i < nx * ny * nz; ++i) append<int16_t>(p16, static_cast<int16_t>(i * 50));
  write_bytes(d / "s16.nii", nifti_bytes(nx, ny, nz, NIFTI_TYPE_INT16, 16, p16));
  const Volume v16 = load_volume((d / "s16.nii").string());
  CHECK(v16.bits == 12);
  CHECK(v16.at(1, 1, 1) == (1 + 5 * (1 + 4)) * 50);
  // float32 with scl_slope: rescaled from [min, max] to 12 bits.
  std::vector<uint8_t> pf;
  for (int i = 0; i < nx * ny * nz; ++i) append<float>(pf, -1.0f + 0.5f * i);
  write_gz(d / "f32.nii.gz", nifti_bytes(nx, ny, nz, NIFTI_TYPE_FLOAT32, 32, pf, 2.0f, 1.0f));
  const Volume vf = load_volume((d / "f32.nii.gz").string());
  CHECK(vf.bits == 12);
  CHECK(vf.data.front() == 0);
  CHECK(vf.data.back() == 4095);
  CHECK(vf.data[30] == std::lround(30.0 / 59.0 * 4095.0));
}

TEST_CASE("NIfTI big-endian header is byte-swapped", "[volume_io]") {
  const fs::path d = temp_dir();
  std::vector<uint8_t> p16;
  for (int i = 0; i < 8; ++i) append<uint16_t>(p16, static_cast<uint16_t>(1000 + i), true);
  auto b = nifti_bytes(2, 2, 2, NIFTI_TYPE_UINT16, 16, p16);
  // swap the fields the reader uses
  auto swap_at = [&](size_t off, size_t n) { std::reverse(b.begin() + off, b.begin() + off + n); };
  swap_at(0, 4);
  for (int i = 0; i < 8; ++i) swap_at(40 + 2 * i, 2);
  swap_at(70, 2);
  swap_at(72, 2);
  for (int i = 0; i < 8; ++i) swap_at(76 + 4 * i, 4);
  swap_at(108, 4);
  swap_at(112, 4);
  swap_at(116, 4);
  write_bytes(d / "be.nii", b);
  const Volume v = load_volume((d / "be.nii").string());
  CHECK(v.nx == 2);
  CHECK(v.at(1, 1, 1) == 1007);
  CHECK(v.spacing.y == Approx(2.0));
}

TEST_CASE("VolPack .den as denfile.c writes it, and the real brainsmall.den", "[volume_io]") {
  const fs::path d = temp_dir();
  const auto p = ramp8(6 * 5 * 4);
  write_bytes(d / "small.den", den_bytes(6, 5, 4, p));
  const Volume v = load_volume((d / "small.den").string());
  CHECK(v.dims() == glm::ivec3(6, 5, 4));
  CHECK(v.bits == 8);
  for (size_t i = 0; i < p.size(); ++i) REQUIRE(v.data[i] == p[i]);

  const std::string brain = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  if (fs::exists(brain)) {
    const Volume b = load_volume(brain);
    CHECK(b.dims() == glm::ivec3(128, 128, 84));
    uint32_t mx = 0;
    for (auto x : b.data) mx = std::max<uint32_t>(mx, x);
    CHECK(mx > 100);
  } else {
    WARN("brainsmall.den not installed (libvolpack1-dev); real-file check skipped");
  }
}

TEST_CASE("NRRD detached .nhdr raw and gzip, attached .nrrd", "[volume_io]") {
  const fs::path d = temp_dir();
  std::vector<uint8_t> raw;
  for (int i = 0; i < 3 * 4 * 5; ++i) append<uint16_t>(raw, static_cast<uint16_t>(i * 1000), true);
  write_bytes(d / "v.raw", raw);
  {
    std::ofstream h(d / "v.nhdr");
    h << "NRRD0004\n# comment\ntype: unsigned short\ndimension: 3\nsizes: 3 4 5\n"
         "spacings: 1 1 3\nendian: big\nencoding: raw\ndata file: v.raw\n";
  }
  const Volume v = load_volume((d / "v.nhdr").string());
  CHECK(v.dims() == glm::ivec3(3, 4, 5));
  CHECK(v.bits == 16);
  CHECK(v.at(2, 3, 4) == (2 + 3 * (3 + 4 * 4)) * 1000);
  CHECK(v.spacing.z == Approx(3.0));
  {  // "nan" is NRRD's "spacing unknown": that axis gets 1.0, the others keep theirs.
    std::ofstream h(d / "n.nhdr");
    h << "NRRD0004\ntype: unsigned short\ndimension: 3\nsizes: 3 4 5\n"
         "spacings: 0.5 NaN 2\nendian: big\nencoding: raw\ndata file: v.raw\n";
  }
  const Volume n = load_volume((d / "n.nhdr").string());
  CHECK(n.spacing == glm::dvec3(0.5, 1.0, 2.0));

  std::vector<uint8_t> le;
  for (int i = 0; i < 60; ++i) append<uint16_t>(le, static_cast<uint16_t>(i * 10));
  write_gz(d / "v.raw.gz", le);
  {
    std::ofstream h(d / "g.nhdr");
    h << "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 3 4 5\nendian: little\n"
         "encoding: gzip\ndata file: v.raw.gz\n";
  }
  const Volume g = load_volume((d / "g.nhdr").string());
  CHECK(g.bits == 12);
  CHECK(g.at(2, 3, 4) == 590);

  std::string hdr = "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n";
  std::vector<uint8_t> att(hdr.begin(), hdr.end());
  for (int i = 0; i < 8; ++i) att.push_back(static_cast<uint8_t>(i * 30));
  write_bytes(d / "a.nrrd", att);
  const Volume a = load_volume((d / "a.nrrd").string());
  CHECK(a.at(1, 1, 1) == 210);
}

TEST_CASE("bad volume files throw a clear error naming the file", "[volume_io]") {
  const fs::path d = temp_dir();
  expect_error(d / "missing.nii", "cannot open");
  expect_error(d / "unknown.xyz", "unknown volume file type");

  const auto p8 = ramp8(4 * 4 * 4);
  auto good = nifti_bytes(4, 4, 4, NIFTI_TYPE_UINT8, 8, p8);
  write_bytes(d / "trunc_data.nii", std::vector<uint8_t>(good.begin(), good.end() - 10));
  expect_error(d / "trunc_data.nii", "truncated");
  write_bytes(d / "trunc_hdr.nii", std::vector<uint8_t>(good.begin(), good.begin() + 100));
  expect_error(d / "trunc_hdr.nii", "truncated");
  write_bytes(d / "empty.nii", {});
  expect_error(d / "empty.nii", "truncated");
  {  // a gzip stream cut in half
    write_gz(d / "full.nii.gz", good);
    std::ifstream f(d / "full.nii.gz", std::ios::binary);
    std::vector<uint8_t> z((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    z.resize(z.size() / 2);
    write_bytes(d / "cut.nii.gz", z);
    INFO("cut gzip");
    CHECK_THROWS_AS(load_volume((d / "cut.nii.gz").string()), std::runtime_error);
  }
  write_bytes(d / "zero.nii", nifti_bytes(4, 0, 4, NIFTI_TYPE_UINT8, 8, p8));
  expect_error(d / "zero.nii", "dimensions");
  write_bytes(d / "neg.nii", nifti_bytes(4, -3, 4, NIFTI_TYPE_UINT8, 8, p8));
  expect_error(d / "neg.nii", "dimensions");
  write_bytes(d / "huge.nii", nifti_bytes(30000, 30000, 30000, NIFTI_TYPE_UINT8, 8, p8));
  expect_error(d / "huge.nii", "absurd");
  write_bytes(d / "type.nii", nifti_bytes(4, 4, 4, NIFTI_TYPE_COMPLEX64, 64, p8));
  expect_error(d / "type.nii", "datatype");
  write_bytes(d / "badtype.nii", nifti_bytes(4, 4, 4, 12345, 8, p8));
  expect_error(d / "badtype.nii", "datatype");
  {
    auto b = good;
    std::memcpy(b.data() + 344, "xyz", 4);
    write_bytes(d / "magic.nii", b);
    expect_error(d / "magic.nii", "magic");
    b = good;
    b[0] = 7;
    write_bytes(d / "sizeof.nii", b);
    expect_error(d / "sizeof.nii", "not a NIfTI");
  }

  write_bytes(d / "trunc.den", den_bytes(6, 5, 4, ramp8(100)));
  expect_error(d / "trunc.den", "truncated");
  const auto den_header = den_bytes(6, 5, 4, {});
  write_bytes(d / "hdr.den", std::vector<uint8_t>(den_header.begin(), den_header.begin() + 30));
  expect_error(d / "hdr.den", "truncated");
  write_bytes(d / "incons.den", den_bytes(6, 5, 4, ramp8(120), 99));
  expect_error(d / "incons.den", "inconsistent");
  write_bytes(d / "zero.den", den_bytes(6, 0, 4, {}));
  expect_error(d / "zero.den", "dimensions");
  write_bytes(d / "notden.den", {9, 9, 9, 9});
  expect_error(d / "notden.den", "not a VolPack");

  auto nhdr = [&](const std::string& name, const std::string& body) {
    std::ofstream h(d / name);
    h << body;
  };
  write_bytes(d / "r.raw", ramp8(20));
  nhdr("t.nhdr",
       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 4 5\nencoding: raw\ndata file: r.raw\n");
  expect_error(d / "t.nhdr", "truncated");
  nhdr("ty.nhdr",
       "NRRD0004\ntype: complex\ndimension: 3\nsizes: 2 2 5\nencoding: raw\ndata file: r.raw\n");
  expect_error(d / "ty.nhdr", "type");
  nhdr("z.nhdr",
       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 0 5\nencoding: raw\ndata file: r.raw\n");
  expect_error(d / "z.nhdr", "dimensions");
  nhdr("ab.nhdr",
       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 99999 99999 99999\nencoding: raw\ndata file: "
       "r.raw\n");
  expect_error(d / "ab.nhdr", "absurd");
  nhdr("sz.nhdr",
       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 x 5\nencoding: raw\ndata file: r.raw\n");
  expect_error(d / "sz.nhdr", "size");
  nhdr(
      "df.nhdr",
      "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 5\nencoding: raw\ndata file: nothere.raw\n");
  expect_error(d / "df.nhdr", "nothere.raw");
  nhdr("nomagic.nhdr", "hello\n");
  expect_error(d / "nomagic.nhdr", "NRRD");
  nhdr("noty.nhdr", "NRRD0004\ndimension: 3\nsizes: 2 2 5\nencoding: raw\ndata file: r.raw\n");
  expect_error(d / "noty.nhdr", "type");
  // A spacing that does not parse or is not positive names the field, not silently 1.0.
  for (const char* bad : {"1 x 1", "1 0 1", "1 -2 1", "1 inf 1", "1 1.5mm 1", "1 1"}) {
    INFO("spacings: " << bad);
    nhdr("sp.nhdr", std::string("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 5\n"
                                "encoding: raw\ndata file: r.raw\nspacings: ") +
                        bad + "\n");
    expect_error(d / "sp.nhdr", "NRRD spacings");
  }
  fs::remove_all(d);
}

TEST_CASE("built-in volumes: sizes, ranges and unknown names", "[volume]") {
  const Volume ml = make_builtin_volume("marschner-lobb", 41);
  CHECK(ml.dims() == glm::ivec3(41));
  CHECK(ml.bits == 12);
  uint32_t lo = 4095, hi = 0;
  for (auto x : ml.data) {
    lo = std::min<uint32_t>(lo, x);
    hi = std::max<uint32_t>(hi, x);
  }
  CHECK(lo < 200);
  CHECK(hi > 3900);
  const Volume ph = make_builtin_volume("phantom", 33);
  CHECK(ph.dims() == glm::ivec3(33));
  CHECK(ph.at(0, 0, 0) == 0);
  CHECK(ph.at(16, 16, 16) > 2000);
  CHECK(make_builtin_volume("phantom", 7).voxel_count() == 343);
  try {
    make_builtin_volume("teapot", 32);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("phantom") != std::string::npos);
    CHECK(std::string(e.what()).find("marschner-lobb") != std::string::npos);
  }
  CHECK_THROWS_AS(make_builtin_volume("phantom", 0), std::invalid_argument);
}

TEST_CASE("randomly corrupted headers load or throw std::runtime_error, never crash",
          "[volume_io]") {
  const fs::path d = temp_dir();
  const auto good_nii = nifti_bytes(4, 4, 4, NIFTI_TYPE_UINT8, 8, ramp8(64));
  const auto good_den = den_bytes(6, 5, 4, ramp8(120));
  uint32_t seed = 12345;
  auto rnd = [&] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  int loaded = 0, rejected = 0;
  for (int it = 0; it < 600; ++it) {
    const bool nii = it % 2 == 0;
    std::vector<uint8_t> b = nii ? good_nii : good_den;
    const size_t header = nii ? 352 : 62;
    for (int m = 0, n = 1 + static_cast<int>(rnd() % 4); m < n; ++m)
      b[rnd() % header] = static_cast<uint8_t>(rnd());
    if (rnd() % 4 == 0) b.resize(rnd() % b.size());
    const fs::path p = d / (nii ? "fuzz.nii" : "fuzz.den");
    write_bytes(p, b);
    try {
      const Volume v = load_volume(p.string());
      REQUIRE(v.data.size() == v.voxel_count());
      ++loaded;
    } catch (const std::runtime_error&) {
      ++rejected;
    }
  }
  // both outcomes occur: some corruptions leave a valid header, most do not
  CHECK(loaded > 0);
  CHECK(rejected > 0);
  fs::remove_all(d);
}

TEST_CASE("PNG writer: the image reads back and a failed write throws naming the file",
          "[png_io]") {
  ImageRgba8 img(5, 3);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) img.at(x, y) = pack_rgba8(40 * x, 80 * y, 7 + x + y, 255);
  const fs::path d = temp_dir();
  const fs::path p = d / "img.png";
  write_png_over_black(img, p.string());
  {  // read back through libpng's simplified API
    png_image r;
    std::memset(&r, 0, sizeof r);
    r.version = PNG_IMAGE_VERSION;
    REQUIRE(png_image_begin_read_from_file(&r, p.string().c_str()) != 0);
    r.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> px(PNG_IMAGE_SIZE(r));
    REQUIRE(png_image_finish_read(&r, nullptr, px.data(), 0, nullptr) != 0);
    REQUIRE(r.width == 5u);
    REQUIRE(r.height == 3u);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        for (int c = 0; c < 3; ++c)
          CHECK(px[(static_cast<size_t>(y) * 5 + x) * 3 + c] == channel8(img.at(x, y), c));
  }
  auto expect_write_error = [&](const std::string& path) {
    INFO("writing " << path);
    try {
      write_png_over_black(img, path);
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      INFO("message: " << msg);
      CHECK(msg.find(path) != std::string::npos);
    }
  };
  // A directory cannot be opened for writing.
  expect_write_error(d.string());
  // /dev/full opens, but every write fails with ENOSPC; a 5x3 PNG fits in stdio's buffer,
  // so the failure first shows when fclose flushes it.
  if (fs::exists("/dev/full")) expect_write_error("/dev/full");
  // A large image overflows the buffer, so fwrite itself fails, inside libpng.
  if (fs::exists("/dev/full")) {
    ImageRgba8 big(1024, 1024);
    for (size_t i = 0; i < big.px.size(); ++i) big.px[i] = static_cast<uint32_t>(i * 2654435761u);
    INFO("1024x1024 to /dev/full");
    CHECK_THROWS_WITH(write_png_over_black(big, "/dev/full"),
                      Catch::Contains("/dev/full") && Catch::Contains("error writing"));
  }
  fs::remove_all(d);
}
