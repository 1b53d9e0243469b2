#include "pipeline.h"

#include <chrono>

#include "error.h"
#include "stages/stage.h"

namespace holo {

Plane PipelineData::to_scan(const Plane& p) const {
  // A rotation keeps distances to the origin: only the normal turns.
  Plane out;
  out.normal = to_aligned.transpose() * p.normal;
  out.d = p.d;
  return out;
}

Mesh PipelineData::mesh_to_scan(const Mesh& aligned) const {
  Mesh m = aligned;
  const Eigen::Matrix3f back = to_aligned.transpose().cast<float>();
  for (Vec3& v : m.vertices) v = back * v;
  return m;
}

const std::vector<StageDef>& Pipeline::stages() {
  static const std::vector<StageDef> defs = {
      import_stage(),   clean_stage(),   sample_stage(), align_stage(),   downsample_stage(),
      outline_stage(),  floor_stage(),   walls_stage(),  patches_stage(), shell_stage(),
      interior_stage(), objects_stage(), meshes_stage(), final_stage()};
  return defs;
}

std::vector<ParamDecl> Pipeline::all_params() {
  std::vector<ParamDecl> all;
  for (const auto& s : stages()) all.insert(all.end(), s.params.begin(), s.params.end());
  return all;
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

Pipeline::Pipeline() : params_(all_params()), times_ms_(stages().size(), 0.0) {}
Pipeline::~Pipeline() = default;

void Pipeline::set_scan_path(const std::string& path) {
  if (path != data_.scan_path) data_.objects.clear();
  data_.scan_path = path;
  scan_in_memory_ = false;
  invalidate_from(0);
}

void Pipeline::set_scan(Scan scan) {
  data_.scan_path.clear();
  data_.objects.clear();  // ids of another scan's objects mean nothing here
  data_.scan = std::move(scan);
  scan_in_memory_ = true;
  invalidate_from(0);
}

void Pipeline::set_param(const std::string& id, double value) {
  const double old = params_.get(id);
  params_.set(id, value);
  if (old != value) invalidate_from(stage_index(params_.decl(id).stage()));
}

void Pipeline::set_param(const std::string& id, const std::string& text) {
  const double old = params_.get(id);
  params_.set_from_string(id, text);
  if (old != params_.get(id)) invalidate_from(stage_index(params_.decl(id).stage()));
}

void Pipeline::set_excluded(std::set<std::string> ids) {
  if (ids == excluded_) return;
  excluded_ = std::move(ids);
  // Exclusions are read by the stages that build on the segments (the shell);
  // the detection stages themselves only mark them.
  invalidate_from(stage_index("shell"));
}

void Pipeline::set_decision(const std::string& id, const std::string& decision) {
  if (decision != "keep" && decision != "discard")
    throw Error("object " + id + ": decision must be keep or discard, not '" + decision + "'");
  if (decisions_.count(id) && decisions_[id] == decision) return;
  decisions_[id] = decision;
  invalidate_from(stage_index("final"));
}

void Pipeline::set_decisions(std::map<std::string, std::string> decisions) {
  for (const auto& [id, d] : decisions)
    if (d != "keep" && d != "discard")
      throw Error("object " + id + ": decision must be keep or discard, not '" + d + "'");
  if (decisions == decisions_) return;
  decisions_ = std::move(decisions);
  invalidate_from(stage_index("final"));
}

void Pipeline::set_object_hints(std::vector<ObjectHint> hints) {
  data_.object_hints = std::move(hints);
  invalidate_from(stage_index("objects"));
}

void Pipeline::invalidate_from(int stage) {
  if (stage < valid_) valid_ = stage;
}

void Pipeline::run_all(const Progress& progress) {
  run_until(int(stages().size()) - 1, progress);
}

void Pipeline::run_until(int last, const Progress& progress, const std::atomic<bool>* cancel) {
  const auto& defs = stages();
  if (last >= int(defs.size())) last = int(defs.size()) - 1;
  for (int i = valid_; i <= last; ++i) {
    const StageDef& s = defs[size_t(i)];
    StageContext ctx{params_, excluded_, decisions_, nullptr, cancel, s.id};
    if (progress) ctx.progress = [&progress, i](double f) { progress(i, f); };
    const auto t0 = std::chrono::steady_clock::now();
    ctx.step(0.0);
    data_.warnings.erase(s.id);
    if (i == 0 && scan_in_memory_) {
      // Handed over in memory: nothing to read.
    } else {
      s.run(data_, ctx);
    }
    times_ms_[size_t(i)] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    valid_ = i + 1;
    ctx.step(1.0);
  }
}

}  // namespace holo
