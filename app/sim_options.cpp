#include "sim_options.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include "board_driver.h"
#include "channel_bits_auto.h"
#include "golden_sbp.h"

namespace sepia {

const char* to_string(Fidelity f) {
  switch (f) {
    case Fidelity::Golden:
      return "golden";
    case Fidelity::Model:
      return "model";
    case Fidelity::Rtl:
      return "rtl";
    case Fidelity::Auto:
      return "auto";
  }
  return "?";
}
const char* to_string(Topology t) { return t == Topology::Chain ? "chain" : "switched"; }
const char* to_string(RenderMode m) { return m == RenderMode::Fixed ? "fixed" : "float"; }

namespace {

const std::map<std::string, PartitionKind> kPartitions{{"slabs", PartitionKind::Slabs},
                                                       {"bricks", PartitionKind::Bricks}};
const std::map<std::string, RenderMode> kRenderModes{{"float", RenderMode::Float},
                                                     {"fixed", RenderMode::Fixed}};
const std::map<std::string, Fidelity> kFidelities{{"golden", Fidelity::Golden},
                                                  {"model", Fidelity::Model},
                                                  {"rtl", Fidelity::Rtl},
                                                  {"auto", Fidelity::Auto}};
const std::map<std::string, Topology> kTopologies{{"chain", Topology::Chain},
                                                  {"switched", Topology::Switched}};

template <class E>
std::vector<std::string> names(const std::map<std::string, E>& m) {
  std::vector<std::string> v;
  for (const auto& kv : m) v.push_back(kv.first);
  return v;
}

// "A<sep>B", two whole decimal integers and nothing else.
bool parse_int_pair(const std::string& s, char sep, int& a, int& b) {
  const auto at = s.find(sep);
  if (at == std::string::npos) return false;
  try {
    size_t used_a = 0, used_b = 0;
    a = std::stoi(s.substr(0, at), &used_a);
    b = std::stoi(s.substr(at + 1), &used_b);
    return used_a == at && used_b == s.size() - at - 1;
  } catch (const std::exception&) {
    return false;
  }
}

// "WxH" with both in [1, 8192].
std::string parse_image_size(const std::string& s, int& w, int& h) {
  if (!parse_int_pair(s, 'x', w, h)) {
    return "--image: '" + s + "' is not WIDTHxHEIGHT, each side 1..8192 (e.g. 256x256)";
  }
  if (w < 1 || h < 1 || w > 8192 || h > 8192) {
    return "--image: " + s + " is out of range (each side 1..8192)";
  }
  return {};
}

// A floating-point flag's check: a finite number in [lo, hi]. CLI11 reads "nan" and "inf"
// into a double, and a NaN passes CLI::Range (every comparison with it is false), so this
// rejects both before conversion, with the flag's name (CLI11 prefixes it).
CLI::Validator finite_in(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  return CLI::Validator(
      [lo, hi, range = range.str()](std::string& s) -> std::string {
        double v = 0.0;
        size_t used = 0;
        try {
          v = std::stod(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != s.size() || !std::isfinite(v))
          return "'" + s + "' is not a finite number";
        if (v < lo || v > hi) return s + " is out of range " + range;
        return {};
      },
      "FLOAT in " + range.str());
}

}  // namespace

const std::vector<std::pair<std::string, golden::BlendOp>>& blend_modes() {
  static const std::vector<std::pair<std::string, golden::BlendOp>> modes = [] {
    using golden::BlendOp;
    std::vector<std::pair<std::string, BlendOp>> m{{"over", BlendOp::kOver},
                                                   {"under", BlendOp::kOverReverse},
                                                   {"mip", BlendOp::kMax},
                                                   {"minip", BlendOp::kMin}};
    for (unsigned k = 0; k < golden::kBlendOpCount; ++k) {
      const auto op = static_cast<BlendOp>(k);
      if (op != BlendOp::kOver) m.emplace_back(golden::blend_op_name(op), op);
    }
    return m;
  }();
  return modes;
}

bool sends_full_sbp(const SimOptions& opts) {
  // MINIP on a volume pads each node's tiles with min's identity (white, opaque;
  // NodeBasePlane::empty), so the touched tiles alone give the whole composition.
  const bool volume = renders_volume(opts);
  // Depth on a volume pads with colour 0 at kDepthFar (no surface): the depth compare's
  // identity, so that too sends only the touched tiles.
  const bool pads_with_identity = transparent_is_identity(opts.blend_op) ||
                                  (volume && (opts.blend_op == golden::BlendOp::kMin ||
                                              opts.blend_op == golden::BlendOp::kDepth));
  return opts.full_sbp || !pads_with_identity;
}

int parse_sim_options(int argc, char** argv, SimOptions& opts) {
  CLI::App app{
      "sepia-sim: hardware-in-the-loop co-simulation of the Sepia-2 volume-rendering cluster.\n"
      "Each node's base plane streams, tile by tile, through its Sepia-2 board (the Verilated\n"
      "RTL or a transaction model) and over the network to the next board in the frame's\n"
      "visibility order; the display's SBP is checked bit for bit against the golden model.\n"
      "Writes frame PNGs and report.json under --out. With no arguments: the built-in\n"
      "phantom on 4 nodes (bricks) at rtl fidelity.\n"
      "Across processes or hosts: mpirun -np K sepia-sim ... splits the boards over K ranks,\n"
      "with the same frames and report.json (README, \"Across processes and hosts (MPI)\").",
      "sepia-sim"};
  app.option_defaults()->always_capture_default();
  std::string image = std::to_string(opts.width) + "x" + std::to_string(opts.height);
  app.add_option("--out", opts.out_dir, "Output folder for frame PNGs and report.json");
  app.add_option("--scene", opts.scene,
                 "Built-in scene: phantom (nested spheres), marschner-lobb (the reconstruction "
                 "test signal), layers (flat translucent discs, no renderer), fog-column (chart "
                 "2's 48x48x1024 translucent column, seen along its length at --yaw 0 --pitch "
                 "0; --volume-size does not apply; report.json gains sbp_psnr_vs_float_db)")
      ->check(CLI::IsMember({"phantom", "marschner-lobb", "layers", "fog-column"}));
  app.add_option("--volume", opts.volume_path,
                 "Volume file instead of a built-in scene: .nii, .nii.gz, .den (VolPack), "
                 ".nhdr/.nrrd");
  app.add_option("--volume-size", opts.volume_size, "Edge of a built-in volume, in voxels")
      ->check(CLI::Range(4, 1024));
  app.add_option("--tf", opts.transfer_function,
                 "Transfer function (JSON file); default: the volume's own");
  std::string partition = to_string(opts.partition);
  app.add_option("--partition", partition, "Subvolumes: slabs (along z) or bricks")
      ->check(CLI::IsMember(names(kPartitions)));
  app.add_option("--yaw", opts.yaw_deg, "View yaw of the first frame, degrees")
      ->check(finite_in(-360.0, 360.0));
  app.add_option("--pitch", opts.pitch_deg, "View pitch, degrees")->check(finite_in(-360.0, 360.0));
  app.add_option("--orbit-deg", opts.orbit_deg, "Yaw added per frame, degrees")
      ->check(finite_in(-360.0, 360.0));
  std::string render_mode = to_string(opts.render_mode);
  app.add_option("--render-mode", render_mode,
                 "Software VolumePro arithmetic: float, or fixed (VolumePro-like widths)")
      ->check(CLI::IsMember(names(kRenderModes)));
  app.add_option("--early-termination", opts.early_termination,
                 "Ray opacity that ends a ray (early ray termination); 1 turns it off")
      ->check(finite_in(0.5, 1.0));
  app.add_option("--iso-threshold", opts.iso_threshold,
                 "--blend depth: the least sample opacity (classified, per unit length) that is "
                 "a ray's isosurface hit, in (0, 1]; 0.06 finds the skin of brainsmall.den and "
                 "the phantom's ball")
      ->check(finite_in(0.001, 1.0));
  std::string shading = opts.shading ? "on" : "off", skip = opts.skip ? "on" : "off";
  app.add_option("--shading", shading, "Phong shading with one directional light, or unlit")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--supersample", opts.supersample,
                 "Sample planes per volume slice (trilinear between slices when > 1)")
      ->check(CLI::Range(1, 8));
  app.add_option("--skip", skip, "Empty-space skipping (same image, less work)")
      ->check(CLI::IsMember({"on", "off"}));
  bool no_reference = !opts.reference;  // a plain flag: a negated one reads back inverted
  app.add_flag("--no-reference", no_reference,
               "Skip the float64 reference render (and psnr_vs_reference_db)");
  app.add_option("--nodes", opts.nodes, "Number of rendering nodes (one board each)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--frames", opts.frames, "Number of frames to simulate")
      ->check(CLI::Range(1, 100000));
  app.add_option("--image", image,
                 "Final image size in pixels, WIDTHxHEIGHT (the SBP itself for 'layers')");
  app.add_option("--tile", opts.tile_size,
                 "Tile edge in pixels (SBP tiles stream one by one); when a board runs at rtl "
                 "at most the largest square the board's receive slot holds (" +
                     std::to_string(BoardDriver::kSlotWords) +
                     " words), half that with --blend depth (two words a pixel)")
      ->check(CLI::Range(1, 1024));
  std::string fidelity = to_string(opts.fidelity);
  app.add_option("--fidelity", fidelity,
                 "golden: pixels from the C++ golden model, no timing; model: SystemC "
                 "transaction model of every board; rtl: every board is the Verilated RTL; "
                 "auto: model, except the boards a trace or --rtl-boards asks for (board 0 "
                 "as a spot check when none does)")
      ->check(CLI::IsMember(names(kFidelities)));
  app.add_flag("--full-sbp", opts.full_sbp,
               "Pad every node's base plane with transparent pixels to the whole SBP, so "
               "that every node sends and every board blends every SBP tile, not only those "
               "the scene touches (the rendering is unchanged; same pixels, more work: for "
               "measuring what the default saves)");
  std::vector<std::string> blend_names;
  for (const auto& m : blend_modes()) blend_names.push_back(m.first);
  app.add_option("--blend", opts.blend,
                 "The boards' operator, op(src, dst) with src the stream in front: over (front to "
                 "back in visibility order); under = over_reverse along the same order (the "
                 "back-most layer ends up in front); mip = max, minip = min (per channel, alpha "
                 "included; order-free, so a chain streams nodes 0..N-1 whatever the view); or "
                 "any operator of the core by its golden name. The first node's tiles start the "
                 "composition (they pass its board unchanged) and each later node's blend in: "
                 "pixman compositing the layers in the stream's sequence. Operators whose "
                 "identity is not a transparent pixel (clear, src, dst, in, out, atop and their "
                 "reverses, min) send every SBP tile, as --full-sbp. Volumes: over, mip or minip "
                 "(minip pads each node's tiles with min's identity, white opaque, so it sends "
                 "only the touched tiles; pixels no sample reaches end transparent), or depth: "
                 "each node renders its brick's isosurface (the first sample of opacity >= "
                 "--iso-threshold on each ray, with a 24-bit depth), packets carry a depth word "
                 "after each pixel, and the boards z-composite (the nearer wins, on a tie the "
                 "front stream); 8-bit channels, and volumes only (the layers scene has no "
                 "depth)")
      ->check(CLI::IsMember(blend_names));
  app.add_option("--channel-bits", opts.channel_bits_arg,
                 "The boards' channel width: 8, 12 or 16 bits (the renderer's base planes are "
                 "quantized to it, packets carry 4 x that many bits a pixel, the rtl boards are "
                 "the board top built at it, the display checks against golden at it); auto: "
                 "the cheapest width that keeps 40 dB at --nodes pipeline stages, from chart 2's "
                 "measured table (report.json says which and why). Above 8: volumes only, the "
                 "float renderer, untraced boards")
      ->check(CLI::IsMember({"8", "12", "16", "auto"}));
  app.add_option("--rtl-boards", opts.rtl_boards,
                 "Boards (comma-separated ids) simulated at rtl whatever --fidelity says")
      ->delimiter(',')
      ->check(CLI::Range(0, 4095));
  std::string topology = to_string(opts.topology);
  app.add_option("--topology", topology,
                 "chain: fixed daisy chain 0 -> N-1 (slab orders only); switched: fat tree "
                 "of 12-port ServerNet-II-like crossbars")
      ->check(CLI::IsMember(names(kTopologies)));
  app.add_option("--frame-hz", opts.frame_hz, "Renderer frame rate (frame ticks per second)")
      ->check(finite_in(0.1, 1000.0));
  app.add_flag("--quiet", opts.quiet, "No progress line");
  std::string trace_frames;
  app.add_option(
      "--trace", opts.trace_path,
      "Write waveforms (FST) of the traced boards (the whole board top) to this file; with "
      "several boards, FILE.fst becomes FILE.b<N>.fst");
  app.add_option("--trace-frames", trace_frames,
                 "Frames to trace, A:B inclusive (default: all); needs --trace");
  app.add_option("--trace-boards", opts.trace_boards,
                 "Boards to trace, comma-separated (default: 0); they run at rtl; needs --trace")
      ->delimiter(',')
      ->check(CLI::Range(0, 4095));
  app.add_option("--timeline", opts.timeline_path,
                 "Write the run's busy intervals in simulated time to this JSON file, in the "
                 "Chrome trace-event format (open it in ui.perfetto.dev or chrome://tracing): "
                 "each host's render and DMA, each board's frames and packets out, each link, "
                 "the display; one track each");
  app.add_flag("--trace-on-mismatch", opts.trace_on_mismatch,
               "If a frame differs from golden: run it again with the board where it first "
               "diverged traced (a child sepia-sim, same options), writing under --out "
               "mismatch/frameF.boardB.fst and its .gtkw save files, with a marker at the cycle "
               "the wrong tile left that board; prints the gtkwave command that opens them");
  std::string save_frames = "all";
  app.add_option("--save-frames", save_frames,
                 "Frames whose final and reference PNGs are written: all, none, or A:B "
                 "inclusive (every frame is still checked; for long runs)");
  app.add_option("--quantum", opts.quantum_cycles,
                 "Cycles the RTL runs between SystemC synchronisations (temporal decoupling)")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 30));
  app.add_option("--threads", opts.threads,
                 "Threads that clock the rtl boards between synchronisations, SystemC's "
                 "included (1, the default: SystemC's alone; 0: one a hardware thread). "
                 "Results are the same for every count")
      ->check(CLI::Range(0, 256));
  app.add_option("--seed", opts.seed,
                 "Seed of every fault decision (--link-ber, --drop): the same seed gives the "
                 "same faults at every fidelity level and thread count");
  app.add_option("--link-ber", opts.link_ber,
                 "Bit error rate of every link, per bit (0 to 0.01): a damaged packet fails "
                 "its receiver's CRC check, is NACKed and resent")
      ->check(finite_in(0.0, 0.01));
  app.add_option("--drop", opts.drop,
                 "Probability that a packet is lost whole (0 to 0.5): never answered, it is "
                 "resent when the sender's timeout fires")
      ->check(finite_in(0.0, 0.5));
  app.add_option("--max-retries", opts.max_retries,
                 "Resends of one packet (after a NACK or a timeout) before the transmitter "
                 "gives it up (default 8)")
      ->check(CLI::Range(0, 64));
  std::vector<std::string> fail_specs, stall_specs;
  app.add_option("--fail", fail_specs,
                 "A component dies at frame F. board:N@F: from F on board N's brick is left "
                 "out, the pipeline remapped around it, the frames marked degraded, naming the "
                 "brick (switched network only). fabric:X@F (or Y): a whole fabric. "
                 "switch:[X.|Y.]L<level>.<word>@F: one crossbar (the timeline's names; L0 "
                 "the leaves, endpoint E's leaf is L0.<E/6>). link:[X.|Y.]<E>@F: endpoint E's "
                 "link to its leaf switch (a chain: cable E to E+1; the display is endpoint "
                 "N). Packets on a path through a dead part are lost; their sender times out "
                 "and fails the path over to the other fabric. May repeat")
      ->take_all();
  app.add_option("--stall", stall_specs,
                 "board:N@F: board N stops answering at frame F (it takes no more frames and "
                 "acknowledges no packet); board:N@F.T: in mid-frame, after sending T packets "
                 "of frame F (its receiver still answers that frame). The cluster manager declares it dead when its packets go "
                 "unanswered or the watchdog ends its frame: the frames under way with it are "
                 "lost, the later ones remapped around it, degraded, naming its brick. May "
                 "repeat")
      ->take_all();
  app.add_option("--watchdog", opts.watchdog_periods,
                 "A frame's deadline, in frame periods after its tick (or after the previous "
                 "frame ended, if later); a frame not complete by then is ended, marked lost "
                 "(default 4)")
      ->check(CLI::Range(1, 1000));
  app.set_config("--config", "",
                 "Read options from a TOML or INI file (report.json's 'config' is one: any "
                 "run can be repeated from its report); flags on the command line win");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A config file's errors name the file but not the flag that named it.
    std::string what = std::string(dynamic_cast<const CLI::FileError*>(&e) ||
                                           dynamic_cast<const CLI::ConfigError*>(&e)
                                       ? "--config: "
                                       : "") +
                       e.what();
    for (auto& ch : what) {
      if (ch == '\n') ch = ' ';
    }
    std::cerr << "sepia-sim: error: " << what << " (see --help)\n";
    return 2;
  }
  // The named choices become enums here, once (CLI11 has checked each is a member).
  opts.partition = kPartitions.at(partition);
  opts.render_mode = kRenderModes.at(render_mode);
  opts.fidelity = kFidelities.at(fidelity);
  opts.topology = kTopologies.at(topology);
  opts.reference = !no_reference;
  opts.shading = shading == "on";
  opts.skip = skip == "on";
  for (const auto& [name, op] : blend_modes()) {
    if (name == opts.blend) opts.blend_op = op;
  }
  std::string err = parse_image_size(image, opts.width, opts.height);
  // A volume is rendered front to back with over, as a maximum (--blend mip) or minimum
  // (--blend minip) intensity projection (the renderer's per-channel max or min, composited
  // with the boards' max or min), or as isosurfaces with a depth a pixel (--blend depth,
  // z-composited with the boards' depth compare).
  const bool volume = renders_volume(opts);
  const bool depth = opts.blend_op == golden::BlendOp::kDepth;
  if (err.empty() && depth && !volume) {
    err =
        "--blend depth: the layers scene has no depth (its discs are flat); depth compare "
        "z-composites isosurfaces of a volume";
  }
  if (err.empty() && volume && opts.blend_op != golden::BlendOp::kOver &&
      opts.blend_op != golden::BlendOp::kMax && opts.blend_op != golden::BlendOp::kMin && !depth) {
    err = "--blend " + opts.blend +
          ": a volume is rendered front to back with over, or with mip or minip, or as "
          "isosurfaces with depth; other operators need --scene layers";
  }
  if (depth && opts.channel_bits_arg == "auto") {
    // The depth compare picks whole pixels and rounds nothing: any pipeline depth is exact.
    opts.channel_bits = 8;
    opts.channel_bits_reason =
        "depth compare selects whole pixels and rounds nothing, so 8 bits are exact at any "
        "pipeline depth";
  } else if (opts.channel_bits_arg == "auto") {
    const ChannelBitsChoice c = auto_channel_bits(opts.nodes);
    opts.channel_bits = c.bits;
    opts.channel_bits_reason = c.reason;
  } else {
    opts.channel_bits = static_cast<unsigned>(std::stoi(opts.channel_bits_arg));
  }
  if (err.empty() && opts.channel_bits != 8) {
    const std::string w = "--channel-bits " + std::to_string(opts.channel_bits);
    if (!volume) {
      err = w + ": the layers scene is 8-bit (pixman's reference); use a volume";
    } else if (opts.render_mode != RenderMode::Float) {
      err = w +
            ": base planes wider than 8 bits come from the float renderer (--render-mode "
            "float)";
    } else if (!opts.trace_path.empty() || opts.trace_on_mismatch) {
      err = w + ": only the 8-bit board top is built with tracing (--trace, --trace-on-mismatch)";
    }
  }
  if (err.empty() && !trace_frames.empty() &&
      (!parse_int_pair(trace_frames, ':', opts.trace_first, opts.trace_last) ||
       opts.trace_first < 0 || opts.trace_last < opts.trace_first)) {
    err = "--trace-frames: '" + trace_frames + "' is not A:B with 0 <= A <= B (e.g. 2:3)";
  }
  if (save_frames == "none") {
    opts.save_first = 1;
    opts.save_last = 0;
  } else if (save_frames != "all" &&
             (!parse_int_pair(save_frames, ':', opts.save_first, opts.save_last) ||
              opts.save_first < 0 || opts.save_last < opts.save_first)) {
    if (err.empty()) {
      err = "--save-frames: '" + save_frames + "' is not all, none or A:B with 0 <= A <= B";
    }
  }
  if (err.empty() && opts.trace_path.empty() &&
      (!trace_frames.empty() || !opts.trace_boards.empty())) {
    err = "--trace-frames and --trace-boards need --trace FILE.fst";
  }
  if (err.empty() && !opts.timeline_path.empty() && opts.fidelity == Fidelity::Golden) {
    err = "--timeline needs --fidelity model or rtl (golden runs no simulated time)";
  }
  if (err.empty() && !opts.trace_path.empty()) {
    if (opts.fidelity == Fidelity::Golden)
      err = "--trace needs --fidelity model or rtl (golden runs no boards)";
    if (opts.trace_boards.empty()) opts.trace_boards.push_back(0);
    for (int b : opts.trace_boards) {
      if (err.empty() && b >= opts.nodes) {
        err = "--trace-boards: board " + std::to_string(b) + " does not exist (--nodes " +
              std::to_string(opts.nodes) + ")";
      }
    }
  }
  if (err.empty() && opts.trace_on_mismatch && opts.fidelity == Fidelity::Golden) {
    err = "--trace-on-mismatch needs --fidelity model or rtl (golden runs no boards)";
  }
  for (int b : opts.rtl_boards) {
    if (err.empty() && b >= opts.nodes) {
      err = "--rtl-boards: board " + std::to_string(b) + " does not exist (--nodes " +
            std::to_string(opts.nodes) + ")";
    }
  }
  const bool any_rtl = opts.fidelity == Fidelity::Rtl || opts.fidelity == Fidelity::Auto ||
                       !opts.rtl_boards.empty() || !opts.trace_path.empty();
  // the rtl board's receive slot holds a whole tile (a depth frame's: two words a pixel)
  const int per_pixel = depth ? 2 : 1;
  int max_tile = 1;
  while (per_pixel * (max_tile + 1) * (max_tile + 1) <= static_cast<int>(BoardDriver::kSlotWords))
    ++max_tile;
  if (err.empty() && any_rtl && opts.tile_size > max_tile) {
    err = "--tile " + std::to_string(opts.tile_size) + ": rtl boards take " +
          (depth ? "depth " : "") + "tiles of at most " + std::to_string(max_tile) + "x" +
          std::to_string(max_tile) + " (their receive slot holds " +
          std::to_string(BoardDriver::kSlotWords) +
          (depth ? " words, two a pixel with depth)" : " pixels)");
  }
  for (const auto* specs : {&fail_specs, &stall_specs}) {
    for (const std::string& spec : *specs) {
      Failure f;
      const auto kind = specs == &fail_specs ? Failure::kBoardFail : Failure::kBoardStall;
      if (err.empty() && parse_failure(spec, kind, &f, &err)) opts.failures.push_back(f);
      const bool board = f.kind == Failure::kBoardFail || f.kind == Failure::kBoardStall;
      if (err.empty() && board && f.index >= opts.nodes) {
        err = std::string(kind == Failure::kBoardFail ? "--fail " : "--stall ") + spec +
              ": board " + std::to_string(f.index) + " does not exist (--nodes " +
              std::to_string(opts.nodes) + ")";
      }
    }
  }
  for (const Failure& f : opts.failures) {
    if (err.empty() && opts.topology == Topology::Chain && f.kind == Failure::kBoardFail) {
      err =
          "--fail board: a daisy chain has no path around a dead board (use --topology "
          "switched)";
    }
    if (err.empty() && opts.topology == Topology::Chain && f.kind == Failure::kSwitch) {
      err = "--fail switch: a daisy chain has no switches (use --topology switched)";
    }
    if (err.empty() && f.kind == Failure::kLink && f.index > opts.nodes) {
      err = "--fail link: endpoint " + std::to_string(f.index) + " does not exist (0.." +
            std::to_string(opts.nodes) + ", " + std::to_string(opts.nodes) + " the display)";
    }
  }
  if (err.empty() && opts.fidelity == Fidelity::Golden &&
      (opts.link_ber > 0 || opts.drop > 0 || !opts.failures.empty())) {
    err =
        "--link-ber, --drop, --fail and --stall need --fidelity model or rtl (golden runs no "
        "network)";
  }
  if (!opts.rtl_boards.empty() && opts.fidelity == Fidelity::Golden && err.empty()) {
    err = "--rtl-boards needs --fidelity model or rtl (golden runs no boards)";
  }
  if (!err.empty()) {
    std::cerr << "sepia-sim: error: " << err << "\n";
    return 2;
  }
  // Every option, defaults included, so that a later default cannot change a repeated
  // run; an empty list's default ("[]") is left out, as CLI11 cannot read it back.
  std::istringstream all(app.config_to_str(true, false));
  for (std::string line; std::getline(all, line);) {
    if (line.size() < 5 || line.compare(line.size() - 5, 5, "=\"[]\"") != 0) {
      opts.config_toml += line + "\n";
    }
  }
  return -1;
}

}  // namespace sepia
