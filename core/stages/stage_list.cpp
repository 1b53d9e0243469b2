#include "stage_list.h"

#include "align_stage.h"
#include "clean_stage.h"
#include "downsample_stage.h"
#include "final_stage.h"
#include "floor_stage.h"
#include "import_stage.h"
#include "interior_stage.h"
#include "layout_stage.h"
#include "meshes_stage.h"
#include "objects_stage.h"
#include "outline_stage.h"
#include "patches_stage.h"
#include "sample_stage.h"
#include "shell_stage.h"
#include "walls_stage.h"

namespace holo {

std::vector<StageDef> stage_list() {
  return {import_stage(),  clean_stage(),    sample_stage(),  align_stage(),   downsample_stage(),
          outline_stage(), floor_stage(),    walls_stage(),   patches_stage(), layout_stage(),
          shell_stage(),   interior_stage(), objects_stage(), meshes_stage(),  final_stage()};
}

}  // namespace holo
