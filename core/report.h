// report.json, the params file, and each stage's output files.
#pragma once

#include <string>
#include <vector>

namespace holo {

class Pipeline;

// report.json text: every result in the scan's own frame, metres.
std::string report_json(const Pipeline& p);

// Reads a params JSON file into the pipeline: {"params": {"walls.distance": 0.03,
// "walls.method": "cgal"}, "exclude": ["wall-2"]}. Top-level parameter ids are
// accepted too. Throws InputError naming the file and the bad entry.
void load_params_file(const std::string& path, Pipeline& p);

// The params file text for the pipeline's current values (changed ones only).
std::string params_json(const Pipeline& p);

// Writes each finished stage's output (PLY, scan frame) into dir; returns the paths.
std::vector<std::string> write_stage_outputs(const Pipeline& p, const std::string& dir);

}  // namespace holo
