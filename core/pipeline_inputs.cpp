#include "pipeline_inputs.h"

#include "error.h"

namespace holo {

const char* decision_name(Decision d) {
  return d == Decision::kKeep ? "keep" : "discard";
}

Decision parse_decision(const std::string& word) {
  if (word == "keep") return Decision::kKeep;
  if (word == "discard") return Decision::kDiscard;
  throw Error("a decision is keep or discard, not '" + word + "'");
}

}  // namespace holo
