// Drives the editor in a real window under xvfb-run, as a person would: a
// shell driver with helpers to start it, wait for a window title or a
// condition, press keys (xdotool) and collect its exit status and log.
#pragma once

#include <string>

#include "test_support.h"

namespace holo::testing {

bool have_window_tools();  // xvfb-run and xdotool

// "xvfb-run -a -n N ": the search for a free display starts at a random
// number, so that tests run in parallel do not race for the same one (two
// plain `xvfb-run -a` started together can both pick :99, and one editor then
// finds no display).
std::string xvfb_run();

// What every driver starts with: the binary, the test's directory, and
// helpers: `start ARGS` (the editor at 1280x800, its stderr to app.log),
// `title REGEX`, `await CONDITION`, `keys KEY...` (the pointer over the
// window first) and `finish` (waits for the editor, writes exit.txt).
std::string window_prelude(const TempDir& tmp);

struct Driven {
  int rc = -1;
  std::string log;  // the editors' terminal output, then the driver's errors
  int exit_status = -1;
};

// Runs prelude + body under xvfb-run (a 2560x1440 screen).
Driven drive(const TempDir& tmp, const std::string& body);

}  // namespace holo::testing
