#include "editor.h"

#include <filesystem>

#include "error.h"
#include "io/atomic_file.h"
#include "session.h"
#include "stages/objects_stage.h"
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
  s.scan_path = path;
  undo_.clear();
  redo_.clear();
  state_ = s;
  worker_.post(state_);
  autosave();
}

void Editor::commit(EditorState next) {
  if (next == state_) return;
  if (!coalescing_ || undo_.empty()) undo_.push_back(state_);
  redo_.clear();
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
             },
             a);
  commit(std::move(s));
}

// Undo and redo: the state moves from one stack to the other, no new step.
bool Editor::step(std::vector<EditorState>& from, std::vector<EditorState>& to) {
  if (from.empty()) return false;
  to.push_back(state_);
  state_ = std::move(from.back());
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
  write_file_atomic(path, session_json(state_));
  session_path_ = path;
}

std::vector<std::string> Editor::open_session(const std::string& path) {
  std::vector<std::string> warnings;
  EditorState s = parse_session(path, warnings);
  if (!std::filesystem::exists(s.scan_path))
    throw InputError(path, "scan", "the session's scan " + s.scan_path + " does not exist");
  session_path_ = path;
  undo_.clear();
  redo_.clear();
  state_ = std::move(s);
  worker_.post(state_);
  return warnings;
}

std::string Editor::autosave_path() const {
  if (!session_path_.empty()) return session_path_ + ".autosave";
  return (state_dir() / "autosave.holorecon.json").string();
}

void Editor::autosave() {
  // A crash loses nothing: every edit is on disk (atomically) at once.
  try {
    const std::filesystem::path p = autosave_path();
    std::filesystem::create_directories(p.parent_path());
    write_file_atomic(p.string(), session_json(state_));
  } catch (const std::exception&) {
    // Autosave is a safety net; a read-only home must not stop editing.
  }
}

}  // namespace holo::panels
