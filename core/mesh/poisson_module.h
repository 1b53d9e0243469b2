// PCL's Poisson surface reconstruction, in a module loaded on first use
// (libholorecon_poisson.so). Its code is partly compiled into Debian's
// libpcl_surface, which drags 30 VTK libraries in; loading that at every start
// cost more than any run that never meshes by Poisson could gain. Where the
// module is looked for: modules/module_loader.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace holo {

// What crosses the module boundary: plain arrays, same compiler either side.
struct PoissonInput {
  const float* points = nullptr;  // x y z nx ny nz per point
  size_t count = 0;
  int depth = 7;
};
struct PoissonOutput {
  std::vector<float> vertices;          // x y z per vertex
  std::vector<uint32_t> polygon_sizes;  // one per polygon
  std::vector<uint32_t> polygon_indices;
  std::string error;  // set when the reconstruction threw
};

// The module's one entry point.
using PoissonFunction = void (*)(const PoissonInput&, PoissonOutput&);
inline constexpr const char* kPoissonModule = "libholorecon_poisson.so";
inline constexpr const char* kPoissonSymbol = "holorecon_poisson_v1";

// Loads the module (once) and runs it; throws holo::Error naming the places
// searched when it cannot be loaded.
void run_poisson(const PoissonInput& in, PoissonOutput& out);

}  // namespace holo
