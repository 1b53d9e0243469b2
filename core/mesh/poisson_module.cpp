#include "poisson_module.h"

#include "error.h"
#include "modules/module_loader.h"

namespace holo {

void run_poisson(const PoissonInput& in, PoissonOutput& out) {
  const auto function = reinterpret_cast<PoissonFunction>(
      module_function(kPoissonModule, kPoissonSymbol, "Poisson meshing",
                      "build the holorecon_poisson target, or choose another meshes.method"));
  function(in, out);
  if (!out.error.empty()) throw Error("Poisson reconstruction failed: " + out.error);
}

}  // namespace holo
