// report.json, the CLI summary and the params file: each iterates over the
// stages, which say what they contribute. (The output folder's files:
// export/pipeline_exports.h.)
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

}  // namespace holo
