// Ids a user names (segments to exclude, objects to keep or discard) checked
// against what the run found, so that a typo is an error, not silently ignored.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace holo {

class Pipeline;

struct UnknownId {
  std::string id;
  std::string what;   // "excluded segment" or "object decision"
  std::string known;  // the ids the run has, for the message
  std::string message() const;
};

// What the finished stages found, by kind of id: segments (floor, ceiling,
// wall-N), objects (object-N), and every id the display can hide or solo
// (those two, patches and the scan's groups). nullopt-like: `known` is false
// when the stage that makes the ids has not run yet.
enum class IdKind { kSegment, kObject, kShown };
struct KnownIds {
  bool known = false;
  std::set<std::string> ids;
  std::string list() const;  // "a, b, c" or "none"
};
KnownIds known_ids(const Pipeline& p, IdKind kind);

// Excluded ids are checked once the walls stage has run, decisions once the
// objects stage has: before that the ids are not known yet.
std::vector<UnknownId> unknown_ids(const Pipeline& p);

}  // namespace holo
