#include "bim_model.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "content_hash.h"

namespace holo {

std::string ifc_global_id(const std::string& seed, const std::string& id) {
  // 128 bits from two FNV-1a lanes (different bases) over "seed/id", each
  // finished with splitmix64's mixer so that ids one character apart differ
  // in every digit. IFC's base 64 (0-9, A-Z, a-z, _, $): 2 bits, then 21 x 6.
  auto mix = [](uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  const std::string key = seed + "/" + id;
  const uint64_t hi = mix(Fnv64().bytes(key).value());
  const uint64_t lo = mix(Fnv64(0x84222325cbf29ce4ull).bytes(key).value());
  static const char* kDigits = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
  std::string out(22, '0');
  // Bit k of the 128 (0 the highest): hi's then lo's.
  auto bit = [&](int k) { return k < 64 ? (hi >> (63 - k)) & 1 : (lo >> (127 - k)) & 1; };
  int k = 0;
  for (int c = 0; c < 22; ++c) {
    const int width = c == 0 ? 2 : 6;
    unsigned v = 0;
    for (int b = 0; b < width; ++b) v = (v << 1) | unsigned(bit(k++));
    out[size_t(c)] = kDigits[v];
  }
  return out;
}

std::string scan_seed(uint64_t content_seed) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(content_seed));
  return buf;
}

std::string bim_timestamp(const std::string& scan_path) {
  std::time_t t = 0;
  struct stat st {};
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"))
    t = std::time_t(std::strtoll(epoch, nullptr, 10));
  else if (!scan_path.empty() && ::stat(scan_path.c_str(), &st) == 0)
    t = st.st_mtime;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::vector<BimWall> bim_walls(const Ring& outline, double height,
                               const std::vector<double>& thickness) {
  // Past this the mitre's point runs more than 4 thicknesses from its corner
  // (a corner under about 29 deg): the two walls end square there instead.
  constexpr double kMitreLimit = 4;  // a share of the thickness, not a length
  const size_t n = outline.size();
  const Ring outer = offset_ring(outline, thickness);
  auto dir = [&](size_t i) { return V2((outline[(i + 1) % n] - outline[i]).normalized()); };
  // Corner i is mitred where edges i - 1 and i turn and their outer faces
  // meet near it; where they go straight on, each ends square at its own
  // thickness.
  auto mitred = [&](size_t i) {
    const size_t h = (i + n - 1) % n;
    const V2 d0 = dir(h), d1 = dir(i);
    return std::abs(d0.x() * d1.y() - d0.y() * d1.x()) >= 1e-6 &&
           (outer[i] - outline[i]).norm() <= kMitreLimit * std::max(thickness[h], thickness[i]);
  };
  std::vector<BimWall> walls(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    BimWall& w = walls[i];
    w.a = outline[i];
    w.b = outline[j];
    w.height = height;
    w.thickness = thickness[i];
    const V2 d = dir(i), out = w.thickness * V2(d.y(), -d.x());  // outward: right of a -> b
    w.body = {w.a, w.b, mitred(j) ? outer[j] : w.b + out, mitred(i) ? outer[i] : w.a + out};
  }
  return walls;
}

}  // namespace holo
