// Reading volumes from files: NIfTI-1/NIfTI-2 (.nii, .nii.gz), VolPack density files
// (.den), and raw data described by an NRRD header (.nhdr detached, .nrrd attached).
//
// Every error (missing file, truncated data, zero/negative/absurd dimensions, unknown data
// type, inconsistent header) throws VolumeFileError, a std::runtime_error whose message
// starts with the path and says what is wrong. Nothing here aborts or reads out of bounds.
//
// Scalar conversion: unsigned 8-bit data stays 8-bit. Other types, after NIfTI's
// scl_slope/scl_inter, keep their values when all are integers in [0, 65535] (bits = 12
// if the maximum fits 12 bits, else 16); otherwise they are mapped linearly from
// [min, max] onto [0, 4095] (bits = 12), as a 12-bit VolumePro voxel would hold them.
#pragma once

#include <stdexcept>
#include <string>

#include "volume.h"

namespace sepia {

struct VolumeFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Picks the reader by extension (.nii, .nii.gz, .den, .nhdr, .nrrd); throws on any other.
Volume load_volume(const std::string& path);

Volume load_nifti(const std::string& path);
Volume load_den(const std::string& path);
Volume load_nrrd(const std::string& path);

}  // namespace sepia
