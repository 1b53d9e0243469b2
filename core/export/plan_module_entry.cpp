// The body of libholorecon_plan.so (see plan_module.h): the floor-plan
// writers behind one C entry point.
#include <exception>

#include "plan_module.h"

extern "C" __attribute__((visibility("default"))) void holorecon_plan_v1(
    const holo::FloorPlan& plan, const std::string& path, holo::PlanFormat format,
    std::string& error) {
  try {
    if (format == holo::PlanFormat::kDxf)
      holo::write_dxf(plan, path);
    else
      holo::draw_plan(plan, path, format == holo::PlanFormat::kPdf);
  } catch (const std::exception& e) {
    error = e.what();
  }
}
