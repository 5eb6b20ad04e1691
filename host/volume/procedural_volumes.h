// Built-in procedural volumes for tests and the default scene, at any size.
#pragma once

#include <string>
#include <vector>

#include "volume.h"

namespace sepia {

// The Marschner-Lobb test signal (Marschner & Lobb, "An evaluation of reconstruction
// filters for volume rendering", 1994) on [-1, 1]^3 sampled at n^3 voxel centres,
// f_M = 6, alpha = 0.25, scaled to 12 bits (0..4095). Its isosurface 0.5 is the usual
// reconstruction-accuracy benchmark.
Volume make_marschner_lobb(int n);

// A nested-sphere phantom, 12 bits: a soft outer shell, a mid-density ball, a dense core
// and two small off-centre spheres (so that orientation errors show). Edges are smooth
// over about 1.5 voxels, so the signal is band-limited at any size.
Volume make_phantom(int n);

// "phantom" or "marschner-lobb" (alias "ml"); throws std::invalid_argument listing
// builtin_volume_names() for any other name, or if n is not in [4, 1024].
Volume make_builtin_volume(const std::string& name, int n);
std::vector<std::string> builtin_volume_names();

}  // namespace sepia
