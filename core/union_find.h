// Disjoint sets over 0..n-1 with path halving: the pieces of a mesh, the
// pieces of one wall. unite(a, b) makes b's root the root of both (callers
// that key results by root rely on it).
#pragma once

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace holo {

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) { parent_[find(a)] = find(b); }
  // The lower root becomes the root of both. For a mesh numbered in the
  // order its triangles use the vertices, each new vertex hangs straight
  // under its piece's old root, so finds stay one step deep (unite's
  // newest-root chains made the mesh's pieces 5x slower at 3 M triangles).
  void unite_low(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a < b) std::swap(a, b);
    parent_[a] = b;
  }

 private:
  std::vector<uint32_t> parent_;
};

}  // namespace holo
