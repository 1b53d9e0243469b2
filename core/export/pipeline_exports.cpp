#include "pipeline_exports.h"

#include <filesystem>

#include "error.h"
#include "export.h"
#include "formats.h"
#include "ids.h"
#include "ifc_module.h"
#include "io/output_files.h"
#include "pipeline.h"
#include "stages/align_stage.h"
#include "stages/final_stage.h"
#include "stages/import_stage.h"
#include "stages/layout_stage.h"
#include "stages/shell_stage.h"
#include "stages/stage.h"

namespace holo {

FloorPlan make_floor_plan(const Pipeline& p) {
  const LayoutOut* lay = p.find<LayoutOut>();
  const ShellOut* shell = p.find<ShellOut>();
  if (!lay || !shell || !p.done(ShellOut::kStage))
    throw Error(
        "floor plan: the layout and shell stages have not run (run the pipeline through "
        "the shell stage)");
  FloorPlan plan;
  const std::string& scan = p.inputs().scan_path;
  plan.title = scan.empty() ? "scan" : std::filesystem::path(scan).filename().string();
  plan.date = plan_date();
  plan.ceiling_height = shell->ceiling_y - shell->floor_y;
  // The walls as thick as the building model's (final.wall_thickness; its
  // default before the final stage has run).
  const FinalOut* final_out = p.find<FinalOut>();
  plan.wall_thickness = (final_out ? final_out->options : FinalOptions{}).wall_thickness;
  plan.rooms.push_back(plan_room(lay->rooms.empty() ? make_id(IdKind::kRoom, 1) : lay->rooms[0].id,
                                 lay->polygon, lay->edges));
  for (size_t r = 1; r < lay->rooms.size(); ++r)
    plan.rooms.push_back(plan_room(lay->rooms[r].id, lay->rooms[r].polygon, {}));
  const size_t n = lay->polygon.size();
  for (const Opening& o : lay->openings) {
    if (o.edge >= n) continue;
    const V2 a = lay->polygon[o.edge], b = lay->polygon[(o.edge + 1) % n];
    const V2 d = (b - a).normalized();
    PlanOpening po;
    po.id = o.id;
    po.wall = o.wall;
    po.door = o.door();
    po.a = to_plan(a + o.offset * d);
    po.b = to_plan(a + (o.offset + o.width) * d);
    po.width = o.width;
    po.sill = o.sill;
    po.head = o.head;
    plan.openings.push_back(po);
  }
  return plan;
}

void check_export_format(const std::string& path) {
  if (!is_plan_file(path) && !is_model_file(path) && !is_building_file(path))
    throw Error(path + ": unknown export format '." + extension_of(path) + "' (use " +
                formats_list(false) + " for the model, " + plan_formats_list() +
                " for the floor plan, " + building_formats_list() + " for the building model)");
}

std::vector<std::string> export_pipeline(const Pipeline& p, const std::string& path) {
  check_export_format(path);
  if (is_plan_file(path)) {
    write_floor_plan(make_floor_plan(p), path);
    return {path};
  }
  if (is_building_file(path)) {
    if (!p.find<FinalOut>())
      throw Error(path + ": the final model is not built (run the pipeline to its final stage)");
    write_ifc(make_bim_model(p, std::filesystem::path(path).filename().string()), path);
    return {path};
  }
  const FinalOut* f = p.find<FinalOut>();
  if (!f)
    throw Error(path + ": the final model is not built (run the pipeline to its final stage)");
  return export_mesh(p.get<AlignOut>().mesh_to_scan(f->model), path,
                     p.get<ImportOut>().scan().offset);
}

std::vector<std::string> write_stage_outputs(const Pipeline& p, const std::string& dir,
                                             bool intermediates) {
  OutputFiles files(dir, intermediates,
                    [](const Mesh& m, const std::string& path) { return export_mesh(m, path); });
  for (int i = 0; i < p.valid_count(); ++i)
    if (const auto& write = Pipeline::stages()[size_t(i)].files) write(p, files);
  return files.written();
}

}  // namespace holo
