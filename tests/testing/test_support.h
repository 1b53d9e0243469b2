// Shared helpers for the test suites: temporary folders, synthetic rooms run
// through the pipeline, and comparisons with ground truth.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "geometry.h"
#include "pipeline.h"
#include "stages/align_stage.h"
#include "stages/clean_stage.h"
#include "stages/downsample_stage.h"
#include "stages/final_stage.h"
#include "stages/floor_stage.h"
#include "stages/import_stage.h"
#include "stages/interior_stage.h"
#include "stages/layout_stage.h"
#include "stages/meshes_stage.h"
#include "stages/objects_stage.h"
#include "stages/outline_stage.h"
#include "stages/patches_stage.h"
#include "stages/sample_stage.h"
#include "stages/shell_stage.h"
#include "stages/walls_stage.h"
#include "synth/synth_room.h"

namespace holo::testing {

// The holorecon program run with `args` (stdout and stderr together); `env`
// goes before the command: "NAME=value ". status: the exit status, -1 when
// killed by a signal.
struct CommandResult {
  int status;
  std::string output;
};
CommandResult run_holorecon(const std::string& args, const std::string& env = "");

// The OBJ text with every vertex ("v x y z") moved by `move`, in double and
// written with 9 decimals, as a file from elsewhere would have it.
std::string moved_obj(const std::string& obj, const std::function<Vec3d(const Vec3d&)>& move);

// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path dir_;
};

// A synthetic room as a test parameter: its layout and seed, printed and
// named (gtest names allow no '-') the same way in every suite.
struct SynthCase {
  std::string layout;
  uint32_t seed;
};
void PrintTo(const SynthCase& c, std::ostream* os);
std::string synth_case_name(const ::testing::TestParamInfo<SynthCase>& info);

// ../shared/data/<rel> or "" when the shared folder is absent.
std::string shared_data(const std::string& rel);

// Angle between two directions, degrees.
double angle_deg(const Vec3d& a, const Vec3d& b);

// Runs the whole pipeline on a generated room held in memory.
struct RunResult {
  SynthRoom room;
  std::unique_ptr<Pipeline> pipeline;
};
RunResult run_synthetic(const SynthOptions& o,
                        const std::vector<std::pair<std::string, std::string>>& sets = {});

// A detected plane (scan frame) compared with a true one at a point on the true plane.
struct PlaneError {
  double angle_deg = 0, distance_m = 0;
};
PlaneError plane_error(const Plane& found, const Plane& truth, const Vec3d& at);

}  // namespace holo::testing
