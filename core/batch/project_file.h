// A survey's project (DIR/.holorecon-project.json, beside its scans): the
// scans (paths relative to DIR, content fingerprints), each with its session
// (what `run --params`, `--decisions` and `--layout` read: params, exclude,
// objects, layout_edits) and its placement in the project's frame (a turn
// about +Y and a shift, as `holorecon align` writes it), and the storey's
// settings. `holorecon project new DIR` makes one (project_placement.h
// places its scans).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch_tasks.h"
#include "registration/scan_alignment.h"

namespace holo {

inline constexpr const char* kProjectFileName = ".holorecon-project.json";

struct ProjectScan {
  std::string path;  // relative to the project's folder, '/'-separated
  std::string hash;  // scan_fingerprint (batch_tasks.h) when the project last read it
  // {"params": {}, "exclude": [], "objects": {}, "layout_edits": []}: the
  // session's settings, as the run's params, decisions and layout files hold them.
  nlohmann::json session = nlohmann::json::object();
  PlanMove placement;  // the scan's frame -> the project's
  // How it was placed: "recorded" (its own frame kept: scans of one device's
  // map share it), "aligned to PATH", "by hand".
  std::string placed = "recorded";
  // The scan whose walls placed this one (or whose recorded frame it was
  // found to share); empty when none did: then nothing says where it lies
  // against the others.
  std::string placed_on;
  double placement_rms = 0, placement_overlap = 0;  // of the fit, when aligned
};

struct Project {
  std::string dir;  // the folder the project lies in
  std::vector<ProjectScan> scans;
  std::string storey = "Storey 1";
  double storey_elevation = 0;  // m
};

// DIR/.holorecon-project.json
std::string project_file(const std::string& dir);
// Every scan of `dir` (walked as `holorecon batch` walks it), in its own
// frame, with an empty session. Throws holo::Error naming the folder when it
// holds none.
Project gather_project(const std::string& dir);
nlohmann::json project_json(const Project& p);
// The batch's tasks for the project's scans, each with its session.
std::vector<BatchTask> project_tasks(const Project& p);
// Reads a project file; throws InputError naming it and what is wrong (a
// scan's path absolute or leaving the folder, a placement not finite...).
Project parse_project(const std::string& path);

}  // namespace holo
