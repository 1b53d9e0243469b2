// report.json, the CLI summary, the params file, and each stage's output
// files: each iterates over the stages, which say what they contribute.
#pragma once

#include <string>
#include <vector>

namespace holo {

class Pipeline;
struct SummaryLine;

// report.json text: every result in the scan's own frame, metres.
std::string report_json(const Pipeline& p);

// "stage: warning" for every warning of the finished stages.
std::vector<std::string> warning_lines(const Pipeline& p);

// The finished stages' lines for the CLI summary.
std::vector<SummaryLine> summary_lines(const Pipeline& p);

// Reads a params JSON file into the pipeline: {"params": {"walls.distance": 0.03,
// "walls.method": "cgal"}, "exclude": ["wall-2"]}. Top-level parameter ids are
// accepted too. Throws InputError naming the file and the bad entry.
void load_params_file(const std::string& path, Pipeline& p);

// The params file text for the pipeline's current values (changed ones only).
std::string params_json(const Pipeline& p);

// Writes each finished stage's output files into dir; returns the paths.
std::vector<std::string> write_stage_outputs(const Pipeline& p, const std::string& dir,
                                             bool intermediates = true);

}  // namespace holo
