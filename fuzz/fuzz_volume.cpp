// libFuzzer: the volume readers (host/volume/volume_io.h). The first byte picks the format
// (0: NIfTI .nii, 1: NRRD .nrrd, 2: VolPack .den, the rest modulo 3); the other bytes are
// the file, written to a private temporary folder because the readers take paths. Every
// input must end in a Volume that keeps volume.h's invariants or in a VolumeFileError
// (volume_io.h's contract); anything else escaping, or a sanitizer report, is a finding.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "volume_io.h"

namespace {

const std::string& temp_dir() {
  static const std::string dir = [] {
    std::string t = "/tmp/sepia_fuzz_volume_XXXXXX";
    if (!mkdtemp(t.data())) std::abort();
    return t;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kExt[3] = {".nii", ".nrrd", ".den"};
  const std::string path = temp_dir() + "/input" + kExt[data[0] % 3];
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!f) std::abort();
  }
  try {
    const sepia::Volume v = sepia::load_volume(path);
    const glm::ivec3 d = v.dims();
    if (d.x < 1 || d.y < 1 || d.z < 1) std::abort();
    if (v.data.size() != v.voxel_count()) std::abort();
    if (v.bits != 8 && v.bits != 12 && v.bits != 16) std::abort();
    for (uint16_t x : v.data) {
      if (x >> v.bits) std::abort();  // every voxel fits the volume's bit depth
    }
    for (int i = 0; i < 3; ++i) {
      if (!(v.spacing[i] > 0.0) || !std::isfinite(v.spacing[i])) std::abort();
    }
  } catch (const sepia::VolumeFileError&) {
    // a clear error: fine
  }
  return 0;
}
