// The room as an IFC4 model (--export model.ifc), read back with IFC++'s
// reader and geometry converter: the spatial tree, one wall per outline edge
// joined at the corners, each opening voiding its wall and filled by its
// door or window, the solids' volumes from the outline, heights and
// thickness, the space's quantities those of report.json; the same run gives
// the same bytes and an edit keeps every id.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "error.h"
#include "export/bim_model.h"
#include "export/pipeline_exports.h"
#include "io/read_file.h"
#include "layout/layout_edits.h"
#include "pipeline.h"
#include "polygon2d.h"
#include "report.h"
#include "stages/final_stage.h"
#include "stages/layout_stage.h"
#include "stages/objects_stage.h"
#include "stages/scan_frame_json.h"
#include "stages/shell_stage.h"
#include "synth/synth_room.h"
#include "testing/ifc_reading.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

const RunResult& room(const std::string& layout, uint32_t seed) {
  static std::map<std::string, RunResult> runs;
  const std::string key = layout + std::to_string(seed);
  auto it = runs.find(key);
  if (it == runs.end()) {
    SynthOptions o;
    o.layout = layout;
    o.seed = seed;
    it = runs.emplace(key, run_synthetic(o)).first;
  }
  return it->second;
}

IfcReading exported(const Pipeline& p, const TempDir& tmp, const std::string& name,
                    bool geometry = false) {
  const std::string path = tmp.path(name);
  export_pipeline(p, path);
  return read_ifc(path, geometry);
}

bool has(const std::vector<NamePair>& pairs, const std::string& a, const std::string& b) {
  return std::find(pairs.begin(), pairs.end(), NamePair{a, b}) != pairs.end();
}

// The structure: project > site > building > storey > spaces; every wall,
// slab, door and window in the storey; one wall per outline edge named by its
// label, each joined to the next; each opening in its wall, filled.
void expect_structure(const Pipeline& p, const IfcReading& r) {
  const LayoutOut& lay = p.get<LayoutOut>();
  EXPECT_EQ(r.count.at("IfcProject"), 1u);
  EXPECT_EQ(r.count.at("IfcBuildingStorey"), 1u);
  EXPECT_TRUE(has(r.aggregates, "Site", "Building"));
  EXPECT_TRUE(has(r.aggregates, "Building", "Storey"));
  EXPECT_EQ(r.count.at("IfcSpace"), lay.rooms.size());
  for (const LayoutRoom& room : lay.rooms) EXPECT_TRUE(has(r.aggregates, "Storey", room.id));
  ASSERT_EQ(r.count.at("IfcWall"), lay.polygon.size());
  // A wall seen on both sides of an alcove is two edges of one label: the
  // second is named "wall-2 (2)".
  std::map<std::string, int> uses;
  std::map<std::string, int> connected;
  for (const auto& [a, b] : r.connections) ++connected[a], ++connected[b];
  for (const OutlineEdge& e : lay.edges) {
    const int use = ++uses[e.label];
    const std::string wall = e.label + (use > 1 ? " (" + std::to_string(use) + ")" : "");
    ASSERT_TRUE(r.type_of.count(wall)) << wall;
    EXPECT_EQ(r.type_of.at(wall), "IfcWall");
    EXPECT_TRUE(r.contained.count(wall)) << wall;
    EXPECT_TRUE(has(r.boundaries, lay.rooms[0].id, wall)) << wall;
    EXPECT_EQ(connected[wall], 2) << wall << " does not meet both its neighbours";
    const bool seen = e.kind != EdgeKind::kGap;
    EXPECT_EQ(r.properties.at(wall).at("Holorecon_Scan.Seen"), seen ? "true" : "false") << wall;
    EXPECT_EQ(r.properties.at(wall).at("Holorecon_Scan.Label"), e.label) << wall;
    EXPECT_EQ(r.properties.at(wall).at("Pset_WallCommon.IsExternal"), "") << "unknown";
  }
  EXPECT_EQ(r.connections.size(), lay.edges.size());
  EXPECT_TRUE(r.contained.count("floor"));
  EXPECT_EQ(r.count.count("IfcOpeningElement") ? r.count.at("IfcOpeningElement") : 0,
            lay.openings.size());
  for (const Opening& o : lay.openings) {
    EXPECT_EQ(r.type_of.at(o.id), o.door() ? "IfcDoor" : "IfcWindow");
    const auto in = std::find_if(r.voids.begin(), r.voids.end(), [&](const NamePair& v) {
      return v.second == "opening of " + o.id;
    });
    ASSERT_NE(in, r.voids.end()) << o.id << " voids no wall";
    EXPECT_EQ(in->first.substr(0, o.wall.size()), o.wall) << o.id << " is not in " << o.wall;
    EXPECT_TRUE(has(r.fills, "opening of " + o.id, o.id)) << o.id;
    EXPECT_TRUE(r.contained.count(o.id)) << o.id;
    EXPECT_NEAR(r.quantities.at(o.id).at(
                    std::string(o.door() ? "Qto_DoorBaseQuantities" : "Qto_WindowBaseQuantities") +
                    ".Width"),
                o.width, 1e-9);
  }
}

TEST(IfcExport, AWindowedRoomReadsBackWithItsTreeWallsAndOpening) {
  const Pipeline& p = *room("alcove", 3).pipeline;
  ASSERT_EQ(p.get<LayoutOut>().openings.size(), 1u) << "the premise: the alcove's window is found";
  TempDir tmp;
  const IfcReading r = exported(p, tmp, "alcove.ifc");
  expect_structure(p, r);
  EXPECT_NE(r.header.find("FILE_SCHEMA(('IFC4'))"), std::string::npos) << r.header;
  EXPECT_NE(r.header.find("'alcove.ifc'"), std::string::npos) << r.header;
}

TEST(IfcExport, ADoorBetweenTwoRoomsGivesTwoSpacesAndTheDoorInItsWall) {
  const Pipeline& p = *room("corridor", 11).pipeline;
  const LayoutOut& lay = p.get<LayoutOut>();
  ASSERT_EQ(lay.rooms.size(), 2u) << "the premise: a room seen through the door";
  ASSERT_FALSE(lay.openings.empty());
  TempDir tmp;
  expect_structure(p, exported(p, tmp, "corridor.ifc"));
}

// The solids the converter makes (the walls with their openings cut out)
// have the volumes of the outline grown by the thickness, the heights and
// the openings; the space's quantities are the report's.
TEST(IfcExport, SolidsHaveTheVolumesOfTheOutlineHeightsAndThickness) {
  const Pipeline& p = *room("alcove", 3).pipeline;
  TempDir tmp;
  const IfcReading r = exported(p, tmp, "alcove.ifc", true);
  const LayoutOut& lay = p.get<LayoutOut>();
  const ShellOut& shell = p.get<ShellOut>();
  const FinalOptions& o = p.get<FinalOut>().options;
  const double t = o.wall_thickness, h = shell.height, area = shell.floor_area;
  // The outline's outer face, corner by corner: each pair of neighbouring
  // edges' lines moved out by t, where they meet (computed here, not by the
  // exporter's code).
  const size_t n = lay.polygon.size();
  Ring outer;
  for (size_t i = 0; i < n; ++i) {
    const V2 p0 = lay.polygon[(i + n - 1) % n], p1 = lay.polygon[i], p2 = lay.polygon[(i + 1) % n];
    const V2 d0 = (p1 - p0).normalized(), d1 = (p2 - p1).normalized();
    const V2 n0(d0.y(), -d0.x()), n1(d1.y(), -d1.x());  // right of a counter-clockwise ring
    const V2 a = p0 + t * n0, b = p1 + t * n1;
    const double s =
        ((b - a).x() * d1.y() - (b - a).y() * d1.x()) / (d0.x() * d1.y() - d0.y() * d1.x());
    outer.push_back(a + s * d0);
  }
  double voids = 0;
  for (const Opening& op : lay.openings) voids += op.width * (op.head - op.sill) * t;
  double walls = 0;
  for (const auto& [name, type] : r.type_of)
    if (type == "IfcWall") walls += r.volume.at(name);
  const double expected = (signed_area(outer) - area) * h - voids;
  EXPECT_NEAR(walls, expected, 0.01 * expected);
  EXPECT_NEAR(r.volume.at("floor"), area * o.slab_thickness, 0.01 * area * o.slab_thickness);
  ASSERT_TRUE(r.volume.count("ceiling")) << "the alcove's ceiling was seen";
  EXPECT_NEAR(r.volume.at("ceiling"), area * o.slab_thickness, 0.01 * area * o.slab_thickness);
  const std::string& id = lay.rooms[0].id;
  EXPECT_NEAR(r.volume.at(id), shell.volume, 0.01 * shell.volume);
  // The space's base quantities against the report's numbers.
  const nlohmann::json report = nlohmann::json::parse(report_json(p));
  const auto& q = r.quantities.at(id);
  EXPECT_NEAR(q.at("Qto_SpaceBaseQuantities.NetFloorArea"),
              report["shell"]["floor_area_m2"].get<double>(), 1e-6);
  EXPECT_NEAR(q.at("Qto_SpaceBaseQuantities.Height"),
              report["shell"]["ceiling_height_m"].get<double>(), 1e-6);
  EXPECT_NEAR(q.at("Qto_SpaceBaseQuantities.NetVolume"), report["shell"]["volume_m3"].get<double>(),
              1e-6);
  double perimeter = 0;
  for (size_t i = 0; i < n; ++i) perimeter += lay.edge_length(i);
  EXPECT_NEAR(q.at("Qto_SpaceBaseQuantities.GrossPerimeter"), perimeter, 1e-6);
}

// Kept pillars become columns and kept furniture furnishing elements, each
// with its mesh as a triangulated face set.
TEST(IfcExport, KeptObjectsCarryTheirMeshes) {
  SynthOptions so;
  so.layout = "pillars";
  so.seed = 1;
  RunResult run = run_synthetic(so);
  Pipeline& p = *run.pipeline;
  const auto& objects = p.get<ObjectsOut>().objects;
  const auto furniture = std::find_if(objects.begin(), objects.end(), [](const RoomObject& o) {
    return o.kind == ObjectKind::kFurniture;
  });
  ASSERT_NE(furniture, objects.end()) << "the premise: the pillars room has furniture";
  const std::string kept = furniture->id;
  p.set_decision(kept, Decision::kKeep);
  p.run_until(Pipeline::stage_index("final"));
  TempDir tmp;
  const IfcReading r = exported(p, tmp, "pillars.ifc", true);
  size_t pillars = 0;
  for (const auto& [id, d] : p.get<FinalOut>().decisions) {
    const RoomObject* o = p.get<ObjectsOut>().find(id);
    if (d != Decision::kKeep) {
      EXPECT_FALSE(r.type_of.count(id)) << id << " was not kept";
      continue;
    }
    pillars += o->kind == ObjectKind::kPillar;
    EXPECT_EQ(r.type_of.at(id),
              o->kind == ObjectKind::kPillar ? "IfcColumn" : "IfcFurnishingElement");
    EXPECT_TRUE(r.contained.count(id)) << id;
    EXPECT_GT(r.faces.at(id), 0u) << id << " has no mesh";
  }
  EXPECT_GE(pillars, 1u);
  EXPECT_EQ(r.type_of.at(kept), "IfcFurnishingElement");
  EXPECT_GE(r.count.at("IfcTriangulatedFaceSet"), pillars + 1);
}

// Exported twice, from the same run and from a fresh run of the same scan,
// the bytes are the same; after a corner is moved, every element keeps its
// GlobalId and the walls away from that corner (not ending at it or at its
// neighbours, whose mitres the move turns) are unchanged to the byte.
TEST(IfcExport, TheSameSessionGivesTheSameBytesAndAnEditKeepsTheIds) {
  SynthOptions so;
  so.layout = "l-shape";
  so.seed = 3;
  so.furniture = false;
  const SynthRoom synth = synth_room(so);
  TempDir tmp;
  const std::string scan = tmp.write("l.obj", mesh_to_obj(synth.mesh));
  auto run = [&]() {
    auto p = std::make_unique<Pipeline>();
    p->set_scan_path(scan);
    p->run_until(Pipeline::stage_index("final"));
    return p;
  };
  const auto p = run();
  for (const char* dir : {"a", "b", "c"}) std::filesystem::create_directory(tmp.path(dir));
  export_pipeline(*p, tmp.path("a/room.ifc"));
  export_pipeline(*p, tmp.path("b/room.ifc"));
  export_pipeline(*run(), tmp.path("c/room.ifc"));
  const std::string a = read_file_bytes(tmp.path("a/room.ifc"));
  EXPECT_EQ(a, read_file_bytes(tmp.path("b/room.ifc")));
  EXPECT_EQ(a, read_file_bytes(tmp.path("c/room.ifc"))) << "a fresh run of the same scan differs";

  const LayoutOut& lay = p->get<LayoutOut>();
  const size_t n = lay.polygon.size();
  ASSERT_EQ(n, 6u);
  const size_t c = 2;  // the corner moved: 20 cm outwards along both axes' diagonal
  const Vec3d at = floor_point_in_scan(*p, lay.polygon[c]);
  const Vec3d to = floor_point_in_scan(*p, lay.polygon[c] + V2(0.1, 0.1));
  LayoutEdit e;
  e.op = LayoutEdit::Op::kMoveCorner;
  e.at = {at.x(), at.z()};
  e.to = {to.x(), to.z()};
  const IfcReading before = read_ifc(tmp.path("a/room.ifc"));
  std::vector<std::string> walls;
  for (const OutlineEdge& edge : lay.edges) walls.push_back(edge.label);
  p->set_layout_edits({e});
  p->run_until(Pipeline::stage_index("final"));
  ASSERT_EQ(p->get<LayoutOut>().edit_results, std::vector<std::string>{""});
  const IfcReading after = exported(*p, tmp, "edited.ifc");
  EXPECT_EQ(after.global_id, before.global_id) << "an element lost or changed its id";
  EXPECT_EQ(after.entities, before.entities);
  // Edge i runs from corner i to i + 1: those ending at corners c - 1 .. c + 1 change.
  for (size_t i = 0; i < n; ++i) {
    const bool touched = i + 2 >= c && i <= c + 1;
    if (touched)
      EXPECT_NE(after.text.at(walls[i]), before.text.at(walls[i])) << walls[i] << " did not move";
    else
      EXPECT_EQ(after.text.at(walls[i]), before.text.at(walls[i])) << walls[i] << " changed";
  }
}

TEST(IfcExport, BeforeTheFinalStageItSaysWhatIsMissing) {
  SynthOptions so;
  so.layout = "rect";
  so.seed = 1;
  auto p = std::make_unique<Pipeline>();
  Scan scan;
  scan.format = "obj";
  scan.mesh = synth_room(so).mesh;
  p->set_scan(std::move(scan));
  p->run_until(Pipeline::stage_index("shell"));
  TempDir tmp;
  try {
    export_pipeline(*p, tmp.path("early.ifc"));
    FAIL() << "exported without a final model";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("final"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.path("early.ifc")));
}

TEST(IfcExport, GlobalIdsAreIfcBase64AndDifferForEveryElement) {
  const std::string id = ifc_global_id("0123456789abcdef", "wall-1");
  ASSERT_EQ(id.size(), 22u);
  EXPECT_TRUE(id[0] >= '0' && id[0] <= '3') << "the first digit holds 2 bits: " << id;
  const std::string digits = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
  for (char ch : id) EXPECT_NE(digits.find(ch), std::string::npos) << id;
  EXPECT_EQ(id, ifc_global_id("0123456789abcdef", "wall-1"));
  EXPECT_NE(id, ifc_global_id("0123456789abcdef", "wall-2"));
  EXPECT_NE(id, ifc_global_id("0123456789abcdee", "wall-1"));
}

}  // namespace
}  // namespace holo::testing

namespace holo::testing {
namespace {

// The room's wall x = W seen from outside too (a neighbour's scan of its
// other face, 0.2 m further out, facing away from the room): a grid of
// triangles like the rest of the scan, in the scan's frame.
void add_far_face(SynthRoom& r, double depth) {
  const GroundTruth& gt = r.truth;
  const double w = gt.footprint[1].x(), d = gt.footprint[2].y(), h = gt.ceiling_height;
  const double x = w + depth, step = 0.07;
  const uint32_t base = uint32_t(r.mesh.vertices.size());
  const int nz = int((d - 0.6) / step), ny = int((h - 0.1) / step);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nz; ++i) {
      const Vec3d room(x, 0.05 + j * step, 0.3 + i * step);
      r.mesh.vertices.push_back((gt.rotation * (room - gt.head)).cast<float>());
    }
  const Vec3 away = (gt.rotation * Vec3d(1, 0, 0)).cast<float>();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nz; ++i) {
      const uint32_t a = base + uint32_t(j * (nz + 1) + i), b = a + 1, c = a + uint32_t(nz + 1),
                     e = c + 1;
      for (Tri t : {Tri{a, b, c}, Tri{b, e, c}}) {
        const Vec3 n = (r.mesh.vertices[t[1]] - r.mesh.vertices[t[0]])
                           .cross(r.mesh.vertices[t[2]] - r.mesh.vertices[t[0]]);
        if (n.dot(away) < 0) std::swap(t[1], t[2]);
        r.mesh.triangles.push_back(t);
        if (!r.mesh.triangle_group.empty()) r.mesh.triangle_group.push_back(0);
      }
    }
}

// Where the scan saw a wall's far face, the model's wall is as thick as
// measured; the others take final.wall_thickness.
TEST(IfcExport, AWallSeenFromBothSidesIsAsThickAsMeasured) {
  SynthOptions so;
  so.layout = "rect";
  so.seed = 3;
  so.furniture = false;
  SynthRoom synth = synth_room(so);
  add_far_face(synth, 0.2);
  TempDir tmp;
  const std::string scan = tmp.write("both.obj", mesh_to_obj(synth.mesh));
  Pipeline p;
  p.set_scan_path(scan);
  p.set_param("final.wall_thickness", 0.35);
  p.run_until(Pipeline::stage_index("final"));
  const IfcReading r = exported(p, tmp, "both.ifc");
  std::vector<double> widths;
  size_t measured = 0;
  for (const auto& [name, type] : r.type_of) {
    if (type != "IfcWall") continue;
    const double width = r.quantities.at(name).at("Qto_WallBaseQuantities.Width");
    const bool m = r.properties.at(name).at("Holorecon_Scan.ThicknessMeasured") == "true";
    measured += m;
    EXPECT_NEAR(width, m ? 0.2 : 0.35, m ? 0.03 : 1e-9) << name;
  }
  EXPECT_EQ(measured, 1u) << "one wall's far face was seen";
}

}  // namespace
}  // namespace holo::testing
