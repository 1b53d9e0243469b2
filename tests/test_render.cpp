// The renderer, offscreen through OSMesa (no display): golden snapshots of
// every stage of a synthetic room and of one real scan, and checks that fail
// on a blank image, a hidden segment still drawn, or a cutaway that leaves the
// ceiling in. Also picking and upload-only-what-changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "render/snapshot.h"
#include "stages/floor_stage.h"
#include "stages/stage.h"
#include "testing/image_compare.h"
#include "testing/item_goldens.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

constexpr int kW = 320, kH = 240;

// The README's default room: L-shaped, seed 1.
Pipeline& room() {
  static RunResult r = [] {
    SynthOptions o;
    o.layout = "l-shape";
    o.seed = 1;
    return run_synthetic(o);
  }();
  return *r.pipeline;
}

view::Snapshotter& shot() {
  static view::Snapshotter s(1280, 720);
  return s;
}

view::SnapshotOptions options(const std::string& stage,
                              view::Camera::Preset preset = view::Camera::Preset::kIso) {
  view::SnapshotOptions o;
  o.scene.stage = stage;
  o.view = preset;
  o.width = kW;
  o.height = kH;
  // As `run --snapshots` does: from the floor on, the ceiling is cut away.
  o.cutaway = Pipeline::stage_index(stage) >= Pipeline::stage_index("floor");
  o.cutaway_height = 2.0f;
  return o;
}

size_t count_id(const std::vector<uint32_t>& ids, const view::Renderer& r, const std::string& id) {
  const int k = r.scene().pick_index(id);
  if (k < 0) return 0;
  return size_t(std::count(ids.begin(), ids.end(), uint32_t(k + 1)));
}

// Each drawn item (a wall, an object, the outline...) where the golden has it.
std::string items_match(const Pipeline& p, const view::SnapshotOptions& o,
                        const std::string& name) {
  const std::vector<uint32_t> ids = shot().render_item_ids(p, o);
  return check_golden_items(ids, o.width, o.height, shot().renderer().scene(), name);
}

class StageSnapshot : public ::testing::TestWithParam<std::string> {};

TEST_P(StageSnapshot, MatchesItsGolden) {
  const view::Image img = shot().render(room(), options(GetParam()));
  ASSERT_EQ(img.width, kW);
  EXPECT_GT(non_background_share(img), 0.05) << GetParam() << ": the image is blank";
  const std::string problem = check_golden(img, "synthetic-" + GetParam());
  EXPECT_TRUE(problem.empty()) << problem;
  EXPECT_EQ(items_match(room(), options(GetParam()), "synthetic-" + GetParam()), "");
}

std::vector<std::string> stage_ids() {
  std::vector<std::string> ids;
  for (const auto& s : Pipeline::stages()) ids.push_back(s.id);
  return ids;
}

INSTANTIATE_TEST_SUITE_P(Synthetic, StageSnapshot, ::testing::ValuesIn(stage_ids()));

TEST(Snapshot, RealScanMatchesItsGolden) {
  const std::string path = shared_data("hololens_obj_collabxr/SRMesh.obj");
  if (path.empty()) GTEST_SKIP() << "../shared/data absent";
  Pipeline p;
  p.set_scan_path(path);
  p.run_all();
  for (const char* stage : {"walls", "final"}) {
    const view::Image img = shot().render(p, options(stage));
    const std::string problem = check_golden(img, std::string("real-collabxr-") + stage);
    EXPECT_TRUE(problem.empty()) << problem;
    EXPECT_EQ(items_match(p, options(stage), std::string("real-collabxr-") + stage), "");
  }
}

// A hard real room from above (the README shows both): the footprint the
// shell followed before the layout stage (the seen floor, bitten into where
// furniture hid it), and the layout's outline along the walls.
TEST(Snapshot, AHardRealRoomBeforeAndAfterTheLayoutMatchesItsGoldens) {
  const std::string path = shared_data("hololens_obj_indelens/SRMesh.obj");
  if (path.empty()) GTEST_SKIP() << "../shared/data absent";
  Pipeline p;
  p.set_scan_path(path);
  p.run_until(Pipeline::stage_index("layout"));
  for (const char* stage : {"outline", "layout"}) {
    const view::Image img = shot().render(p, options(stage, view::Camera::Preset::kTop));
    const std::string problem = check_golden(img, std::string("real-indelens-") + stage);
    EXPECT_TRUE(problem.empty()) << problem;
    EXPECT_EQ(items_match(p, options(stage, view::Camera::Preset::kTop),
                          std::string("real-indelens-") + stage),
              "");
  }
}

TEST(Snapshot, BlankRenderIsCaught) {
  // The blank check tells a drawn stage (here with floor, ceiling, grid and axes left out)
  // from a frame where nothing was drawn.
  view::SnapshotOptions o = options("floor");
  o.scene.hidden = {"floor", "ceiling"};
  o.scene.grid = o.scene.axes = false;
  const view::Image img = shot().render(room(), o);
  const double share = non_background_share(img);
  shot().renderer().set_scene(view::Scene{});
  const view::Image blank = shot().renderer().render_image();
  EXPECT_LT(non_background_share(blank), 0.001);
  EXPECT_GT(share, non_background_share(blank));
}

TEST(Snapshot, HiddenSegmentIsNotDrawn) {
  const auto o = options("walls", view::Camera::Preset::kTop);
  const auto ids = shot().render_ids(room(), o);
  const std::string wall = room().get<WallsOut>().walls.at(0).id;
  const size_t seen = count_id(ids, shot().renderer(), wall);
  ASSERT_GT(seen, 50u) << wall << " should be visible from above with the ceiling cut away";
  const view::Image with = shot().render(room(), o);
  auto hidden = o;
  hidden.scene.hidden = {wall};
  const auto ids2 = shot().render_ids(room(), hidden);
  EXPECT_EQ(count_id(ids2, shot().renderer(), wall), 0u);
  EXPECT_EQ(shot().renderer().scene().pick_index(wall), -1);
  const view::Image without = shot().render(room(), hidden);
  // Where the wall was, the picture changed.
  size_t changed = 0, at_wall = 0;
  const int k = [&] {
    shot().render_ids(room(), o);
    return shot().renderer().scene().pick_index(wall) + 1;
  }();
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] != uint32_t(k)) continue;
    ++at_wall;
    int m = 0;
    for (int c = 0; c < 3; ++c)
      m = std::max(
          m, std::abs(int(with.rgba[4 * i + size_t(c)]) - int(without.rgba[4 * i + size_t(c)])));
    changed += m > 10;
  }
  EXPECT_GT(double(changed), 0.8 * double(at_wall));
}

TEST(Snapshot, CutawayRemovesTheCeiling) {
  auto o = options("shell", view::Camera::Preset::kTop);
  o.cutaway = false;
  const auto closed = shot().render_ids(room(), o);
  const size_t ceiling = count_id(closed, shot().renderer(), "ceiling");
  EXPECT_GT(ceiling, size_t(kW * kH / 10)) << "from above, the closed shell shows its ceiling";
  o.cutaway = true;
  o.cutaway_height = 2.0f;
  const auto open = shot().render_ids(room(), o);
  EXPECT_EQ(count_id(open, shot().renderer(), "ceiling"), 0u);
  EXPECT_GT(count_id(open, shot().renderer(), "floor"), size_t(kW * kH / 10));
}

TEST(Renderer, PickingMapsAPixelToASegment) {
  auto o = options("shell", view::Camera::Preset::kTop);
  shot().render(room(), o);
  const auto ids = shot().renderer().render_ids();
  // Find a floor pixel and ask for it by coordinates.
  const int k = shot().renderer().scene().pick_index("floor") + 1;
  ASSERT_GT(k, 0);
  const auto it = std::find(ids.begin(), ids.end(), uint32_t(k));
  ASSERT_NE(it, ids.end());
  const int i = int(it - ids.begin());
  EXPECT_EQ(shot().renderer().pick(i % kW, i / kW), "floor");
  EXPECT_EQ(shot().renderer().pick(-1, 0), "");
}

// A click just beside a small object picks the object, not the wall or floor behind.
TEST(Renderer, AClickBesideAnObjectPicksIt) {
  auto o = options("final", view::Camera::Preset::kTop);
  shot().render(room(), o);
  const auto ids = shot().renderer().render_ids();
  const auto& names = shot().renderer().scene().ids;
  auto name = [&](uint32_t id) { return id == 0 || id > names.size() ? "" : names[id - 1]; };
  int tried = 0;
  for (int y = 0; y < kH && tried < 20; ++y)
    for (int x = 0; x + 3 < kW && tried < 20; ++x) {
      const std::string here = name(ids[size_t(y * kW + x)]);
      const std::string beside = name(ids[size_t(y * kW + x + 3)]);
      if (here.rfind("object-", 0) != 0 || beside.rfind("object-", 0) == 0) continue;
      ++tried;
      EXPECT_EQ(shot().renderer().pick(x + 3, y).rfind("object-", 0), 0u)
          << "3 px beside " << here << " picked " << beside;
    }
  EXPECT_GT(tried, 0) << "no object edge in the top view";
}

TEST(Renderer, UploadsOnlyWhatChangedAndDrawsOnlyWhenNeeded) {
  view::Renderer& r = shot().renderer();
  view::SceneOptions so;
  so.stage = "walls";
  r.set_scene(view::build_scene(room(), so));
  r.draw(true);
  EXPECT_EQ(r.set_scene(view::build_scene(room(), so)), 0u);  // same content: nothing uploaded
  EXPECT_FALSE(r.draw());                                     // and nothing to draw
  so.hidden = {"floor"};
  EXPECT_EQ(r.set_scene(view::build_scene(room(), so)), 0u);  // hiding uploads nothing...
  EXPECT_TRUE(r.needs_redraw());                              // ...but redraws
  so.colour = ColourMode::kHeight;
  EXPECT_GT(r.set_scene(view::build_scene(room(), so)), 0u);  // new colours are uploaded
}

// The editor's frame: the scene is redrawn under the panels only when it or
// the view changed; otherwise the kept picture is copied, and it is the same.
TEST(Renderer, TheEditorsPictureIsRedrawnOnlyWhenTheSceneOrViewChanged) {
  view::Renderer& r = shot().renderer();
  view::SceneOptions so;
  so.stage = "walls";
  r.set_scene(view::build_scene(room(), so));
  view::ViewState v = view::framed_view(r.scene(), view::Camera::Preset::kIso, kW, kH);
  r.set_view(v);
  const view::Image fresh = r.render_image();
  view::RenderTarget into;
  auto frame = [&] {
    into.bind(kW, kH);
    const bool redrawn = r.draw_cached();
    return std::make_pair(redrawn, into.read_rgba());
  };
  EXPECT_TRUE(frame().first);
  const auto [again, pixels] = frame();
  EXPECT_FALSE(again);  // nothing changed: copied
  EXPECT_EQ(pixels, fresh.rgba);
  r.render_ids();  // picking draws elsewhere: the picture stays
  EXPECT_FALSE(frame().first);
  v.cutaway = true;
  r.set_view(v);
  EXPECT_TRUE(frame().first);
  so.hidden = {"floor"};
  r.set_scene(view::build_scene(room(), so));
  EXPECT_TRUE(frame().first);
}

// A list row under the mouse highlights its item (the floor): its pixels change,
// the rest of the picture does not.
TEST(Renderer, AHighlightedItemIsDrawnBrighterAndNothingElseChanges) {
  view::Renderer& r = shot().renderer();
  view::SceneOptions so;
  so.stage = "walls";
  r.set_scene(view::build_scene(room(), so));
  r.set_view(view::framed_view(r.scene(), view::Camera::Preset::kIso, kW, kH));
  const view::Image plain = r.render_image();
  r.set_highlight("floor");
  EXPECT_TRUE(r.needs_redraw());
  const view::Image lit = r.render_image();
  r.set_highlight("");
  const auto ids = r.render_ids();
  const uint32_t wall = uint32_t(r.scene().pick_index("floor") + 1);
  size_t changed_on = 0, changed_off = 0, on = 0;
  for (size_t i = 0; i < ids.size(); ++i) {
    const bool differs = std::memcmp(&plain.rgba[4 * i], &lit.rgba[4 * i], 3) != 0;
    if (ids[i] == wall) {
      ++on;
      changed_on += differs;
    } else {
      changed_off += differs;
    }
  }
  ASSERT_GT(on, 100u);
  EXPECT_GT(double(changed_on), 0.5 * double(on));            // points overlap: not every one
  EXPECT_LT(double(changed_off), 0.02 * double(ids.size()));  // point edges next to it
}

TEST(SceneBuilder, EveryStageHasSomethingToShowAndRespectsHiding) {
  for (const auto& s : Pipeline::stages()) {
    view::SceneOptions so;
    so.stage = s.id;
    const view::Scene scene = view::build_scene(room(), so);
    EXPECT_GT(scene.items.size(), 1u) << s.id;
    EXPECT_TRUE(scene.bounds.valid()) << s.id;
    for (const auto& id : scene.ids) {
      so.hidden = {id};
      for (const auto& it : view::build_scene(room(), so).items) EXPECT_NE(it.segment, id) << s.id;
    }
  }
  // Display options reach the items: shading and edges of the scan mesh, point size.
  {
    view::SceneOptions d;
    d.stage = "clean";
    d.flat = false;
    d.wireframe = true;
    const view::Scene s = view::build_scene(room(), d);
    ASSERT_FALSE(s.items.empty());
    EXPECT_FALSE(s.items[0].flat);
    EXPECT_TRUE(s.items[0].wireframe);
    d.stage = "walls";
    d.point_size = 5;
    for (const auto& it : view::build_scene(room(), d).items)
      if (it.kind == view::DrawItem::Kind::kPoints) {
        EXPECT_EQ(it.point_size, 5);
      }
  }
  // Discarded objects are ghosted in the final model, kept ones solid.
  view::SceneOptions so;
  so.stage = "final";
  for (const auto& it : view::build_scene(room(), so).items)
    if (it.segment.rfind("object-", 0) == 0) {
      EXPECT_EQ(it.ghost, room().get<FinalOut>().decisions.at(it.segment) == Decision::kDiscard)
          << it.segment;
    }
}

// The height colours' span, for the legend: from the floor to the ceiling
// of the synthetic room (points a few cm off either), in metres above the floor.
TEST(SceneBuilder, HeightColoursSpanFloorToCeiling) {
  view::SceneOptions so;
  so.stage = "walls";
  so.colour = ColourMode::kHeight;
  const view::Scene s = view::build_scene(room(), so);
  ASSERT_TRUE(s.has_floor);
  EXPECT_NEAR(s.height_lo, 0.0, 0.1);
  const FloorOut& f = room().get<FloorOut>();
  ASSERT_TRUE(f.floor && f.ceiling);
  EXPECT_NEAR(s.height_hi, f.ceiling->level() - f.floor->level(), 0.1);
  so.colour = ColourMode::kSegment;
  const view::Scene seg = view::build_scene(room(), so);
  EXPECT_GT(seg.height_lo, seg.height_hi);  // nothing coloured by height
}

}  // namespace
}  // namespace holo::testing
