#include "downsample_stage.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "align_stage.h"
#include "display.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "stage.h"
#include "voxel_grid.h"

namespace holo {
namespace {

void run_downsample(const PipelineData& in, const DownsampleOptions& o, DownsampleOut& out,
                    const StageContext& ctx) {
  out.voxel = o.voxel;
  const PointCloud& aligned = in.get<AlignOut>().cloud;
  out.cloud = voxel_downsample(aligned, float(o.voxel));
  // Points on surfaces scale with 1 / voxel^2: grow the voxel until within budget.
  while (out.cloud.size() > size_t(o.max_points)) {
    out.voxel *= std::max(1.1, std::sqrt(double(out.cloud.size()) / o.max_points));
    out.cloud = voxel_downsample(aligned, float(out.voxel));
  }
  out.coarsening = out.voxel / o.voxel;
  if (out.voxel != o.voxel) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "downsampled with %.3g m voxels instead of %.3g m to stay within "
                  "downsample.max_points (a very large scan, or not in metres?)",
                  out.voxel, o.voxel);
    ctx.warn(b);
  }
  if (out.cloud.size() < 50) ctx.fail("fewer than 50 points after downsampling");
}

void report_downsample(const Pipeline&, const DownsampleOut& out, nlohmann::json& j) {
  j["downsampled_points"] = out.cloud.size();
}

void write_downsample(const Pipeline& p, const DownsampleOut& out, OutputFiles& files) {
  files.intermediate("downsample.ply",
                     [&] { return ply_points(p.get<AlignOut>().cloud_to_scan(out.cloud), {}); });
}

void show_downsample(const Pipeline&, const DownsampleOut& out, Display& d) {
  d.cloud({.key = "downsample",
           .cloud = &out.cloud,
           .frame = Frame::kAligned,
           .unlabelled = PointColour::kHeight});
}

const OptionTable<DownsampleOptions>& downsample_options() {
  static const OptionTable<DownsampleOptions> t(
      "downsample",
      {opt::real(&DownsampleOptions::voxel, "voxel", "Voxel size", "m", 0.005, 0.5,
                 "one point per voxel of this size: the resolution every later stage works at"),
       opt::integer(&DownsampleOptions::max_points, "max_points", "Max points", 10000, 10000000,
                    "more points than this and the voxel grows: the later stages' work budget")});
  return t;
}

}  // namespace

StageDef downsample_stage() {
  return Stage<DownsampleOptions, DownsampleOut>("downsample", "Voxel downsample",
                                                 downsample_options(), run_downsample)
      .about("Thins the points on a voxel grid: the working cloud of the stages after it.")
      .report(report_downsample)
      .files(write_downsample)
      .display(show_downsample);
}

}  // namespace holo
