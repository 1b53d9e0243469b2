// final: the shell plus the objects the user keeps (their decision where they
// took one, the suggestion otherwise).
#include "stage.h"

namespace holo {
namespace {

void append(Mesh& to, const Mesh& from) {
  const uint32_t base = uint32_t(to.vertices.size()), gbase = uint32_t(to.group_names.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const Tri& t : from.triangles)
    to.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  to.group_names.insert(to.group_names.end(), from.group_names.begin(), from.group_names.end());
  for (size_t i = 0; i < from.triangles.size(); ++i)
    to.triangle_group.push_back(gbase + (from.triangle_group.empty() ? 0 : from.triangle_group[i]));
}

void run_final(PipelineData& d, const StageContext& ctx) {
  d.decisions.clear();
  d.final_model = d.shell.mesh;
  for (const RoomObject& o : d.objects) {
    const auto it = ctx.decisions.find(o.id);
    const std::string decision = it != ctx.decisions.end() ? it->second : o.suggestion;
    d.decisions[o.id] = decision;
    if (decision == "keep") append(d.final_model, o.mesh);
  }
  for (const auto& [id, dec] : ctx.decisions)
    if (!d.decisions.count(id))
      d.warnings["final"].push_back("decision for " + id + " (" + dec +
                                    ") matches no object found in this run");
}

}  // namespace

StageDef final_stage() {
  return {"final", "Final model", {}, run_final};
}

}  // namespace holo
