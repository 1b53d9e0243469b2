// The body of libholorecon_ifc.so (see ifc_module.h): the IFC writer behind
// one C entry point.
#include <exception>

#include "ifc_module.h"
#include "io/atomic_file.h"

extern "C" __attribute__((visibility("default"))) void holorecon_ifc_v1(const holo::BimModel& model,
                                                                        const std::string& path,
                                                                        std::string& error) {
  try {
    holo::write_file_atomic(path, holo::ifc_step_text(model));
  } catch (const std::exception& e) {
    error = e.what();
  }
}
