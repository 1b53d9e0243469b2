// The chain of stages with kept outputs, invalidation and timing.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "import/import.h"
#include "params.h"
#include "pipeline_data.h"
#include "pipeline_inputs.h"

namespace holo {

struct StageDef;

class Pipeline {
 public:
  Pipeline();
  ~Pipeline();

  // Every stage in order, and all their parameters.
  static const std::vector<StageDef>& stages();
  static const ParamSet& default_params();  // every declaration, at its default
  static std::vector<ParamDecl> all_params();
  static int stage_index(const std::string& id);  // throws holo::Error for an unknown id
  static int stage_count();
  static const std::string& stage_id(int index);
  static const std::string& stage_title(int index);
  // The first stage that reads the input (a Reads bit); the stage count if none.
  static int first_reader(unsigned input);

  // Each stage runs once, as the CLI's run does: clean takes the import's
  // mesh and cleans it in place rather than a copy (no second copy of the
  // scan alive at once). A stage made stale up to clean then re-imports.
  void set_single_pass(bool on) { single_pass_ = on; }

  void set_scan_path(const std::string& path);
  void set_scan(Scan scan);  // in memory (tests, generated rooms)

  const ParamSet& params() const { return params_; }
  // Changes a parameter and invalidates its stage and those after it if the value changed.
  void set_param(const std::string& id, double value);
  void set_param(const std::string& id, const std::string& text);
  // Takes every value of `ps` (the pipeline's declarations); invalidates from
  // the earliest stage whose value changed.
  void set_params(const ParamSet& ps);

  const PipelineInputs& inputs() const { return inputs_; }
  const std::set<std::string>& excluded() const { return inputs_.excluded; }
  void set_excluded(std::set<std::string> ids);
  // The user's keep / discard per object id; they override the suggestions.
  const std::map<std::string, Decision>& decisions() const { return inputs_.decisions; }
  void set_decision(const std::string& object_id, Decision decision);
  void set_decisions(std::map<std::string, Decision> decisions);
  // Where objects were in an earlier run (a decisions file), to keep their ids.
  void set_object_hints(std::vector<ObjectHint> hints);
  void set_wall_hints(std::vector<WallHint> hints);
  // The technician's outline corrections (layout/layout_edits.h), applied by the layout stage.
  void set_layout_edits(std::vector<LayoutEdit> edits);

  using Progress = std::function<void(int stage, double fraction)>;
  // Runs every stale stage up to and including `last`. A StageError or
  // Cancelled leaves the earlier stages' outputs in place.
  void run_until(int last, const Progress& progress = nullptr,
                 const std::atomic<bool>* cancel = nullptr);
  void run_all(const Progress& progress = nullptr);

  int valid_count() const { return valid_; }  // stages [0, valid_) are up to date
  bool done(int stage) const { return stage < valid_; }
  bool done(const std::string& stage) const { return done(stage_index(stage)); }
  double time_ms(int stage) const { return times_ms_.at(size_t(stage)); }
  const PipelineData& data() const { return data_; }

  // A finished stage's output; null while that stage is stale or has not run.
  template <class Out>
  const Out* find() const {
    static const int index = stage_index(Out::kStage);
    return done(index) ? data_.find<Out>() : nullptr;
  }
  // The same, throwing holo::Error when the stage is not done.
  template <class Out>
  const Out& get() const {
    if (const Out* o = find<Out>()) return *o;
    throw Error(std::string("the ") + Out::kStage + " stage has not run");
  }

  void invalidate_from(int stage);

 private:
  void input_changed(unsigned input) { invalidate_from(first_reader(input)); }
  std::shared_ptr<Scan> hand_on_scan();
  bool single_pass_ = false;
  ParamSet params_;
  PipelineInputs inputs_;
  PipelineData data_;
  int valid_ = 0;
  std::vector<double> times_ms_;
};

}  // namespace holo
