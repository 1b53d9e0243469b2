// A parameter set with one declaration of every kind (real, integer, choice,
// auto): what the params-reading harnesses read values into.
#pragma once

#include <cmath>

#include "params.h"

inline holo::ParamSet sample_params() {
  std::vector<holo::ParamDecl> d(4);
  d[0].id = "walls.distance";
  d[0].min = 0.005;
  d[0].max = 0.2;
  d[0].def = 0.03;
  d[1].id = "walls.iterations";
  d[1].integer = true;
  d[1].min = 10;
  d[1].max = 20000;
  d[1].def = 500;
  d[2].id = "walls.method";
  d[2].choices = {"pcl", "cgal"};
  d[3].id = "floor.floor_at";
  d[3].allows_auto = true;
  d[3].min = -10;
  d[3].max = 10;
  d[3].def = NAN;
  return holo::ParamSet(d);
}
