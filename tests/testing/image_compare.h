// Snapshot comparison with goldens: a per-pixel tolerance and a share of
// pixels allowed to differ; on failure the actual image and a diff image are
// written beside the build and named in the message.
#pragma once

#include <string>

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

// Share of pixels that differ from the top-left (background) pixel.
double non_background_share(const view::Image& img);

}  // namespace holo::testing
