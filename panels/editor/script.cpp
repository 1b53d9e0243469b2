#include "script.h"

#include <map>
#include <sstream>

#include "error.h"
#include "export/export.h"

namespace holo::panels {
namespace {

// Command -> number of arguments.
const std::map<std::string, size_t>& commands() {
  static const std::map<std::string, size_t> c = {
      {"stage", 1},       {"set", 2},        {"reset", 1},        {"hide", 1},
      {"show", 1},        {"solo", 1},       {"unsolo", 0},       {"exclude", 1},
      {"include", 1},     {"keep", 1},       {"discard", 1},      {"keep-all", 1},
      {"discard-all", 1}, {"view", 1},       {"cutaway", 1},      {"undo", 0},
      {"redo", 0},        {"wait", 0},       {"save-session", 1}, {"open-session", 1},
      {"shading", 1},     {"wireframe", 1},  {"colour", 1},       {"point-size", 1},
      {"export", 1},      {"screenshot", 1}, {"quit", 0}};
  return c;
}

}  // namespace

std::vector<ScriptLine> parse_script(const std::string& text, const std::string& path) {
  std::vector<ScriptLine> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream ws(line);
    ScriptLine l{n, {}};
    for (std::string w; ws >> w;) l.words.push_back(w);
    if (l.words.empty()) continue;
    const auto it = commands().find(l.words[0]);
    if (it == commands().end())
      throw InputError(path, "line " + std::to_string(n), "unknown command '" + l.words[0] + "'");
    if (l.words.size() - 1 != it->second)
      throw InputError(path, "line " + std::to_string(n),
                       "'" + l.words[0] + "' takes " + std::to_string(it->second) + " argument(s)");
    out.push_back(std::move(l));
  }
  return out;
}

bool run_script_line(Editor& e, const ScriptLine& l, const ScriptHost& host,
                     const std::string& path) {
  const auto& w = l.words;
  const std::string& c = w[0];
  using K = Action::Kind;
  try {
    if (c == "quit") return false;
    if (c == "stage")
      e.apply(act(K::kSelectStage, w[1], "", "", 0, false));
    else if (c == "set") {
      ParamSet ps = e.state().params;
      ps.set_from_string(w[1], w[2]);
      e.apply(act(K::kSetParam, w[1], "", "", ps.get(w[1]), false));
    } else if (c == "reset")
      e.apply(act(K::kResetParam, w[1], "", "", 0, false));
    else if (c == "hide" || c == "show")
      e.apply(act(K::kSetHidden, w[1], "", "", 0, c == "hide"));
    else if (c == "solo")
      e.apply(act(K::kSolo, w[1], "", "", 0, false));
    else if (c == "unsolo")
      e.apply(act(K::kSolo, "", "", "", 0, false));
    else if (c == "exclude" || c == "include")
      e.apply(act(K::kSetExcluded, w[1], "", "", 0, c == "exclude"));
    else if (c == "keep" || c == "discard") {
      e.worker().wait_idle();
      e.apply(act(K::kSetDecision, w[1], c, "", 0, false));
    } else if (c == "keep-all" || c == "discard-all") {
      e.worker().wait_idle();
      e.apply(act(K::kDecideAllKind, "", c.substr(0, c.find('-')), w[1], 0, false));
    } else if (c == "view")
      e.apply(act(K::kSetView, "", w[1], "", 0, false));
    else if (c == "cutaway") {
      if (w[1] == "off")
        e.apply(act(K::kSetCutaway, "", "", "", 0, false));
      else
        e.apply(act(K::kSetCutaway, "", "", "", std::stod(w[1]), true));
    } else if (c == "shading" || c == "colour")
      e.apply(act(K::kSetDisplay, c, w[1]));
    else if (c == "wireframe")
      e.apply(act(K::kSetDisplay, c, "", "", 0, w[1] == "on"));
    else if (c == "point-size")
      e.apply(act(K::kSetDisplay, c, "", "", std::stod(w[1])));
    else if (c == "undo")
      e.undo();
    else if (c == "redo")
      e.redo();
    else if (c == "wait") {
      e.worker().wait_idle();
      if (host.frame) host.frame();
    } else if (c == "save-session")
      e.save_session(w[1]);
    else if (c == "open-session")
      e.open_session(w[1]);
    else if (c == "export") {
      e.worker().wait_idle();
      bool ok = false;
      e.worker().with([&](const Pipeline& p) {
        if (!p.done(Pipeline::stage_index("final"))) return;
        export_mesh(p.data().mesh_to_scan(p.data().final_model), w[1]);
        ok = true;
      });
      if (!ok)
        throw Error(
            "the final model is not built (select the final stage, or see the pipeline panel)");
    } else if (c == "screenshot") {
      e.worker().wait_idle();
      if (host.frame) host.frame();
      if (!host.screenshot) throw Error("screenshots need a window or an offscreen context");
      host.screenshot(w[1]);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {
    throw InputError(path, "line " + std::to_string(l.line), ex.what());
  }
  return true;
}

}  // namespace holo::panels
