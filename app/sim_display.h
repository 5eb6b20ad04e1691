// sepia-sim's display, a sink of the cluster's frames: each frame's SBP is checked bit for
// bit against the golden model as it completes, warped into the final image (a PNG under
// --out for the frames --save-frames names), and held against the float64 reference render
// of the same view. Nothing but a few numbers a frame is kept.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frame_log.h"
#include "frame_source.h"
#include "sim_frames.h"
#include "sim_mismatch.h"
#include "sim_options.h"

namespace sepia {

struct DisplayResult {
  bool bitexact = true;             // every frame equal to the golden model's
  std::vector<std::string> images;  // frame_NNNN.png written
  std::vector<std::string> references;
  FrameLog<double> psnr_db;       // per frame, against the reference (empty without one)
  FrameLog<int> active_tiles;     // per frame
  FrameLog<char> principal_axis;  // per frame, 'x', 'y' or 'z' (volumes only)
  // --scene fog-column: per frame, chart 2's measure of the SBP (fog_column.h
  // sbp_accuracy: rounded to 8 bits, against the float one-volume base plane), and the
  // worst frame's largest channel error.
  FrameLog<double> sbp_psnr_db;
  int sbp_max_abs_err = 0;
  double golden_wall_seconds = 0;  // the pixel-wise golden composition of every frame
  double wall_seconds = 0;         // all of the display's work (checks, warps, PNGs, reference)
  std::optional<Mismatch> first_mismatch;  // the first frame that differs: where it went wrong
};

class FrameDisplay final : public FrameSink {
 public:
  FrameDisplay(const SimOptions& opt, const RunScene& scene);
  // Throws if a PNG cannot be written; names a frame that differs on stderr, and for the
  // first such frame where it first went wrong (the board, tile, pixel and cycle).
  void frame_done(const ClusterFrame& cf, ImageRgba8 sbp, const sc_core::sc_time& done) override;
  // --channel-bits 12|16: checked against golden at the width, then shown (warped, PNG,
  // reference) as its 8-bit rounding.
  void frame_done_wide(const ClusterFrame& cf, ImageWide sbp,
                       const sc_core::sc_time& done) override;
  // --blend depth: colour and depth checked against golden's z-composite, then shown as
  // any 8-bit frame.
  void frame_done_depth(const ClusterFrame& cf, ImageWide sbp, std::vector<uint32_t> depth,
                        const sc_core::sc_time& done) override;
  // A frame the watchdog ended: checked against golden with its missing tiles transparent,
  // as the display shows it (the tiles that did arrive must be exact); the report marks it
  // lost.
  void frame_lost(const ClusterFrame& cf, ImageRgba8 sbp, const std::vector<int>& missing,
                  const sc_core::sc_time& done) override;
  const DisplayResult& result() const { return d_; }
  // Bind to every board's tap (ClusterConfig::tap): their tiles, for locating a mismatch.
  tile_tap_if& tap() { return locator_; }

 private:
  const SimOptions& opt_;
  const RunScene& scene_;
  DisplayResult d_;
  MismatchLocator locator_;
  // A frame at its width (and, given, its depths) held against golden: the result, the
  // first mismatch located, the frame's tiles forgotten.
  void check_wide(const ClusterFrame& cf, const ImageWide& sbp, const std::vector<uint32_t>* depth);
  // The 8-bit part of a frame's handling: the image, its PNG and the reference.
  void show(const ClusterFrame& cf, const ImageRgba8& sbp);
  const std::vector<int>* missing_ = nullptr;  // during frame_lost: the tiles that never came
};

}  // namespace sepia
