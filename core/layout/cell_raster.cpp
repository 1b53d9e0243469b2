#include "cell_raster.h"

#include <algorithm>
#include <cmath>

namespace holo {

double Raster::value(int i, int j) const {
  if (!inside(i, j)) return 0;
  const size_t k = size_t(j * nx + i);
  if (!shadow.empty() && shadow[k]) return 0;
  if (in[k]) return 1;
  return !enclosed.empty() && enclosed[k] ? enclosed_cover : 0;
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
  // Square dilation, separable: rows, then columns.
  const int k = int(std::ceil(margin / r.cell));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint8_t> out(r.in.size(), 0);
    for (int j = 0; j < r.ny; ++j)
      for (int i = 0; i < r.nx; ++i) {
        bool any = false;
        for (int s = -k; s <= k && !any; ++s) any = pass == 0 ? r.at(i + s, j) : r.at(i, j + s);
        out[size_t(j * r.nx + i)] = any;
      }
    r.in.swap(out);
  }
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
