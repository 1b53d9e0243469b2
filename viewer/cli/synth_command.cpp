// holorecon synth: a deterministic HoloLens-like scan with ground truth.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "error.h"
#include "io/atomic_file.h"
#include "synth/synth_room.h"

namespace holo::cli {

void add_synth_command(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  auto out = std::make_shared<std::string>();
  auto* cmd =
      app.add_subcommand("synth", "Write a synthetic HoloLens-like room scan and room.gt.json");
  cmd->add_option("--layout", o->layout,
                  "rect | l-shape | angled | pillars (fully seen); office | corridor | alcove "
                  "| hall (as real scans show rooms; hall: 9-10 x 14-16 m with two pilasters)")
      ->check(CLI::IsMember(holo::synth_all_layouts()))
      ->default_val("rect");
  cmd->add_option("--seed", o->seed, "random seed")->default_val(1);
  cmd->add_option("--session", o->session,
                  "0: the room's scan; K > 0: another session of the same room (another start "
                  "pose and yaw, coverage, surface noise and warp)")
      ->default_val(0);
  cmd->add_option("--triangles", o->target_triangles,
                  "about this many triangles (overrides --triangle-size)");
  cmd->add_option("--triangle-size", o->triangle_size, "m, grid step of the surfaces")
      ->default_val(0.07);
  cmd->add_option("--noise", o->noise, "m, Gaussian noise along normals")->default_val(0.003);
  cmd->add_option("--bias", o->bias, "m, amplitude of each surface's warp")->default_val(0.015);
  cmd->add_option("--tilt", o->max_tilt_deg, "deg, largest gravity tilt")->default_val(1.5);
  cmd->add_flag("!--no-furniture", o->furniture, "no tables, desks or cabinets");
  cmd->add_flag("!--no-holes", o->holes, "no unseen patches");
  cmd->add_flag("!--no-hallucinations", o->hallucinations, "no floating fragments");
  cmd->add_option("--out", *out, "scan path (.obj); the ground truth goes beside it as .gt.json")
      ->required();
  cmd->callback([o, out] {
    try {
      const SynthRoom room = synth_room(*o);
      std::filesystem::path path(*out);
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
      write_file_atomic(path.string(), mesh_to_obj(room.mesh));
      std::filesystem::path gt = path;
      gt.replace_extension(".gt.json");
      write_file_atomic(gt.string(), ground_truth_json(room.truth));
      std::printf(
          "holorecon synth: %s room, seed %u: %zu triangles in %zu groups, %zu walls, "
          "%zu objects\n  wrote %s and %s\n",
          o->layout.c_str(), o->seed, room.mesh.triangle_count(), room.mesh.group_names.size(),
          room.truth.walls.size(), room.truth.objects.size(), path.c_str(), gt.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "holorecon synth: %s\n", e.what());
      throw CLI::RuntimeError(kUsage);
    }
  });
}

}  // namespace holo::cli
