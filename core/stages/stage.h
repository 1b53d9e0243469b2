// The stage interface: an id, its parameter declarations and a function that
// reads earlier stages' outputs and writes its own.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "error.h"
#include "params.h"
#include "pipeline_data.h"

namespace holo {

struct StageContext {
  const ParamSet& params;
  const std::set<std::string>& excluded;                // segment ids the user turned off
  const std::map<std::string, std::string>& decisions;  // object id -> keep | discard
  std::function<void(double)> progress;                 // fraction of this stage done
  const std::atomic<bool>* cancel = nullptr;
  std::string stage;

  // Call between steps: reports progress and throws Cancelled if asked to stop.
  void step(double fraction) const {
    if (cancel && cancel->load()) throw Cancelled();
    if (progress) progress(fraction);
  }
  double p(const std::string& name) const { return params.get(stage + "." + name); }
  [[noreturn]] void fail(const std::string& what) const { throw StageError(stage, what); }
};

struct StageDef {
  std::string id;
  std::string title;
  std::vector<ParamDecl> params;
  std::function<void(PipelineData&, const StageContext&)> run;
};

StageDef import_stage();
StageDef clean_stage();
StageDef sample_stage();
StageDef align_stage();
StageDef downsample_stage();
StageDef outline_stage();
StageDef floor_stage();
StageDef walls_stage();
StageDef patches_stage();
StageDef shell_stage();
StageDef interior_stage();
StageDef objects_stage();
StageDef meshes_stage();
StageDef final_stage();

}  // namespace holo
