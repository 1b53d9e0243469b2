#include "test_support.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "stages/stage.h"

namespace holo::testing {

CommandResult run_holorecon(const std::string& args, const std::string& env) {
  const std::string cmd = env + std::string(HOLORECON_BINARY) + " " + args + " 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  CommandResult r{-1, ""};
  if (!f) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) r.output.append(buf, n);
  const int st = pclose(f);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TempDir::TempDir() {
  std::random_device rd;
  dir_ = std::filesystem::temp_directory_path() /
         ("holorecon-test-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() {
  // HOLORECON_KEEP_TEMP=1 keeps it, to look at what a failing test left.
  if (const char* keep = std::getenv("HOLORECON_KEEP_TEMP"); keep && std::string(keep) == "1") {
    std::fprintf(stderr, "kept %s\n", dir_.c_str());
    return;
  }
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& bytes) const {
  const std::string p = path(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string moved_obj(const std::string& obj, const std::function<Vec3d(const Vec3d&)>& move) {
  std::istringstream in(obj);
  std::string out, line;
  char buf[128];
  while (std::getline(in, line)) {
    double x, y, z;
    if (line.rfind("v ", 0) == 0 && std::sscanf(line.c_str() + 2, "%lf %lf %lf", &x, &y, &z) == 3) {
      const Vec3d q = move({x, y, z});
      std::snprintf(buf, sizeof buf, "v %.9f %.9f %.9f", q.x(), q.y(), q.z());
      out += buf;
    } else {
      out += line;
    }
    out += '\n';
  }
  return out;
}

std::string shared_data(const std::string& rel) {
  const std::filesystem::path p = std::filesystem::path(HOLORECON_SHARED_DIR) / "data" / rel;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

double angle_deg(const Vec3d& a, const Vec3d& b) {
  const double c = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

RunResult run_synthetic(const SynthOptions& o,
                        const std::vector<std::pair<std::string, std::string>>& sets) {
  RunResult r;
  r.room = synth_room(o);
  r.pipeline = std::make_unique<Pipeline>();
  for (const auto& [id, v] : sets) r.pipeline->set_param(id, v);
  Scan scan;
  scan.path = "synthetic";
  scan.format = "obj";
  scan.mesh = r.room.mesh;
  r.pipeline->set_scan(std::move(scan));
  r.pipeline->run_all();
  return r;
}

PlaneError plane_error(const Plane& found, const Plane& truth, const Vec3d& at) {
  PlaneError e;
  e.angle_deg = angle_deg(found.normal, truth.normal);
  e.distance_m = std::abs(found.signed_distance(at));
  return e;
}

void PrintTo(const SynthCase& c, std::ostream* os) {
  *os << c.layout << " seed " << c.seed;
}

std::string synth_case_name(const ::testing::TestParamInfo<SynthCase>& info) {
  std::string s = info.param.layout + "_" + std::to_string(info.param.seed);
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

}  // namespace holo::testing
