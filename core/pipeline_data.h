// What the stages produce. Each stage writes one typed output (declared in its
// own header, core/stages/<id>_stage.h) and only reads the others: the
// pipeline hands a stage a fresh output to fill and stores it when the stage
// finishes, so no stage changes what another one made. Outputs are kept so
// that a parameter change recomputes only that stage and the ones after it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "error.h"

namespace holo {

class PipelineData {
 public:
  // The output of type Out (each declares `static constexpr const char* kStage`).
  // get throws when that stage has not produced one yet; find returns null.
  template <class Out>
  const Out& get() const {
    if (const Out* o = find<Out>()) return *o;
    throw Error(std::string("the ") + Out::kStage + " stage has not run");
  }
  template <class Out>
  const Out* find() const {
    const auto it = outputs_.find(typeid(Out));
    return it == outputs_.end() ? nullptr : static_cast<const Out*>(it->second.get());
  }
  template <class Out>
  void put(Out out) {
    outputs_[typeid(Out)] = std::make_shared<const Out>(std::move(out));
  }
  void clear() {
    outputs_.clear();
    warnings.clear();
  }

  // Problems a stage met without failing (no ceiling found...), keyed by stage id.
  std::map<std::string, std::vector<std::string>> warnings;

 private:
  std::unordered_map<std::type_index, std::shared_ptr<const void>> outputs_;
};

}  // namespace holo
