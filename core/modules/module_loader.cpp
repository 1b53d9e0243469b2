#include "module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "error.h"

#ifndef HOLORECON_MODULE_BUILD_DIR
#define HOLORECON_MODULE_BUILD_DIR ""
#endif

namespace holo {
namespace {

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

void* load(const std::string& file, const std::string& symbol, const std::string& needed_for,
           const std::string& hint) {
  std::string tried;
  for (const auto& dir : module_folders()) {
    const auto path = dir / file;
    if (!std::filesystem::exists(path)) {
      tried += "\n  " + path.string() + " (not there)";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += "\n  " + path.string() + " (" + dlerror() + ")";
      continue;
    }
    if (void* f = dlsym(handle, symbol.c_str())) return f;
    tried += "\n  " + path.string() + " (no " + symbol + ")";
  }
  throw Error(needed_for + " needs " + file + ", which was not loaded:" + tried + "\n" + hint);
}

}  // namespace

void* module_function(const std::string& file, const std::string& symbol,
                      const std::string& needed_for, const std::string& hint) {
  static std::mutex mutex;
  static std::map<std::string, void*> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  void*& f = loaded[file + ":" + symbol];
  if (!f) f = load(file, symbol, needed_for, hint);
  return f;
}

}  // namespace holo
