// A params file, read as `--params` reads it: JSON through read_json_object
// (written to a temporary file: it takes a path), then its "params" object
// into a parameter set of every kind of declaration (real, integer, choice,
// auto). Decisions files and sessions are read by the full program's
// libraries and are not fuzzed here yet.
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "fuzz_main.h"
#include "io/json_file.h"
#include "params_json.h"

namespace {

holo::ParamSet sample_params() {
  std::vector<holo::ParamDecl> d(4);
  d[0].id = "walls.distance";
  d[0].min = 0.005;
  d[0].max = 0.2;
  d[0].def = 0.03;
  d[1].id = "walls.iterations";
  d[1].integer = true;
  d[1].min = 10;
  d[1].max = 20000;
  d[1].def = 500;
  d[2].id = "walls.method";
  d[2].choices = {"pcl", "cgal"};
  d[3].id = "floor.floor_at";
  d[3].allows_auto = true;
  d[3].min = -10;
  d[3].max = 10;
  d[3].def = NAN;
  return holo::ParamSet(d);
}

}  // namespace

void fuzz_one(const std::string& bytes) {
  static const std::string path = "/tmp/holorecon-fuzz-" + std::to_string(::getpid()) + ".json";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const nlohmann::json j = holo::read_json_object(path);
  holo::ParamSet ps = sample_params();
  if (j.contains("params")) holo::read_params_json(j["params"], path, ps);
}
