#include "stage.h"

namespace holo {

StageDef import_stage() {
  return {"import", "Import", {}, [](PipelineData& d, const StageContext& ctx) {
            if (d.scan_path.empty()) ctx.fail("no scan given");
            d.scan = load_scan(d.scan_path);
            if (d.scan.dropped_nonfinite_points > 0)
              d.warnings["import"].push_back(std::to_string(d.scan.dropped_nonfinite_points) +
                                             " NaN points of an organised cloud were skipped");
          }};
}

}  // namespace holo
