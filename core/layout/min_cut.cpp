#include "min_cut.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

namespace holo {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_index_t, long,
                    boost::property<boost::vertex_color_t, boost::default_color_type,
                                    boost::property<boost::vertex_distance_t, long,
                                                    boost::property<boost::vertex_predecessor_t,
                                                                    Traits::edge_descriptor>>>>,
    boost::property<
        boost::edge_capacity_t, double,
        boost::property<boost::edge_residual_capacity_t, double,
                        boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

// An edge u -> v of capacity c and its reverse of capacity r.
void add(Graph& g, long u, long v, double c, double r) {
  auto cap = boost::get(boost::edge_capacity, g);
  auto rev = boost::get(boost::edge_reverse, g);
  const auto e = boost::add_edge(size_t(u), size_t(v), g).first;
  const auto f = boost::add_edge(size_t(v), size_t(u), g).first;
  cap[e] = c;
  cap[f] = r;
  rev[e] = f;
  rev[f] = e;
}

}  // namespace

std::vector<bool> min_cut_labels(const std::vector<double>& cost_in,
                                 const std::vector<double>& cost_out,
                                 const std::vector<Pair>& pairs) {
  const long n = long(cost_in.size()), s = n, t = n + 1;
  Graph g(size_t(n + 2));
  // Cutting s -> i puts i outside (pays cost_out); cutting i -> t puts it inside.
  for (long i = 0; i < n; ++i) {
    add(g, s, i, cost_out[size_t(i)], 0);
    add(g, i, t, cost_in[size_t(i)], 0);
  }
  for (const Pair& p : pairs) add(g, p.a, p.b, p.w, p.w);
  boost::boykov_kolmogorov_max_flow(g, size_t(s), size_t(t));
  const auto colour = boost::get(boost::vertex_color, g);
  std::vector<bool> inside(static_cast<size_t>(n), false);
  // The source's tree is black: those cells are on the inside of the cut.
  for (long i = 0; i < n; ++i)
    inside[size_t(i)] = boost::get(colour, size_t(i)) == boost::black_color;
  return inside;
}

}  // namespace holo
