// layout_score: how the layout does on every annotated real scan, and the
// leave-one-out table the layout issue asks for.
//
//   layout_score [--set id=value]...            one row per scan: IoU, corner F1, area
//   --seeds 1,2,3: every score the mean over these sample.seed draws (the
//       layout changes with the draw as much as with most parameters)
//   layout_score --grid id=v1,v2,... [--grid ...] [--set ...]
//       every combination of the grid's values on every scan (each one's
//       mean); then, for each scan, the combination that scores best on the
//       scans of the *other* spaces (folders: one room's sessions are held out
//       together; merit: IoU + F1), and that scan's score with it: the score
//       a scan of a room nobody tuned for would get.
//
// A tool, not a test: it reads ../shared/data (absent: it says so and exits 0)
// and takes minutes with a grid. One Pipeline per scan, so the stages before
// the first one a grid parameter belongs to run once.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"
#include "pipeline.h"
#include "polygon2d.h"
#include "stages/layout_stage.h"
#include "testing/real_scans.h"
#include "testing/test_support.h"

using namespace holo;
using namespace holo::testing;

namespace {

struct Axis {
  std::string id;
  std::vector<std::string> values;
};

struct Score {
  double iou = 0, f1 = 0, area = 0;
  bool failed = false;
  double merit() const { return failed ? 0 : 0.5 * (iou + f1); }
};

using Sets = std::vector<std::pair<std::string, std::string>>;

Axis parse_axis(const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos) throw Error("--grid wants id=v1,v2,...: " + arg);
  Axis a{arg.substr(0, eq), {}};
  std::stringstream ss(arg.substr(eq + 1));
  for (std::string v; std::getline(ss, v, ',');) a.values.push_back(v);
  return a;
}

// Every combination of the axes' values (the first axis slowest).
std::vector<Sets> combinations(const std::vector<Axis>& axes) {
  std::vector<Sets> out{{}};
  for (const Axis& a : axes) {
    std::vector<Sets> next;
    for (const Sets& s : out)
      for (const std::string& v : a.values) {
        Sets t = s;
        t.emplace_back(a.id, v);
        next.push_back(t);
      }
    out = next;
  }
  return out;
}

std::string describe(const Sets& s) {
  std::string d;
  for (const auto& [id, v] : s) d += (d.empty() ? "" : " ") + id + "=" + v;
  return d.empty() ? "defaults" : d;
}

Score score(Pipeline& p, const std::string& file, const Sets& base, const Sets& combo) {
  for (const auto& [id, v] : base) p.set_param(id, v);
  for (const auto& [id, v] : combo) p.set_param(id, v);
  Score s;
  try {
    p.run_until(Pipeline::stage_index("layout"));
    const OutlineScore o = score_against_annotation(p, annotation(file));
    s = {o.iou, o.f1(), signed_area(p.get<LayoutOut>().polygon)};
  } catch (const Error& e) {
    std::fprintf(stderr, "%s (%s): %s\n", file.c_str(), describe(combo).c_str(), e.what());
    s.failed = true;
  }
  return s;
}

void print_row(const std::string& file, const Score& s, const std::string& extra = "") {
  std::printf("%-62s %s IoU %.3f  F1 %.2f  %6.1f m2 (drawn %.1f)%s\n", file.c_str(),
              s.failed ? "FAILED" : "      ", s.iou, s.f1, s.area,
              annotation(file)["area_m2"].get<double>(), extra.c_str());
}

// The folder a scan lies in: one space (the thesis room's three sessions,
// the booth's three files) is held out whole, or its other files would vote
// for what suits it.
std::string space_of(const std::string& file) {
  return file.substr(0, file.find('/'));
}

// A grid value that reads as the number `def`.
bool same_number(const std::string& text, double def) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == 0 && std::abs(v - def) < 1e-9;
}

// How many of a combination's values are their parameter's declared default.
// Where the other spaces cannot tell combinations apart (a rule none of them
// needs), the held-out scan gets the defaults, the rule as designed, not
// whichever combination the grid happens to list first.
int at_default(const Sets& sets) {
  int n = 0;
  for (const auto& [id, value] : sets)
    for (const ParamDecl& d : Pipeline::all_params())
      if (d.id == id && (value == d.format(d.def) || same_number(value, d.def))) ++n;
  return n;
}

// Each combination's mean over every scan; then, for each scan, the
// combination best on the scans of other spaces, and its score there.
void leave_one_out(const std::vector<std::string>& files, const std::vector<Sets>& combos,
                   const std::vector<std::vector<Score>>& table) {
  std::printf("\nper combination, mean over all %zu scans:\n", files.size());
  for (size_t c = 0; c < combos.size(); ++c) {
    double iou = 0, f1 = 0;
    for (size_t f = 0; f < files.size(); ++f)
      iou += table[f][c].iou / double(files.size()), f1 += table[f][c].f1 / double(files.size());
    std::printf("  IoU %.3f  F1 %.2f  %s\n", iou, f1, describe(combos[c]).c_str());
  }
  std::printf("\nleave-one-space-out (%zu combinations):\n", combos.size());
  double iou = 0, f1 = 0;
  for (size_t held = 0; held < files.size(); ++held) {
    size_t best = 0;
    double best_merit = -1;
    for (size_t c = 0; c < combos.size(); ++c) {
      double m = 0;
      for (size_t f = 0; f < files.size(); ++f)
        if (space_of(files[f]) != space_of(files[held])) m += table[f][c].merit();
      const bool tie = std::abs(m - best_merit) <= 1e-9;
      if ((!tie && m > best_merit) || (tie && at_default(combos[c]) > at_default(combos[best])))
        best_merit = m, best = c;
    }
    const Score& s = table[held][best];
    print_row(files[held], s, "  with " + describe(combos[best]));
    iou += s.iou / double(files.size()), f1 += s.f1 / double(files.size());
  }
  std::printf("mean held-out IoU %.3f, corner F1 %.2f\n", iou, f1);
}

}  // namespace

int main(int argc, char** argv) {
  Sets base;
  std::vector<Axis> axes;
  std::string only;
  std::vector<std::string> seeds = {""};  // "": the default seed
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], arg = argv[i + 1];
    if (flag == "--set") {
      const size_t eq = arg.find('=');
      base.emplace_back(arg.substr(0, eq), eq == std::string::npos ? "" : arg.substr(eq + 1));
    } else if (flag == "--grid") {
      axes.push_back(parse_axis(arg));
    } else if (flag == "--only") {
      only = arg;
    } else if (flag == "--seeds") {
      seeds = parse_axis("sample.seed=" + arg).values;
    } else {
      std::fprintf(
          stderr,
          "usage: layout_score [--set id=v]... [--grid id=v1,v2]... [--seeds 1,2,3] [--only s]\n");
      return 2;
    }
  }
  std::vector<std::string> files;
  for (const std::string& f : annotated_scans())
    if (!shared_data(f).empty() && f.find(only) != std::string::npos) files.push_back(f);
  if (files.empty()) {
    std::printf("no annotated scans in ../shared/data: nothing to score\n");
    return 0;
  }
  const std::vector<Sets> combos = combinations(axes);
  std::vector<std::vector<Score>> table(files.size());
  double iou = 0, f1 = 0;
  for (size_t f = 0; f < files.size(); ++f) {
    auto p = std::make_unique<Pipeline>();
    p->set_scan_path(shared_data(files[f]));
    table[f].assign(combos.size(), Score{});
    for (const std::string& seed : seeds) {
      Sets with_seed = base;
      if (!seed.empty()) with_seed.emplace_back("sample.seed", seed);
      for (size_t c = 0; c < combos.size(); ++c) {
        const Score s = score(*p, files[f], with_seed, combos[c]);
        Score& t = table[f][c];
        const double w = 1.0 / double(seeds.size());
        t.iou += w * s.iou, t.f1 += w * s.f1, t.area += w * s.area;
        t.failed = t.failed || s.failed;
      }
    }
    if (combos.size() == 1) print_row(files[f], table[f][0]);
    iou += table[f][0].iou / double(files.size()), f1 += table[f][0].f1 / double(files.size());
  }
  if (combos.size() == 1)
    std::printf("mean IoU %.3f, corner F1 %.2f over %zu scans\n", iou, f1, files.size());
  else
    leave_one_out(files, combos, table);
  return 0;
}
