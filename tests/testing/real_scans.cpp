#include "real_scans.h"

#include <fstream>

#include "stages/align_stage.h"
#include "stages/floor_stage.h"
#include "stages/layout_stage.h"

namespace holo::testing {

const std::vector<std::string>& annotated_scans() {
  static const std::vector<std::string> files = {
      "hololens_mrtk_example_room/ExampleSpatialMesh.room",
      "hololens_obj_collabxr/SRMesh.obj",
      "hololens_obj_indelens/SRMesh.obj",
      "hololens_obj_labelplace/SpatialMapping.obj",
      "hololens_obj_reality/SpatialMapping.obj",
      "hololens_obj_holosoma/room.obj",
      "hololens2_uwp_thesisroom/1500Original.obj",
      "hololens2_uwp_thesisroom/2500Original.obj",
      "hololens2_uwp_thesisroom/4500Original.obj",
      "hololens_room_murmurg_booth/ArtFair_SpatialMappingMesh.room",
      "hololens_room_murmurg_booth/0803_SpatialMappingMesh.room",
      "hololens_room_murmurg_booth/0803_SpatialUnderstandingMesh.room"};
  return files;
}

nlohmann::json annotation(const std::string& file) {
  const std::string stem = file.substr(0, file.rfind('.'));
  std::ifstream in(std::string(HOLORECON_SOURCE_DIR) + "/tests/data/annotations/" + stem + ".json");
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

Ring annotated_outline(const nlohmann::json& doc, const Pipeline& p) {
  const AlignOut& al = p.get<AlignOut>();
  const Plane floor = al.to_scan(p.get<FloorOut>().floor->plane);
  const double y = -floor.d / floor.normal.y();
  Ring r;
  for (const auto& c : doc.at("outline")) {
    const Vec3d a = al.to_aligned_frame(Vec3d(c[0].get<double>(), y, c[1].get<double>()));
    r.emplace_back(a.x(), a.z());
  }
  return r;
}

OutlineScore score_against_annotation(const Pipeline& p, const nlohmann::json& doc) {
  return score_outline(p.get<LayoutOut>().polygon, annotated_outline(doc, p));
}

}  // namespace holo::testing
