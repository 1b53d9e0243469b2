// import: the scan read from its file (or handed over in memory).
#pragma once

#include <memory>
#include <optional>

#include "import/import.h"
#include "import/scan_frame_guess.h"

namespace holo {

struct StageDef;

struct ImportOptions {
  FrameGuessOptions::Winding winding = FrameGuessOptions::Winding::kAuto;
  FrameGuessOptions::Up up = FrameGuessOptions::Up::kAuto;
  std::optional<double> scale;  // empty: auto
  double up_ratio = 1.5;
  double up_ratio_alone = 8;
};

struct ImportOut {
  static constexpr const char* kStage = "import";
  // Shared with the pipeline's input when in memory (a copy where the frame
  // was turned right: FrameGuess). In a single pass its mesh's arrays are
  // handed on to clean (Pipeline::set_single_pass): what stays is the rest
  // (format, offset, group names) and what is below.
  std::shared_ptr<const Scan> held;
  FrameGuess frame;                    // what was found wrong with the file's frame, and done
  size_t vertices = 0, triangles = 0;  // as read (points for a point cloud)
  // The content's seed, taken when the mesh was handed on.
  std::optional<uint64_t> handed_seed;
  const Scan& scan() const { return *held; }
  bool handed_on() const { return handed_seed.has_value(); }
  uint64_t content_seed() const {
    return handed_seed ? *handed_seed : holo::content_seed(held->mesh, held->points);
  }
};

StageDef import_stage();

}  // namespace holo
