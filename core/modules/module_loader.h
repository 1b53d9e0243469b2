// Parts of holorecon whose libraries cost every start more than they are
// worth to a run that does not use them live in modules (shared objects)
// loaded on first use: PCL's Poisson (libpcl_surface drags 30 VTK libraries
// in) and the floor-plan writers (cairo, its fonts and X libraries; dxflib).
// A module is found in $HOLORECON_MODULE_DIR, beside the running program, in
// its parent folder (the build tree's tests), in ../lib/holorecon (an
// install) or in the build tree.
#pragma once

#include <string>

namespace holo {

// The address of `symbol` in module `file`, loaded once (a failed load is
// tried again next time: the user may build it meanwhile). Throws holo::Error
// saying what needs it (`needed_for`), every place searched and `hint`.
void* module_function(const std::string& file, const std::string& symbol,
                      const std::string& needed_for, const std::string& hint);

}  // namespace holo
