#include "script.h"

#include "script_writes.h"

#include <fast_float/fast_float.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "error.h"
#include "export/pipeline_exports.h"
#include "id_check.h"

namespace holo::panels {
namespace {

using Words = std::vector<std::string>;
// Runs one checked line (its word count is script_syntax's); returns false to
// stop the script (quit).
using Command = std::function<bool(Editor&, const Words&, const ScriptHost&)>;

// An edit: applied, the script goes on.
Command edit(std::function<Action(const Words&)> make) {
  return {[make](Editor& e, const Words& w, const ScriptHost&) {
    e.apply(make(w));
    return true;
  }};
}

// An edit of what the pipeline found (objects): it waits for the pipeline first.
Command edit_found(std::function<Action(const Words&)> make) {
  return {[make](Editor& e, const Words& w, const ScriptHost&) {
    e.worker().wait_idle();
    e.apply(make(w));
    return true;
  }};
}

// An edit naming an id of the pipeline's results: it waits for the pipeline,
// and an id the results do not have is an error naming it (a typo would
// otherwise do nothing, silently).
Command edit_named(IdKind kind, std::function<Action(const Words&)> make) {
  return {[kind, make](Editor& e, const Words& w, const ScriptHost&) {
    e.worker().wait_idle();
    KnownIds k;
    e.worker().with([&](const Pipeline& p) { k = known_ids(p, kind); });
    if (k.known && !k.ids.count(w[1]))
      throw Error("unknown id '" + w[1] + "' (this scan has: " + k.list() + ")");
    e.apply(make(w));
    return true;
  }};
}

Command act(std::function<void(Editor&, const Words&, const ScriptHost&)> f) {
  return {[f](Editor& e, const Words& w, const ScriptHost& h) {
    f(e, w, h);
    return true;
  }};
}

bool on_off(const std::string& w) {
  if (w != "on" && w != "off") throw Error("expected on or off, not '" + w + "'");
  return w == "on";
}

// Decimal numbers only, as --set takes them (fast_float: no hex, no locale).
double number(const std::string& w) {
  double v = 0;
  const auto r = fast_float::from_chars(w.data(), w.data() + w.size(), v);
  if (w.empty() || r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(v))
    throw Error("'" + w + "' is not a number");
  return v;
}

void export_model(Editor& e, const Words& w, const ScriptHost&) {
  e.worker().wait_idle();
  e.worker().with([&](const Pipeline& p) { export_pipeline(p, w[1]); });
}

void screenshot(Editor& e, const Words& w, const ScriptHost& host) {
  e.worker().wait_idle();
  if (host.frame) host.frame();
  if (!host.screenshot) throw Error("screenshots need a window or an offscreen context");
  host.screenshot(w[1]);
}

// "1024x700": a window size in pixels.
std::pair<int, int> window_size(const std::string& w) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(w.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || x != 'x' ||
      width < 64 || height < 64 || width > 8192 || height > 8192)
    throw Error("size expects WxH (64..8192), not '" + w + "'");
  return {width, height};
}

void open_file(Editor& e, const Words& w, const ScriptHost& host) {
  if (host.open) return host.open(w[1]);
  if (w[1].ends_with(".holorecon.json"))
    e.open_session(w[1]);
  else
    e.open_scan(w[1]);
}

// The window: its size and where its panels are.
void add_window(std::map<std::string, Command>& c) {
  c["open"] = act(open_file);
  c["size"] = act([](Editor&, const Words& w, const ScriptHost& h) {
    const auto [width, height] = window_size(w[1]);
    if (!h.resize) throw Error("size needs a window or an offscreen context");
    h.resize(width, height);
    if (h.frame) h.frame();
  });
  // Time passes as for a person watching: frames drawn, the pipeline not waited for.
  c["sleep"] = act([](Editor&, const Words& w, const ScriptHost& h) {
    const double seconds = number(w[1]);
    if (seconds < 0 || seconds > 600) throw Error("sleep takes 0 to 600 seconds");
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (h.pump) h.pump();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  // Waits, drawing frames, until the stage is running and has reported
  // progress from inside its work: an edit after it lands mid-run, however
  // fast the machine (a sleep would guess how long the run takes).
  c["wait-running"] = act([](Editor& e, const Words& w, const ScriptHost& h) {
    const int stage = Pipeline::stage_index(w[1]);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < end) {
      const std::vector<StageStatus> st = e.worker().status();
      if (size_t(stage) < st.size() && st[size_t(stage)].state == StageStatus::State::kRunning &&
          st[size_t(stage)].progress > 0)
        return;
      if (h.pump) h.pump();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    throw Error("wait-running: " + w[1] + " did not start running within 120 s");
  });
  c["plan"] = act([](Editor&, const Words& w, const ScriptHost& h) {
    const bool on = on_off(w[1]);
    if (!h.plan) throw Error("plan needs a window or an offscreen context");
    h.plan(on);
    if (h.frame) h.frame();
  });
  c["plan-geometry"] = act([](Editor& e, const Words& w, const ScriptHost& h) {
    e.worker().wait_idle();
    if (h.frame) h.frame();
    if (!h.plan_geometry) throw Error("plan-geometry needs a window or an offscreen context");
    h.plan_geometry(w[1]);
  });
  c["panel-rects"] = act([](Editor& e, const Words& w, const ScriptHost& h) {
    e.worker().wait_idle();
    if (h.frame) h.frame();
    if (!h.panel_rects) throw Error("panel-rects needs a window or an offscreen context");
    h.panel_rects(w[1]);
  });
}

// The edits, one per action of the action layer.
void add_edits(std::map<std::string, Command>& c) {
  namespace a = action;
  c["stage"] = edit([](const Words& w) { return a::SelectStage{w[1]}; });
  c["set"] = [](Editor& e, const Words& w, const ScriptHost&) {
    ParamSet ps = e.state().params;
    ps.set_from_string(w[1], w[2]);
    e.apply(a::SetParam{w[1], ps.get(w[1])});
    return true;
  };
  c["reset"] = edit([](const Words& w) { return a::ResetParam{w[1]}; });
  c["hide"] = edit_named(IdKind::kShown, [](const Words& w) { return a::SetHidden{w[1], true}; });
  c["show"] = edit_named(IdKind::kShown, [](const Words& w) { return a::SetHidden{w[1], false}; });
  c["solo"] = edit_named(IdKind::kShown, [](const Words& w) { return a::Solo{w[1]}; });
  c["unsolo"] = edit([](const Words&) { return a::Solo{""}; });
  c["exclude"] = edit_named(IdKind::kSegment, [](const Words& w) {
    return a::SetExcluded{w[1], true};
  });
  c["include"] = edit_named(IdKind::kSegment, [](const Words& w) {
    return a::SetExcluded{w[1], false};
  });
  c["keep"] = edit_named(IdKind::kObject, [](const Words& w) {
    return a::SetDecision{w[1], Decision::kKeep};
  });
  c["discard"] = edit_named(IdKind::kObject, [](const Words& w) {
    return a::SetDecision{w[1], Decision::kDiscard};
  });
  c["keep-all"] = edit_found([](const Words& w) {
    return a::DecideKind{parse_object_kind(w[1]), Decision::kKeep, {}};
  });
  c["discard-all"] = edit_found([](const Words& w) {
    return a::DecideKind{parse_object_kind(w[1]), Decision::kDiscard, {}};
  });
}

// The outline edits (layout/layout_edits.h): points as the scan frame's x z.
LayoutEdit layout_edit(LayoutEdit::Op op, const Words& w) {
  LayoutEdit e;
  e.op = op;
  if (op != LayoutEdit::Op::kRemoveOpening) e.at = {number(w[1]), number(w[2])};
  return e;
}

void add_layout_edits(std::map<std::string, Command>& c) {
  using Op = LayoutEdit::Op;
  auto layout = [](std::function<LayoutEdit(const Words&)> make) {
    return edit([make](const Words& w) -> Action { return action::AddLayoutEdit{make(w)}; });
  };
  auto plain = [&](Op op) { return layout([op](const Words& w) { return layout_edit(op, w); }); };
  c["insert-corner"] = plain(Op::kInsertCorner);
  c["delete-corner"] = plain(Op::kDeleteCorner);
  c["delete-wall"] = plain(Op::kDeleteWall);
  c["move-corner"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kMoveCorner, w);
    e.to = {number(w[3]), number(w[4])};
    return e;
  });
  c["draw-wall"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kDrawWall, w);
    e.to = {number(w[3]), number(w[4])};
    return e;
  });
  c["edit-opening"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kEditOpening, w);
    e.to = {number(w[3]), number(w[4])};
    e.width = number(w[5]);
    e.sill = number(w[6]);
    e.head = number(w[7]);
    if (e.head <= e.sill) throw Error("an opening's head is above its sill");
    return e;
  });
  c["move-wall"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kMoveWall, w);
    e.by = number(w[3]);
    return e;
  });
  c["set-wall-length"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kSetWallLength, w);
    e.by = number(w[3]);
    return e;
  });
  c["add-door"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kAddOpening, w);
    e.width = number(w[3]);
    return e;
  });
  c["add-window"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kAddOpening, w);
    e.door = false;
    e.width = number(w[3]);
    e.sill = number(w[4]);
    e.head = number(w[5]);
    if (e.head <= e.sill) throw Error("a window's head is above its sill");
    return e;
  });
  c["remove-opening"] = layout([](const Words& w) {
    LayoutEdit e = layout_edit(Op::kRemoveOpening, w);
    e.id = w[1];
    return e;
  });
  c["clear-layout-edits"] = edit([](const Words&) -> Action { return action::ClearLayoutEdits{}; });
}

// The display settings.
void add_display(std::map<std::string, Command>& c) {
  namespace a = action;
  c["view"] = edit([](const Words& w) { return a::SetView{parse_view(w[1])}; });
  c["cutaway"] = edit([](const Words& w) {
    return w[1] == "off" ? a::SetCutaway{false, 0} : a::SetCutaway{true, float(number(w[1]))};
  });
  c["shading"] = edit([](const Words& w) {
    if (w[1] != "flat" && w[1] != "smooth") throw Error("shading is flat or smooth");
    return a::SetShading{w[1] == "flat"};
  });
  c["wireframe"] = edit([](const Words& w) { return a::SetWireframe{on_off(w[1])}; });
  c["colour"] = edit([](const Words& w) { return a::SetColour{parse_colour(w[1])}; });
  c["dimensions"] = edit([](const Words& w) { return a::SetDimensions{on_off(w[1])}; });
  c["point-size"] = edit([](const Words& w) { return a::SetPointSize{float(number(w[1]))}; });
}

// Undo, waiting, files and quitting.
void add_controls(std::map<std::string, Command>& c) {
  c["undo"] = act([](Editor& e, const Words&, const ScriptHost&) { e.undo(); });
  c["redo"] = act([](Editor& e, const Words&, const ScriptHost&) { e.redo(); });
  c["wait"] = act([](Editor& e, const Words&, const ScriptHost& h) {
    e.worker().wait_idle();
    if (h.frame) h.frame();
  });
  c["save-session"] =
      act([](Editor& e, const Words& w, const ScriptHost&) { e.save_session(w[1]); });
  c["open-session"] =
      act([](Editor& e, const Words& w, const ScriptHost&) { e.open_session(w[1]); });
  c["export"] = act(export_model);
  c["screenshot"] = act(screenshot);
  c["quit"] = [](Editor&, const Words&, const ScriptHost&) { return false; };
}

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> c = [] {
    std::map<std::string, Command> all;
    add_edits(all);
    add_display(all);
    add_controls(all);
    add_window(all);
    add_layout_edits(all);
    return all;
  }();
  return c;
}

}  // namespace

std::vector<std::string> script_runners() {
  std::vector<std::string> names;
  for (const auto& [name, run] : commands()) names.push_back(name);
  return names;
}

bool run_script_line(Editor& e, const ScriptLine& l, const ScriptHost& host,
                     const std::string& path) {
  try {
    const bool writes = writes_file(l.words[0]);
    if (writes) check_script_write(l, path);
    const bool go_on = commands().at(l.words[0])(e, l.words, host);
    if (writes) note_script_write(l.words[1]);
    return go_on;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {
    throw InputError(path, "line " + std::to_string(l.line), ex.what());
  }
}

}  // namespace holo::panels
