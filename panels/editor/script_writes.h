// What a script may write: a script (or a session's script from someone
// else) writes only inside the folder it lies in or the folder the editor
// was started in, and replaces no file there unless its line ends in
// `--overwrite` or this editor wrote that file itself.
#pragma once

#include <string>

#include "script_syntax.h"

namespace holo::panels {

// Throws Error saying why when the line may not write its file (words[1]).
void check_script_write(const ScriptLine& l, const std::string& script_path);
// Remembers a file this editor wrote (it may write it again), and asks.
void note_script_write(const std::string& file);
bool editor_wrote(const std::string& file);

}  // namespace holo::panels
