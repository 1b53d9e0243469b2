#include "project_placement.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "error.h"
#include "pipeline.h"

namespace holo {

PlanMove compose(const PlanMove& first, const PlanMove& then) {
  return {std::remainder(first.yaw_deg + then.yaw_deg, 360.0), then.apply(first.translation)};
}

namespace {

bool near_identity(const PlanMove& m, const PlacementOptions& o) {
  return std::abs(m.yaw_deg) < o.same_frame_deg && m.translation.norm() < o.same_frame_m;
}

struct Placed {
  size_t index;
  std::unique_ptr<Pipeline> pipeline;
};

std::string placement_line(const ProjectScan& s) {
  char b[200];
  std::snprintf(b, sizeof b, "%s: %s (yaw %.2f deg, shift %.3f m)", s.path.c_str(),
                s.placed.c_str(), s.placement.yaw_deg, s.placement.translation.norm());
  return b;
}

}  // namespace

void place_scans(Project& p, const PlacementOptions& o,
                 const std::function<void(Pipeline&, const std::string& path)>& run,
                 const std::function<void(const std::string&)>& progress) {
  std::vector<Placed> placed;
  for (size_t i = 0; i < p.scans.size(); ++i) {
    ProjectScan& s = p.scans[i];
    auto pipeline = std::make_unique<Pipeline>();
    run(*pipeline, (std::filesystem::path(p.dir) / s.path).string());
    s.placement = PlanMove{};
    s.placed = i == 0 ? "recorded (the project's frame)" : "recorded (overlaps no placed scan)";
    s.placement_rms = s.placement_overlap = 0;
    s.placed_on.clear();
    // The fit on the placed scan it overlaps most.
    const Placed* best = nullptr;
    ScanAlignment fit;
    for (const Placed& q : placed) {
      ScanAlignment a;
      try {
        a = align_scans(*pipeline, *q.pipeline);
      } catch (const Error&) {
        continue;  // too few walls to fit: it overlaps nothing it can show
      }
      if (a.inlier_share >= o.min_overlap && (!best || a.inlier_share > fit.inlier_share))
        best = &q, fit = a;
    }
    if (best) {
      const ProjectScan& to = p.scans[best->index];
      s.placement_rms = fit.rms, s.placement_overlap = fit.inlier_share;
      s.placed_on = to.path;
      if (near_identity(fit.move, o)) {  // the frame `to` recorded: the same device's map
        s.placement = to.placement;
        s.placed = "recorded (shares the frame of " + to.path + ")";
      } else {
        s.placement = compose(fit.move, to.placement);
        s.placed = "aligned to " + to.path;
      }
    }
    if (progress) progress(placement_line(s));
    placed.push_back({i, std::move(pipeline)});
  }
}

}  // namespace holo
