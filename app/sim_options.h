// sepia-sim's command line (CLI11). The flag names are a contract: README.md lists them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fault_plan.h"
#include "golden_blend.h"
#include "partition.h"
#include "shear_warp_renderer.h"

namespace sepia {

enum class Fidelity { Golden, Model, Rtl, Auto };
enum class Topology { Chain, Switched };
const char* to_string(Fidelity f);
const char* to_string(Topology t);
const char* to_string(RenderMode m);

struct SimOptions {
  std::string out_dir = "sepia-out";
  std::string scene = "phantom";  // layers | phantom | marschner-lobb
  std::string volume_path;        // a volume file instead of a built-in scene
  int volume_size = 128;          // edge of a built-in volume, voxels
  std::string transfer_function;  // JSON file; empty: the volume's default
  PartitionKind partition = PartitionKind::Bricks;
  double yaw_deg = 30.0, pitch_deg = 20.0, orbit_deg = 0.0;
  RenderMode render_mode = RenderMode::Float;
  // The software VolumePro's settings (host/frames/scene_render.h RenderSettings).
  double early_termination = 0.99;  // ray opacity that ends a ray; 1 turns it off
  // --blend depth: the least sample alpha that is a ray's isosurface hit (RenderSettings::
  // iso_threshold: the classified opacity per unit length, before opacity correction).
  double iso_threshold = 0.06;
  bool shading = true;
  int supersample = 1;    // sample planes per slice
  bool skip = true;       // empty-space skipping
  bool reference = true;  // float64 reference render and PSNR per frame
  int nodes = 4;
  int frames = 1;
  int width = 256, height = 256;
  int tile_size = 16;  // the board's receive slot holds 256 pixels
  Fidelity fidelity = Fidelity::Rtl;
  bool full_sbp = false;  // send every SBP tile, not just the touched ones
  // The boards' operator (--blend): its name as given (over, under, mip, minip or a
  // golden::BlendOp name) and the operator it is.
  std::string blend = "over";
  golden::BlendOp blend_op = golden::BlendOp::kOver;
  // The boards' channel width (--channel-bits 8|12|16|auto), resolved: auto picks the
  // cheapest width that keeps 40 dB at the run's pipeline depth (channel_bits_auto.h),
  // and channel_bits_reason says why (empty unless auto).
  std::string channel_bits_arg = "8";
  unsigned channel_bits = 8;
  std::string channel_bits_reason;
  std::vector<int> rtl_boards;  // boards at rtl whatever the default
  Topology topology = Topology::Switched;
  uint64_t quantum_cycles = 256;
  // Clocking the rtl boards, SystemC's included; 0: one a hardware thread. 1 by default:
  // with idle boards gated, batches are short and a worker's handoff costs more than it
  // saves (README, "Simulation speed").
  int threads = 1;
  double frame_hz = 30.0;
  bool quiet = false;
  std::string trace_path;  // FST file; empty: no waveforms
  int trace_first = 0, trace_last = 1 << 30;
  std::vector<int> trace_boards;            // default with --trace: board 0
  std::string timeline_path;                // Chrome trace-event JSON; empty: none
  bool trace_on_mismatch = false;           // re-run the first wrong frame with its board traced
  int save_first = 0, save_last = 1 << 30;  // frames whose PNGs are written (none: 1 > 0)
  // Faults (README, "Faults"): deterministic for a seed.
  uint64_t seed = 1;
  double link_ber = 0;            // per bit, on every link
  double drop = 0;                // per packet
  int max_retries = 8;            // resends of a packet before it is given up
  std::vector<Failure> failures;  // --fail, --stall
  int watchdog_periods = 4;       // a frame's deadline, in frame periods
  // The whole resolved configuration as a --config file (TOML) would give it.
  std::string config_toml;
};

// Parses argv into opts (options may also come from a TOML or INI file, --config FILE;
// the command line wins). Returns -1 to go on, else the exit code to return now (0 after
// --help; 2 after one "sepia-sim: error: ..." line on stderr).
int parse_sim_options(int argc, char** argv, SimOptions& opts);

// --blend's names and the operators they are: over (the default), under (over_reverse),
// mip (max), minip (min), then every golden::BlendOp by its golden name.
const std::vector<std::pair<std::string, golden::BlendOp>>& blend_modes();

// Every node sends every SBP tile: --full-sbp, or an operator whose identity is not the
// pixel the tiles are padded with (a tile only one stream has passes the board unchanged,
// which is then not the tile blended with the padding; golden_sbp.h
// transparent_is_identity). The padding is transparent, but min's identity for minip on a
// volume (NodeBasePlane::empty), which thus sends only the touched tiles; so does depth on
// a volume, whose padding (colour 0 at golden::kDepthFar) is the depth compare's identity.
bool sends_full_sbp(const SimOptions& opts);
// Whether the run renders a volume (a file or a built-in one), not the 'layers' scene.
inline bool renders_volume(const SimOptions& opts) {
  return !(opts.volume_path.empty() && opts.scene == "layers");
}

}  // namespace sepia
