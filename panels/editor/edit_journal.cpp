#include "edit_journal.h"

#include <nlohmann/json.hpp>
#include "error.h"

#include "io/atomic_file.h"
#include "io/json_file.h"
#include "io/read_file.h"

namespace holo::panels {

std::string journal_line(const LayoutEdit& e) {
  return layout_edit_json_line(e) + "\n";
}

size_t EditJournal::kept(const std::string& path, const EditList& list) const {
  if (!file_.is_open() || file_.path() != path) return 0;
  return written_.shared_prefix(list);
}

void EditJournal::sync(const std::string& path, const EditList& list) {
  if (!file_.is_open() || file_.path() != path) return rewrite(path, list);
  const size_t keep = written_.shared_prefix(list);
  if (keep < list.size()) {  // new edits: the lines after the shared ones go
    if (ends_.size() > keep) {
      file_.truncate(keep ? ends_[keep - 1] : 0);
      ends_.resize(keep);
    }
    std::string lines;
    long long end = keep ? ends_[keep - 1] : 0;
    for (const LayoutEdit& e : list.after(keep)) {
      lines += journal_line(e);
      ends_.push_back(end += (long long)journal_line(e).size());
    }
    file_.append(lines);
  }
  written_ = list;
}

void EditJournal::rewrite(const std::string& path, const EditList& list) {
  file_.close();
  ends_.clear();
  std::string text;
  for (const LayoutEdit& e : list.to_vector()) {
    text += journal_line(e);
    ends_.push_back((long long)text.size());
  }
  write_file_atomic(path, text);  // made new and renamed: no planted link followed
  file_.open(path);
  written_ = list;
}

void EditJournal::forget() {
  file_.close();
  ends_.clear();
  written_.clear();
}

std::vector<LayoutEdit> read_edit_journal(const std::string& path, size_t count) {
  const std::string bytes = read_file_bytes(path);
  // Each line read alone (a line cannot reach into the next), then the list
  // as a layout file has it: one parser, one set of checks.
  nlohmann::json list = nlohmann::json::array();
  size_t at = 0;
  for (size_t i = 0; i < count; ++i) {
    const std::string where = "line " + std::to_string(i + 1);
    const size_t nl = bytes.find('\n', at);
    if (nl == std::string::npos)
      throw InputError(path, where,
                       "the journal ends before its " + std::to_string(count) + " edits");
    nlohmann::json e = parse_json(bytes.substr(at, nl - at), path + " " + where);
    if (!e.is_object()) throw InputError(path, where, "expected an edit (a JSON object)");
    list.push_back(std::move(e));
    at = nl + 1;
  }
  return parse_layout_edits(nlohmann::json{{"layout_edits", list}}.dump(), path);
}

}  // namespace holo::panels
