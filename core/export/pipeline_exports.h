// What a pipeline run hands over, in one place over the stages: the files of
// the output folder (each stage's, StageDef::files), the exported model and
// the floor plan. The CLI, the editor and scripts call these; the writers
// below (export.h, floor_plan.h) take plain data only.
#pragma once

#include <string>
#include <vector>

#include "bim_model.h"
#include "floor_plan.h"

namespace holo {

class Pipeline;

// Writes the final model in the scan's frame (.obj, .ply, .stl, .glb), the
// room's floor plan (.svg, .pdf, .dxf: the layout and shell stages') or its
// building model (.ifc: make_bim_model, in the plan's frame), the format by
// the extension; returns the files written. Throws holo::Error when
// the stages it needs have not run, or naming the file when it cannot be written.
std::vector<std::string> export_pipeline(const Pipeline& p, const std::string& path);
// Throws holo::Error for a path whose extension is no export format (before a run).
void check_export_format(const std::string& path);

// The floor plan of a pipeline run through the shell stage; throws
// holo::Error otherwise. Dated today (plan_date).
FloorPlan make_floor_plan(const Pipeline& p);

// The building model of a pipeline run through the final stage (its spaces,
// walls, slabs, openings and kept objects); throws holo::Error otherwise.
// `file_name`: what the model's header names.
BimModel make_bim_model(const Pipeline& p, const std::string& file_name = "");

// Writes each finished stage's output files into dir; returns the paths.
// `intermediates`: also the stages' big intermediate files.
std::vector<std::string> write_stage_outputs(const Pipeline& p, const std::string& dir,
                                             bool intermediates = true);

}  // namespace holo
