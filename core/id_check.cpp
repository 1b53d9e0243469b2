#include "id_check.h"

#include <set>

#include "pipeline.h"
#include "stages/floor_stage.h"
#include "stages/import_stage.h"
#include "stages/objects_stage.h"
#include "stages/patches_stage.h"
#include "stages/walls_stage.h"

namespace holo {
namespace {

void add_segments(const Pipeline& p, std::set<std::string>& ids) {
  const FloorOut& f = p.get<FloorOut>();
  if (f.floor) ids.insert(f.floor->id);
  if (f.ceiling) ids.insert(f.ceiling->id);
  for (const auto& w : p.get<WallsOut>().walls) ids.insert(w.id);
}

void add_objects(const Pipeline& p, std::set<std::string>& ids) {
  for (const auto& o : p.get<ObjectsOut>().objects) ids.insert(o.id);
}

bool done(const Pipeline& p, const char* stage) {
  return p.done(Pipeline::stage_index(stage));
}

}  // namespace

std::string KnownIds::list() const {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s.empty() ? "none" : s;
}

KnownIds known_ids(const Pipeline& p, IdKind kind) {
  KnownIds k;
  if (kind == IdKind::kSegment) {
    k.known = done(p, WallsOut::kStage);
    if (k.known) add_segments(p, k.ids);
  } else if (kind == IdKind::kObject) {
    k.known = done(p, ObjectsOut::kStage);
    if (k.known) add_objects(p, k.ids);
  } else {
    // Every id can be hidden once the last stage that adds ids has run.
    k.known = done(p, ObjectsOut::kStage);
    if (!k.known) return k;
    add_segments(p, k.ids);
    add_objects(p, k.ids);
    for (const auto& pa : p.get<PatchesOut>().patches) k.ids.insert(pa.id);
    for (const auto& g : p.get<ImportOut>().scan().mesh.group_names) k.ids.insert(g);
  }
  return k;
}

std::string UnknownId::message() const {
  return what + " '" + id + "' names nothing in this scan (it has: " + known + ")";
}

std::vector<UnknownId> unknown_ids(const Pipeline& p) {
  std::vector<UnknownId> out;
  if (const KnownIds k = known_ids(p, IdKind::kSegment); k.known)
    for (const auto& id : p.excluded())
      if (!k.ids.count(id)) out.push_back({id, "excluded segment", k.list()});
  if (const KnownIds k = known_ids(p, IdKind::kObject); k.known)
    for (const auto& [id, d] : p.decisions())
      if (!k.ids.count(id)) out.push_back({id, "object decision", k.list()});
  return out;
}

}  // namespace holo
