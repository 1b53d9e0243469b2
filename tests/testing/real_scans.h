// The real scans in ../shared/data that have a hand-drawn outline
// (tests/data/annotations/<folder>/<stem>.json, drawn from the scan alone),
// and how a layout is scored against it. Shared by test_real_scans and the
// layout_score tool, so the tests and the leave-one-out table measure alike.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "outline_metrics.h"
#include "pipeline.h"

namespace holo::testing {

// Every annotated scan with an outline (relative to ../shared/data).
const std::vector<std::string>& annotated_scans();

// The annotation of a scan file (null when it has none).
nlohmann::json annotation(const std::string& file);

// The hand-drawn outline (scan frame x, z) in the pipeline's aligned frame,
// on its floor.
Ring annotated_outline(const nlohmann::json& doc, const Pipeline& p);

// The layout's outline against the annotation (the pipeline ran to layout).
OutlineScore score_against_annotation(const Pipeline& p, const nlohmann::json& doc);

}  // namespace holo::testing
