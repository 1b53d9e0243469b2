// What the two executables share: `holorecon` (headless: run, synth, params)
// and `holorecon-view` (the editor and everything that draws). The headless
// one hands the drawing commands over to the other (view_program.h), so a
// `run` loads no GL, window or UI library.
#pragma once

#include <CLI/CLI.hpp>

namespace holo::cli {

// Parses and runs a subcommand. `add_drawing` adds the snapshot command: the
// real one in holorecon-view, a listing for --help in holorecon.
int commands(int argc, char** argv, void (*add_drawing)(CLI::App&));

// The last boundary: the commands report their own errors, and whatever still
// escapes (a bug, the machine running out of memory outside a stage) becomes
// one line and a documented exit status instead of an abort.
int guarded(int (*body)(int, char**), int argc, char** argv);

// Whether argv[1] names a subcommand (or --help) rather than a scan to open.
bool is_subcommand(const char* arg);

}  // namespace holo::cli
