// The Pipeline's stage ids and parameter declarations, for the session
// harness only. The real ones are defined beside each stage's code, which
// pulls PCL and CGAL into the link; the fuzz build has only the readers
// library, so this file stands in with the same contract (stage_index throws
// holo::Error for an unknown id) and a parameter of every kind.
#include "error.h"
#include "pipeline.h"
#include "sample_params.h"

namespace holo {
namespace {
const std::vector<std::string>& stage_ids() {
  static const std::vector<std::string> ids = {"import", "clean", "walls", "objects", "final"};
  return ids;
}
}  // namespace

const ParamSet& Pipeline::default_params() {
  static const ParamSet params = sample_params();
  return params;
}
int Pipeline::stage_count() {
  return int(stage_ids().size());
}
int Pipeline::stage_index(const std::string& id) {
  for (size_t i = 0; i < stage_ids().size(); ++i)
    if (stage_ids()[i] == id) return int(i);
  throw Error("unknown stage '" + id + "'");
}
const std::string& Pipeline::stage_id(int i) {
  return stage_ids().at(size_t(i));
}

}  // namespace holo
