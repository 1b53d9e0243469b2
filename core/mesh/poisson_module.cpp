#include "poisson_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "error.h"

#ifndef HOLORECON_MODULE_BUILD_DIR
#define HOLORECON_MODULE_BUILD_DIR ""
#endif

namespace holo {
namespace {

// Where the module may be, in order: $HOLORECON_MODULE_DIR, beside the running
// program, its parent folder, ../lib/holorecon (an install), the build tree.
std::vector<std::filesystem::path> module_folders() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("HOLORECON_MODULE_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(self.parent_path());
    dirs.push_back(self.parent_path().parent_path());
    dirs.push_back(self.parent_path().parent_path() / "lib" / "holorecon");
  }
  if (*HOLORECON_MODULE_BUILD_DIR) dirs.emplace_back(HOLORECON_MODULE_BUILD_DIR);
  return dirs;
}

PoissonFunction load() {
  std::string tried;
  for (const auto& dir : module_folders()) {
    const auto path = dir / kPoissonModule;
    if (!std::filesystem::exists(path)) {
      tried += "\n  " + path.string() + " (not there)";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += "\n  " + path.string() + " (" + dlerror() + ")";
      continue;
    }
    if (void* f = dlsym(handle, kPoissonSymbol)) return reinterpret_cast<PoissonFunction>(f);
    tried += "\n  " + path.string() + " (no " + kPoissonSymbol + ")";
  }
  throw Error(std::string("Poisson meshing needs ") + kPoissonModule + ", which was not loaded:" +
              tried + "\nbuild the holorecon_poisson target, or choose another meshes.method");
}

}  // namespace

void run_poisson(const PoissonInput& in, PoissonOutput& out) {
  // Loaded once; a failed load is retried next time (the user may build it meanwhile).
  static std::mutex mutex;
  static PoissonFunction function = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!function) function = load();
  }
  function(in, out);
  if (!out.error.empty()) throw Error("Poisson reconstruction failed: " + out.error);
}

}  // namespace holo
