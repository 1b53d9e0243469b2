// The one key table (panels/shortcuts.h): what the help lists is what a key
// does, each key does one thing in each place, and the plan view's keys come
// first while it is on.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "shortcuts.h"

namespace holo::testing {
namespace {

using panels::Command;
using panels::commands_for;
using panels::Key;
using panels::shortcuts;

TEST(Shortcuts, EachChordDoesOneThingInEachPlace) {
  std::set<std::tuple<bool, Key, bool, bool>> seen;
  for (const auto& s : shortcuts())
    for (const auto& c : s.chords)
      EXPECT_TRUE(seen.insert({s.plan, c.key, c.ctrl, c.shift}).second)
          << panels::keys_text(s) << " is bound twice";
}

TEST(Shortcuts, EveryCommandHasOneRowAndGesturesHaveNoKeys) {
  std::map<Command, int> rows;
  for (const auto& s : shortcuts()) {
    if (s.command == Command::kNone) {
      EXPECT_TRUE(s.chords.empty());
      EXPECT_STRNE(s.gesture, "");
      continue;
    }
    EXPECT_FALSE(s.chords.empty()) << s.what;
    ++rows[s.command];
  }
  for (int c = int(Command::kUndo); c <= int(Command::kStopDrawing); ++c)
    EXPECT_EQ(rows[Command(c)], 1) << "command " << c;
}

TEST(Shortcuts, TheHelpNamesEachKeyAsPressed) {
  std::map<Command, std::string> text;
  for (const auto& s : shortcuts()) text[s.command] = panels::keys_text(s);
  EXPECT_EQ(text[Command::kRedo], "Ctrl+Shift+Z");
  EXPECT_EQ(text[Command::kView], "1 2 3 4");
  EXPECT_EQ(text[Command::kInsertCorner], "  I / Insert");
  EXPECT_EQ(text[Command::kAddWindow], "  Shift+O");
}

TEST(Shortcuts, ThePlanViewsKeysComeFirstAndEscFallsThrough) {
  const auto esc_plan = commands_for({Key::kEscape, false, false}, true);
  ASSERT_EQ(esc_plan.size(), 2u);
  EXPECT_EQ(esc_plan[0].command, Command::kStopDrawing);
  EXPECT_TRUE(esc_plan[0].plan);
  EXPECT_EQ(esc_plan[1].command, Command::kQuit);
  const auto esc = commands_for({Key::kEscape, false, false}, false);
  ASSERT_EQ(esc.size(), 1u);
  EXPECT_EQ(esc[0].command, Command::kQuit);
  // O adds a door in the plan; Ctrl+O opens a file anywhere.
  EXPECT_EQ(commands_for({Key::kO, false, false}, true)[0].command, Command::kAddDoor);
  EXPECT_EQ(commands_for({Key::kO, false, true}, true)[0].command, Command::kAddWindow);
  EXPECT_TRUE(commands_for({Key::kO, false, false}, false).empty());
  EXPECT_EQ(commands_for({Key::kO, true, false}, true)[0].command, Command::kOpen);
  EXPECT_EQ(commands_for({Key::k3, false, false}, false)[0].index, 2);  // the front view
}

}  // namespace
}  // namespace holo::testing
