// A project's scans placed in one frame: the first keeps its own (the
// project's); each other is fitted to the scans placed before it (a rigid fit
// of their walls in the plan refined by ICP: align_scans), and placed by the
// fit that overlaps most where one overlaps enough. A fit within
// `same_frame` of what the scans record keeps the recorded frame (scans of
// one device's map share it). A scan that overlaps none keeps its frame and
// says so (a person places it in the plan).
#pragma once

#include <functional>
#include <string>

#include "project_file.h"

namespace holo {

class Pipeline;

struct PlacementOptions {
  double min_overlap = 0.5;     // of a scan's walls on a placed scan's, to be placed by it
  double same_frame_m = 0.02;   // a fit this close to the recorded frame...
  double same_frame_deg = 0.2;  // ...and turned less than this keeps it
};

// A turn about +Y and a shift: `first`, then `then`.
PlanMove compose(const PlanMove& first, const PlanMove& then);

// `run` takes a scan's pipeline to the floor stage (its caller's settings);
// `progress` hears a line per scan.
void place_scans(Project& p, const PlacementOptions& o,
                 const std::function<void(Pipeline&, const std::string& path)>& run,
                 const std::function<void(const std::string&)>& progress = nullptr);

}  // namespace holo
