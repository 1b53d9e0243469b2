// import: the scan read from its file (or handed over in memory).
#pragma once

#include <memory>

#include "import/import.h"

namespace holo {

struct StageDef;

struct ImportOut {
  static constexpr const char* kStage = "import";
  std::shared_ptr<const Scan> held;  // shared with the pipeline's input when in memory
  const Scan& scan() const { return *held; }
};

StageDef import_stage();

}  // namespace holo
