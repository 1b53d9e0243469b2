#include "pipeline.h"

#include <chrono>

#include "error.h"
#include "import/import.h"
#include "stages/clean_stage.h"
#include "stages/import_stage.h"
#include "stages/stage_list.h"

namespace holo {

const std::vector<StageDef>& Pipeline::stages() {
  static const std::vector<StageDef> defs = stage_list();
  return defs;
}

std::vector<ParamDecl> Pipeline::all_params() {
  return default_params().decls();
}

const ParamSet& Pipeline::default_params() {
  static const ParamSet params = [] {
    std::vector<ParamDecl> all;
    for (const auto& s : stages()) all.insert(all.end(), s.params.begin(), s.params.end());
    return ParamSet(std::move(all));
  }();
  return params;
}

int Pipeline::stage_index(const std::string& id) {
  const auto& s = stages();
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i].id == id) return int(i);
  std::string names;
  for (const auto& st : s) names += (names.empty() ? "" : ", ") + st.id;
  throw Error("unknown stage '" + id + "' (stages: " + names + ")");
}

int Pipeline::stage_count() {
  return int(stages().size());
}
const std::string& Pipeline::stage_id(int i) {
  return stages().at(size_t(i)).id;
}
const std::string& Pipeline::stage_title(int i) {
  return stages().at(size_t(i)).title;
}

int Pipeline::first_reader(unsigned input) {
  for (int i = 0; i < stage_count(); ++i)
    if (stages()[size_t(i)].reads & input) return i;
  return stage_count();
}

Pipeline::Pipeline() : params_(default_params()), times_ms_(stages().size(), 0.0) {}
Pipeline::~Pipeline() = default;

void Pipeline::set_scan_path(const std::string& path) {
  // Another scan's outputs (object ids included) mean nothing for this one.
  if (path != inputs_.scan_path || inputs_.scan) data_.clear();
  inputs_.scan_path = path;
  inputs_.scan.reset();
  input_changed(kReadsScan);
}

void Pipeline::set_scan(Scan scan) {
  data_.clear();
  inputs_.scan_path.clear();
  inputs_.scan = std::make_shared<const Scan>(std::move(scan));
  input_changed(kReadsScan);
}

void Pipeline::set_param(const std::string& id, double value) {
  const double old = params_.get(id);
  params_.set(id, value);
  if (!same_value(old, value)) invalidate_from(stage_index(params_.decl(id).stage()));
}

void Pipeline::set_param(const std::string& id, const std::string& text) {
  const double old = params_.get(id);
  params_.set_from_string(id, text);
  if (!same_value(old, params_.get(id))) invalidate_from(stage_index(params_.decl(id).stage()));
}

void Pipeline::set_params(const ParamSet& ps) {
  for (const auto& d : ps.decls())
    if (!same_value(params_.get(d.id), ps.get(d.id))) set_param(d.id, ps.get(d.id));
}

void Pipeline::set_excluded(std::set<std::string> ids) {
  if (ids == inputs_.excluded) return;
  inputs_.excluded = std::move(ids);
  input_changed(kReadsExclusions);
}

void Pipeline::set_decision(const std::string& id, Decision decision) {
  auto it = inputs_.decisions.find(id);
  if (it != inputs_.decisions.end() && it->second == decision) return;
  inputs_.decisions[id] = decision;
  input_changed(kReadsDecisions);
}

void Pipeline::set_decisions(std::map<std::string, Decision> decisions) {
  if (decisions == inputs_.decisions) return;
  inputs_.decisions = std::move(decisions);
  input_changed(kReadsDecisions);
}

void Pipeline::set_object_hints(std::vector<ObjectHint> hints) {
  inputs_.object_hints = std::move(hints);
  input_changed(kReadsObjectHints);
}

void Pipeline::set_wall_hints(std::vector<WallHint> hints) {
  if (hints == inputs_.wall_hints) return;
  inputs_.wall_hints = std::move(hints);
  input_changed(kReadsWallHints);
}

void Pipeline::set_layout_edits(std::vector<LayoutEdit> edits) {
  if (edits == inputs_.layout_edits) return;
  inputs_.layout_edits = std::move(edits);
  input_changed(kReadsLayoutEdits);
}

void Pipeline::invalidate_from(int stage) {
  // The import's mesh was handed on to clean: to run clean again, read it again.
  static const int clean = stage_index(CleanOut::kStage);
  const ImportOut* import = data_.find<ImportOut>();
  if (stage <= clean && import && import->handed_on()) stage = 0;
  if (stage < valid_) valid_ = stage;
}

// The import's output keeps all but the mesh's arrays (ImportOut), and the
// content's seed taken now; the scan goes to the caller, its only holder.
std::shared_ptr<Scan> Pipeline::hand_on_scan() {
  const ImportOut* import = data_.find<ImportOut>();
  if (!import || import->handed_on() || import->held.use_count() != 1 ||
      import->scan().is_point_cloud())
    return nullptr;
  // Made non-const by the import stage (fix_frame), held by nothing else.
  auto scan = std::const_pointer_cast<Scan>(import->held);
  ImportOut rest;
  rest.frame = import->frame;
  rest.vertices = import->vertices, rest.triangles = import->triangles;
  rest.handed_seed = import->content_seed();
  auto kept = std::make_shared<Scan>();
  kept->path = scan->path, kept->format = scan->format, kept->offset = scan->offset;
  kept->dropped_nonfinite_points = scan->dropped_nonfinite_points;
  kept->mesh.group_names = scan->mesh.group_names;
  rest.held = std::move(kept);
  data_.put(std::move(rest));  // the old output, and its hold on the scan, go
  return scan;
}

void Pipeline::run_all(const Progress& progress) {
  run_until(stage_count() - 1, progress);
}

void Pipeline::run_until(int last, const Progress& progress, const std::atomic<bool>* cancel) {
  const auto& defs = stages();
  if (last >= int(defs.size())) last = int(defs.size()) - 1;
  for (int i = valid_; i <= last; ++i) {
    const StageDef& s = defs[size_t(i)];
    std::vector<std::string> warnings;
    // A stage's warnings are kept whether it finishes or fails (they say why).
    auto keep_warnings = [&] {
      if (warnings.empty())
        data_.warnings.erase(s.id);
      else
        data_.warnings[s.id] = std::move(warnings);
    };
    StageContext ctx{inputs_, s.id, nullptr, cancel, &warnings, nullptr};
    if (single_pass_) ctx.take_scan = [this] { return hand_on_scan(); };
    if (progress) ctx.progress = [&progress, i](double f) { progress(i, f); };
    const auto t0 = std::chrono::steady_clock::now();
    try {
      ctx.step(0.0);
      s.run(data_, params_, ctx);
    } catch (const Error&) {
      keep_warnings();
      throw;
    } catch (const std::bad_alloc&) {
      // Every boundary (CLI, editor worker) reports Errors; nothing else escapes a stage.
      keep_warnings();
      throw InternalStageError(s.id, "out of memory (the scan is too large for this machine)");
    } catch (const std::exception& e) {
      keep_warnings();
      throw InternalStageError(s.id, std::string("internal error: ") + e.what());
    }
    keep_warnings();
    times_ms_[size_t(i)] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    valid_ = i + 1;
    ctx.step(1.0);
  }
}

}  // namespace holo
