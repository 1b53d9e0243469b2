// The editor's action layer without a window: edits go to the background
// worker, undo and redo, drags as one undo step, sessions (and a scan changed
// on disk), scripts with bad lines.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "editor/edit_journal.h"
#include "editor/editor.h"
#include "editor/script.h"
#include "editor/session.h"
#include "error.h"
#include "import/import.h"
#include "io/read_file.h"
#include "panel_model.h"
#include "polygon2d.h"
#include "report.h"
#include "stages/layout_stage.h"
#include "stages/scan_frame_json.h"
#include "stages/shell_stage.h"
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

// An editor with its state (autosaves, recent files) in the test's own
// directory, the synthetic room open and its run done.
struct OpenRoom {
  OpenRoom() {
    setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
    e.open_scan(room_file(tmp));
    e.worker().wait_idle();
  }
  TempDir tmp;
  panels::Editor e;
};

double walls_distance(panels::Editor& e) {
  double v = 0;
  e.worker().with([&](const Pipeline& p) { v = p.params().get("walls.distance"); });
  return v;
}

TEST(Editor, EditsRunInTheBackgroundAndUndoRedo) {
  OpenRoom room;
  panels::Editor& e = room.e;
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

// At the layout stage (the shell not run): the walls' labels and lengths and
// the floor's area come from the outline, so an edit there does not make
// them vanish until a later stage is shown.
TEST(Editor, TheLayoutStageAloneGivesTheWallsTheirLabelsAndLengths) {
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  o.furniture = false;
  TempDir tmp;
  Pipeline p;
  p.set_scan_path(tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh)));
  p.run_until(Pipeline::stage_index("layout"));
  ASSERT_EQ(p.find<ShellOut>(), nullptr);
  const auto m = panels::build_panel_model(p, {});
  const LayoutOut& lay = p.get<LayoutOut>();
  ASSERT_EQ(m.wall_spans.size(), lay.polygon.size());
  EXPECT_FALSE(m.has_shell);
  for (size_t i = 0; i < lay.polygon.size(); ++i) {
    EXPECT_EQ(m.wall_spans[i].id, lay.edges[i].label);
    EXPECT_NEAR(m.wall_spans[i].length, lay.edge_length(i), 1e-9);
  }
  EXPECT_NEAR(m.floor_area, std::abs(signed_area(lay.polygon)), 1e-9);
  EXPECT_GT(m.perimeter, 0);
}

// A newer state cancels only a stage it makes stale: outline edits streamed
// while the scan is read and cleaned let those stages finish (each edit
// restarted the clean, so a script's burst starved the whole run).
TEST(Editor, OutlineEditsWhileTheScanLoadsDoNotRestartItsStages) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  const int walls = Pipeline::stage_index("walls");
  LayoutEdit edit;
  edit.op = LayoutEdit::Op::kMoveWall;
  edit.at = {1, 2};
  bool done = false;
  const auto t0 = std::chrono::steady_clock::now();
  // The bound only stops a starved run; a run that is not starved is done
  // within a second or two.
  for (int i = 0; !done && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60); ++i) {
    edit.by = i % 2 ? 0.05 : -0.05;
    e.apply(a::AddLayoutEdit{edit});
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    done = e.worker().status()[size_t(walls)].state == panels::StageStatus::State::kDone;
  }
  EXPECT_TRUE(done) << "the stages before the layout never finished while edits came";
  // What cancels what, as the pipeline invalidates.
  panels::EditorState a, b = a;
  b.layout_edits.push_back(edit);
  EXPECT_EQ(panels::first_changed_stage(a, b), Pipeline::stage_index("layout"));
  b = a;
  b.params.set("walls.distance", 0.05);
  EXPECT_EQ(panels::first_changed_stage(a, b), walls);
  b = a;
  b.view = ViewPreset::kTop;
  b.hidden.insert("wall-1");
  EXPECT_EQ(panels::first_changed_stage(a, b), Pipeline::stage_count());
  b.scan_path = "other.obj";
  EXPECT_EQ(panels::first_changed_stage(a, b), 0);
}

// Choosing a stage, a view or a display mode changes how the model is seen,
// not the model: no undo step, no unsaved edit; undo keeps the view as it is.
TEST(Editor, ViewChangesAreNoUndoStepAndNoUnsavedEdit) {
  OpenRoom room;
  panels::Editor& e = room.e;
  e.apply(a::SelectStage{"walls"});
  e.apply(a::SetView{ViewPreset::kTop});
  e.apply(a::SetWireframe{true});
  EXPECT_FALSE(e.can_undo());
  EXPECT_FALSE(e.unsaved());
  e.apply(a::SetParam{"walls.distance", 0.04});
  e.apply(a::SelectStage{"shell"});
  EXPECT_TRUE(e.unsaved());
  ASSERT_TRUE(e.undo());
  EXPECT_FALSE(e.can_undo());
  EXPECT_FALSE(e.unsaved());
  EXPECT_EQ(e.state().stage, Pipeline::stage_index("shell"));  // still what is on screen
  EXPECT_EQ(e.state().view, ViewPreset::kTop);
  EXPECT_DOUBLE_EQ(e.state().params.get("walls.distance"), 0.03);
}

// The window's first picture of a scan: the UI asks for the pipeline while a
// long run holds it (try_with fails between stages almost always), and gets it
// at the next stage's end, long before the run is over.
TEST(Editor, TheUiGetsThePipelineAtTheNextStageEndWhenItAsks) {
  OpenRoom room;
  panels::Editor& e = room.e;
  // A rerun from the sample stage on of many seconds: dense samples, thin
  // inlier bands, walls RANSAC at its most iterations.
  e.apply(a::SetParam{"walls.iterations", 20000});
  e.apply(a::SetParam{"walls.distance", 0.005});
  e.apply(a::SetParam{"downsample.voxel", 0.01});
  e.apply(a::SetParam{"sample.density", 5000});
  const int walls = Pipeline::stage_index("walls");
  int valid = -1;
  const auto t0 = std::chrono::steady_clock::now();
  while (e.worker().busy() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
    int v = -1;
    const bool got = e.worker().try_with([&](const Pipeline& p) { v = p.valid_count(); });
    if (got && e.worker().busy() && v < walls) {  // mid-run: the stages before walls done
      valid = v;
      break;
    }
    if (!got) e.worker().want_turn();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GT(valid, Pipeline::stage_index("sample")) << "no turn before the walls stage";
  EXPECT_TRUE(e.worker().busy()) << "the run ended before the UI got its turn";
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
  OpenRoom room;
  panels::Editor& e = room.e;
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
  panels::EditorState reopened = f.state();
  reopened.objects = e.state().objects;  // where the objects were: not an edit
  EXPECT_TRUE(reopened == e.state());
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

// Sessions name objects as a fresh run will not: a decision goes with the
// object's centre and box, not its number.
TEST(Session, ADecisionFollowsTheObjectNotItsNumber) {
  OpenRoom room;
  panels::Editor& e = room.e;
  const TempDir& tmp = room.tmp;
  std::vector<std::string> ids;
  e.worker().with([&](const Pipeline& p) {
    for (const auto& o : p.get<ObjectsOut>().objects) ids.push_back(o.id);
  });
  ASSERT_GE(ids.size(), 2u);
  e.apply(a::SetDecision{ids[0], Decision::kKeep});
  e.apply(a::SetDecision{ids[1], Decision::kDiscard});
  e.worker().wait_idle();
  const std::string session = tmp.path("s.holorecon.json");
  e.save_session(session);
  // As if the session's run had numbered them the other way round.
  nlohmann::json j = nlohmann::json::parse(read_file_bytes(session));
  // Every object is listed (its id kept on reopening), the decided ones with
  // their decisions; as a session from elsewhere, only those two are kept.
  ASSERT_EQ(j["objects"].size(), ids.size());
  nlohmann::json decided = nlohmann::json::array();
  for (const auto& o : j["objects"])
    if (o.contains("decision")) decided.push_back(o);
  j["objects"] = decided;
  ASSERT_EQ(j["objects"].size(), 2u);
  ASSERT_TRUE(j["objects"][0].contains("centroid"));
  j["objects"][0]["id"] = ids[1];
  j["objects"][1]["id"] = ids[0];
  // And one whose object is gone: reported, not given to another object.
  j["objects"].push_back({{"id", "object-99"},
                          {"decision", "keep"},
                          {"centroid", {40, 0, 40}},
                          {"bbox_min", {39, -1, 39}},
                          {"bbox_max", {41, 1, 41}}});
  tmp.write("s.holorecon.json", j.dump());
  panels::Editor f;
  f.open_session(session);
  f.worker().wait_idle();
  f.worker().with([&](const Pipeline& p) {
    const ObjectsOut& now = p.get<ObjectsOut>();
    const RoomObject* kept = now.find(ids[1]);  // the first object, under its new number
    ASSERT_NE(kept, nullptr);
    EXPECT_EQ(decision_of(p, *kept), Decision::kKeep);
    EXPECT_EQ(now.find("object-99"), nullptr);
  });
  Vec3d first{0, 0, 0}, renamed{0, 0, 0};
  e.worker().with([&](const Pipeline& p) { first = p.get<ObjectsOut>().find(ids[0])->centroid; });
  f.worker().with([&](const Pipeline& p) { renamed = p.get<ObjectsOut>().find(ids[1])->centroid; });
  EXPECT_LT((first - renamed).norm(), 1e-6);
  EXPECT_EQ(f.unmatched_decisions(), std::vector<std::string>{"object-99 (keep)"});
}

// Every edit is autosaved per scan; another scan never overwrites it; the next
// open of the same scan offers it back; a save names the session and ends it.
TEST(Session, AutosavePerScanIsOfferedBackAfterACrash) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  const std::string a_scan = room_file(tmp);
  const std::string b_scan = tmp.write("other.obj", read_file_bytes(a_scan) + "# another\n");
  std::string a_autosave;
  {
    panels::Editor e;  // "crashes": never saved
    e.open_scan(a_scan);
    EXPECT_FALSE(e.unsaved());
    EXPECT_EQ(e.recovery_path(), "");
    e.apply(a::SetParam{"walls.distance", 0.045});
    EXPECT_TRUE(e.unsaved());
    a_autosave = e.autosave_path();
    e.open_scan(b_scan);  // another scan: its own autosave, none written yet
    EXPECT_NE(e.autosave_path(), a_autosave);
    EXPECT_TRUE(e.session_path().empty());
    EXPECT_FALSE(e.unsaved());
  }
  ASSERT_TRUE(std::filesystem::exists(a_autosave));
  panels::Editor f;
  f.open_scan(a_scan);
  EXPECT_EQ(f.recovery_path(), a_autosave);
  f.recover();
  EXPECT_DOUBLE_EQ(f.state().params.get("walls.distance"), 0.045);
  EXPECT_TRUE(f.unsaved());
  // A relative name is saved as an absolute path; the scan's autosave is done.
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(tmp.path(""));
  f.save_session("mine.holorecon.json");
  std::filesystem::current_path(cwd);
  EXPECT_EQ(f.session_path(), tmp.path("mine.holorecon.json"));
  EXPECT_FALSE(f.unsaved());
  EXPECT_FALSE(std::filesystem::exists(a_autosave));
  EXPECT_EQ(f.recovery_path(), "");
  // Later edits go beside the named session.
  f.apply(a::SetParam{"walls.distance", 0.05});
  EXPECT_EQ(f.autosave_path(), tmp.path("mine.holorecon.json.autosave"));
  EXPECT_TRUE(std::filesystem::exists(f.autosave_path()));
}

// A child process opens the scan, makes the edits and is killed with
// SIGKILL (no destructor, no flush): true once it died so.
bool edited_then_killed(const std::string& scan, void (*edits)(panels::Editor&)) {
  const pid_t child = fork();
  if (child < 0) return false;
  if (child == 0) {
    panels::Editor e;
    e.open_scan(scan);
    edits(e);
    kill(getpid(), SIGKILL);
  }
  int status = 0;
  return waitpid(child, &status, 0) == child && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// kill -9 right after an edit: the next open of the scan offers the edit back.
TEST(Session, AnEditSurvivesKillDashNine) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  const std::string scan = room_file(tmp);
  ASSERT_TRUE(edited_then_killed(scan, [](panels::Editor& e) {
    e.apply(a::SetParam{"walls.distance", 0.042});
    e.apply(a::SetExcluded{"wall-3", true});
  }));
  panels::Editor f;
  f.open_scan(scan);
  ASSERT_NE(f.recovery_path(), "");
  f.recover();
  EXPECT_DOUBLE_EQ(f.state().params.get("walls.distance"), 0.042);
  EXPECT_TRUE(f.state().excluded.count("wall-3"));
  EXPECT_TRUE(f.unsaved());
  ASSERT_TRUE(f.undo());  // recovering is one undoable step
  EXPECT_DOUBLE_EQ(f.state().params.get("walls.distance"), 0.03);
}

// A session from elsewhere cannot give the view values the editor's own
// controls never would (an infinite point size reached the renderer).
TEST(Session, ViewValuesOutOfRangeAreRefusedNamingThem) {
  TempDir tmp;
  const std::string scan = room_file(tmp);
  for (const auto& [part, bad] : {std::pair{"display", R"("point_size": 1e308)"},
                                  std::pair{"camera", R"("cutaway_height": -3)"}}) {
    const std::string f =
        tmp.write("s.holorecon.json",
                  std::string(R"({"scan": ")") + scan + R"(", ")" + part + R"(": {)" + bad + "}}");
    std::vector<std::string> warnings;
    try {
      panels::parse_session(f, warnings);
      ADD_FAILURE() << part << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(part) + "."), std::string::npos) << e.what();
    }
  }
}

LayoutEdit moved_wall(double by) {
  LayoutEdit e;
  e.op = LayoutEdit::Op::kMoveWall;
  e.at = {1, 2};
  e.by = by;
  return e;
}

// The outline edits of the autosave lie in its journal: after kill -9 the
// next start has them as they were, through undo and a new edit (the undone
// lines are replaced, not counted).
TEST(Session, OutlineEditsSurviveKillDashNineThroughUndoAndNewEdits) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  const std::string scan = room_file(tmp);
  ASSERT_TRUE(edited_then_killed(scan, [](panels::Editor& e) {
    for (int i = 1; i <= 5; ++i) e.apply(a::AddLayoutEdit{moved_wall(0.01 * i)});
    e.undo();
    e.undo();
    e.apply(a::AddLayoutEdit{moved_wall(-0.2)});
  }));
  panels::Editor f;
  f.open_scan(scan);
  ASSERT_NE(f.recovery_path(), "");
  f.recover();
  const std::vector<LayoutEdit> want = {moved_wall(0.01), moved_wall(0.02), moved_wall(0.03),
                                        moved_wall(-0.2)};
  EXPECT_EQ(f.state().layout_edits.to_vector(), want);
  // A journal cut short (a disk that filled) is not offered as edits.
  const std::string journal = f.autosave_path() + ".edits";
  const std::string lines = read_file_bytes(journal);
  std::filesystem::resize_file(journal, lines.find('\n') + 1);
  panels::Editor g;
  g.open_scan(scan);
  EXPECT_EQ(g.recovery_path(), "");
}

// An edit writes one journal line and a small autosave, whatever came before:
// the autosave is as large after 3000 edits as after 1000, the journal grows
// by the edits' lines (each edit once rewrote every edit before it).
TEST(Session, AnOutlineEditWritesALineNotTheHistory) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(room_file(tmp));
  e.worker().wait_idle();  // the walls and objects found, whose ids the autosave lists
  std::vector<uintmax_t> autosave, journal;
  for (int i = 1; i <= 3000; ++i) {
    e.apply(a::AddLayoutEdit{moved_wall(i % 2 ? 0.05 : -0.05)});
    if (i % 1000 == 0) {
      autosave.push_back(std::filesystem::file_size(e.autosave_path()));
      journal.push_back(std::filesystem::file_size(e.autosave_path() + ".edits"));
    }
  }
  EXPECT_NEAR(double(autosave[2]), double(autosave[0]), 2.0);  // the count's digits
  EXPECT_LT(autosave[2], 8000u);
  const uintmax_t line = panels::journal_line(moved_wall(0.05)).size();
  EXPECT_NEAR(double(journal[2] - journal[1]), 1000.0 * double(line), 1000.0);
  EXPECT_NEAR(double(journal[1] - journal[0]), 1000.0 * double(line), 1000.0);
  // What was autosaved reads back as the 3000 edits.
  std::vector<std::string> warnings;
  EXPECT_EQ(panels::parse_autosave(e.autosave_path(), warnings).layout_edits.size(), 3000u);
}

// Outline edits through scripts: undoable, in the session, applied by the
// pipeline after reopening (the shell grows as the wall moved out).
TEST(Session, LayoutEditsAreUndoableSavedAndAppliedOnReopen) {
  TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  o.furniture = false;
  const std::string scan = tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  panels::Editor e;
  e.open_scan(scan);
  e.worker().wait_idle();
  double before = 0;
  Vec3d a{0, 0, 0}, b{0, 0, 0};
  e.worker().with([&](const Pipeline& p) {
    before = p.get<ShellOut>().floor_area;
    const LayoutOut& lay = p.get<LayoutOut>();
    a = floor_point_in_scan(p, lay.polygon[0]);
    b = floor_point_in_scan(p, lay.polygon[1]);
  });
  const Vec3d m = (a + b) / 2;
  const panels::ScriptHost host;
  const std::string line =
      "move-wall " + std::to_string(m.x()) + " " + std::to_string(m.z()) + " 0.5\n";
  for (const auto& l : panels::parse_script(line, "s.txt"))
    panels::run_script_line(e, l, host, "s.txt");
  ASSERT_EQ(e.state().layout_edits.size(), 1u);
  e.worker().wait_idle();
  double moved = 0;
  e.worker().with([&](const Pipeline& p) { moved = p.get<ShellOut>().floor_area; });
  EXPECT_NEAR(moved, before + 0.5 * (b - a).norm(), 0.1);
  const std::string session = tmp.path("room.holorecon.json");
  e.save_session(session);
  ASSERT_TRUE(e.undo());
  EXPECT_TRUE(e.state().layout_edits.empty());
  panels::Editor f;
  f.open_session(session);
  ASSERT_EQ(f.state().layout_edits.size(), 1u);
  EXPECT_NEAR(f.state().layout_edits.to_vector()[0].by, 0.5, 1e-12);
  f.worker().wait_idle();
  f.worker().with(
      [&](const Pipeline& p) { EXPECT_NEAR(p.get<ShellOut>().floor_area, moved, 1e-6); });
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
  OpenRoom room;
  panels::Editor& e = room.e;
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

namespace holo::testing {
namespace {

// The undo stack's states share their outline edits: a state copied after
// each of n edits holds n nodes in all, not n^2 edits; a list of a million
// edits goes without a recursion per edit.
TEST(EditList, CopiesShareTheirEditsAndLongListsUnlinkWithoutRecursion) {
  panels::EditList a;
  std::vector<panels::EditList> history;
  for (int i = 0; i < 1000; ++i) {
    history.push_back(a);
    LayoutEdit e;
    e.at = Eigen::Vector2d(i, 0);
    a.push_back(e);
  }
  ASSERT_EQ(a.size(), 1000u);
  EXPECT_EQ(history[10].size(), 10u);
  EXPECT_EQ(a.to_vector()[999].at.x(), 999);
  EXPECT_EQ(history[500].to_vector().back().at.x(), 499);
  panels::EditList b = a;
  EXPECT_TRUE(b == a);
  LayoutEdit other;
  other.at = Eigen::Vector2d(-1, 0);
  b.push_back(other);
  EXPECT_FALSE(b == a);
  const panels::EditList rebuilt(a.to_vector());  // equal by value, no node shared
  EXPECT_TRUE(rebuilt == a);
  panels::EditList big;
  for (int i = 0; i < 1000000; ++i) big.push_back(other);
  big = panels::EditList();  // unlinks a million nodes one by one
  EXPECT_TRUE(big.empty());
}

}  // namespace
}  // namespace holo::testing
