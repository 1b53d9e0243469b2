#include "final_stage.h"

#include <nlohmann/json.hpp>

#include "align_stage.h"
#include "decisions.h"
#include "display.h"
#include "io/output_files.h"
#include "mesh/mesh_ops.h"
#include "meshes_stage.h"
#include "objects_stage.h"
#include "shell_stage.h"
#include "stage.h"

namespace holo {
namespace {

void run_final(const PipelineData& in, const FinalOptions& o, FinalOut& out,
               const StageContext& ctx) {
  out.options = o;
  out.model = in.get<ShellOut>().mesh;
  const auto& objects = in.get<ObjectsOut>().objects;
  const auto& meshes = in.get<MeshesOut>().meshes;
  const auto& chosen = ctx.inputs.decisions;
  for (size_t k = 0; k < objects.size(); ++k) {
    const RoomObject& o = objects[k];
    const auto it = chosen.find(o.id);
    const Decision d = it != chosen.end() ? it->second : o.suggestion;
    out.decisions[o.id] = d;
    if (d == Decision::kKeep && k < meshes.size()) append_mesh(out.model, meshes[k]);
  }
  for (const auto& [id, d] : chosen)
    if (!out.decisions.count(id))
      ctx.warn("decision for " + id + " (" + decision_name(d) +
               ") matches no object found in this run");
}

void report_final(const Pipeline& p, const FinalOut& out, nlohmann::json& j) {
  j["final"] = {{"triangles", out.model.triangle_count()},
                {"object_method", p.get<MeshesOut>().method}};
}

void summarise_final(const Pipeline&, const FinalOut& out, std::vector<SummaryLine>& lines) {
  size_t kept = 0;
  for (const auto& [id, d] : out.decisions) kept += d == Decision::kKeep;
  lines.push_back({"final", std::to_string(out.model.triangle_count()) + " triangles (shell + " +
                                std::to_string(kept) + " kept objects)"});
}

void write_final(const Pipeline& p, const FinalOut& out, OutputFiles& files) {
  files.export_mesh("final.obj", p.get<AlignOut>().mesh_to_scan(out.model));
  files.write("decisions.json", decisions_json(p));
}

void show_final(const Pipeline& p, const FinalOut&, Display& d) {
  d.mesh(
      {.key = "shell", .mesh = &p.get<ShellOut>().mesh, .frame = Frame::kAligned, .edges = true});
  show_object_meshes(p, p.get<MeshesOut>(), d);
}

OptionField<FinalOptions> advanced(OptionField<FinalOptions> f) {
  f.decl.advanced = true;
  return f;
}

const OptionTable<FinalOptions>& final_options() {
  static const OptionTable<FinalOptions> t(
      "final",
      {opt::real(&FinalOptions::wall_thickness, "wall_thickness", "Wall thickness", "m", 0.01, 1,
                 "the exported walls (IFC, floor plan) grow outwards from the scanned face by "
                 "this, where their far face was not seen"),
       opt::real(&FinalOptions::measured_wall, "measured_wall", "Measured wall up to", "m", 0, 2,
                 "a wall whose far face (seen from the other side) lies within this is exported "
                 "as thick as measured (IFC); 0: every wall takes the thickness"),
       advanced(opt::real(&FinalOptions::far_face_angle, "far_face_angle", "Far face angle", "deg",
                          0.1, 15,
                          "a wall's far face is a candidate line this near parallel to it...")),
       advanced(opt::real(&FinalOptions::far_face_seen, "far_face_seen", "Far face seen", "", 0, 1,
                          "...seen from the other side along this share of the wall")),
       opt::real(&FinalOptions::slab_thickness, "slab_thickness", "Slab thickness", "m", 0.01, 1,
                 "the exported floor slab lies below the floor, the ceiling slab above, this "
                 "thick")});
  return t;
}

}  // namespace

StageDef final_stage() {
  return Stage<FinalOptions, FinalOut>("final", "Final model", final_options(), run_final)
      .about("The shell with the objects marked keep: the model that is exported.")
      .shows_inside()
      .reads(kReadsDecisions)
      .report(report_final)
      .summary(summarise_final)
      .files(write_final)
      .display(show_final);
}

}  // namespace holo
