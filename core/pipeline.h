// The chain of stages with kept outputs, invalidation and timing.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "params.h"
#include "pipeline_data.h"

namespace holo {

struct StageDef;

class Pipeline {
 public:
  Pipeline();
  ~Pipeline();

  // Every stage in order, and all their parameters.
  static const std::vector<StageDef>& stages();
  static std::vector<ParamDecl> all_params();
  static int stage_index(const std::string& id);  // throws holo::Error for an unknown id
  static int stage_count();
  static const std::string& stage_id(int index);
  static const std::string& stage_title(int index);

  void set_scan_path(const std::string& path);
  void set_scan(Scan scan);  // in memory (tests, generated rooms)

  const ParamSet& params() const { return params_; }
  // Changes a parameter and invalidates its stage and those after it if the value changed.
  void set_param(const std::string& id, double value);
  void set_param(const std::string& id, const std::string& text);

  const std::set<std::string>& excluded() const { return excluded_; }
  void set_excluded(std::set<std::string> ids);

  // The user's keep / discard per object id; they override the suggestions.
  const std::map<std::string, std::string>& decisions() const { return decisions_; }
  void set_decision(const std::string& object_id, const std::string& decision);
  void set_decisions(std::map<std::string, std::string> decisions);
  // Where objects were in an earlier run (a decisions file), to keep their ids.
  void set_object_hints(std::vector<ObjectHint> hints);

  using Progress = std::function<void(int stage, double fraction)>;
  // Runs every stale stage up to and including `last`. A StageError or
  // Cancelled leaves the earlier stages' outputs in place.
  void run_until(int last, const Progress& progress = nullptr,
                 const std::atomic<bool>* cancel = nullptr);
  void run_all(const Progress& progress = nullptr);

  int valid_count() const { return valid_; }  // stages [0, valid_) are up to date
  bool done(int stage) const { return stage < valid_; }
  double time_ms(int stage) const { return times_ms_.at(size_t(stage)); }
  const PipelineData& data() const { return data_; }

  void invalidate_from(int stage);

 private:
  ParamSet params_;
  std::set<std::string> excluded_;
  std::map<std::string, std::string> decisions_;
  PipelineData data_;
  int valid_ = 0;
  bool scan_in_memory_ = false;
  std::vector<double> times_ms_;
};

}  // namespace holo
