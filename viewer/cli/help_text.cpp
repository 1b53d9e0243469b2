#include <cstdio>

#include "commands.h"
#include "pipeline.h"
#include "stages/stage.h"

namespace holo::cli {

const char* const kSnapshotSummary = "Render one stage offscreen to a PNG (no display needed)";

std::string stages_help() {
  std::string s =
      "\nStages (in order) and their parameters (--set id=value; \"advanced\": folded in the "
      "editor's Parameters panel):\n";
  for (const auto& st : Pipeline::stages()) {
    s += "  " + st.id + "  -  " + st.title + "\n";
    for (const auto& p : st.params) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "      %-28s %-34s %s%s\n", p.id.c_str(),
                    p.describe_range().c_str(), p.advanced ? "(advanced) " : "", p.help.c_str());
      s += buf;
    }
  }
  return s;
}

void add_params_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("params", "List every stage and parameter (id, default, range, help)");
  cmd->callback([] { std::fputs(stages_help().c_str(), stdout); });
}

}  // namespace holo::cli
