// Goldens per drawn item, not per picture: beside screenshots/NAME.png,
// NAME.items.json holds where each draw item (a wall of the shell, an
// object, the outline, a candidate line...) covers the picture, in cells of
// 4 x 4 pixels. An item of the golden that is gone or has moved more than a
// cell (a deleted wall, a corner shifted), or a new one, fails however small
// its share of the picture; the picture's own tolerance stays for
// anti-aliasing only.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"

namespace holo::testing {

// `ids`: per pixel the item's index in `scene.items` + 1, 0 for none
// (Renderer::render_item_ids), top row first, width x height. Compares with
// screenshots/<name>.items.json (HOLORECON_UPDATE_GOLDENS=1 writes it).
// Returns "" when every item is where it was, else which are not.
std::string check_golden_items(const std::vector<uint32_t>& ids, int width, int height,
                               const view::Scene& scene, const std::string& name);

}  // namespace holo::testing
