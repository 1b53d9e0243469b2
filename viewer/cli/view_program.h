// Handing a command over to holorecon-view, the program that draws.
#pragma once

namespace holo::cli {

// Whether these arguments ask for drawing: the editor (no subcommand, or a
// scan or session to open), snapshot, or run with --snapshots.
bool needs_view_program(int argc, char** argv);

// Replaces this process with holorecon-view (beside this executable, or
// $HOLORECON_VIEW) and the same arguments; returns only if that failed, with
// the message printed and the exit status to use.
int exec_view_program(char** argv);

}  // namespace holo::cli
