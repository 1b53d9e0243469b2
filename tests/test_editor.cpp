// The editor's action layer without a window: edits go to the background
// worker, undo and redo, drags as one undo step, sessions (and a scan changed
// on disk), scripts with bad lines.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "editor/editor.h"
#include "editor/script.h"
#include "editor/session.h"
#include "error.h"
#include "import/import.h"
#include "panel_model.h"
#include "report.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

namespace a = panels::action;

std::string room_file(const TempDir& tmp, const char* layout = "pillars") {
  SynthOptions o;
  o.layout = layout;
  o.seed = 1;
  return tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
}

double walls_distance(panels::Editor& e) {
  double v = 0;
  e.worker().with([&](const Pipeline& p) { v = p.params().get("walls.distance"); });
  return v;
}

TEST(Editor, EditsRunInTheBackgroundAndUndoRedo) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  e.worker().wait_idle();
  e.worker().with([&](const Pipeline& p) { EXPECT_TRUE(p.done(Pipeline::stage_index("final"))); });
  e.apply(a::SetParam{"walls.distance", 0.04});
  e.apply(a::SetHidden{"wall-1", true});
  e.worker().wait_idle();
  EXPECT_DOUBLE_EQ(walls_distance(e), 0.04);
  EXPECT_TRUE(e.state().hidden.count("wall-1"));
  ASSERT_TRUE(e.undo());
  EXPECT_FALSE(e.state().hidden.count("wall-1"));
  ASSERT_TRUE(e.undo());
  e.worker().wait_idle();
  EXPECT_DOUBLE_EQ(walls_distance(e), 0.03);
  ASSERT_TRUE(e.redo());
  e.worker().wait_idle();
  EXPECT_DOUBLE_EQ(walls_distance(e), 0.04);
  EXPECT_THROW(e.apply(a::SetParam{"walls.distance", 99.0}), Error);
  EXPECT_THROW(e.apply(a::SelectStage{"shell-of-the-future"}), Error);
  // The autosave has every edit.
  const auto j = nlohmann::json::parse(read_file_bytes(e.autosave_path()));
  EXPECT_DOUBLE_EQ(j["params"]["walls.distance"].get<double>(), 0.04);
}

TEST(Editor, ASliderDragIsOneUndoStepAndTheLastValueWins) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  for (double v : {0.031, 0.033, 0.036, 0.039}) {
    e.apply(a::SetParam{"walls.distance", v, true});  // dragging: each cancels the run in flight
  }
  e.apply(a::SetParam{"walls.distance", 0.04});  // released
  e.worker().wait_idle();
  EXPECT_DOUBLE_EQ(walls_distance(e), 0.04);
  e.worker().with([&](const Pipeline& p) { EXPECT_TRUE(p.done(Pipeline::stage_count() - 1)); });
  ASSERT_TRUE(e.undo());
  EXPECT_NEAR(e.state().params.get("walls.distance"), 0.03, 1e-12);
}

TEST(Editor, DecisionsAndBulkActionsReachTheFinalModel) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  e.worker().wait_idle();
  size_t pillars = 0, before = 0;
  e.worker().with([&](const Pipeline& p) {
    before = p.get<FinalOut>().model.triangle_count();
    for (const auto& o : p.get<ObjectsOut>().objects) pillars += o.kind == ObjectKind::kPillar;
  });
  ASSERT_GT(pillars, 0u);
  e.apply(a::DecideKind{ObjectKind::kPillar, Decision::kDiscard, {}});
  e.worker().wait_idle();
  e.worker().with([&](const Pipeline& p) {
    EXPECT_EQ(p.get<FinalOut>().model.triangle_count(), p.get<ShellOut>().mesh.triangle_count());
    EXPECT_LT(p.get<FinalOut>().model.triangle_count(), before);
    const auto m = panels::build_panel_model(p, e.worker().status());
    for (const auto& o : m.objects) EXPECT_EQ(o.decision, Decision::kDiscard) << o.id;
    EXPECT_TRUE(m.has_shell);
    EXPECT_GT(m.total_area, m.horizontal_area);
  });
}

// One action makes another horizontal candidate the floor (or the ceiling),
// undoably, and the choice is kept by sessions.
TEST(Editor, AnotherCandidateBecomesTheFloorInOneUndoableStep) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  e.apply(a::SelectStage{"floor"});
  e.worker().wait_idle();
  double floor = 0, ceiling = 0;
  e.worker().with([&](const Pipeline& p) {
    floor = p.get<FloorOut>().floor->level();
    ceiling = p.get<FloorOut>().ceiling->level();
  });
  e.apply(a::SetParam{"floor.floor_at", ceiling});
  e.worker().wait_idle();
  e.worker().with([&](const Pipeline& p) {
    EXPECT_NEAR(p.get<FloorOut>().floor->level(), ceiling, 1e-9);
    EXPECT_FALSE(p.get<FloorOut>().ceiling.has_value());
  });
  const std::string session = tmp.path("chosen.holorecon.json");
  e.save_session(session);
  panels::Editor f;
  f.open_session(session);
  EXPECT_NEAR(f.state().params.get("floor.floor_at"), ceiling, 1e-9);
  ASSERT_TRUE(e.undo());
  e.worker().wait_idle();
  EXPECT_TRUE(std::isnan(e.state().params.get("floor.floor_at")));  // auto again
  e.worker().with(
      [&](const Pipeline& p) { EXPECT_NEAR(p.get<FloorOut>().floor->level(), floor, 1e-9); });
}

TEST(Session, RoundTripAndAChangedScanWarns) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  const std::string scan = room_file(tmp);
  panels::Editor e;
  e.open_scan(scan);
  e.apply(a::SetParam{"walls.distance", 0.035});
  e.apply(a::SetExcluded{"wall-2", true});
  e.apply(a::SetDecision{"object-1", Decision::kKeep});
  e.apply(a::SetView{ViewPreset::kTop});
  e.apply(a::SetShading{false});
  e.apply(a::SetColour{ColourMode::kHeight});
  e.apply(a::SetPointSize{4});
  EXPECT_FALSE(e.state().flat);
  EXPECT_THROW(parse_colour("plaid"), Error);
  EXPECT_THROW(e.apply(a::SetPointSize{99}), Error);
  const std::string session = tmp.path("room.holorecon.json");
  e.save_session(session);
  panels::Editor f;
  EXPECT_TRUE(f.open_session(session).empty());
  EXPECT_TRUE(f.state() == e.state());
  // The session is a params file and a decisions file for `holorecon run`.
  Pipeline p;
  load_params_file(session, p);
  EXPECT_DOUBLE_EQ(p.params().get("walls.distance"), 0.035);
  EXPECT_TRUE(p.excluded().count("wall-2"));
  // The scan changes on disk: the decisions are not applied, with a warning.
  tmp.write("room.obj", read_file_bytes(scan) + "\n# edited\n");
  panels::Editor g;
  const auto warnings = g.open_session(session);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("changed on disk"), std::string::npos);
  EXPECT_TRUE(g.state().decisions.empty());
  EXPECT_DOUBLE_EQ(g.state().params.get("walls.distance"), 0.035);
  EXPECT_THROW(g.open_session(tmp.write("bad.json", "{\"params\": {\"walls.distance\": 7}}")),
               InputError);
}

TEST(Script, BadLinesNameTheFileAndLine) {
  try {
    panels::parse_script("stage walls\n\nfly away\n", "demo.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("demo.txt"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos);
  }
  EXPECT_THROW(panels::parse_script("set walls.distance\n", "s"), InputError);
  const auto lines = panels::parse_script("# a comment\nstage walls  # trailing\nquit\n", "s");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].line, 2);
}

TEST(Script, TheSyntaxTableAndTheRunnersAgree) {
  std::vector<std::string> syntax;
  for (const auto& [name, args] : panels::script_commands()) syntax.push_back(name);
  EXPECT_EQ(panels::script_runners(), syntax);  // both sorted: std::map keys
}

// A typo in an id would otherwise do nothing, silently.
TEST(Script, UnknownIdsAreErrorsNamingTheId) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  e.worker().wait_idle();
  const panels::ScriptHost host;
  auto run = [&](const std::string& text) {
    for (const auto& l : panels::parse_script(text, "s.txt"))
      panels::run_script_line(e, l, host, "s.txt");
  };
  for (const char* bad : {"keep object-99\n", "hide nosuch\n", "exclude wall-77\n"}) {
    try {
      run(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& err) {
      const std::string msg = err.what();
      EXPECT_NE(msg.find("s.txt:line 1"), std::string::npos) << msg;
      EXPECT_NE(msg.find("unknown id"), std::string::npos) << msg;
    }
  }
  EXPECT_NO_THROW(run("hide wall-1\nexclude wall-2\nkeep object-1\n"));
  EXPECT_TRUE(e.state().hidden.count("wall-1"));
}

}  // namespace
}  // namespace holo::testing
