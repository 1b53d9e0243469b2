// Snapshot comparison with goldens: a per-pixel tolerance and a share of
// pixels allowed to differ; on failure the actual image and a diff image are
// written beside the build and named in the message.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"

namespace holo::testing {

struct ImageDiff {
  bool same_size = false;
  double share = 1;  // of pixels whose largest channel difference exceeds the tolerance
  int max_diff = 255;
};

ImageDiff compare_images(const view::Image& a, const view::Image& b, int tolerance);

// Compares with screenshots/<name>.png; with HOLORECON_UPDATE_GOLDENS=1 in the
// environment writes the golden instead. Returns "" when they match, else what
// differed and where the actual and diff images went.
std::string check_golden(const view::Image& actual, const std::string& name, int tolerance = 40,
                         double max_share = 0.02);

// The dark strokes of a drawing (a floor plan, the plan view, the panels'
// text) against the golden's, per 4 x 4 pixel cell: every inked cell of the
// golden must have ink within one cell in the actual, and the other way
// round, for all but `max_lost` of them. One missing wall, opening or outline
// edge fails however small its share of the picture; a shift of a pixel or
// a stage time's other digits do not. "" when they match.
std::string check_golden_ink(const view::Image& actual, const std::string& name,
                             double max_lost = 0.01);

// Two grids of cells (row * columns + column, 1 marked): of a's marked
// cells, the share with no marked cell of b within one cell.
double lost_cells(const std::vector<char>& a, const std::vector<char>& b, int columns, int rows);

// Share of pixels that differ from the top-left (background) pixel.
double non_background_share(const view::Image& img);

}  // namespace holo::testing
