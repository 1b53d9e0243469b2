// holorecon align A B --out T.json: the move that takes scan A's coordinates
// to scan B's (two sessions of one room), as {"yaw_deg", "translation"}.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "io/atomic_file.h"
#include "pipeline.h"
#include "registration/scan_alignment.h"

namespace holo::cli {
namespace {

struct AlignArgs {
  std::string a, b, out;
  Settings settings;
  bool quiet = false;
};

// Whether `out` is the same file as one of the scans (writing it would destroy that scan).
bool is_a_scan(const AlignArgs& args) {
  std::error_code ec;
  for (const std::string& scan : {args.a, args.b})
    if (std::filesystem::equivalent(args.out, scan, ec)) return true;
  return false;
}

int run_align(const AlignArgs& args) {
  if (is_a_scan(args)) {
    std::fprintf(stderr, "holorecon: --out %s is one of the scans: it would be overwritten\n",
                 args.out.c_str());
    return kUsage;
  }
  Pipeline pa, pb;
  for (Pipeline* p : {&pa, &pb})
    if (const int st = configure(*p, args.settings); st != kOk) return st;
  pa.set_scan_path(args.a);
  pb.set_scan_path(args.b);
  const int last = Pipeline::stage_index("floor");
  for (Pipeline* p : {&pa, &pb})
    if (const int st = run_stages(*p, last, true); st != kOk) return st;
  return exit_on_error(kStageFailed, [&] {
    const ScanAlignment s = align_scans(pa, pb);
    const Vec3d& t = s.move.translation;
    const nlohmann::json j = {
        {"yaw_deg", s.move.yaw_deg},
        {"translation", {t.x(), t.y(), t.z()}},
        {"convention",
         "x' = x cos(yaw) + z sin(yaw) + tx, y' = y + ty, z' = z cos(yaw) - x sin(yaw) + tz: "
         "scan A's coordinates to scan B's"},
        {"a", args.a},
        {"b", args.b},
        {"fit", {{"rms_m", s.rms}, {"inlier_share", s.inlier_share}}}};
    write_file_atomic(args.out, j.dump(1) + "\n");
    if (!args.quiet)
      std::printf(
          "holorecon align: %s -> %s: yaw %.3f deg, translation (%.3f, %.3f, %.3f) m; %.0f %% "
          "of A's walls within 5 cm of B's (rms %.3f m)\n  wrote %s\n",
          args.a.c_str(), args.b.c_str(), s.move.yaw_deg, t.x(), t.y(), t.z(), 100 * s.inlier_share,
          s.rms, args.out.c_str());
    return int(kOk);
  });
}

}  // namespace

void add_align_command(CLI::App& app) {
  auto args = std::make_shared<AlignArgs>();
  auto* cmd = app.add_subcommand(
      "align", "Bring two scans of one room into one frame: the move from A's to B's coordinates");
  cmd->add_option("a", args->a, "scan A (moved onto B)")->required();
  cmd->add_option("b", args->b, "scan B")->required();
  cmd->add_option("--out", args->out, "T.json: {\"yaw_deg\", \"translation\": [x, y, z]}")
      ->required();
  cmd->add_option("--set", args->settings.sets, "override a parameter of both runs (repeatable)");
  cmd->add_flag("-q,--quiet", args->quiet, "print only errors");
  cmd->callback([args] { throw CLI::RuntimeError(run_align(*args)); });
}

}  // namespace holo::cli
