// The editor script's syntax: command names and word counts, and the parser
// that checks a whole script before any of it runs. Apart from the runners
// (script.cpp) so that it builds, and is fuzzed, without the editor.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace holo::panels {

struct ScriptLine {
  int line = 0;
  std::vector<std::string> words;
};

// Every command and the number of words after it.
const std::map<std::string, size_t>& script_commands();

// The commands that write a file (save-session, export, screenshot,
// panel-rects, plan-geometry): their line may end in --overwrite
// (script_writes.h says what they may write).
bool writes_file(const std::string& command);

// Throws InputError naming the file and line for an unknown command or a wrong word count.
std::vector<ScriptLine> parse_script(const std::string& text, const std::string& path);

}  // namespace holo::panels
