// Subcommands of the holorecon program. Each returns the process exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace holo::cli {

// Exit statuses a script can test.
enum Exit : int {
  kOk = 0,
  kUsage = 1,        // bad command line or parameter value
  kBadInput = 2,     // a scan or params file could not be read
  kStageFailed = 3,  // a stage failed; earlier stages' outputs and report.json were written
};

void add_run_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_params_command(CLI::App& app);

// Text listing every stage and its parameters, for --help.
std::string stages_help();

}  // namespace holo::cli
