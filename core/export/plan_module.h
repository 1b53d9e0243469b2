// What crosses the floor-plan module's boundary (libholorecon_plan.so: cairo
// for SVG and PDF, dxflib for DXF): the plan, the path, the format; an error
// comes back as text. Same compiler on both sides.
#pragma once

#include <string>

#include "floor_plan.h"

namespace holo {

enum class PlanFormat { kSvg = 0, kPdf = 1, kDxf = 2 };

using PlanWriter = void (*)(const FloorPlan& plan, const std::string& path, PlanFormat format,
                            std::string& error);
inline constexpr const char* kPlanModule = "libholorecon_plan.so";
inline constexpr const char* kPlanSymbol = "holorecon_plan_v1";

// The module's writers (plan_cairo.cpp, plan_dxf.cpp); they throw holo::Error.
void draw_plan(const FloorPlan& plan, const std::string& path, bool pdf);
void write_dxf(const FloorPlan& plan, const std::string& path);

}  // namespace holo
