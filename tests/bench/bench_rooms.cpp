#include "bench_rooms.h"
#include "stages/downsample_stage.h"
#include "stages/import_stage.h"
#include "stages/objects_stage.h"

#include <filesystem>
#include <map>

#include "import/import.h"
#include "io/atomic_file.h"
#include "io/read_file.h"
#include "synth/synth_room.h"

namespace holo::bench {

const std::string& room_file(size_t triangles) {
  static std::map<size_t, std::string> files;
  auto& f = files[triangles];
  if (f.empty()) {
    const auto dir = std::filesystem::temp_directory_path() / "holorecon-bench";
    std::filesystem::create_directories(dir);
    f = (dir / ("room-" + std::to_string(triangles) + ".obj")).string();
    if (!std::filesystem::exists(f)) {
      SynthOptions o;
      o.layout = "l-shape";
      o.target_triangles = triangles;
      write_file_atomic(f, mesh_to_obj(synth_room(o).mesh));
    }
  }
  return f;
}

const std::string& room_file_lf(size_t triangles) {
  static std::map<size_t, std::string> files;
  auto& f = files[triangles];
  if (f.empty()) {
    f = room_file(triangles) + ".lf.obj";
    if (!std::filesystem::exists(f)) {
      std::string text = read_file_bytes(room_file(triangles));
      std::erase(text, '\r');
      write_file_atomic(f, text);
    }
  }
  return f;
}

Pipeline& room_pipeline(size_t triangles, const std::string& through_stage) {
  static std::map<size_t, std::unique_ptr<Pipeline>> pipes;
  auto& p = pipes[triangles];
  if (!p) {
    p = std::make_unique<Pipeline>();
    p->set_scan_path(room_file(triangles));
  }
  p->run_until(Pipeline::stage_index(through_stage));
  return *p;
}

void stage_bench(benchmark::State& st, const std::string& stage,
                 const std::vector<std::pair<std::string, std::string>>& sets) {
  const size_t n = size_t(st.range(0));
  const int idx = Pipeline::stage_index(stage);
  Pipeline& p = room_pipeline(n, Pipeline::stage_id(idx - 1));
  std::vector<std::pair<std::string, double>> saved;
  for (const auto& [id, v] : sets) {
    saved.emplace_back(id, p.params().get(id));
    p.set_param(id, v);
  }
  for (auto _ : st) {
    p.invalidate_from(idx);
    p.run_until(idx);
  }
  st.counters["triangles"] = double(p.get<ImportOut>().scan().mesh.triangle_count());
  if (p.done(Pipeline::stage_index("downsample")))
    st.counters["points"] = double(p.get<DownsampleOut>().cloud.size());
  if (p.done(Pipeline::stage_index("objects")))
    st.counters["objects"] = double(p.get<ObjectsOut>().objects.size());
  for (const auto& [id, v] : saved) p.set_param(id, v);
}

}  // namespace holo::bench
