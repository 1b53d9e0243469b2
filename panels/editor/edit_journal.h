// The autosave's outline edits: one JSON line per edit in a journal beside the
// autosave (AUTOSAVE.edits), which names how many of its lines it holds. The
// autosave itself stays as small as the session's other parts, so an edit
// costs one line and a small rewrite, not the whole history: 10 000 edits,
// each rewriting every edit before it, were quadratic.
#pragma once

#include <string>
#include <vector>

#include "edit_list.h"
#include "io/append_file.h"

namespace holo::panels {

class EditJournal {
 public:
  // How many of `list`'s first edits the journal at `path` holds now, as its
  // first lines (0 for another path or another history).
  size_t kept(const std::string& path, const EditList& list) const;
  // Makes the journal at `path` hold `list` as its first lines: appends what
  // is new since the last sync (an edit: one line), cuts lines undone only
  // when a new edit takes their place, and rewrites the file for another
  // path or history (an opened session). Lines past list.size() mean nothing.
  // Throws holo::Error naming the file.
  void sync(const std::string& path, const EditList& list);
  void forget();  // its file was removed (saved, discarded)

 private:
  void rewrite(const std::string& path, const EditList& list);
  AppendFile file_;
  EditList written_;             // what the file's first lines hold
  std::vector<long long> ends_;  // where each line of the file ends
};

// One line of a journal: the edit as a layout file has it, compact, with '\n'.
std::string journal_line(const LayoutEdit& e);
// The first `count` edits of the journal at `path`; throws InputError naming
// the file if it holds fewer or a line is not an edit.
std::vector<LayoutEdit> read_edit_journal(const std::string& path, size_t count);

}  // namespace holo::panels
