// The viewport camera and the generated parameter panel (no GL needed).
#include <gtest/gtest.h>

#include <imgui.h>
#include "app/app_files.h"
#include "app/editor_app.h"
#include "app/input_queue.h"
#include "render/offscreen_context.h"
#include "stages/align_stage.h"
#include "stages/floor_stage.h"
#include "stages/layout_stage.h"
#include "stages/shell_stage.h"
#include "synth/synth_room.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "camera.h"
#include "io/read_file.h"
#include "param_panel.h"
#include "pipeline.h"
#include "testing/panel_layout.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

Eigen::Vector3f to_ndc(const view::Camera& c, float aspect, const Vec3& p) {
  const Eigen::Vector4f h =
      c.projection(aspect) * c.view() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  return h.head<3>() / h.w();
}

TEST(Camera, FitFramesEveryCornerOfTheScene) {
  Box3 b;
  b.extend({-3, -1.6f, -2});
  b.extend({4, 1.1f, 3});
  for (auto preset : {view::Camera::Preset::kIso, view::Camera::Preset::kTop,
                      view::Camera::Preset::kFront, view::Camera::Preset::kSide})
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
      view::Camera c;
      c.set_preset(preset);
      c.fit(b, aspect);
      for (int i = 0; i < 8; ++i) {
        const Vec3 p(i & 1 ? b.max.x() : b.min.x(), i & 2 ? b.max.y() : b.min.y(),
                     i & 4 ? b.max.z() : b.min.z());
        const Eigen::Vector3f n = to_ndc(c, aspect, p);
        EXPECT_LE(n.cwiseAbs().maxCoeff(), 1.0f) << "corner " << i << " aspect " << aspect;
      }
    }
}

// F fits into the columns the panels leave: every corner of the scene
// projects between them; a map (orthographic) fills them, not the sphere.
TEST(Camera, FitBetweenKeepsTheSceneBetweenThePanels) {
  Box3 b;
  b.extend({-3, -1.6f, -4});
  b.extend({3, 1.1f, 4});
  const float w = 1024, h = 700, x0 = 240, x1 = 700, y0 = 40, y1 = 600;
  const float free[4] = {x0, y0, x1, y1};
  for (const bool ortho : {false, true}) {
    view::Camera c;
    c.set_preset(ortho ? view::Camera::Preset::kTop : view::Camera::Preset::kIso);
    c.set_orthographic(ortho);
    c.fit_between(b, w, h, free);
    float lo = w, hi = 0, top = h, bottom = 0;
    for (int i = 0; i < 8; ++i) {
      const Vec3 p(i & 1 ? b.max.x() : b.min.x(), i & 2 ? b.max.y() : b.min.y(),
                   i & 4 ? b.max.z() : b.min.z());
      const Eigen::Vector3f n = to_ndc(c, w / h, p);
      lo = std::min(lo, (n.x() + 1) * w / 2), hi = std::max(hi, (n.x() + 1) * w / 2);
      top = std::min(top, (1 - n.y()) * h / 2), bottom = std::max(bottom, (1 - n.y()) * h / 2);
    }
    EXPECT_GE(lo, x0) << ortho;
    EXPECT_LE(hi, x1) << ortho;
    EXPECT_GE(top, y0) << ortho;
    EXPECT_LE(bottom, y1) << ortho;
    // Perspective draws the near side larger: its middle is the box's, not the picture's.
    EXPECT_NEAR((lo + hi) / 2, (x0 + x1) / 2, ortho ? 2 : 0.05 * (x1 - x0)) << ortho;
    if (ortho) {
      EXPECT_GT(std::max((hi - lo) / (x1 - x0), (bottom - top) / (y1 - y0)), 0.9f);
    }
  }
}

TEST(Camera, TopLooksDownAndOrbitStopsAtThePole) {
  view::Camera c;
  c.set_preset(view::Camera::Preset::kTop);
  const Vec3 dir = (c.target() - c.eye()).normalized();
  EXPECT_LT(dir.y(), -0.999f);
  c.orbit(0, 10);
  EXPECT_LT(c.pitch(), 1.5708f);
  const float d = c.distance();
  c.zoom(0.5f);
  EXPECT_FLOAT_EQ(c.distance(), d * 0.5f);
  const Vec3 t = c.target();
  c.pan(0.1f, 0);
  EXPECT_GT((c.target() - t).norm(), 0.0f);
  EXPECT_NEAR((c.target() - t).y(), 0.0f, 1e-4f);  // seen from the top, pan stays horizontal
}

// Map-like: a drag moves what is under the mouse with it (the horizontal
// pan was inverted), a wheel turn keeps what is under the cursor there;
// in perspective (at the target's depth) and in the plan's orthographic view.
TEST(Camera, PanFollowsTheMouseAndZoomKeepsThePointUnderTheCursor) {
  const float aspect = 1280.0f / 800.0f;
  for (const bool ortho : {false, true})
    for (auto preset : {view::Camera::Preset::kIso, view::Camera::Preset::kTop}) {
      view::Camera c;
      c.set_preset(preset);
      c.set_orthographic(ortho);
      Box3 b;
      b.extend({-3, -1.5f, -2});
      b.extend({4, 1.2f, 3});
      c.fit(b, aspect);
      const Vec3 p = c.target();  // at the target's depth
      const Eigen::Vector3f before = to_ndc(c, aspect, p);
      // The mouse 80 px right and 40 px down on an 800 px high view.
      c.pan(80.0f / 800, 40.0f / 800);
      const Eigen::Vector3f after = to_ndc(c, aspect, p);
      EXPECT_NEAR((after.x() - before.x()) * 1280 / 2, 80, 0.5) << ortho;
      EXPECT_NEAR(-(after.y() - before.y()) * 800 / 2, 40, 0.5) << ortho;
      // The point under the cursor at NDC (0.5, -0.3), at the target's depth.
      const Eigen::Matrix4f v = c.view();
      const Vec3 right = v.block<1, 3>(0, 0).transpose(), up = v.block<1, 3>(1, 0).transpose();
      const Vec3 under =
          c.target() + (0.5f * aspect * right - 0.3f * up) * c.distance() * std::tan(0.4f);
      const Eigen::Vector3f u0 = to_ndc(c, aspect, under);
      ASSERT_NEAR(u0.x(), 0.5f, 1e-3f);
      ASSERT_NEAR(u0.y(), -0.3f, 1e-3f);
      for (const float f : {0.9f, 1.1f, 0.5f}) {
        c.zoom_at(f, u0.x(), u0.y(), aspect);
        const Eigen::Vector3f u1 = to_ndc(c, aspect, under);
        EXPECT_NEAR(u1.x(), 0.5f, 1e-3f) << ortho << " " << f;
        EXPECT_NEAR(u1.y(), -0.3f, 1e-3f) << ortho << " " << f;
      }
    }
}

TEST(ParamPanel, DrawsOneWidgetPerParameterAndReturnsNoEditWithoutInput) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(800, 600);
  unsigned char* px;
  int w, h;
  io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  Pipeline p;
  size_t walls_params = 0;
  for (const auto& d : p.params().decls()) walls_params += d.stage() == "walls";
  ASSERT_GT(walls_params, 10u);
  for (int frame = 0; frame < 2; ++frame) {
    ImGui::NewFrame();
    ImGui::SetNextWindowSize(ImVec2(400, 2000));
    ImGui::Begin("Parameters");
    const float top = ImGui::GetCursorPosY();
    const auto edit = panels::param_panel(p.params(), "walls");
    EXPECT_FALSE(edit.has_value());
    // One row per parameter: the cursor moved down by exactly that many rows.
    const float rows = (ImGui::GetCursorPosY() - top) / ImGui::GetFrameHeightWithSpacing();
    EXPECT_NEAR(rows, float(walls_params), 0.01f);
    ImGui::End();
    ImGui::Render();
  }
  ImGui::DestroyContext();
}

}  // namespace

// Keys reach ImGui a frame's worth at a time, in order (viewer/app/input_queue.h).
TEST(InputQueue, AFramesEventsStopAtASecondEventOfAnEditingKeyOrACharacterAfterIt) {
  using E = view::InputEvent;
  auto key = [](int k, E::Action a, bool printable = false, bool modifier = false) {
    E e;
    e.key = k, e.action = a, e.printable = printable, e.modifier = modifier;
    return e;
  };
  auto chr = [](unsigned c) {
    E e;
    e.kind = E::Kind::kChar, e.codepoint = c;
    return e;
  };
  constexpr int kBack = 259, kShift = 340, kX = 88;
  view::InputQueue q;
  // "x", BackSpace twice, Shift+"X": as typed within one frame.
  for (const E& e : {key(kX, E::Action::kPress, true), chr('x'), key(kX, E::Action::kRelease, true),
                     key(kBack, E::Action::kPress), key(kBack, E::Action::kRelease),
                     key(kBack, E::Action::kPress), key(kBack, E::Action::kRelease),
                     key(kShift, E::Action::kPress, false, true), chr('X'),
                     key(kShift, E::Action::kRelease, false, true)})
    q.push(e);
  std::vector<size_t> per_frame;
  for (int frame = 0; frame < 10 && !q.empty(); ++frame) {
    size_t n = 0;
    q.drain([&](const E&) { ++n; });
    per_frame.push_back(n);
  }
  // Frame 1: x typed, BackSpace down. 2: up. 3: down again. 4: up (Shift
  // waits: a modifier after an editing key). 5: Shift, X (a modifier holds no
  // character back). 6: Shift up.
  EXPECT_EQ(per_frame, (std::vector<size_t>{4, 1, 1, 1, 2, 1}));
  // Ctrl+A as xdotool sends it (Ctrl up before A): A is read with Ctrl down.
  constexpr int kCtrl = 341, kA = 65;
  for (const E& e : {key(kCtrl, E::Action::kPress, false, true), key(kA, E::Action::kPress),
                     key(kCtrl, E::Action::kRelease, false, true),
                     key(kA, E::Action::kRelease, true)})  // no Ctrl now: printable as sent
    q.push(e);
  std::vector<int> first;
  q.drain([&](const E& e) { first.push_back(e.key); });
  EXPECT_EQ(first, (std::vector<int>{kCtrl, kA}));
  q.drain([](const E&) {});
  EXPECT_TRUE(q.empty());
  // Keys typed after a click wait for the frame after the click's.
  E click;
  click.kind = E::Kind::kClick;
  q.push(click);
  q.push(key(kBack, E::Action::kPress));
  size_t n = 0;
  q.drain([&](const E&) { ++n; });
  EXPECT_EQ(n, 0u);
  q.drain([&](const E&) { ++n; });
  EXPECT_EQ(n, 1u);
  // A held key's repeats while the frames lag: one waits at a time.
  q.push(key(kBack, E::Action::kPress));
  for (int i = 0; i < 10; ++i) q.push(key(kBack, E::Action::kRepeat));
  q.push(key(kBack, E::Action::kRelease));
  EXPECT_EQ(q.size(), 3u);
}

// An editor drawing offscreen on a synthetic room, with a state directory of
// its own (no other test's autosave is offered back). The GL context is
// context_w x context_h (the window's size unless given: a test may resize up to it).
struct EditorOnRoom {
  EditorOnRoom(const std::string& layout, bool furniture, int w, int h, int context_w = 0,
               int context_h = 0)
      : state(set_state_dir(tmp)),
        ctx(view::create_offscreen_context(context_w ? context_w : w, context_h ? context_h : h)),
        app(w, h) {
    SynthOptions o;
    o.layout = layout;
    o.furniture = furniture;
    app.open(tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh)));
  }
  static bool set_state_dir(const TempDir& t) {
    return setenv("XDG_STATE_HOME", t.path("state").c_str(), 1) == 0;
  }
  TempDir tmp;
  bool state;
  std::unique_ptr<view::OffscreenContext> ctx;
  view::EditorApp app;
};

// The first frames after an open still see the last scan's stages (the
// worker has not yet taken the new one): they neither put the new scan into
// Recent nor keep its failed import from being said.
TEST(EditorFiles, AnOpensImportIsJudgedOnItsOwnStagesNotTheLastScans) {
  TempDir tmp;
  ASSERT_EQ(setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1), 0);
  panels::Editor editor;
  panels::PanelState flags;
  view::AppFiles files(editor, flags, [] {});
  const std::string room = tmp.write("room.obj", mesh_to_obj(synth_room({}).mesh));
  const std::string empty = tmp.write("empty.obj", "");
  files.open(room);
  editor.worker().wait_idle();
  std::string scan;
  const std::vector<panels::StageStatus> room_stages = editor.worker().status(scan);
  ASSERT_EQ(scan, room);
  files.note_import(room_stages, scan);
  ASSERT_EQ(flags.recent.size(), 1u);

  files.open(empty);
  files.note_import(room_stages, room);  // a frame before the worker took it
  EXPECT_EQ(flags.recent.size(), 1u) << "the empty scan went into Recent";
  editor.worker().wait_idle();
  const std::vector<panels::StageStatus> stages = editor.worker().status(scan);
  ASSERT_EQ(scan, empty);
  files.note_import(stages, scan);
  EXPECT_EQ(flags.message, "could not open " + empty + ": " + empty + ": empty file");
  EXPECT_EQ(flags.recent.size(), 1u);
}

// A scan opened (from Recent, Open or the command line) whose session lies
// beside it, or was saved elsewhere for its bytes, is offered that session
// first: Enter opens it; declined, Ctrl+S asks before replacing it. A session
// of another scan under that name is not offered.
TEST(EditorFiles, AScanWithASessionIsOfferedItAndSavingTheScanAloneAsks) {
  TempDir tmp;
  ASSERT_EQ(setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1), 0);
  const std::string room = tmp.write("room.obj", mesh_to_obj(synth_room({}).mesh));
  const std::string beside = tmp.path("room.holorecon.json");
  {
    panels::Editor e;
    e.open_scan(room);
    e.apply(panels::action::SetParam{"walls.distance", 0.042});
    e.save_session(beside);
  }
  panels::Editor editor;
  panels::PanelState flags;
  view::AppFiles files(editor, flags, [] {});
  files.open(room);
  EXPECT_EQ(flags.offered_session, beside);
  EXPECT_NE(flags.message.find("a session of this scan is saved"), std::string::npos)
      << flags.message;
  panels::UiRequests yes;
  yes.offered = panels::UiRequests::kYes;
  files.answer_dialogs(yes);
  EXPECT_EQ(editor.session_path(), beside);
  EXPECT_DOUBLE_EQ(editor.state().params.get("walls.distance"), 0.042);
  // Declined: the scan alone, and Ctrl+S asks before replacing the session.
  files.open(room);
  panels::UiRequests no;
  no.offered = panels::UiRequests::kNo;
  files.answer_dialogs(no);
  EXPECT_EQ(editor.session_path(), "");
  EXPECT_TRUE(flags.offered_session.empty());
  editor.apply(panels::action::SetParam{"walls.distance", 0.05});
  files.request_save();
  EXPECT_EQ(flags.replace_what, "save");
  EXPECT_EQ(flags.replace_path, beside);
  flags.replace_what.clear();
  // Saved elsewhere (Save As) and gone from beside the scan: found by its bytes.
  std::filesystem::create_directories(tmp.path("work"));
  const std::string elsewhere = tmp.path("work/mine.holorecon.json");
  editor.save_session(elsewhere);
  std::filesystem::remove(beside);
  files.open(room);
  EXPECT_EQ(flags.offered_session, elsewhere);
  // Another scan's session under this one's name is not offered.
  const std::string other = tmp.write("other.obj", read_file_bytes(room) + "# other\n");
  std::filesystem::copy_file(elsewhere, tmp.path("other.holorecon.json"));
  files.open(other);
  EXPECT_TRUE(flags.offered_session.empty());
  EXPECT_EQ(editor.state().scan_path, other);
  editor.worker().wait_idle();
}

// The panels fit the window from 1024x700 to 2560x1440: none overlaps another
// or leaves the window, with a real scan's worth of rows (walls, objects,
// warnings) and the legend showing.
TEST(EditorLayout, PanelsNeitherOverlapNorLeaveTheWindow) {
  EditorOnRoom room("office", true, 1024, 700, 2560, 1440);
  view::EditorApp& app = room.app;
  app.editor().apply(panels::action::SelectStage{"walls"});
  app.editor().apply(panels::action::SetColour{ColourMode::kHeight});  // the legend shows
  app.editor().worker().wait_idle();
  for (const auto& [w, h] : {std::pair{1024, 700}, std::pair{1280, 800}, std::pair{2560, 1440}}) {
    app.resize(w, h);
    for (int i = 0; i < 4; ++i) app.frame(1.0 / 60);
    const auto rects = app.panel_rects();
    EXPECT_EQ(rects.size(), 6u) << w << "x" << h;  // five panels and the legend
    std::vector<PanelBox> boxes;
    for (const auto& r : rects) boxes.push_back({r.title, r.x, r.y, r.w, r.h});
    EXPECT_EQ(panel_layout_problems(boxes, w, h), std::vector<std::string>{});
  }
}

// Shift+click measures: the points lie on what is drawn there (the floor, from
// above, with the ceiling cut away); a third click starts another, the first
// kept (until M clears them).
TEST(EditorMeasure, ShiftClicksPickPointsOnTheSurfaceDrawnThere) {
  EditorOnRoom room("rect", false, 800, 600);
  view::EditorApp& app = room.app;
  app.editor().apply(panels::action::SelectStage{"walls"});
  app.editor().apply(panels::action::SetView{ViewPreset::kTop});
  app.editor().apply(panels::action::SetCutaway{true, 1.0f});
  app.editor().worker().wait_idle();
  for (int i = 0; i < 3; ++i) app.frame(1.0 / 60);
  app.click(380, 280, true);
  app.click(440, 330, true);
  ASSERT_EQ(app.measurements().size(), 1u);
  EXPECT_FALSE(app.measuring_from());
  Plane floor;
  app.editor().worker().with([&](const Pipeline& p) {
    floor = p.get<AlignOut>().to_scan(p.get<FloorOut>().floor->plane);
  });
  const auto& m = app.measurements()[0];
  for (const Vec3& q : {m.a, m.b})
    EXPECT_LT(std::abs(floor.signed_distance(q.cast<double>())), 0.04) << q.transpose();
  EXPECT_GT((m.b - m.a).norm(), 0.1);
  app.click(400, 300, true);
  EXPECT_EQ(app.measurements().size(), 1u);
  EXPECT_TRUE(app.measuring_from());
  app.click(420, 300, true);
  EXPECT_EQ(app.measurements().size(), 2u);
  app.key({view::Key::kM, false, false});
  EXPECT_TRUE(app.measurements().empty());
}

// Pointing at an object in the view highlights it there and marks its row
// in the Objects list; moving off the view takes both away.
TEST(EditorPointing, AnItemUnderTheMouseIsHighlightedInTheViewAndItsRow) {
  EditorOnRoom room("pillars", true, 1024, 700);
  view::EditorApp& app = room.app;
  app.editor().apply(panels::action::SetView{ViewPreset::kTop});
  app.editor().worker().wait_idle();
  for (int i = 0; i < 3; ++i) app.frame(1.0 / 60);
  auto frame_at = [&](float x, float y) {
    ImGui::GetIO().MousePos = ImVec2(x, y);
    app.frame(1.0 / 60);
  };
  // The viewport between the panel columns, swept until an object is under the mouse.
  std::string id;
  float at_x = 0, at_y = 0;
  for (float y = 60; y < 640 && id.rfind("object-", 0) != 0; y += 12)
    for (float x = 330; x < 670 && id.rfind("object-", 0) != 0; x += 12) {
      frame_at(x, y);
      id = app.pointed();
      at_x = x, at_y = y;
    }
  ASSERT_EQ(id.rfind("object-", 0), 0u) << "no object under the mouse anywhere";
  frame_at(at_x, at_y);
  const view::Image pointed = app.read_window();
  frame_at(-1, -1);  // off the window
  frame_at(-1, -1);
  EXPECT_EQ(app.pointed(), "");
  const view::Image away = app.read_window();
  auto changed_in = [&](float x0, float y0, float x1, float y1) {
    size_t n = 0;
    for (int y = int(y0); y < int(y1); ++y)
      for (int x = int(x0); x < int(x1); ++x) {
        const size_t k = (size_t(y) * size_t(pointed.width) + size_t(x)) * 4;
        n += pointed.rgba[k] != away.rgba[k] || pointed.rgba[k + 1] != away.rgba[k + 1];
      }
    return n;
  };
  for (const auto& r : app.panel_rects()) {
    if (r.title != "Objects") continue;
    EXPECT_GT(changed_in(r.x, r.y, r.x + r.w, r.y + r.h), 200u) << "the row was not marked";
  }
  EXPECT_GT(changed_in(at_x - 20, at_y - 20, at_x + 20, at_y + 20), 50u)
      << id << " was not highlighted in the view";
}

// The dimensions overlay (D): each wall's length written over the view where
// the wall is, the room's figures at the top; off again, the picture as it was.
TEST(EditorDimensions, EachWallsLengthIsWrittenOverTheView) {
  EditorOnRoom room("rect", false, 1280, 800);
  view::EditorApp& app = room.app;
  app.editor().apply(panels::action::SetView{ViewPreset::kTop});
  app.editor().worker().wait_idle();
  auto settle = [&] {
    for (int i = 0; i < 3; ++i) app.frame(1.0 / 60);
  };
  settle();
  const view::Image off = app.read_window();
  app.key({view::Key::kD, false, false});
  EXPECT_TRUE(app.editor().state().dimensions);
  settle();
  const view::Image on = app.read_window();
  // The labels: white boxes in the viewport, between the panel columns.
  size_t changed = 0;
  for (int y = 0; y < 800; ++y)
    for (int x = 320; x < 920; ++x) {
      const size_t k = (size_t(y) * 1280 + size_t(x)) * 4;
      changed += off.rgba[k] != on.rgba[k] || off.rgba[k + 1] != on.rgba[k + 1];
    }
  EXPECT_GT(changed, 4000u) << "no labels drawn";
  app.key({view::Key::kD, false, false});
  settle();
  const view::Image again = app.read_window();
  EXPECT_EQ(again.rgba, off.rgba);
}

// The worker's run done and a few frames drawn: the panels and the picture caught up.
void settle(view::EditorApp& app) {
  app.editor().worker().wait_idle();
  for (int i = 0; i < 3; ++i) app.frame(1.0 / 60);
}

// A session reopens as it was left: the plan view on, the camera where it
// was (panned and zoomed, not fitted anew); the view is no unsaved edit.
TEST(EditorFiles, ASessionReopensWithItsPlanViewAndCamera) {
  view::Camera kept;
  std::string session;
  {
    EditorOnRoom room("rect", false, 1280, 800);
    view::EditorApp& app = room.app;
    settle(app);
    app.key({view::Key::kP, false, false});
    settle(app);
    app.drag(1, 40, -25);
    app.scroll(1, 700, 300);
    settle(app);
    EXPECT_FALSE(app.editor().unsaved());
    app.key({view::Key::kS, true, false});  // Ctrl+S: beside the scan
    settle(app);
    session = app.editor().session_path();
    ASSERT_FALSE(session.empty()) << app.message();
    kept = app.camera();
    view::EditorApp again(1280, 800);
    again.open(session);
    settle(again);
    settle(again);
    EXPECT_TRUE(again.plan());
    EXPECT_NEAR(again.camera().distance(), kept.distance(), 1e-4f);
    EXPECT_NEAR((again.camera().target() - kept.target()).norm(), 0, 1e-4f);
    EXPECT_NEAR(again.camera().yaw(), kept.yaw(), 1e-5f);
    EXPECT_FALSE(again.editor().unsaved());
  }
}

// An edit the layout stage skips says so, and why, once it has run: a wall
// of a rectangle deleted (its neighbours are parallel) changed nothing, and
// "deleted wall-2" alone said otherwise.
TEST(EditorPlan, AnEditThatChangedNothingSaysWhy) {
  EditorOnRoom room("rect", false, 1280, 800);
  view::EditorApp& app = room.app;
  settle(app);
  app.key({view::Key::kP, false, false});
  settle(app);
  const auto corners = app.plan_corners();
  ASSERT_EQ(corners.size(), 4u);
  app.move_to(int((corners[0][0] + corners[1][0]) / 2), int((corners[0][1] + corners[1][1]) / 2));
  app.key({view::Key::kDelete, false, false});
  settle(app);
  settle(app);
  EXPECT_EQ(app.plan_corners().size(), 4u);
  EXPECT_NE(app.message().find("nothing changed: deleted "), std::string::npos) << app.message();
  EXPECT_NE(app.message().find("its neighbours are parallel"), std::string::npos) << app.message();
}

// The plan view's keys act on what the mouse is over (I inserts a corner on
// a wall, Delete removes the corner, O adds a door), W and two clicks draw a
// wall across the room, and Shift+click measures on the floor.
TEST(EditorPlan, KeysClicksAndMeasuringActOnWhatTheMouseIsOver) {
  EditorOnRoom room("rect", false, 1280, 800);
  view::EditorApp& app = room.app;
  settle(app);
  app.key({view::Key::kP, false, false});
  settle(app);
  auto corners = app.plan_corners();
  ASSERT_EQ(corners.size(), 4u);
  auto middle = [&](size_t i) {
    const auto &a = corners[i], &b = corners[(i + 1) % corners.size()];
    return std::array<int, 2>{int((a[0] + b[0]) / 2), int((a[1] + b[1]) / 2)};
  };
  using Op = LayoutEdit::Op;
  const auto& edits = app.editor().state().layout_edits;
  auto key_over = [&](const std::array<int, 2>& at, view::Key k) {
    app.move_to(at[0], at[1]);
    app.key({k, false, false});
    settle(app);
  };
  const auto m0 = middle(0);
  key_over(m0, view::Key::kI);
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits.back().op, Op::kInsertCorner);
  EXPECT_EQ(app.plan_corners().size(), 5u);
  key_over(m0, view::Key::kDelete);  // over the new corner
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(edits.back().op, Op::kDeleteCorner);
  corners = app.plan_corners();
  ASSERT_EQ(corners.size(), 4u);
  key_over(middle(1), view::Key::kO);
  ASSERT_EQ(edits.size(), 3u);
  EXPECT_EQ(edits.back().op, Op::kAddOpening);
  // Measured on the floor between two corners, clicked a few pixels off
  // them: snapped, the wall's length exactly.
  double length = 0, area = 0;
  app.editor().worker().with([&](const Pipeline& p) {
    EXPECT_EQ(p.get<LayoutOut>().openings.size(), 1u);
    length = p.get<LayoutOut>().edge_length(0);
    area = p.get<ShellOut>().floor_area;
  });
  app.click(int(std::lround(corners[0][0])) + 4, int(std::lround(corners[0][1])) - 3, true);
  app.click(int(std::lround(corners[1][0])) - 3, int(std::lround(corners[1][1])) + 4, true);
  ASSERT_EQ(app.measurements().size(), 1u);
  EXPECT_NEAR((app.measurements()[0].b - app.measurements()[0].a).norm(), length, 1e-3);
  // W, then a click at a quarter and one at three quarters across the room,
  // a third of the way along wall 0: the room loses a third.
  auto along = [&](double s, double t) {  // s along wall 0, t across towards wall 2
    const auto &a = corners[0], &b = corners[1], &d = corners[3];
    return std::array<int, 2>{int(a[0] + s * (b[0] - a[0]) + t * (d[0] - a[0])),
                              int(a[1] + s * (b[1] - a[1]) + t * (d[1] - a[1]))};
  };
  app.key({view::Key::kW, false, false});
  for (const auto& q : {along(1.0 / 3, 0.25), along(1.0 / 3, 0.75)}) {
    app.move_to(q[0], q[1]);
    ASSERT_TRUE(app.press(q[0], q[1]));
    app.release(q[0], q[1]);
  }
  settle(app);
  ASSERT_EQ(edits.size(), 4u);
  EXPECT_EQ(edits.back().op, Op::kDrawWall);
  app.editor().worker().with([&](const Pipeline& p) {
    EXPECT_EQ(p.get<LayoutOut>().edit_results.back(), "");
    EXPECT_NEAR(p.get<ShellOut>().floor_area, area * 2 / 3, 0.03 * area);
  });
  // The outline changing under a drag (an undo here; a slider's run alike)
  // ends the drag: its release makes no edit, and a menu opened before shows none.
  corners = app.plan_corners();
  const int cx0 = int(std::lround(corners[0][0])), cy0 = int(std::lround(corners[0][1]));
  app.context_menu(cx0, cy0);
  ASSERT_TRUE(app.press(cx0, cy0));
  ASSERT_TRUE(app.editor().undo());
  settle(app);
  app.release(cx0 + 30, cy0 + 30);
  settle(app);
  EXPECT_EQ(edits.size(), 3u);
}

// A room seen through a door (the corridor beyond it, room-2) is drawn in
// the plan, thin and grey with its name, beside the room the shell closes.
TEST(EditorPlan, ARoomSeenThroughADoorIsDrawnAndNamed) {
  EditorOnRoom room("corridor", false, 1280, 800);
  view::EditorApp& app = room.app;
  settle(app);
  app.key({view::Key::kP, false, false});
  settle(app);
  size_t rooms = 0;
  app.editor().worker().with([&](const Pipeline& p) { rooms = p.get<LayoutOut>().rooms.size(); });
  ASSERT_GE(rooms, 2u) << "the corridor was not found as a room of its own";
  const std::string path = room.tmp.path("plan.json");
  app.write_plan_geometry(path);
  const nlohmann::json g = nlohmann::json::parse(read_file_bytes(path));
  ASSERT_EQ(g["other_rooms"].size(), rooms - 1);
  EXPECT_EQ(g["other_rooms"][0]["id"], "room-2");
  // Its sides are drawn in grey: one in the viewport between the panel
  // columns (0 .. 308 and 932 .. 1280 at this size), not on room-1's outline.
  const auto& c = g["other_rooms"][0]["corners"];
  ASSERT_GE(c.size(), 3u);
  int x = -1, y = -1;
  for (size_t i = 0; i < c.size() && x < 0; ++i) {
    const auto &a = c[i], &b = c[(i + 1) % c.size()];
    const double mx = (a["px"].get<double>() + b["px"].get<double>()) / 2,
                 my = (a["py"].get<double>() + b["py"].get<double>()) / 2;
    if (mx > 320 && mx < 920 && my > 40 && my < 700 &&
        std::abs(a["py"].get<double>() - b["py"].get<double>()) < 2)  // a side across the view
      x = int(mx), y = int(my);
  }
  ASSERT_GE(x, 0) << "no side of room-2 in the viewport: " << c.dump();
  const view::Image img = app.read_window();
  bool grey = false;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const uint8_t* px = &img.rgba[(size_t(y + dy) * 1280 + size_t(x + dx)) * 4];
      grey |=
          std::abs(px[0] - 110) < 30 && std::abs(px[1] - 110) < 30 && std::abs(px[2] - 130) < 30;
    }
  EXPECT_TRUE(grey) << "room-2's side is not drawn at " << x << ", " << y;
}

// The plan view: from above, orthographic, the outline's corners as handles.
// A corner dragged outwards and let go is one undoable outline edit; the
// shell recomputes larger; undo puts it back.
TEST(EditorPlan, DraggingACornerMovesItAndTheShellFollows) {
  EditorOnRoom room("rect", false, 1280, 800);
  view::EditorApp& app = room.app;
  app.editor().worker().wait_idle();
  settle(app);
  double area = 0;
  app.editor().worker().with([&](const Pipeline& p) { area = p.get<ShellOut>().floor_area; });
  app.key({view::Key::kP, false, false});
  ASSERT_TRUE(app.plan());
  settle(app);
  const auto corners = app.plan_corners();
  ASSERT_EQ(corners.size(), 4u);
  // The corners lie inside the view, around its middle, as a top view draws them.
  float cx = 0, cy = 0;
  for (const auto& c : corners) cx += c[0] / 4, cy += c[1] / 4;
  EXPECT_NEAR(cx, 640, 200);
  EXPECT_NEAR(cy, 400, 200);
  EXPECT_FALSE(app.press(int(cx), int(cy)));  // not a handle: the camera's
  const auto& c0 = corners[0];
  const int x0 = int(std::lround(c0[0])), y0 = int(std::lround(c0[1]));
  ASSERT_TRUE(app.press(x0 + 2, y0 - 1));
  const int dx = c0[0] < cx ? -40 : 40, dy = c0[1] < cy ? -40 : 40;  // outwards
  app.move_to(x0 + dx / 2, y0 + dy / 2);
  app.release(x0 + dx, y0 + dy);
  ASSERT_EQ(app.editor().state().layout_edits.size(), 1u);
  EXPECT_EQ(app.editor().state().layout_edits.back().op, LayoutEdit::Op::kMoveCorner);
  settle(app);
  double moved = 0;
  app.editor().worker().with([&](const Pipeline& p) {
    moved = p.get<ShellOut>().floor_area;
    EXPECT_EQ(p.get<LayoutOut>().edit_results, std::vector<std::string>{""});
  });
  EXPECT_GT(moved, area + 0.3);
  // The handle is where it was dropped.
  const auto after = app.plan_corners();
  double nearest = 1e9;
  for (const auto& c : after)
    nearest = std::min(nearest, double(std::hypot(c[0] - float(x0 + dx), c[1] - float(y0 + dy))));
  EXPECT_LT(nearest, 3.0);
  ASSERT_TRUE(app.editor().undo());
  settle(app);
  app.editor().worker().with(
      [&](const Pipeline& p) { EXPECT_NEAR(p.get<ShellOut>().floor_area, area, 1e-6); });
  app.key({view::Key::kP, false, false});
  EXPECT_FALSE(app.plan());
}

}  // namespace holo::testing
