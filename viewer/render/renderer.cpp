#include "renderer.h"

#include <algorithm>

#include "error.h"
#include "gl_api.h"
#include "ids.h"
#include "shader_sources.h"

namespace holo::view {

std::optional<Eigen::Vector2d> to_pixels(const ViewState& v, const Vec3d& p) {
  const Eigen::Vector4f c =
      v.projection * v.view * Eigen::Vector4f(float(p.x()), float(p.y()), float(p.z()), 1.0f);
  if (c.w() <= 1e-6f) return std::nullopt;
  return Eigen::Vector2d((c.x() / c.w() * 0.5 + 0.5) * v.width,
                         (0.5 - c.y() / c.w() * 0.5) * v.height);
}

using namespace holo::gl;

namespace {

GLuint compile(GLenum type, const std::string& name) {
  const auto& src = shader_sources();
  const auto it = src.find(name);
  if (it == src.end()) throw Error("shader " + name + " is not embedded");
  const GLuint s = glCreateShader(type);
  const char* text = it->second.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error("shader " + name + ": " + log);
  }
  return s;
}

GLuint link(const std::string& vs, const std::string& fs) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw Error("program " + vs + "+" + fs + ": " + log);
  }
  return p;
}

}  // namespace

struct Renderer::Programs {
  GLuint mesh = link("mesh.vert", "mesh.frag");
  GLuint unlit = link("unlit.vert", "unlit.frag");
  GLuint pick = link("pick.vert", "pick.frag");
  ~Programs() {
    glDeleteProgram(mesh);
    glDeleteProgram(unlit);
    glDeleteProgram(pick);
  }
};

struct Renderer::Gpu {
  GLuint vao = 0, vbo[3] = {0, 0, 0}, ibo = 0;
  GLsizei count = 0;       // indices, or vertices when there are none
  GLsizei edge_count = 0;  // DrawItem::edges, after the indices in the same buffer
  uint64_t version = 0;
  ~Gpu() {
    glDeleteBuffers(3, vbo);
    glDeleteBuffers(1, &ibo);
    glDeleteVertexArrays(1, &vao);
  }
  void upload(const DrawItem& it) {
    if (!vao) {
      glGenVertexArrays(1, &vao);
      glGenBuffers(3, vbo);
      glGenBuffers(1, &ibo);
    }
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(it.positions.size() * sizeof(Vec3)),
                 it.positions.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
    if (!it.normals.empty()) {
      glBindBuffer(GL_ARRAY_BUFFER, vbo[1]);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(it.normals.size() * sizeof(Vec3)), it.normals.data(),
                   GL_STATIC_DRAW);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
    } else {
      glDisableVertexAttribArray(1);
      glVertexAttrib4f(1, 0, 1, 0, 0);
    }
    glBindBuffer(GL_ARRAY_BUFFER, vbo[2]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(it.colors.size() * sizeof(Rgba)), it.colors.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Rgba), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    std::vector<uint32_t> all = it.indices;
    all.insert(all.end(), it.edges.begin(), it.edges.end());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(all.size() * 4), all.data(), GL_STATIC_DRAW);
    count = GLsizei(it.indices.empty() ? it.positions.size() : it.indices.size());
    edge_count = it.indices.empty() ? 0 : GLsizei(it.edges.size());
    version = it.version;
    glBindVertexArray(0);
  }
};

Renderer::Renderer()
    : programs_(std::make_unique<Programs>()), target_(std::make_unique<RenderTarget>()) {}

Renderer::~Renderer() {
  gpu_.clear();
  programs_.reset();
  target_.reset();
  cache_.reset();
}

size_t Renderer::set_scene(Scene scene) {
  size_t uploaded = 0;
  std::map<std::string, std::unique_ptr<Gpu>> next;
  for (const DrawItem& it : scene.items) {
    auto found = gpu_.find(it.key);
    std::unique_ptr<Gpu> g;
    if (found != gpu_.end()) g = std::move(found->second);
    if (!g) g = std::make_unique<Gpu>();
    if (g->version != it.version || g->count == 0) {
      g->upload(it);
      ++uploaded;
    }
    next[it.key] = std::move(g);
  }
  gpu_ = std::move(next);  // items gone from the scene free their buffers
  // A changed scene needs a redraw even if nothing was uploaded (items hidden).
  bool changed = uploaded || scene.items.size() != scene_.items.size();
  for (size_t i = 0; !changed && i < scene.items.size(); ++i)
    if (scene.items[i].key != scene_.items[i].key) changed = true;
  if (changed) dirty_ = cache_dirty_ = true;
  scene_ = std::move(scene);
  uploads_ += uploaded;
  return uploaded;
}

void Renderer::set_highlight(const std::string& id) {
  if (id == highlight_) return;
  highlight_ = id;
  dirty_ = cache_dirty_ = true;
}

void Renderer::set_view(const ViewState& v) {
  if (!(v == view_)) dirty_ = cache_dirty_ = true;
  view_ = v;
}

namespace {
void set_common(GLuint prog, const ViewState& v, const Scene& s) {
  const Eigen::Matrix4f vp = v.projection * v.view;
  glUniformMatrix4fv(glGetUniformLocation(prog, "u_view_projection"), 1, GL_FALSE, vp.data());
  // The cutaway plane: above floor + height, along the floor's normal.
  float clip[4] = {0, 0, 0, -1};
  if (v.cutaway && s.has_floor) {
    clip[0] = float(s.floor.normal.x());
    clip[1] = float(s.floor.normal.y());
    clip[2] = float(s.floor.normal.z());
    clip[3] = float(s.floor.d) - v.cutaway_height;
  }
  glUniform4f(glGetUniformLocation(prog, "u_clip"), clip[0], clip[1], clip[2], clip[3]);
}
}  // namespace

void Renderer::draw_item(const DrawItem& it, bool ids, bool surfaces) {
  const auto found = gpu_.find(it.key);
  if (found == gpu_.end() || found->second->count == 0) return;
  // Grid, axes and outlines are not pickable; the scan and unlabelled points
  // only give depth (id 0) when asked for.
  if (ids && !item_ids_ && it.segment.empty() && (!surfaces || it.kind == DrawItem::Kind::kLines))
    return;
  const Gpu& g = *found->second;
  const GLenum mode = it.kind == DrawItem::Kind::kTriangles ? GL_TRIANGLES
                      : it.kind == DrawItem::Kind::kLines   ? GL_LINES
                                                            : GL_POINTS;
  const GLuint prog =
      ids ? programs_->pick
          : (it.kind == DrawItem::Kind::kTriangles ? programs_->mesh : programs_->unlit);
  glUseProgram(prog);
  set_common(prog, view_, scene_);
  glUniform1f(glGetUniformLocation(prog, "u_point_size"), it.point_size);
  if (ids) {
    const uint32_t id = item_ids_ ? uint32_t(&it - scene_.items.data() + 1)
                                  : uint32_t(scene_.pick_index(it.segment) + 1);
    glUniform4f(glGetUniformLocation(prog, "u_id_color"), float(id & 255) / 255.0f,
                float((id >> 8) & 255) / 255.0f, float((id >> 16) & 255) / 255.0f, 1.0f);
  } else {
    glUniform1f(glGetUniformLocation(prog, "u_alpha"), 1.0f);
    glUniform1i(glGetUniformLocation(prog, "u_highlight"),
                !highlight_.empty() && it.segment == highlight_ ? 1 : 0);
    if (prog == programs_->mesh) {
      glUniform4f(glGetUniformLocation(prog, "u_tint"), 1, 1, 1, 0);
      glUniform1i(glGetUniformLocation(prog, "u_flat"), it.flat ? 1 : 0);
      const GLint eye = glGetUniformLocation(prog, "u_eye");
      glUniform3f(eye, view_.eye.x(), view_.eye.y(), view_.eye.z());
    }
  }
  glBindVertexArray(g.vao);
  const bool edges = mode == GL_TRIANGLES && it.wireframe && !ids;
  if (edges) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  if (!it.indices.empty())
    glDrawElements(mode, g.count, GL_UNSIGNED_INT, nullptr);
  else
    glDrawArrays(mode, 0, g.count);
  if (edges) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glUniform4f(glGetUniformLocation(prog, "u_tint"), 0.35f, 0.35f, 0.35f, 1);
    if (g.edge_count > 0)
      glDrawElements(GL_LINES, g.edge_count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(uintptr_t(g.count) * 4));
    else
      glDrawElements(mode, g.count, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
}

void Renderer::draw_items(bool ids, bool surfaces) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glDisable(GL_CULL_FACE);
  // Opaque first, ghosts after with blending and no depth writes.
  for (int pass = 0; pass < 2; ++pass) {
    const bool ghosts = pass == 1;
    if (ghosts && !ids) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
    }
    for (const DrawItem& it : scene_.items)
      if (it.ghost == ghosts) draw_item(it, ids, surfaces);
    if (ghosts && !ids) {
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
    }
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

bool Renderer::draw(bool force) {
  if (!dirty_ && !force) return false;
  glViewport(0, 0, view_.width, view_.height);
  glClearColor(0.97f, 0.97f, 0.96f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_items(false);
  dirty_ = false;
  return true;
}

bool Renderer::draw_cached() {
  GLint into = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &into);
  if (!cache_) cache_ = std::make_unique<RenderTarget>();
  const bool redraw =
      cache_dirty_ || cache_->width() != view_.width || cache_->height() != view_.height;
  if (redraw) {
    cache_->bind(view_.width, view_.height);
    draw(true);
    cache_dirty_ = false;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, cache_->framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(into));
  glBlitFramebuffer(0, 0, view_.width, view_.height, 0, 0, view_.width, view_.height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(into));
  glViewport(0, 0, view_.width, view_.height);
  return redraw;
}

void Renderer::bind_target() {
  target_->bind(view_.width, view_.height);
}

Image Renderer::render_image() {
  bind_target();
  draw(true);
  Image img{view_.width, view_.height, target_->read_rgba()};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

namespace {
// The id pass's pixels back to ids (scene.ids index + 1, 0 for the background).
std::vector<uint32_t> ids_of(const std::vector<uint8_t>& px) {
  std::vector<uint32_t> ids(px.size() / 4);
  for (size_t i = 0; i < ids.size(); ++i)
    ids[i] = uint32_t(px[4 * i]) | uint32_t(px[4 * i + 1]) << 8 | uint32_t(px[4 * i + 2]) << 16;
  return ids;
}
}  // namespace

void Renderer::draw_id_pass(bool surfaces) {
  bind_target();
  glViewport(0, 0, view_.width, view_.height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_items(true, surfaces);
  dirty_ = true;  // the id pass overwrote what was on screen
}

std::vector<uint32_t> Renderer::render_ids(bool surfaces) {
  draw_id_pass(surfaces);
  const std::vector<uint8_t> px = target_->read_rgba();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ids_of(px);
}

std::vector<uint32_t> Renderer::render_item_ids() {
  item_ids_ = true;
  draw_id_pass(true);
  item_ids_ = false;
  const std::vector<uint8_t> px = target_->read_rgba();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ids_of(px);
}

std::vector<uint32_t> Renderer::render_ids_near(int x, int y, int r, bool surfaces) {
  glEnable(GL_SCISSOR_TEST);  // the clear and the draw stay within the block
  glScissor(x - r, view_.height - 1 - (y + r), 2 * r + 1, 2 * r + 1);
  draw_id_pass(surfaces);
  glDisable(GL_SCISSOR_TEST);
  return ids_of(target_->read_rgba(x, y, r));
}

std::string Renderer::pick(int x, int y) {
  if (x < 0 || y < 0 || x >= view_.width || y >= view_.height) return "";
  // A small object is hard to hit exactly and a miss lands on the wall
  // behind it: an object within a few pixels of the click wins, nearest first.
  constexpr int kReach = 6;
  const std::vector<uint32_t> ids = render_ids_near(x, y, kReach, false);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  auto id_at = [&](int px, int py) -> std::string {
    if (px < 0 || py < 0 || px >= view_.width || py >= view_.height) return "";
    const uint32_t id =
        ids[size_t(py - y + kReach) * size_t(2 * kReach + 1) + size_t(px - x + kReach)];
    return id == 0 || id > scene_.ids.size() ? "" : scene_.ids[id - 1];
  };
  const std::string hit = id_at(x, y);
  if (id_kind(hit) == IdKind::kObject) return hit;
  std::string best;
  int best_d2 = kReach * kReach + 1;
  for (int dy = -kReach; dy <= kReach; ++dy)
    for (int dx = -kReach; dx <= kReach; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 >= best_d2) continue;
      const std::string near = id_at(x + dx, y + dy);
      if (id_kind(near) == IdKind::kObject) best = near, best_d2 = d2;
    }
  return best.empty() ? hit : best;
}

std::optional<Vec3> Renderer::pick_point(int x, int y) {
  if (x < 0 || y < 0 || x >= view_.width || y >= view_.height) return std::nullopt;
  // Points leave gaps between them: the nearest pixel drawn within a few.
  constexpr int kReach = 4;
  render_ids_near(x, y, kReach, true);  // the id pass draws the scene's surfaces, with depth
  const std::vector<float> depth = target_->read_depth(x, y, kReach);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  int best = -1, best_d2 = 1 << 30;
  for (int dy = -kReach; dy <= kReach; ++dy)
    for (int dx = -kReach; dx <= kReach; ++dx) {
      const int k = (dy + kReach) * (2 * kReach + 1) + dx + kReach;
      if (depth[size_t(k)] < 1.0f && dx * dx + dy * dy < best_d2)
        best = k, best_d2 = dx * dx + dy * dy;
    }
  if (best < 0) return std::nullopt;
  const int px = x + best % (2 * kReach + 1) - kReach, py = y + best / (2 * kReach + 1) - kReach;
  const Eigen::Vector4f ndc(2 * (float(px) + 0.5f) / float(view_.width) - 1,
                            1 - 2 * (float(py) + 0.5f) / float(view_.height),
                            2 * depth[size_t(best)] - 1, 1);
  const Eigen::Vector4f w = (view_.projection * view_.view).inverse() * ndc;
  return Vec3(w.head<3>() / w.w());
}

ViewState framed_view(const Scene& scene, Camera::Preset preset, int width, int height) {
  Camera cam;
  cam.set_preset(preset);
  const float aspect = float(width) / float(std::max(height, 1));
  if (scene.bounds.valid()) cam.fit(scene.bounds, aspect);
  ViewState v;
  v.view = cam.view();
  v.projection = cam.projection(aspect);
  v.eye = cam.eye();
  v.width = width;
  v.height = height;
  return v;
}

}  // namespace holo::view
