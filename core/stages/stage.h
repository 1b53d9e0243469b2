// The stage interface. A stage declares, in its own file: its typed options
// (bound to their parameter declarations), its typed output, which user inputs
// it reads, and how it is reported (report.json), summarised (the CLI),
// written (the output folder) and shown (the viewport). The pipeline, report,
// CLI and scene builder only iterate over the stages.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "error.h"
#include "options.h"
#include "pipeline.h"

namespace holo {

class Display;
class OutputFiles;

struct StageContext {
  const PipelineInputs& inputs;
  std::string stage;
  std::function<void(double)> progress;  // fraction of this stage done
  const std::atomic<bool>* cancel = nullptr;
  std::vector<std::string>* warnings = nullptr;
  // Set in a single pass (Pipeline::set_single_pass): the import's scan,
  // taken from its output to be changed in place (clean welds it where it
  // lies: no second copy of the scan alive at once); null where it cannot be
  // taken (shared with the pipeline's input, a point cloud, taken before).
  std::function<std::shared_ptr<Scan>()> take_scan;

  // Call between steps: reports progress and throws Cancelled if asked to stop.
  void step(double fraction) const {
    if (cancel && cancel->load()) throw Cancelled();
    if (progress) progress(fraction);
  }
  // A problem met without failing; shown in report.json, the CLI and the editor.
  void warn(std::string what) const {
    if (warnings) warnings->push_back(std::move(what));
  }
  [[noreturn]] void fail(const std::string& what) const { throw StageError(stage, what); }
};

// A line of the CLI summary: "  walls      3 found ...".
struct SummaryLine {
  std::string label, text;
};

struct StageDef {
  std::string id, title;
  std::string about;  // what it does, a sentence (the editor's stage tooltips)
  std::vector<ParamDecl> params;
  unsigned reads = kReadsNothing;  // Reads bits: the inputs besides parameters
  // What it shows lies inside the room, hidden from outside by the ceiling:
  // snapshots cut the ceiling away.
  bool shows_inside = false;
  std::function<void(PipelineData&, const ParamSet&, const StageContext&)> run;
  // Each is called only once the stage is done.
  std::function<void(const Pipeline&, nlohmann::json&)> report;  // adds its keys to report.json
  std::function<void(const Pipeline&, std::vector<SummaryLine>&)> summary;
  std::function<void(const Pipeline&, OutputFiles&)> files;
  std::function<void(const Pipeline&, Display&)> display;
};

// Builds a StageDef from typed pieces: the run function gets the options read
// from the parameters and a fresh output to fill (the earlier outputs stay
// readable through `in`, this stage's previous output included).
template <class Options, class Out>
class Stage {
 public:
  using Run = void (*)(const PipelineData& in, const Options& o, Out& out, const StageContext& ctx);
  Stage(std::string id, std::string title, const OptionTable<Options>& options, Run run) {
    def_.id = std::move(id);
    def_.title = std::move(title);
    def_.params = options.decls();
    def_.run = [options, run](PipelineData& d, const ParamSet& ps, const StageContext& ctx) {
      Out out;
      run(d, options.read(ps), out, ctx);
      d.put(std::move(out));
    };
  }
  Stage& reads(unsigned inputs) {
    def_.reads = inputs;
    return *this;
  }
  Stage& shows_inside() {
    def_.shows_inside = true;
    return *this;
  }
  Stage& about(std::string text) {
    def_.about = std::move(text);
    return *this;
  }
  Stage& report(void (*fn)(const Pipeline&, const Out&, nlohmann::json&)) {
    def_.report = [fn](const Pipeline& p, nlohmann::json& j) { fn(p, output(p), j); };
    return *this;
  }
  Stage& summary(void (*fn)(const Pipeline&, const Out&, std::vector<SummaryLine>&)) {
    def_.summary = [fn](const Pipeline& p, std::vector<SummaryLine>& l) { fn(p, output(p), l); };
    return *this;
  }
  Stage& files(void (*fn)(const Pipeline&, const Out&, OutputFiles&)) {
    def_.files = [fn](const Pipeline& p, OutputFiles& f) { fn(p, output(p), f); };
    return *this;
  }
  Stage& display(void (*fn)(const Pipeline&, const Out&, Display&)) {
    def_.display = [fn](const Pipeline& p, Display& d) { fn(p, output(p), d); };
    return *this;
  }
  operator StageDef() const { return def_; }

 private:
  static const Out& output(const Pipeline& p) { return p.data().template get<Out>(); }
  StageDef def_;
};

// For stages without parameters.
struct NoOptions {};
inline const OptionTable<NoOptions>& no_options() {
  static const OptionTable<NoOptions> t("", {});
  return t;
}

}  // namespace holo
