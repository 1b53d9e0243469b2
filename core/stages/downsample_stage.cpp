#include "stage.h"
#include "voxel_grid.h"

namespace holo {

StageDef downsample_stage() {
  return {
      "downsample",
      "Voxel downsample",
      {real_param("downsample.voxel", "Voxel size", "m", 0.005, 0.5, 0.04,
                  "one point per voxel of this size: the resolution every later stage works at")},
      [](PipelineData& d, const StageContext& ctx) {
        d.voxel = ctx.p("voxel");
        d.down = voxel_downsample(d.aligned, float(d.voxel));
        d.down.labels.assign(d.down.size(), PointCloud::kUnlabelled);
        if (d.down.size() < 50) ctx.fail("fewer than 50 points after downsampling");
      }};
}

}  // namespace holo
