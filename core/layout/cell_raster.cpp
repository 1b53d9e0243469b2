#include "cell_raster.h"

#include <algorithm>
#include <cmath>

namespace holo {

double Raster::value(int i, int j) const {
  if (!inside(i, j)) return 0;
  const size_t k = size_t(j * nx + i);
  if (!shadow.empty() && shadow[k]) return 0;
  if (in[k]) return feet.empty() || feet[k] || over.empty() || !over[k] ? 1 : overhead_cover;
  return !enclosed.empty() && enclosed[k] ? enclosed_cover : 0;
}

namespace {

// Grows the marked pixels of `mask` by k pixels: a square dilation,
// separable (rows, then columns).
void dilate(std::vector<uint8_t>& mask, int nx, int ny, int k) {
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint8_t> out(mask.size(), 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        bool any = false;
        for (int s = -k; s <= k && !any; ++s) {
          const int a = pass == 0 ? i + s : i, b = pass == 0 ? j : j + s;
          any = a >= 0 && b >= 0 && a < nx && b < ny && mask[size_t(b * nx + a)];
        }
        out[size_t(j * nx + i)] = any;
      }
    mask.swap(out);
  }
}

}  // namespace

void mark_feet(Raster& ras, const std::vector<Ring>& feet, double margin, double overhead_cover) {
  if (feet.empty() || overhead_cover >= 1) return;
  ras.feet.assign(ras.in.size(), 0);
  ras.overhead_cover = overhead_cover;
  std::vector<std::pair<V2, V2>> box;  // each ring's bounds: most pixels are outside most rings
  for (const Ring& r : feet) {
    V2 lo = r[0], hi = r[0];
    for (const V2& p : r) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    box.emplace_back(lo, hi);
  }
  for (int j = 0; j < ras.ny; ++j)
    for (int i = 0; i < ras.nx; ++i) {
      const V2 c = ras.centre(i, j);
      bool in = false;
      for (size_t k = 0; k < feet.size(); ++k)
        if ((c.array() >= box[k].first.array()).all() && (c.array() <= box[k].second.array()).all())
          in ^= point_in_ring(feet[k], c);
      ras.feet[size_t(j * ras.nx + i)] = in;
    }
  dilate(ras.feet, ras.nx, ras.ny, int(std::ceil(margin / ras.cell)));
}

Raster rasterize(const Ring& fp, const V2& lo, const V2& hi, double cell, double margin) {
  Raster r;
  r.origin = lo;
  r.cell = std::max(cell, std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) / kMaxRasterPixels));
  r.nx = int(std::ceil((hi.x() - lo.x()) / r.cell));
  r.ny = int(std::ceil((hi.y() - lo.y()) / r.cell));
  r.in.assign(size_t(r.nx) * size_t(r.ny), 0);
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) r.in[size_t(j * r.nx + i)] = point_in_ring(fp, r.centre(i, j));
  dilate(r.in, r.nx, r.ny, int(std::ceil(margin / r.cell)));
  return r;
}

double cover_of(const Ring& ring, const Raster& ras) {
  V2 lo = ring[0], hi = ring[0];
  for (const V2& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  size_t total = 0;
  double covered = 0;
  const int i0 = std::max(0, int((lo.x() - ras.origin.x()) / ras.cell)),
            i1 = std::min(ras.nx - 1, int((hi.x() - ras.origin.x()) / ras.cell));
  const int j0 = std::max(0, int((lo.y() - ras.origin.y()) / ras.cell)),
            j1 = std::min(ras.ny - 1, int((hi.y() - ras.origin.y()) / ras.cell));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (point_in_ring(ring, ras.centre(i, j))) {
        ++total;
        covered += ras.value(i, j);
      }
  if (total > 0) return covered / double(total);
  const V2 c = vertex_mean(ring);  // thinner than a raster cell: its centre decides
  return ras.value(int((c.x() - ras.origin.x()) / ras.cell),
                   int((c.y() - ras.origin.y()) / ras.cell));
}

}  // namespace holo
