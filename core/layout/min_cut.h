// Binary labelling by a minimum s-t cut (Boost Graph's Boykov-Kolmogorov
// max-flow): the labels minimising
//   sum_i (inside_i ? cost_in[i] : cost_out[i]) + sum_(i, j, w) w [inside_i != inside_j].
#pragma once

#include <tuple>
#include <vector>

namespace holo {

struct Pair {
  int a, b;
  double w;  // paid when a and b get different labels
};

std::vector<bool> min_cut_labels(const std::vector<double>& cost_in,
                                 const std::vector<double>& cost_out,
                                 const std::vector<Pair>& pairs);

}  // namespace holo
