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
  // was turned right: FrameGuess).
  std::shared_ptr<const Scan> held;
  FrameGuess frame;  // what was found wrong with the file's frame, and done
  const Scan& scan() const { return *held; }
};

StageDef import_stage();

}  // namespace holo
