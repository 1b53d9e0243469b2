#include "voxel_grid.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "worker_threads.h"

namespace holo {
namespace {

// Sorts (key, index) pairs by the key's low `bits` bits (the rest are 0) with
// a stable LSD radix sort, 11 bits a pass: 2048 counters and as many write
// streams stay in cache, where 16-bit digits' 65536 did not (1.5 M keys:
// 45 ms against 73 here); for 10^5..10^7 points it beats std::sort by 4x.
void radix_sort(std::vector<std::pair<uint64_t, uint32_t>>& a, int bits) {
  constexpr int kDigit = 11;
  constexpr uint64_t kMask = (1u << kDigit) - 1;
  std::vector<std::pair<uint64_t, uint32_t>> tmp(a.size());
  std::vector<uint32_t> count(size_t(1) << kDigit);
  for (int shift = 0; shift < bits; shift += kDigit) {
    std::fill(count.begin(), count.end(), 0);
    for (const auto& e : a) ++count[(e.first >> shift) & kMask];
    // Skip a pass whose digit is the same for every key.
    if (count[(a.front().first >> shift) & kMask] == a.size()) continue;
    uint32_t sum = 0;
    for (auto& c : count) {
      const uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (const auto& e : a) tmp[count[(e.first >> shift) & kMask]++] = e;
    a.swap(tmp);
  }
}

// The same, unstable and in place (American flag sort: an MSD radix sort
// whose buckets are filled by swapping, 8 bits a level, insertion sort for
// small buckets): no second array, where the stable sort's is as large as
// the keys (25 MB for the 1.5 M vertices of a 3 M-triangle scan, while the
// scan itself is held).
// `threads`: the buckets of the first level are sorted on that many threads,
// each a run of them of about n / threads keys (the same order as on one).
void flag_sort(std::pair<uint64_t, uint32_t>* a, size_t n, int bits, size_t threads = 1) {
  if (n < 32) {
    for (size_t i = 1; i < n; ++i)
      for (size_t j = i; j > 0 && a[j].first < a[j - 1].first; --j) std::swap(a[j], a[j - 1]);
    return;
  }
  const int d = std::min(8, bits), shift = bits - d;
  const uint64_t mask = (uint64_t(1) << d) - 1;
  auto digit = [&](const std::pair<uint64_t, uint32_t>& e) { return (e.first >> shift) & mask; };
  size_t count[256] = {}, start[256], head[256], tail[256];
  for (size_t i = 0; i < n; ++i) ++count[digit(a[i])];
  for (size_t b = 0, sum = 0; b <= mask; sum += count[b++])
    start[b] = head[b] = sum, tail[b] = sum + count[b];
  for (size_t b = 0; b <= mask; ++b)
    while (head[b] < tail[b]) {
      auto e = a[head[b]];
      for (uint64_t t = digit(e); t != b; t = digit(e)) std::swap(e, a[head[t]++]);
      a[head[b]++] = e;
    }
  if (shift == 0) return;
  auto sort_buckets = [&](size_t b0, size_t b1) {
    for (size_t b = b0; b < b1; ++b)
      if (count[b] > 1) flag_sort(a + start[b], count[b], shift);
  };
  if (threads <= 1) return sort_buckets(0, mask + 1);
  std::vector<size_t> cut(threads + 1, mask + 1);
  cut[0] = 0;
  for (size_t k = 1; k < threads; ++k)
    cut[k] = size_t(std::lower_bound(start, start + mask + 1, n * k / threads) - start);
  on_threads(threads, [&](size_t k) { sort_buckets(cut[k], std::max(cut[k], cut[k + 1])); });
}

// Threads for a pass over n items: a thread per kMinPart of them at most.
size_t threads_for(size_t n) {
  constexpr size_t kMinPart = 1 << 16;
  return std::max<size_t>(1, std::min<size_t>(worker_threads(), n / kMinPart));
}

int bits_for(uint64_t span) {
  int b = 0;
  while (b < 21 && (span >> b) != 0) ++b;
  return b;
}

// The box a set of voxel keys spans (each axis's least and greatest cell),
// and a key packed to it: each axis's cells less its least, in the bits its
// span needs, voxel_key's order (x, then y, then z) kept: about 40 bits for a
// room at a weld's half millimetre, not 63, and under 20 at the outlier
// filter's 10 cm.
struct KeyBox {
  static constexpr uint64_t kField = (1u << 21) - 1;
  uint64_t lo[3] = {kField, kField, kField}, hi[3] = {0, 0, 0};
  int by = 0, bz = 0;
  void add(uint64_t k) {
    for (int a = 0; a < 3; ++a) {
      const uint64_t c = (k >> (42 - 21 * a)) & kField;
      lo[a] = std::min(lo[a], c), hi[a] = std::max(hi[a], c);
    }
  }
  void add(const KeyBox& o) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], o.lo[a]), hi[a] = std::max(hi[a], o.hi[a]);
  }
  int bits() {  // once every key is in: how many bits the packed keys use
    by = bits_for(hi[1] - lo[1]), bz = bits_for(hi[2] - lo[2]);
    return bits_for(hi[0] - lo[0]) + by + bz;
  }
  uint64_t pack(uint64_t k) const {
    return ((((k >> 42) & kField) - lo[0]) << (by + bz)) | ((((k >> 21) & kField) - lo[1]) << bz) |
           ((k & kField) - lo[2]);
  }
};

// The points' voxel keys packed to their box, with the points' indices, in
// parts on the threads. `bits`: how many the keys use.
std::vector<std::pair<uint64_t, uint32_t>> packed_keys(const std::vector<Vec3>& pts, float leaf,
                                                       int& bits) {
  const float inv = 1.0f / leaf;
  std::vector<std::pair<uint64_t, uint32_t>> keys(pts.size());
  const size_t threads = threads_for(pts.size());
  std::vector<KeyBox> boxes(threads);
  on_threads(threads, [&](size_t t) {
    const auto [b, e] = part_of(pts.size(), threads, t);
    for (size_t i = b; i < e; ++i) {
      keys[i] = {voxel_key(pts[i], inv), uint32_t(i)};
      boxes[t].add(keys[i].first);
    }
  });
  bits = 0;
  if (keys.empty()) return keys;
  KeyBox box;
  for (const KeyBox& b : boxes) box.add(b);
  bits = box.bits();
  on_threads(threads, [&](size_t t) {
    const auto [b, e] = part_of(keys.size(), threads, t);
    for (size_t i = b; i < e; ++i) keys[i].first = box.pack(keys[i].first);
  });
  return keys;
}

// The same for keys made elsewhere (voxel_numbers), in place.
int pack_keys(std::vector<uint64_t>& keys) {
  if (keys.empty()) return 0;
  KeyBox box;
  for (uint64_t k : keys) box.add(k);
  const int bits = box.bits();
  for (uint64_t& k : keys) k = box.pack(k);
  return bits;
}

// ...sorted by key (stable: a voxel's points in index order).
std::vector<std::pair<uint64_t, uint32_t>> sorted_keys(const std::vector<Vec3>& pts, float leaf) {
  int bits = 0;
  auto keys = packed_keys(pts, leaf, bits);
  if (!keys.empty()) radix_sort(keys, bits);
  return keys;
}

// Keys of at most this many bits are numbered through a table with a slot per
// cell of the box (4 bytes each: 16 MB at most) instead of being sorted.
constexpr int kTableBits = 22;

}  // namespace

std::vector<uint32_t> voxel_numbers(std::vector<uint64_t> keys, size_t* voxel_count) {
  std::vector<uint32_t> out(keys.size());
  if (voxel_count) *voxel_count = 0;
  if (keys.empty()) return out;
  const int bits = pack_keys(keys);
  if (bits <= kTableBits) {
    // A coarse grid (the outlier filter's 10 cm: some 10^4 voxels for 10^6
    // points): the occupied cells numbered in key order, as the sort would,
    // without sorting the points (1.5 M: 40 -> 10 ms).
    std::vector<uint32_t> number(size_t(1) << bits, 0);
    for (uint64_t k : keys) number[k] = 1;
    uint32_t voxels = 0;
    for (uint32_t& n : number) n = n ? voxels++ : 0;
    for (size_t i = 0; i < keys.size(); ++i) out[i] = number[keys[i]];
    if (voxel_count) *voxel_count = voxels;
    return out;
  }
  std::vector<std::pair<uint64_t, uint32_t>> sorted(keys.size());
  for (uint32_t i = 0; i < keys.size(); ++i) sorted[i] = {keys[i], i};
  std::vector<uint64_t>().swap(keys);
  radix_sort(sorted, bits);
  uint32_t voxel = 0;
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0 && sorted[i].first != sorted[i - 1].first) ++voxel;
    out[sorted[i].second] = voxel;
  }
  if (voxel_count) *voxel_count = voxel + 1;
  return out;
}

std::vector<uint32_t> voxel_assignment(const std::vector<Vec3>& points, float leaf,
                                       size_t* voxel_count) {
  const float inv = 1.0f / leaf;
  std::vector<uint64_t> keys(points.size());
  for (size_t i = 0; i < points.size(); ++i) keys[i] = voxel_key(points[i], inv);
  return voxel_numbers(std::move(keys), voxel_count);
}

std::vector<uint32_t> voxel_first_point(const std::vector<Vec3>& points, float leaf) {
  int bits = 0;
  auto keys = packed_keys(points, leaf, bits);
  // A voxel's points together, in any order.
  flag_sort(keys.data(), keys.size(), bits, threads_for(keys.size()));
  std::vector<uint32_t> out(points.size());
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    uint32_t first = keys[i].second;
    for (; j < keys.size() && keys[j].first == keys[i].first; ++j)
      first = std::min(first, keys[j].second);
    for (; i < j; ++i) out[keys[i].second] = first;
  }
  return out;
}

PointCloud voxel_downsample(const PointCloud& in, float leaf) {
  PointCloud out;
  if (in.empty()) return out;
  const auto keys = sorted_keys(in.positions, leaf);
  const bool normals = in.has_normals();
  out.positions.reserve(in.size() / 4);
  if (normals) out.normals.reserve(in.size() / 4);
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    Vec3d p = Vec3d::Zero(), n = Vec3d::Zero();
    for (; j < keys.size() && keys[j].first == keys[i].first; ++j) {
      p += in.positions[keys[j].second].cast<double>();
      if (normals) {
        // Average normals up to sign, so the two sides of a thin slab do not cancel.
        Vec3d nj = in.normals[keys[j].second].cast<double>();
        if (j > i && nj.dot(n) < 0) nj = -nj;
        n += nj;
      }
    }
    out.positions.push_back((p / double(j - i)).cast<float>());
    if (normals) {
      const double len = n.norm();
      out.normals.push_back(len > 0 ? Vec3((n / len).cast<float>()) : Vec3(0, 1, 0));
    }
    i = j;
  }
  return out;
}

}  // namespace holo
