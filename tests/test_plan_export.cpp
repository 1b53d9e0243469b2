// Floor plans: the SVG and PDF rendered to PNG (rsvg-convert, pdftoppm) and
// compared with goldens; the DXF read back with dxflib (one closed polyline
// per room on the outline within 1 mm, one entity per opening, a dimension
// per wall measuring its length within 1 mm); `run --export` and its errors.
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "error.h"
#include "export/pipeline_exports.h"
#include "io/read_file.h"
#include "render/png_io.h"
#include "stages/layout_stage.h"
#include "testing/image_compare.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

// A room with a door onto a corridor (a second room) seen through it.
const RunResult& corridor() {
  static const RunResult r = [] {
    SynthOptions o;
    o.layout = "corridor";
    o.seed = 11;
    return run_synthetic(o);
  }();
  return r;
}

FloorPlan plan_of(const Pipeline& p) {
  FloorPlan plan = make_floor_plan(p);
  plan.date = "2026-01-01";  // the goldens' date
  return plan;
}

bool have(const char* tool) {
  return std::system(("command -v " + std::string(tool) + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(PlanExport, TheModelHasTheRoomsWallsAndOpeningsOfTheLayout) {
  const Pipeline& p = *corridor().pipeline;
  const FloorPlan plan = plan_of(p);
  const LayoutOut& lay = p.get<LayoutOut>();
  ASSERT_EQ(plan.rooms.size(), lay.rooms.size());
  ASSERT_EQ(plan.rooms[0].walls.size(), lay.polygon.size());
  EXPECT_NEAR(plan.rooms[0].area, lay.rooms[0].area, 1e-6);
  // Each outline edge is a wall of the plan with its label and length.
  for (size_t i = 0; i < lay.polygon.size(); ++i) {
    bool found = false;
    for (const PlanWall& w : plan.rooms[0].walls)
      found |= w.label == lay.edges[i].label && std::abs(w.length - lay.edge_length(i)) < 1e-9;
    EXPECT_TRUE(found) << lay.edges[i].label;
  }
  ASSERT_EQ(plan.openings.size(), lay.openings.size());
  EXPECT_GE(plan.openings.size(), 1u);
  EXPECT_NEAR((plan.openings[0].b - plan.openings[0].a).norm(), lay.openings[0].width, 1e-9);
  EXPECT_NEAR(plan.ceiling_height, corridor().room.truth.ceiling_height, 0.05);
  EXPECT_EQ(plan.title, "scan");  // held in memory: no file name to give
}

TEST(PlanExport, SvgAndPdfLookLikeTheirGoldens) {
  if (!have("rsvg-convert") || !have("pdftoppm"))
    GTEST_SKIP() << "rsvg-convert or pdftoppm missing (scripts/install-deps.sh installs them)";
  TempDir tmp;
  const FloorPlan plan = plan_of(*corridor().pipeline);
  write_plan_svg(plan, tmp.path("plan.svg"));
  write_plan_pdf(plan, tmp.path("plan.pdf"));
  // A4 landscape at 96 dpi: 1123 x 794 pixels.
  const std::string svg =
      "rsvg-convert -w 1123 -h 794 -b white " + tmp.path("plan.svg") + " -o " + tmp.path("svg.png");
  const std::string pdf =
      "pdftoppm -png -r 96 -singlefile " + tmp.path("plan.pdf") + " " + tmp.path("pdf");
  ASSERT_EQ(std::system(svg.c_str()), 0) << svg;
  ASSERT_EQ(std::system(pdf.c_str()), 0) << pdf;
  for (const char* kind : {"svg", "pdf"}) {
    const view::Image img = view::read_png(tmp.path(std::string(kind) + ".png"));
    EXPECT_EQ(img.width, 1123);
    const std::string problem = check_golden(img, std::string("plan-corridor-") + kind, 40, 0.01);
    EXPECT_TRUE(problem.empty()) << problem;
    EXPECT_EQ(check_golden_ink(img, std::string("plan-corridor-") + kind), "");
  }
}

// What a CAD program would read.
struct DxfContents : DL_CreationAdapter {
  struct Polyline {
    std::string layer;
    bool closed = false;
    Ring vertices;
  };
  std::vector<Polyline> polylines;
  std::vector<std::pair<std::string, std::pair<V2, V2>>> lines;  // layer, ends
  std::vector<std::pair<V2, V2>> dimensions;                     // extension points
  std::vector<std::string> texts;
  void addPolyline(const DL_PolylineData& d) override {
    polylines.push_back({attributes.getLayer(), (d.flags & 1) != 0, {}});
  }
  void addVertex(const DL_VertexData& d) override {
    if (!polylines.empty()) polylines.back().vertices.emplace_back(d.x, d.y);
  }
  void addLine(const DL_LineData& d) override {
    lines.push_back({attributes.getLayer(), {V2(d.x1, d.y1), V2(d.x2, d.y2)}});
  }
  void addDimAlign(const DL_DimensionData&, const DL_DimAlignedData& d) override {
    dimensions.push_back({V2(d.epx1, d.epy1), V2(d.epx2, d.epy2)});
  }
  void addText(const DL_TextData& d) override { texts.push_back(d.text); }
};

TEST(PlanExport, TheDxfReadsBackWithTheOutlineTheOpeningsAndTheDimensions) {
  TempDir tmp;
  const FloorPlan plan = plan_of(*corridor().pipeline);
  const std::string path = tmp.path("plan.dxf");
  write_plan_dxf(plan, path);
  DxfContents got;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(path, &got)) << path;
  // One closed polyline per room on WALLS, its vertices the outline's within 1 mm.
  std::vector<const DxfContents::Polyline*> walls;
  for (const auto& pl : got.polylines)
    if (pl.layer == "WALLS") walls.push_back(&pl);
  ASSERT_EQ(walls.size(), plan.rooms.size());
  const LayoutOut& lay = corridor().pipeline->get<LayoutOut>();
  for (size_t r = 0; r < walls.size(); ++r) {
    EXPECT_TRUE(walls[r]->closed);
    const Ring& outline = lay.rooms[r].polygon;  // aligned (x, z): the plan has (x, -z)
    ASSERT_EQ(walls[r]->vertices.size(), outline.size());
    for (const V2& q : outline) {
      double best = 1e9;
      for (const V2& v : walls[r]->vertices) best = std::min(best, (v - V2(q.x(), -q.y())).norm());
      EXPECT_LT(best, 1e-3) << "room " << r << " corner " << q.transpose();
    }
  }
  // One line per opening, across its gap.
  size_t openings = 0;
  for (const auto& [layer, ends] : got.lines)
    if (layer == "DOORS" || layer == "WINDOWS") {
      ++openings;
      bool matched = false;
      for (const PlanOpening& o : plan.openings)
        matched |= (ends.first - o.a).norm() < 1e-3 && (ends.second - o.b).norm() < 1e-3 &&
                   layer == (o.door ? "DOORS" : "WINDOWS");
      EXPECT_TRUE(matched) << layer;
    }
  EXPECT_EQ(openings, plan.openings.size());
  // A dimension per wall (none shorter than 5 cm here), its value the wall's length.
  size_t walls_total = 0;
  for (const PlanRoom& room : plan.rooms)
    for (const PlanWall& w : room.walls) {
      ++walls_total;
      bool found = false;
      for (const auto& [a, b] : got.dimensions)
        found |= std::abs((b - a).norm() - w.length) < 1e-3 &&
                 std::min((a - w.a).norm(), (a - w.b).norm()) < 1e-3;
      EXPECT_TRUE(found) << w.label << " " << w.length;
    }
  EXPECT_EQ(got.dimensions.size(), walls_total);
  // Every dimension's arrow flags (group codes 74, 75) written as 0, not
  // whatever dxflib's constructor left there: a plan exports to the same bytes.
  std::istringstream text(read_file_bytes(path));
  std::string code, value;
  size_t flags = 0;
  bool in_dimension = false;
  while (std::getline(text, code) && std::getline(text, value)) {
    if (code == "  0") in_dimension = false;
    if (code == "100" && value == "AcDbDimension") in_dimension = true;
    if (in_dimension && (code == " 74" || code == " 75")) {
      ++flags;
      EXPECT_EQ(value, "0") << "group code" << code;
    }
  }
  EXPECT_EQ(flags, 2 * walls_total);
  bool titled = false;
  for (const auto& t : got.texts) titled |= t.find(plan.title + "  2026-01-01") == 0;
  EXPECT_TRUE(titled);
}

TEST(PlanExport, RunExportsAPlanAndAnUnwritablePathIsAnError) {
  TempDir tmp;
  SynthOptions o;
  o.layout = "rect";
  const std::string scan = tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  for (const char* name : {"plan.svg", "plan.pdf", "plan.dxf"}) {
    const std::string cmd = std::string(HOLORECON_BINARY) + " run " + scan + " --out " +
                            tmp.path("out") + " -q --export " + tmp.path(name);
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_GT(std::filesystem::file_size(tmp.path(name)), 1000u) << name;
  }
  const std::string bad = std::string(HOLORECON_BINARY) + " run " + scan + " --out " +
                          tmp.path("out") + " -q --export " + tmp.path("plan.xyz") + " 2>" +
                          tmp.path("err.txt");
  EXPECT_NE(std::system(bad.c_str()), 0);
  const std::string err = read_file_bytes(tmp.path("err.txt"));
  EXPECT_NE(err.find(".svg, .pdf or .dxf"), std::string::npos) << err;
  // The layout has not run: said so, not a crash.
  Pipeline early;
  early.set_scan_path(scan);
  early.run_until(Pipeline::stage_index("walls"));
  EXPECT_THROW(make_floor_plan(early), Error);
  const FloorPlan plan = plan_of(*corridor().pipeline);
  for (const char* name : {"plan.svg", "plan.dxf"}) {
    try {
      write_floor_plan(plan, tmp.path(std::string("missing/") + name));
      ADD_FAILURE() << name << " written into a folder that does not exist";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace holo::testing
