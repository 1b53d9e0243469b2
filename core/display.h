// What a stage shows, told to a Display in a few plain layers: clouds, meshes
// and lines. Stages describe (in their own files); the viewer's scene builder
// turns the layers into draw items. No GL here.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

struct SegmentLabels;
using Rgb = std::array<uint8_t, 3>;

// How the user asked points to be coloured (the editor's and snapshot's option).
enum class ColourMode { kSegment, kNormal, kHeight };
const char* colour_name(ColourMode c);  // segment | normal | height
// Throws holo::Error naming the word when it is none of those.
ColourMode parse_colour(const std::string& name);

// The camera presets of the viewport and the snapshots.
enum class ViewPreset { kIso, kTop, kFront, kSide };
const char* view_name(ViewPreset v);  // iso | top | front | side
// Throws holo::Error naming the word when it is none of those.
ViewPreset parse_view(const std::string& name);

// Aligned layers are in the gravity-corrected frame; the display moves them
// back to the scan's frame, in which everything is drawn.
enum class Frame { kScan, kAligned };

// How points are coloured when the user asks for segment colours and a point
// belongs to no segment.
enum class PointColour { kGrey, kNormal, kHeight };

struct CloudLayer {
  std::string key{};  // prefix of the layer's draw items, unique in the scene
  const PointCloud* cloud = nullptr;
  Frame frame = Frame::kScan;
  const SegmentLabels* labels = nullptr;          // points split by segment, or
  std::string segment{};                          // every point of this one
  const std::vector<uint32_t>* subset = nullptr;  // only these points (all when null)
  PointColour unlabelled = PointColour::kGrey;
  bool dimmed = false;  // faded: a discarded object
};

struct MeshLayer {
  std::string key{};
  const Mesh* mesh = nullptr;
  Frame frame = Frame::kScan;
  std::string segment{};        // the whole mesh is this segment; "" = one segment per group
  bool scan_surface = false;    // the scan itself: grey, one item, the user's wireframe applies
  bool ghost = false;           // see-through
  bool edges = false;           // triangle edges drawn over the faces
  std::optional<Rgb> colour{};  // instead of the segment's colour
};

struct LineLayer {
  std::string key{};
  std::vector<Vec3> loop{};  // a closed polyline
  Frame frame = Frame::kScan;
  Rgb colour{20, 20, 20};
};

class Display {
 public:
  virtual ~Display() = default;
  virtual void cloud(const CloudLayer& layer) = 0;
  virtual void mesh(const MeshLayer& layer) = 0;
  virtual void lines(const LineLayer& layer) = 0;
};

}  // namespace holo
