// Subcommands of the holorecon program. Each returns the process exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace holo {
class Pipeline;
}

namespace holo::cli {

// Exit statuses a script can test.
enum Exit : int {
  kOk = 0,
  kUsage = 1,        // bad command line or parameter value
  kBadInput = 2,     // a scan or params file could not be read
  kStageFailed = 3,  // a stage failed; earlier stages' outputs and report.json were written
  kNoDisplay = 4,    // the editor found no display (see the headless commands)
  kCannotWrite = 5,  // an output folder or file could not be written
  kInternal = 6,     // out of memory or a bug: the message says which
};

// The one mapping from a reported error to the exit status: runs `body`
// (which returns the status), and a holo::Error it throws is printed
// ("holorecon: [context: ]message") and becomes the status: OutputError
// kCannotWrite, InputError kBadInput, any other `other`.
int exit_on_error(Exit other, const std::function<int()>& body, const std::string& context = "");

// What run and snapshot share: params file, decisions file, --set, --exclude.
struct Settings {
  std::string params_file, decisions_file;
  std::vector<std::string> sets, exclude;
  std::string layout_file;  // the technician's outline edits (layout/layout_edits.h)
};
// Applies them; prints the problem and returns a non-zero exit status on error.
int configure(Pipeline& p, const Settings& s);

// Every --exclude id and decision must name something the run found: prints
// each that does not and returns kUsage, else kOk.
int check_ids(const Pipeline& p);

// Runs the pipeline up to `last`, naming each stage on stderr unless quiet;
// prints the error and returns the exit status.
int run_stages(Pipeline& p, int last, bool quiet);

// Writes DIR/snapshots/NN-stage.png for every finished stage; returns the paths.
std::vector<std::string> write_stage_snapshots(const Pipeline& p, const std::string& dir);

// snapshot's one-line description (holorecon lists it; holorecon-view runs it).
extern const char* const kSnapshotSummary;

void add_run_command(CLI::App& app);
void add_snapshot_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_align_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_project_command(CLI::App& app);
void add_params_command(CLI::App& app);

// Text listing every stage and its parameters, for --help.
std::string stages_help();

}  // namespace holo::cli
