#include "volume_io.h"

#include <nifti/nifti1.h>
#include <nifti/nifti2.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace sepia {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw VolumeFileError(path + ": " + what);
}

// volume.h's check throws std::runtime_error; this file promises VolumeFileError (found by
// fuzz/fuzz_volume).
void check_dims(int64_t nx, int64_t ny, int64_t nz, const std::string& path) {
  try {
    check_volume_dims(nx, ny, nz, path);
  } catch (const std::runtime_error& e) {
    throw VolumeFileError(e.what());
  }
}

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == b;
  });
}

// Reads a whole file through zlib, which passes plain files through unchanged and
// inflates gzip ones; a truncated or corrupt gzip stream is an error.
std::vector<uint8_t> read_file_bytes(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, "cannot open file (missing or unreadable)");
  }
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) fail(path, "cannot open file");
  gzbuffer(f, 1 << 17);
  std::vector<uint8_t> out;
  std::vector<uint8_t> chunk(1 << 20);
  for (;;) {
    const int n = gzread(f, chunk.data(), static_cast<unsigned>(chunk.size()));
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(f, &err);
      gzclose(f);
      fail(path, "read error (corrupt or truncated gzip data?): " + msg);
    }
    if (n == 0) break;
    out.insert(out.end(), chunk.begin(), chunk.begin() + n);
    if (out.size() > (kMaxVoxels * 8 + (1u << 20))) {
      gzclose(f);
      fail(path, "file is larger than any volume this program accepts");
    }
  }
  int err = 0;
  gzerror(f, &err);
  const bool direct = gzdirect(f) != 0;
  gzclose(f);
  if (err != Z_OK && err != Z_STREAM_END) fail(path, "read error (truncated gzip data?)");
  (void)direct;
  return out;
}

enum class SampleType { U8, S8, U16, S16, U32, S32, F32, F64 };

size_t sample_size(SampleType t) {
  switch (t) {
    case SampleType::U8:
    case SampleType::S8:
      return 1;
    case SampleType::U16:
    case SampleType::S16:
      return 2;
    case SampleType::U32:
    case SampleType::S32:
    case SampleType::F32:
      return 4;
    case SampleType::F64:
      return 8;
  }
  return 1;
}

template <typename T>
T load_raw(const uint8_t* p, bool swap) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

double load_sample(const uint8_t* p, SampleType t, bool swap) {
  switch (t) {
    case SampleType::U8:
      return *p;
    case SampleType::S8:
      return static_cast<int8_t>(*p);
    case SampleType::U16:
      return load_raw<uint16_t>(p, swap);
    case SampleType::S16:
      return load_raw<int16_t>(p, swap);
    case SampleType::U32:
      return load_raw<uint32_t>(p, swap);
    case SampleType::S32:
      return load_raw<int32_t>(p, swap);
    case SampleType::F32:
      return load_raw<float>(p, swap);
    case SampleType::F64:
      return load_raw<double>(p, swap);
  }
  return 0.0;
}

// Fills v.data from n samples at p, following the conversion rule in volume_io.h.
void convert_samples(const std::string& path, const uint8_t* p, SampleType t, bool swap,
                     double slope, double inter, Volume& v) {
  const size_t n = v.voxel_count();
  const size_t sz = sample_size(t);
  const bool identity = (slope == 1.0 && inter == 0.0);
  if (t == SampleType::U8 && identity) {
    for (size_t i = 0; i < n; ++i) v.data[i] = p[i];
    v.bits = 8;
    return;
  }
  std::vector<double> vals(n);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  bool integral = true;
  for (size_t i = 0; i < n; ++i) {
    double x = load_sample(p + i * sz, t, swap) * slope + inter;
    if (!std::isfinite(x)) fail(path, "voxel data contains NaN or infinity");
    vals[i] = x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    if (integral && x != std::floor(x)) integral = false;
  }
  if (integral && lo >= 0.0 && hi <= 65535.0) {
    v.bits = hi <= 255.0 ? 8 : (hi <= 4095.0 ? 12 : 16);
    for (size_t i = 0; i < n; ++i) v.data[i] = static_cast<uint16_t>(vals[i]);
    return;
  }
  v.bits = 12;
  const double scale = hi > lo ? 4095.0 / (hi - lo) : 0.0;
  for (size_t i = 0; i < n; ++i)
    v.data[i] = static_cast<uint16_t>(std::lround((vals[i] - lo) * scale));
}

// Some NIfTI writers leave pixdim 0 when the spacing is unknown, so a NIfTI spacing that
// is not positive and finite means 1.0. NRRD spacings are checked where they are
// parsed (load_nrrd), so this passes them through unchanged.
double sane_spacing(double s) { return (std::isfinite(s) && s > 0.0) ? s : 1.0; }

void set_spacing(Volume& v, double sx, double sy, double sz) {
  v.spacing = glm::dvec3(sane_spacing(sx), sane_spacing(sy), sane_spacing(sz));
}

// ---------------------------------------------------------------- NIfTI

bool nifti_type(int code, SampleType* t) {
  switch (code) {
    case NIFTI_TYPE_UINT8:
      *t = SampleType::U8;
      return true;
    case NIFTI_TYPE_INT8:
      *t = SampleType::S8;
      return true;
    case NIFTI_TYPE_UINT16:
      *t = SampleType::U16;
      return true;
    case NIFTI_TYPE_INT16:
      *t = SampleType::S16;
      return true;
    case NIFTI_TYPE_UINT32:
      *t = SampleType::U32;
      return true;
    case NIFTI_TYPE_INT32:
      *t = SampleType::S32;
      return true;
    case NIFTI_TYPE_FLOAT32:
      *t = SampleType::F32;
      return true;
    case NIFTI_TYPE_FLOAT64:
      *t = SampleType::F64;
      return true;
    default:
      return false;
  }
}

template <typename T>
void swap_in_place(T& x) {
  x = load_raw<T>(reinterpret_cast<const uint8_t*>(&x), true);
}

Volume nifti_volume(const std::string& path, const std::vector<uint8_t>& bytes, int64_t ndim,
                    const int64_t* dim, int datatype, int bitpix, int64_t vox_offset,
                    int64_t header_size, double slope, double inter, const double* pixdim,
                    bool swap) {
  if (ndim < 1 || ndim > 7)
    fail(path, "bad NIfTI dim[0] = " + std::to_string(ndim) + " (must be 1..7)");
  int64_t d[8] = {ndim, 1, 1, 1, 1, 1, 1, 1};
  for (int i = 1; i <= ndim; ++i) d[i] = dim[i];
  for (int i = 4; i <= ndim; ++i) {
    if (d[i] <= 0) fail(path, "bad NIfTI dim[" + std::to_string(i) + "] = " + std::to_string(d[i]));
  }
  check_dims(d[1], d[2], d[3], path);
  SampleType t;
  if (!nifti_type(datatype, &t)) {
    fail(path, "unsupported NIfTI datatype " + std::to_string(datatype) +
                   " (supported: uint8, int8, uint16, int16, uint32, int32, float32, float64)");
  }
  if (bitpix != 0 && bitpix != static_cast<int>(8 * sample_size(t))) {
    fail(path, "NIfTI bitpix " + std::to_string(bitpix) + " does not match datatype " +
                   std::to_string(datatype));
  }
  if (vox_offset < header_size) vox_offset = header_size;  // n+1 files may say 0
  const uint64_t need = static_cast<uint64_t>(d[1]) * static_cast<uint64_t>(d[2]) *
                        static_cast<uint64_t>(d[3]) * sample_size(t);  // first 3D volume only
  if (static_cast<uint64_t>(vox_offset) > bytes.size() ||
      bytes.size() - static_cast<uint64_t>(vox_offset) < need) {
    fail(path, "truncated: " + std::to_string(need) + " bytes of voxel data expected at offset " +
                   std::to_string(vox_offset) + ", file has " + std::to_string(bytes.size()) +
                   " bytes");
  }
  Volume v(static_cast<int>(d[1]), static_cast<int>(d[2]), static_cast<int>(d[3]));
  if (!std::isfinite(slope) || slope == 0.0) {
    slope = 1.0;
    inter = 0.0;
  }
  if (!std::isfinite(inter)) inter = 0.0;
  convert_samples(path, bytes.data() + vox_offset, t, swap, slope, inter, v);
  set_spacing(v, pixdim[1], ndim >= 2 ? pixdim[2] : 1.0, ndim >= 3 ? pixdim[3] : 1.0);
  return v;
}

}  // namespace

Volume load_nifti(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  if (bytes.size() < 4) fail(path, "truncated: too short for a NIfTI header");
  int32_t sizeof_hdr;
  std::memcpy(&sizeof_hdr, bytes.data(), 4);
  int32_t swapped = sizeof_hdr;
  swap_in_place(swapped);
  const bool swap = (sizeof_hdr != 348 && sizeof_hdr != 540);
  const int32_t hsize = swap ? swapped : sizeof_hdr;
  if (hsize == 348) {
    if (bytes.size() < sizeof(nifti_1_header)) fail(path, "truncated NIfTI-1 header");
    nifti_1_header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    if (std::memcmp(h.magic, "ni1", 4) == 0)
      fail(path, "NIfTI header/image pair (.hdr/.img) is not supported; use a single .nii");
    if (std::memcmp(h.magic, "n+1", 4) != 0) fail(path, "not a NIfTI-1 file (bad magic)");
    if (swap) {
      for (short& x : h.dim) swap_in_place(x);
      for (float& x : h.pixdim) swap_in_place(x);
      swap_in_place(h.datatype);
      swap_in_place(h.bitpix);
      swap_in_place(h.vox_offset);
      swap_in_place(h.scl_slope);
      swap_in_place(h.scl_inter);
    }
    int64_t dim[8];
    double pixdim[8];
    for (int i = 0; i < 8; ++i) {
      dim[i] = h.dim[i];
      pixdim[i] = h.pixdim[i];
    }
    if (!std::isfinite(h.vox_offset) || h.vox_offset < 0 || h.vox_offset > 1e9)
      fail(path, "bad NIfTI vox_offset");
    Volume v = nifti_volume(path, bytes, dim[0], dim, h.datatype, h.bitpix,
                            static_cast<int64_t>(h.vox_offset), 352, h.scl_slope, h.scl_inter,
                            pixdim, swap);
    v.name = path;
    return v;
  }
  if (hsize == 540) {
    if (bytes.size() < sizeof(nifti_2_header)) fail(path, "truncated NIfTI-2 header");
    nifti_2_header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    if (std::memcmp(h.magic, "n+2", 4) != 0)
      fail(path, "not a single-file NIfTI-2 file (bad magic)");
    if (swap) {
      for (int64_t& x : h.dim) swap_in_place(x);
      for (double& x : h.pixdim) swap_in_place(x);
      swap_in_place(h.datatype);
      swap_in_place(h.bitpix);
      swap_in_place(h.vox_offset);
      swap_in_place(h.scl_slope);
      swap_in_place(h.scl_inter);
    }
    if (h.vox_offset < 0 || h.vox_offset > (int64_t{1} << 40)) fail(path, "bad NIfTI vox_offset");
    Volume v = nifti_volume(path, bytes, h.dim[0], h.dim, h.datatype, h.bitpix, h.vox_offset, 544,
                            h.scl_slope, h.scl_inter, h.pixdim, swap);
    v.name = path;
    return v;
  }
  fail(path,
       "not a NIfTI file (sizeof_hdr is " + std::to_string(sizeof_hdr) + ", expected 348 or 540)");
}

// VolPack .den layout (examples/denfile.c): int16 map_version (1, or 0x0100 byte-swapped),
// then int16 orig_min[3], orig_max[3], orig_len[3], extr_min[3], extr_max[3], extr_len[3],
// map_min[3], map_max[3], map_len[3], map_warps, int32 map_length (= product of map_len),
// 62 bytes in all, then map_length 8-bit densities, x fastest.
Volume load_den(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  constexpr size_t kHeader = 62;
  if (bytes.size() < 2) fail(path, "truncated: empty or too short for a .den header");
  int16_t version;
  std::memcpy(&version, bytes.data(), 2);
  bool swap;
  if (version == 1) {
    swap = false;
  } else if (version == 0x0100) {
    swap = true;
  } else {
    fail(path, "not a VolPack density file (map_version " + std::to_string(version) + ")");
  }
  if (bytes.size() < kHeader) fail(path, "truncated .den header (62 bytes expected)");
  auto sh = [&](int index) {
    return static_cast<int64_t>(load_raw<int16_t>(bytes.data() + 2 * index, swap));
  };
  // map_len is shorts 25..27 counting map_version as 0.
  const int64_t nx = sh(25), ny = sh(26), nz = sh(27);
  const int64_t map_length = load_raw<int32_t>(bytes.data() + 58, swap);
  check_dims(nx, ny, nz, path);
  if (map_length != nx * ny * nz) {
    fail(path, "inconsistent .den header: map_length " + std::to_string(map_length) + " is not " +
                   std::to_string(nx) + "*" + std::to_string(ny) + "*" + std::to_string(nz));
  }
  if (bytes.size() - kHeader < static_cast<uint64_t>(map_length)) {
    fail(path, "truncated: " + std::to_string(map_length) + " voxel bytes expected, " +
                   std::to_string(bytes.size() - kHeader) + " present");
  }
  Volume v(static_cast<int>(nx), static_cast<int>(ny), static_cast<int>(nz), 8);
  convert_samples(path, bytes.data() + kHeader, SampleType::U8, false, 1.0, 0.0, v);
  v.name = path;
  return v;
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool nrrd_type(std::string s, SampleType* t) {
  static const std::map<std::string, SampleType> kTypes = {{"uchar", SampleType::U8},
                                                           {"unsigned char", SampleType::U8},
                                                           {"uint8", SampleType::U8},
                                                           {"uint8_t", SampleType::U8},
                                                           {"char", SampleType::S8},
                                                           {"signed char", SampleType::S8},
                                                           {"int8", SampleType::S8},
                                                           {"int8_t", SampleType::S8},
                                                           {"short", SampleType::S16},
                                                           {"short int", SampleType::S16},
                                                           {"signed short", SampleType::S16},
                                                           {"signed short int", SampleType::S16},
                                                           {"int16", SampleType::S16},
                                                           {"int16_t", SampleType::S16},
                                                           {"ushort", SampleType::U16},
                                                           {"unsigned short", SampleType::U16},
                                                           {"unsigned short int", SampleType::U16},
                                                           {"uint16", SampleType::U16},
                                                           {"uint16_t", SampleType::U16},
                                                           {"int", SampleType::S32},
                                                           {"signed int", SampleType::S32},
                                                           {"int32", SampleType::S32},
                                                           {"int32_t", SampleType::S32},
                                                           {"uint", SampleType::U32},
                                                           {"unsigned int", SampleType::U32},
                                                           {"uint32", SampleType::U32},
                                                           {"uint32_t", SampleType::U32},
                                                           {"float", SampleType::F32},
                                                           {"double", SampleType::F64}};
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  auto it = kTypes.find(s);
  if (it == kTypes.end()) return false;
  *t = it->second;
  return true;
}

std::vector<uint8_t> gunzip_bytes(const std::string& path, const uint8_t* p, size_t n) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) fail(path, "zlib init failed");
  std::vector<uint8_t> out;
  std::vector<uint8_t> buf(1 << 20);
  zs.next_in = const_cast<Bytef*>(p);
  zs.avail_in = static_cast<uInt>(n);
  int rc;
  do {
    zs.next_out = buf.data();
    zs.avail_out = static_cast<uInt>(buf.size());
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      inflateEnd(&zs);
      fail(path, "corrupt or truncated gzip data");
    }
    out.insert(out.end(), buf.data(), buf.data() + (buf.size() - zs.avail_out));
    if (rc == Z_OK && zs.avail_in == 0 && zs.avail_out != 0) {
      inflateEnd(&zs);
      fail(path, "truncated gzip data");
    }
  } while (rc != Z_STREAM_END);
  inflateEnd(&zs);
  return out;
}

}  // namespace

// NRRD (teem's format): "NRRD000N" magic line, "field: value" lines, a blank line, then
// the data (attached .nrrd) or a "data file:" naming it (detached .nhdr, relative to the
// header's folder). Required: type, dimension (3, or 2 for one slice), sizes, encoding
// (raw or gzip), endian for multi-byte types. Optional: spacings, byte skip (>= 0).
Volume load_nrrd(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  if (bytes.size() < 8 || std::memcmp(bytes.data(), "NRRD000", 7) != 0)
    fail(path, "not a NRRD header (missing NRRD000x magic)");
  std::map<std::string, std::string> fields;
  size_t pos = 0;
  size_t data_start = std::string::npos;
  bool first = true;
  while (pos < bytes.size()) {
    size_t eol = pos;
    while (eol < bytes.size() && bytes[eol] != '\n') ++eol;
    std::string line(bytes.begin() + static_cast<long>(pos),
                     bytes.begin() + static_cast<long>(eol));
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first) {
      first = false;
      continue;
    }
    if (line.empty()) {
      data_start = pos;
      break;
    }
    if (line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) {
      if (line.find(":=") != std::string::npos) continue;  // key/value pair, ignored
      fail(path, "bad NRRD header line '" + line + "'");
    }
    std::string key = trim(line.substr(0, colon));
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    fields[key] = trim(line.substr(colon + 2));
  }
  auto need = [&](const std::string& k) -> const std::string& {
    auto it = fields.find(k);
    if (it == fields.end()) fail(path, "NRRD header lacks the required field '" + k + "'");
    return it->second;
  };
  SampleType t;
  if (!nrrd_type(need("type"), &t)) fail(path, "unsupported NRRD type '" + need("type") + "'");
  int dimension = 0;
  try {
    dimension = std::stoi(need("dimension"));
  } catch (const std::exception&) {
    fail(path, "bad NRRD dimension '" + need("dimension") + "'");
  }
  if (dimension != 3 && dimension != 2)
    fail(path, "NRRD dimension " + std::to_string(dimension) + " is not supported (2 or 3)");
  int64_t size[3] = {1, 1, 1};
  {
    std::istringstream ss(need("sizes"));
    for (int i = 0; i < dimension; ++i) {
      std::string tok;
      if (!(ss >> tok))
        fail(path, "NRRD sizes has fewer than " + std::to_string(dimension) + " values");
      try {
        size_t used = 0;
        size[i] = std::stoll(tok, &used);
        if (used != tok.size()) throw std::invalid_argument(tok);
      } catch (const std::exception&) {
        fail(path, "bad NRRD size '" + tok + "'");
      }
    }
  }
  check_dims(size[0], size[1], size[2], path);
  std::string encoding = need("encoding");
  std::transform(encoding.begin(), encoding.end(), encoding.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  const bool gz = (encoding == "gzip" || encoding == "gz");
  if (!gz && encoding != "raw")
    fail(path, "unsupported NRRD encoding '" + encoding + "' (raw or gzip)");
  bool swap = false;
  if (sample_size(t) > 1) {
    std::string endian = need("endian");
    if (endian == "big")
      swap = true;
    else if (endian != "little")
      fail(path, "bad NRRD endian '" + endian + "'");
  }
  int64_t skip = 0;
  if (fields.count("byte skip")) {
    try {
      skip = std::stoll(fields["byte skip"]);
    } catch (const std::exception&) {
      fail(path, "bad NRRD byte skip");
    }
    if (skip < 0) fail(path, "NRRD byte skip -1 is not supported");
  }
  std::string data_path = path;
  std::vector<uint8_t> data;
  std::string datafile = fields.count("data file")
                             ? fields["data file"]
                             : (fields.count("datafile") ? fields["datafile"] : "");
  if (!datafile.empty()) {
    if (datafile.rfind("LIST", 0) == 0 || datafile.find('%') != std::string::npos)
      fail(path, "NRRD multi-file data is not supported");
    if (datafile[0] != '/') {
      const auto slash = path.find_last_of('/');
      if (slash != std::string::npos) datafile = path.substr(0, slash + 1) + datafile;
    }
    data_path = datafile;
    std::ifstream f(datafile, std::ios::binary);
    if (!f) fail(path, "cannot open its data file '" + datafile + "'");
    data.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  } else {
    if (data_start == std::string::npos)
      fail(path, "NRRD header has no data (no blank line and no data file)");
    data.assign(bytes.begin() + static_cast<long>(data_start), bytes.end());
  }
  if (data_path != path) data_path = path + " (data file " + data_path + ")";
  if (gz) data = gunzip_bytes(data_path, data.data(), data.size());
  const uint64_t want = static_cast<uint64_t>(size[0]) * static_cast<uint64_t>(size[1]) *
                        static_cast<uint64_t>(size[2]) * sample_size(t);
  if (static_cast<uint64_t>(skip) > data.size() ||
      data.size() - static_cast<uint64_t>(skip) < want) {
    fail(data_path, "truncated: " + std::to_string(want) + " bytes of voxel data expected, " +
                        std::to_string(data.size()) + " present");
  }
  Volume v(static_cast<int>(size[0]), static_cast<int>(size[1]), static_cast<int>(size[2]));
  convert_samples(data_path, data.data() + skip, t, swap, 1.0, 0.0, v);
  if (fields.count("spacings")) {
    // A spacing that does not parse, or that is zero, negative or infinite, is an error:
    // silently rendering at 1.0 would give a plausible but wrongly proportioned image.
    // "nan" is the one exception: the NRRD format defines it as "no spacing known".
    const std::string& field = fields["spacings"];
    std::istringstream ss(field);
    double s[3] = {1, 1, 1};
    for (int i = 0; i < dimension; ++i) {
      std::string tok;
      if (!(ss >> tok))
        fail(path, "NRRD spacings '" + field + "' has fewer than " + std::to_string(dimension) +
                       " values");
      std::string low = tok;
      std::transform(low.begin(), low.end(), low.begin(),
                     [](unsigned char c) { return std::tolower(c); });
      if (low == "nan") continue;
      size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size() || !std::isfinite(x) || x <= 0.0)
        fail(path, "bad NRRD spacings value '" + tok + "' (a positive number or nan expected)");
      s[i] = x;
    }
    set_spacing(v, s[0], s[1], s[2]);
  }
  v.name = path;
  return v;
}

Volume load_volume(const std::string& path) {
  try {
    if (ends_with(path, ".nii") || ends_with(path, ".nii.gz")) return load_nifti(path);
    if (ends_with(path, ".den")) return load_den(path);
    if (ends_with(path, ".nhdr") || ends_with(path, ".nrrd")) return load_nrrd(path);
  } catch (const std::bad_alloc&) {
    fail(path, "out of memory reading the volume");
  } catch (const std::length_error&) {
    fail(path, "volume too large");
  }
  fail(path, "unknown volume file type (expected .nii, .nii.gz, .den, .nhdr or .nrrd)");
}

}  // namespace sepia
