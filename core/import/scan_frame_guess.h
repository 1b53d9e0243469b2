// Scans from elsewhere that are right in themselves but not as holorecon reads
// them: triangles wound the other way (their surfaces face away from the
// space they enclose), another axis up (Z up, as Blender and CAD write), or
// millimetres and centimetres instead of metres. Each is detected from the
// geometry alone, turned right in place, and said in a warning naming the
// parameter that keeps the file as it is.
#pragma once

#include <string>
#include <vector>

#include "import.h"

namespace holo {

struct FrameGuessOptions {
  enum class Winding { kAuto, kKeep, kReverse } winding = Winding::kAuto;
  enum class Up { kAuto, kY, kZ, kMinusZ, kX, kMinusX } up = Up::kAuto;
  double scale = 0;  // 0: auto (metres, centimetres or millimetres from the room's height)
  // Another axis is up when its largest flat surface is this many times the
  // largest one across Y (a floor outweighs any wall of its room).
  double up_ratio = 1.5;
  // ...and so many times alone, whatever the furniture tops say.
  double up_ratio_alone = 8;
};

// What was found, and is to be done (warnings: one line each).
struct FrameGuess {
  bool reversed = false;
  FrameGuessOptions::Up up = FrameGuessOptions::Up::kY;  // the file's axis that becomes +Y
  std::string up_axis = "y";                             // its name
  double scale = 1;
  std::vector<std::string> warnings;
  bool changes() const { return reversed || up != FrameGuessOptions::Up::kY || scale != 1; }
};

// Looks only: a scan handed over in memory is copied just when it changes.
FrameGuess guess_scan_frame(const Scan& scan, const FrameGuessOptions& o);
// Turns the scan as the guess says.
void apply_scan_frame(Scan& scan, const FrameGuess& g);

}  // namespace holo
