#include "script_syntax.h"

#include <sstream>

#include "error.h"

namespace holo::panels {

const std::map<std::string, size_t>& script_commands() {
  static const std::map<std::string, size_t> c = {
      {"stage", 1},
      {"set", 2},
      {"reset", 1},
      {"hide", 1},
      {"show", 1},
      {"solo", 1},
      {"unsolo", 0},
      {"exclude", 1},
      {"include", 1},
      {"keep", 1},
      {"discard", 1},
      {"keep-all", 1},
      {"discard-all", 1},
      {"view", 1},
      {"cutaway", 1},
      {"shading", 1},
      {"wireframe", 1},
      {"colour", 1},
      {"point-size", 1},
      {"undo", 0},
      {"redo", 0},
      {"wait", 0},
      {"save-session", 1},
      {"open-session", 1},
      {"export", 1},
      {"screenshot", 1},
      {"quit", 0},
      {"open", 1},
      {"size", 1},
      {"panel-rects", 1},
      {"sleep", 1},
      {"move-corner", 4},
      {"insert-corner", 2},
      {"delete-corner", 2},
      {"move-wall", 3},
      {"delete-wall", 2},
      {"add-door", 3},
      {"add-window", 5},
      {"remove-opening", 1},
      {"clear-layout-edits", 0},
      {"dimensions", 1},
      {"plan", 1},
      {"draw-wall", 4},
      {"edit-opening", 7},
      {"plan-geometry", 1},
      {"wait-running", 1},
      {"set-wall-length", 3},
  };
  return c;
}

bool writes_file(const std::string& command) {
  return command == "save-session" || command == "export" || command == "screenshot" ||
         command == "panel-rects" || command == "plan-geometry";
}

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
    const auto it = script_commands().find(l.words[0]);
    if (it == script_commands().end())
      throw InputError(path, "line " + std::to_string(n), "unknown command '" + l.words[0] + "'");
    // A line writing a file may end in --overwrite (script_writes.h).
    const bool overwrite = writes_file(l.words[0]) && l.words.size() == it->second + 2 &&
                           l.words.back() == "--overwrite";
    if (l.words.size() - 1 != it->second && !overwrite)
      throw InputError(path, "line " + std::to_string(n),
                       "'" + l.words[0] + "' takes " + std::to_string(it->second) + " argument(s)");
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace holo::panels
