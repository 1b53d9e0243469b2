// Parameter declarations, validation and the params file.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "error.h"
#include "params.h"
#include "pipeline.h"
#include "report.h"
#include "stages/stage.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

TEST(Params, EveryStageDeclaresCompleteParameters) {
  for (const auto& st : Pipeline::stages())
    for (const auto& p : st.params) {
      EXPECT_EQ(p.stage(), st.id) << p.id;
      EXPECT_FALSE(p.label.empty()) << p.id;
      EXPECT_FALSE(p.help.empty()) << p.id;
      if (p.allows_auto && std::isnan(p.def)) continue;  // "auto" by default
      EXPECT_LE(p.min, p.def) << p.id;
      EXPECT_LE(p.def, p.max) << p.id;
    }
  EXPECT_GT(Pipeline::all_params().size(), 30u);
}

// Issue 26's one declared model: the room cells' finer rules are layout
// parameters, folded away as advanced; the main ones stay in view.
TEST(Params, TheLayoutsFinerRulesAreDeclaredAndFoldedAsAdvanced) {
  std::map<std::string, bool> advanced;
  for (const ParamDecl& d : Pipeline::all_params()) advanced[d.id] = d.advanced;
  for (const char* id :
       {"length_cost", "enclosed_cover", "enclosure_span", "enclosure_reach", "enclosure_seen",
        "facing_support", "parallel_angle", "shadow_start", "seen_through_angle", "twice_apart",
        "twice_angle", "parting_share", "trim_cover", "kink_angle", "kink_offset", "mouth_walled",
        "beyond_walled", "mouth_flank", "mouth_flank_seen",
        // the candidate lines, the stage, the openings
        "measure_angle", "front_agreement", "same_distance", "direction_share", "evidence_bin",
        "echo_distance", "footprint_free_edge", "extent_trim", "band_step", "top_share", "low_band",
        "edge_seen", "corner_reach", "opening_normal_angle", "front_tall", "window_frame_band",
        "window_column"}) {
    const std::string full = std::string("layout.") + id;
    ASSERT_TRUE(advanced.count(full)) << full;
    EXPECT_TRUE(advanced[full]) << full;
  }
  for (const char* id : {"layout.boundary_cost", "layout.corner_cost", "layout.eye_height",
                         "layout.widest_door", "walls.distance"})
    EXPECT_FALSE(advanced.at(id)) << id;
}

TEST(Params, AutoValuesRoundTrip) {
  ParamSet ps(Pipeline::all_params());
  EXPECT_TRUE(std::isnan(ps.get("floor.floor_at")));
  EXPECT_EQ(ps.decl("floor.floor_at").format(ps.get("floor.floor_at")), "auto");
  ps.set_from_string("floor.floor_at", "-1.2");
  EXPECT_DOUBLE_EQ(ps.get("floor.floor_at"), -1.2);
  EXPECT_EQ(ps.changed().size(), 1u);
  ps.set_from_string("floor.floor_at", "auto");
  EXPECT_TRUE(ps.changed().empty());  // auto is the default: NaN equals NaN here
  EXPECT_TRUE(ps == ParamSet(Pipeline::all_params()));
  EXPECT_THROW(ps.set_from_string("walls.distance", "auto"), Error);  // not an auto parameter
  EXPECT_THROW(ps.set("walls.distance", NAN), Error);
}

TEST(Params, RangesChoicesAndIntegersAreEnforced) {
  ParamSet ps(Pipeline::all_params());
  EXPECT_DOUBLE_EQ(ps.get("walls.distance"), 0.03);
  ps.set("walls.distance", 0.05);
  EXPECT_DOUBLE_EQ(ps.get("walls.distance"), 0.05);
  EXPECT_THROW(ps.set("walls.distance", 5.0), Error);
  EXPECT_THROW(ps.set("walls.distance", std::nan("")), Error);
  EXPECT_THROW(ps.set("walls.iterations", 10.5), Error);
  EXPECT_THROW(ps.get("walls.nonsense"), Error);
  ps.set_from_string("walls.method", "cgal");
  EXPECT_EQ(ps.get_choice("walls.method"), "cgal");
  EXPECT_THROW(ps.set_from_string("walls.method", "magic"), Error);
  EXPECT_THROW(ps.set_from_string("walls.distance", "3cm"), Error);
  ps.reset("walls.distance");
  EXPECT_DOUBLE_EQ(ps.get("walls.distance"), 0.03);
  EXPECT_EQ(ps.changed().size(), 1u);  // walls.method
  // An out-of-range value is refused with a message that names the parameter.
  std::string message;
  try {
    ps.set("floor.distance", 9);
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("floor.distance"), std::string::npos)
      << "not refused: '" << message << "'";
}

TEST(ParamsFile, LoadsParamsAndExclusionsAndRoundTrips) {
  TempDir t;
  Pipeline p;
  load_params_file(t.write("p.json", R"({"params": {"walls.distance": 0.04, "walls.method": "cgal"},
                                         "exclude": ["wall-2"], "floor.min_area": 2.5,
                                         "camera": {"ignored": true}})"),
                   p);
  EXPECT_DOUBLE_EQ(p.params().get("walls.distance"), 0.04);
  EXPECT_EQ(p.params().get_choice("walls.method"), "cgal");
  EXPECT_DOUBLE_EQ(p.params().get("floor.min_area"), 2.5);
  EXPECT_EQ(p.excluded(), (std::set<std::string>{"wall-2"}));
  Pipeline q;
  load_params_file(t.write("q.json", params_json(p)), q);
  EXPECT_EQ(q.params().changed(), p.params().changed());
  EXPECT_EQ(q.excluded(), p.excluded());
}

// A file that cannot be read as params is bad input (exit status 2); a value
// out of range or an unknown id in a good file is a bad parameter value
// (exit status 1, as with --set).
TEST(ParamsFile, BadFilesNameTheFileAndEntry) {
  TempDir t;
  Pipeline p;
  auto expect = [&](const std::string& name, const std::string& text, const std::string& part,
                    bool unreadable) {
    const std::string path = t.write(name, text);
    try {
      load_params_file(path, p);
      FAIL() << name;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(part), std::string::npos) << m;
      EXPECT_EQ(dynamic_cast<const InputError*>(&e) != nullptr, unreadable) << m;
    }
  };
  expect("broken.json", "{\"params\": {", "not valid JSON", true);
  expect("range.json", R"({"params": {"walls.distance": 99}})", "walls.distance", false);
  expect("unknown.json", R"({"params": {"walls.bogus": 1}})", "walls.bogus", false);
  expect("type.json", R"({"params": {"walls.distance": [1]}})", "expected a number", false);
  expect("exclude.json", R"({"exclude": "wall-1"})", "exclude", true);
  expect("array.json", "[1, 2]", "JSON object", true);
  expect("deep.json", "{\"params\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
         "nested deeper than", true);
  EXPECT_THROW(load_params_file(t.path("missing.json"), p), InputError);
}

}  // namespace
}  // namespace holo::testing
