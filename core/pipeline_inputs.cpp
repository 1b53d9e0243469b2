#include "pipeline_inputs.h"

#include "enum_names.h"

namespace holo {
namespace {
constexpr EnumName<Decision> kDecisions[] = {{Decision::kKeep, "keep"},
                                             {Decision::kDiscard, "discard"}};
}  // namespace

const char* decision_name(Decision d) {
  return name_in(kDecisions, d);
}

Decision parse_decision(const std::string& word) {
  return parse_in(kDecisions, word, "a decision");
}

}  // namespace holo
