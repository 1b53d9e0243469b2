// What the user gives the pipeline besides parameter values: the scan, the
// segments left out of the shell, keep / discard per object, and where objects
// were in an earlier run. Stages say which of these they read (StageDef::reads),
// so a change re-runs from the first stage that reads it.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "geometry.h"
#include "layout/layout_edits.h"

namespace holo {

struct Scan;

enum class Decision { kKeep, kDiscard };
const char* decision_name(Decision d);  // "keep" | "discard"
// "keep" or "discard"; throws holo::Error naming the bad word otherwise.
Decision parse_decision(const std::string& word);

// Where an object was in an earlier run (scan frame): lets a new run give the
// same object the same id, so that decisions survive parameter changes.
struct ObjectHint {
  std::string id;
  Vec3d centroid{0, 0, 0}, bbox_min{0, 0, 0}, bbox_max{0, 0, 0};
  bool operator==(const ObjectHint& o) const {
    return id == o.id && centroid == o.centroid && bbox_min == o.bbox_min && bbox_max == o.bbox_max;
  }
};

// Where a wall was in an earlier run (scan frame: the ends of its seen extent
// at the aligned frame's y = 0, in the order that tells which way it faces,
// see wall_ids.h): a new run gives the wall it finds there the same id, so
// exclusions, colours and the plan's names survive parameter changes.
struct WallHint {
  std::string id;
  Vec3d start{0, 0, 0}, end{0, 0, 0};
  bool operator==(const WallHint& o) const {
    return id == o.id && start == o.start && end == o.end;
  }
};

// `hint` into `known` by its id: it replaces the entry of that id, else it is
// added (how the walls and objects stages keep every id they gave).
template <class Hint>
void keep_hint(std::vector<Hint>& known, Hint hint) {
  for (Hint& k : known)
    if (k.id == hint.id) {
      k = std::move(hint);
      return;
    }
  known.push_back(std::move(hint));
}

struct PipelineInputs {
  std::string scan_path;                      // empty when the scan is held in memory
  std::shared_ptr<const Scan> scan;           // in memory (tests, generated rooms), else null
  std::set<std::string> excluded;             // segment ids the user turned off
  std::map<std::string, Decision> decisions;  // object id -> the user's decision
  std::vector<ObjectHint> object_hints;       // from a decisions file
  std::vector<WallHint> wall_hints;           // from a session
  std::vector<LayoutEdit> layout_edits;       // the technician's outline corrections
};

// The inputs a stage may read, as bits of StageDef::reads.
enum Reads : unsigned {
  kReadsNothing = 0,
  kReadsScan = 1,
  kReadsExclusions = 2,
  kReadsDecisions = 4,
  kReadsObjectHints = 8,
  kReadsLayoutEdits = 16,
  kReadsWallHints = 32,
};

}  // namespace holo
