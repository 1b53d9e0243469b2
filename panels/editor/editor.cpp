#include "editor.h"

#include <cstdlib>
#include <filesystem>

#include "error.h"
#include "io/atomic_file.h"
#include "session.h"

namespace holo::panels {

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
  coalescing_ = a.kind == Action::Kind::kSetParam && dragging_ == a.id;
  dragging_ = a.kind == Action::Kind::kSetParam && a.coalesce ? a.id : "";
  EditorState s = state_;
  using K = Action::Kind;
  switch (a.kind) {
    case K::kSetParam:
      s.params.set(a.id, a.number);
      break;
    case K::kResetParam:
      s.params.reset(a.id);
      break;
    case K::kSelectStage:
      s.stage = Pipeline::stage_index(a.id);
      break;
    case K::kSetHidden:
      if (a.flag)
        s.hidden.insert(a.id);
      else
        s.hidden.erase(a.id);
      break;
    case K::kSolo:
      s.solo = a.id;
      break;
    case K::kSetExcluded:
      if (a.flag)
        s.excluded.insert(a.id);
      else
        s.excluded.erase(a.id);
      break;
    case K::kSetDecision:
      if (a.text != "keep" && a.text != "discard")
        throw Error("decision must be keep or discard, not '" + a.text + "'");
      s.decisions[a.id] = a.text;
      break;
    case K::kDecideAllKind:
      if (a.text != "keep" && a.text != "discard")
        throw Error("decision must be keep or discard, not '" + a.text + "'");
      if (!a.ids.empty()) {
        for (const auto& id : a.ids) s.decisions[id] = a.text;
      } else {
        for (const auto& [id, kind] : objects())
          if (kind == a.kind_filter) s.decisions[id] = a.text;
      }
      break;
    case K::kSetView:
      if (a.text != "iso" && a.text != "top" && a.text != "front" && a.text != "side")
        throw Error("unknown view '" + a.text + "'");
      s.view = a.text;
      break;
    case K::kSetDisplay:
      if (a.id == "shading") {
        if (a.text != "flat" && a.text != "smooth") throw Error("shading is flat or smooth");
        s.flat = a.text == "flat";
      } else if (a.id == "wireframe") {
        s.wireframe = a.flag;
      } else if (a.id == "colour") {
        if (a.text != "segment" && a.text != "normal" && a.text != "height")
          throw Error("colour is segment, normal or height");
        s.colour = a.text;
      } else if (a.id == "point-size") {
        if (a.number < 1 || a.number > 20) throw Error("point size is 1 .. 20 pixels");
        s.point_size = float(a.number);
      } else {
        throw Error("unknown display setting '" + a.id + "'");
      }
      break;
    case K::kSetCutaway:
      s.cutaway = a.flag;
      if (a.flag && a.number > 0) s.cutaway_height = float(a.number);
      break;
  }
  commit(std::move(s));
}

bool Editor::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(state_);
  state_ = undo_.back();
  undo_.pop_back();
  worker_.post(state_);
  autosave();
  return true;
}

bool Editor::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(state_);
  state_ = redo_.back();
  redo_.pop_back();
  worker_.post(state_);
  autosave();
  return true;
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
  const char* xdg = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base = xdg && *xdg ? std::filesystem::path(xdg) / "holorecon"
                                     : home && *home
                                         ? std::filesystem::path(home) / ".local/state/holorecon"
                                         : std::filesystem::temp_directory_path() / "holorecon";
  return (base / "autosave.holorecon.json").string();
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

std::vector<std::pair<std::string, std::string>> Editor::objects() {
  std::vector<std::pair<std::string, std::string>> out;
  worker_.with([&](const Pipeline& p) {
    for (const auto& o : p.data().objects) out.emplace_back(o.id, o.kind);
  });
  return out;
}

}  // namespace holo::panels
