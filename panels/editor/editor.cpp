#include "editor.h"
#include "known_sessions.h"

#include <filesystem>

#include "error.h"
#include "io/atomic_file.h"
#include "session.h"
#include "stages/objects_stage.h"
#include "stages/walls_stage.h"
#include "state_dir.h"

namespace holo::panels {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

void toggle(std::set<std::string>& s, const std::string& id, bool in) {
  if (in)
    s.insert(id);
  else
    s.erase(id);
}

// The objects of a kind the pipeline found so far (bulk decisions from scripts).
std::vector<std::string> objects_of_kind(PipelineWorker& w, ObjectKind kind) {
  std::vector<std::string> ids;
  w.with([&](const Pipeline& p) {
    if (const ObjectsOut* o = p.find<ObjectsOut>())
      for (const auto& ob : o->objects)
        if (ob.kind == kind) ids.push_back(ob.id);
  });
  return ids;
}

}  // namespace

Editor::Editor() = default;

void Editor::open_scan(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  EditorState s;
  s.scan_path = std::filesystem::absolute(path).lexically_normal().string();
  undo_.clear();
  redo_.clear();
  state_ = saved_ = autosaved_ = s;
  autosaved_edits_ = 0;
  session_path_.clear();  // a new scan is a new session: Save asks for a name
  scan_hash_ = file_hash(s.scan_path);
  worker_.post(state_);
  // No autosave of the blank state: the scan's autosave may hold a crashed
  // session's edits, offered back by recovery_path().
}

void Editor::commit(EditorState next) {
  if (next == state_) return;
  // A view change (a stage chosen, the camera, the display) is no undo step.
  if (!same_model(next, state_)) {
    if (!coalescing_ || undo_.empty()) undo_.push_back(state_);
    redo_.clear();
  }
  state_ = std::move(next);
  worker_.post(state_);
  autosave();
}

void Editor::apply(const Action& a) {
  // A slider drag is one undo step: the first change of the drag records it.
  // The release that ends the drag belongs to the same step.
  const auto* param = std::get_if<action::SetParam>(&a);
  coalescing_ = param && dragging_ == param->id;
  dragging_ = param && param->dragging ? param->id : "";
  EditorState s = state_;
  std::visit(Overloaded{
                 [&](const action::SetParam& x) { s.params.set(x.id, x.value); },
                 [&](const action::ResetParam& x) { s.params.reset(x.id); },
                 [&](const action::SelectStage& x) { s.stage = Pipeline::stage_index(x.id); },
                 [&](const action::SetHidden& x) { toggle(s.hidden, x.id, x.hidden); },
                 [&](const action::Solo& x) { s.solo = x.id; },
                 [&](const action::SetExcluded& x) { toggle(s.excluded, x.id, x.excluded); },
                 [&](const action::SetDecision& x) { s.decisions[x.object] = x.decision; },
                 [&](const action::DecideKind& x) {
                   for (const auto& id : x.ids.empty() ? objects_of_kind(worker_, x.kind) : x.ids)
                     s.decisions[id] = x.decision;
                 },
                 [&](const action::SetView& x) { s.view = x.view; },
                 [&](const action::SetCutaway& x) {
                   s.cutaway = x.on;
                   if (x.on && x.height > 0) s.cutaway_height = x.height;
                 },
                 [&](const action::SetShading& x) { s.flat = x.flat; },
                 [&](const action::SetWireframe& x) { s.wireframe = x.on; },
                 [&](const action::SetColour& x) { s.colour = x.mode; },
                 [&](const action::SetPointSize& x) {
                   if (x.pixels < 1 || x.pixels > 20) throw Error("point size is 1 .. 20 pixels");
                   s.point_size = x.pixels;
                 },
                 [&](const action::AddLayoutEdit& x) { s.layout_edits.push_back(x.edit); },
                 [&](const action::ClearLayoutEdits&) { s.layout_edits.clear(); },
                 [&](const action::SetDimensions& x) { s.dimensions = x.on; },
                 [&](const action::SetCameraPose& x) { s.pose = x.pose, s.plan = x.plan; },
             },
             a);
  commit(std::move(s));
}

// Undo and redo: the state moves from one stack to the other, no new step.
bool Editor::step(std::vector<EditorState>& from, std::vector<EditorState>& to) {
  if (from.empty()) return false;
  to.push_back(state_);
  const ViewFields view = view_fields(state_);  // undo changes the model, not the view
  state_ = std::move(from.back());
  set_view_fields(state_, view);
  from.pop_back();
  worker_.post(state_);
  autosave();
  return true;
}

bool Editor::undo() {
  return step(undo_, redo_);
}

bool Editor::redo() {
  return step(redo_, undo_);
}

void Editor::save_session(const std::string& path) {
  const std::string abs = std::filesystem::absolute(path).lexically_normal().string();
  write_file_atomic(abs, session_json(state_, scan_hash_, found_ids()));
  remove_autosave(scan_autosave_path());
  if (!session_path_.empty() && session_path_ != abs) remove_autosave(session_path_ + ".autosave");
  session_path_ = abs;
  remove_autosave(session_path_ + ".autosave");
  saved_ = autosaved_ = state_;
  remember_session(scan_hash_, session_path_);
}

std::vector<std::string> Editor::open_session(const std::string& path) {
  std::vector<std::string> warnings;
  EditorState s = parse_session(path, warnings);
  if (!std::filesystem::exists(s.scan_path))
    throw InputError(path, "scan", "the session's scan " + s.scan_path + " does not exist");
  session_path_ = std::filesystem::absolute(path).lexically_normal().string();
  undo_.clear();
  redo_.clear();
  state_ = saved_ = autosaved_ = std::move(s);
  autosaved_edits_ = 0;
  scan_hash_ = file_hash(state_.scan_path);
  worker_.post(state_);
  remember_session(scan_hash_, session_path_);
  return warnings;
}

std::string Editor::scan_autosave_path() const {
  return (state_dir() / "autosave" / (scan_hash_ + ".holorecon.json")).string();
}

std::string Editor::autosave_path() const {
  if (!session_path_.empty()) return session_path_ + ".autosave";
  return scan_autosave_path();
}

std::string Editor::recovery_path() const {
  const std::string p = autosave_path();
  if (scan_hash_.empty() || !std::filesystem::exists(p)) return "";
  // Only edits worth offering: the autosave differs from what is open now.
  try {
    std::vector<std::string> warnings;
    EditorState s = parse_autosave(p, warnings);
    s.objects = state_.objects;  // where things were is not an edit
    s.walls = state_.walls;
    return same_model(s, state_) ? "" : p;
  } catch (const Error&) {
    return "";  // a damaged autosave is not offered (nor deleted: the user may want it)
  }
}

std::vector<std::string> Editor::recover() {
  const std::string p = recovery_path();
  if (p.empty()) return {};
  std::vector<std::string> warnings;
  EditorState s = parse_autosave(p, warnings);
  s.scan_path = state_.scan_path;
  undo_.push_back(state_);
  redo_.clear();
  state_ = autosaved_ = std::move(s);             // unsaved edits: saved_ stays what was opened
  autosaved_edits_ = state_.layout_edits.size();  // the autosave holds them
  worker_.post(state_);
  return warnings;
}

void Editor::discard_recovery() {
  autosaved_ = state_;
  remove_autosave(autosave_path());
}

void Editor::remove_autosave(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::filesystem::remove(path + ".edits", ec);
  if (path == autosave_path()) {
    journal_.forget();
    autosaved_edits_ = 0;
  }
}

FoundIds Editor::found_ids() const {
  FoundIds f = worker_.found_ids();
  if (f.scan != state_.scan_path) return {};  // the scan just opened is not read yet
  return f;
}

std::vector<std::string> unmatched_decisions(const Pipeline& p,
                                             const std::map<std::string, Decision>& decisions) {
  std::vector<std::string> out;
  const ObjectsOut* o = p.find<ObjectsOut>();
  if (!o || !p.done("objects")) return out;
  for (const auto& [id, d] : decisions)
    if (!o->find(id)) out.push_back(id + " (" + decision_name(d) + ")");
  return out;
}

std::vector<std::string> Editor::unmatched_decisions() {
  std::vector<std::string> out;
  worker_.try_with(
      [&](const Pipeline& p) { out = panels::unmatched_decisions(p, state_.decisions); });
  return out;
}

void Editor::autosave() {
  // A crash loses nothing: every edit is on disk (atomically) at once. The
  // outline edits go to a journal beside the autosave, a line each (a long
  // history is not rewritten at every edit); the autosave says how many of
  // its lines count, so it is written after the journal, and first with
  // fewer when the journal is to lose lines it still counts.
  if (state_ == autosaved_) return;  // nothing the autosave holds changed
  try {
    const std::filesystem::path p = autosave_path();
    std::filesystem::create_directories(p.parent_path());
    const FoundIds found = found_ids();
    const std::string journal = p.string() + ".edits", name = p.filename().string() + ".edits";
    const size_t keep = journal_.kept(journal, state_.layout_edits);
    if (keep < autosaved_edits_)
      write_file_atomic(p.string(), autosave_json(state_, scan_hash_, found, name, keep));
    journal_.sync(journal, state_.layout_edits);
    write_file_atomic(p.string(),
                      autosave_json(state_, scan_hash_, found, name, state_.layout_edits.size()));
    autosaved_ = state_;
    autosaved_edits_ = state_.layout_edits.size();
  } catch (const std::exception&) {
    // Autosave is a safety net; a read-only home must not stop editing.
  }
}

}  // namespace holo::panels
