// Scene drawing (renderer.hpp).
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <list>
#include <stdexcept>
#include <string>
#include <vector>

namespace matmesh::viewer {
namespace {

// Outline of markers: the canvas background, mostly opaque, so a marker separates from the lines it
// sits on whatever their colour.
constexpr Color kMarkerOutline = Color::rgb8(20, 20, 24, 220);

void bindAttribute(GLuint vao, GLuint vbo, GLint components, GLuint divisor) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, components, GL_FLOAT, GL_FALSE, GLsizei(components * sizeof(float)), nullptr);
  glVertexAttribDivisor(0, divisor);
}

// A line segment instance: its two end points and their colours (line.vert.glsl's attributes).
struct SegmentInstance {
  glm::vec4 ends;
  glm::vec4 color0, color1;
};

void bindSegmentAttributes(GLuint vao, GLuint vbo) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  for (GLuint i = 0; i < 3; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, GLsizei(sizeof(SegmentInstance)),
                          reinterpret_cast<const void*>(i * sizeof(glm::vec4)));
    glVertexAttribDivisor(i, 1);
  }
}

glm::vec4 rgba(Color c) { return {c.r, c.g, c.b, c.a}; }

Color times(Color a, Color b) { return {a.r * b.r, a.g * b.g, a.b * b.b, a.a * b.a}; }

void setColor(Program& p, const char* name, Color c) { glUniform4f(p.uniform(name), c.r, c.g, c.b, c.a); }

}  // namespace

Renderer::Renderer()
    : line_("line.vert.glsl", "line.frag.glsl"),
      marker_("marker.vert.glsl", "marker.frag.glsl"),
      fill_("fill.vert.glsl", "fill.frag.glsl"),
      mesh_("fill.vert.glsl", "mesh.frag.glsl"),
      picture_("picture.vert.glsl", "picture.frag.glsl") {
  glGenVertexArrays(1, &empty_vao_);
}

Renderer::~Renderer() {
  for (auto& [name, b] : buffers_) {
    glDeleteVertexArrays(3, b.vao);
    glDeleteBuffers(3, b.vbo);
    if (b.mesh_vao) {
      glDeleteVertexArrays(1, &b.mesh_vao);
      const GLuint buffers[] = {b.mesh_vbo, b.mesh_ebo, b.color_buffer};
      glDeleteBuffers(3, buffers);
      glDeleteTextures(1, &b.color_texture);
    }
  }
  for (auto& [name, p] : pictures_) {
    glDeleteFramebuffers(1, &p.fbo);
    glDeleteTextures(1, &p.texture);
    glDeleteRenderbuffers(1, &p.stencil);
  }
  glDeleteVertexArrays(1, &empty_vao_);
}

template <class Local>
void Renderer::uploadTriangles(const Triangles& t, Buffers& b, const Local& local) {
  b.mesh_indices = GLsizei(3 * t.corners.size());
  if (t.empty()) return;
  if (!b.mesh_vao) {
    glGenVertexArrays(1, &b.mesh_vao);
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    b.mesh_vbo = buffers[0];
    b.mesh_ebo = buffers[1];
    b.color_buffer = buffers[2];
    glGenTextures(1, &b.color_texture);
    bindAttribute(b.mesh_vao, b.mesh_vbo, 2, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.mesh_ebo);  // recorded in the vertex array
  }
  std::vector<glm::vec2> nodes;
  nodes.reserve(t.nodes.size());
  for (Vec2 p : t.nodes) nodes.push_back(local(p));
  std::vector<std::uint8_t> colors;
  colors.reserve(4 * t.colors.size());
  for (const Color& c : t.colors)
    for (float v : {c.r, c.g, c.b, c.a})
      colors.push_back(std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)));
  glBindVertexArray(b.mesh_vao);
  glBindBuffer(GL_ARRAY_BUFFER, b.mesh_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(nodes.size() * sizeof(nodes[0])), nodes.data(), GL_STATIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(t.corners.size() * sizeof(t.corners[0])), t.corners.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_TEXTURE_BUFFER, b.color_buffer);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(colors.size()), colors.data(), GL_STATIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, b.color_texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, b.color_buffer);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void Renderer::drawTriangles(const Buffers& b, const Camera& camera, Color color, bool per_triangle) {
  setView(mesh_, b, camera);
  setColor(mesh_, "u_color", color);
  glUniform1i(mesh_.uniform("u_per_triangle"), per_triangle ? 1 : 0);
  glUniform1i(mesh_.uniform("u_colors"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, b.color_texture);
  glBindVertexArray(b.mesh_vao);
  if (!per_triangle) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glDrawElements(GL_TRIANGLES, b.mesh_indices, GL_UNSIGNED_INT, nullptr);
  if (!per_triangle) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void Renderer::upload(const Layer& layer, Buffers& b) {
  if (!b.vao[0]) {
    glGenVertexArrays(3, b.vao);
    glGenBuffers(3, b.vbo);
    bindSegmentAttributes(b.vao[0], b.vbo[0]);
    bindAttribute(b.vao[1], b.vbo[1], 2, 1);
    bindAttribute(b.vao[2], b.vbo[2], 2, 0);
  }
  const Box bounds = layer.bounds();
  b.origin = bounds.empty() ? Vec2{0.0} : 0.5 * (bounds.min + bounds.max);
  auto local = [&](Vec2 p) { return glm::vec2(p - b.origin); };

  std::vector<SegmentInstance> segments;
  for (const Polyline& pl : layer.lines) {
    const size_t n = pl.points.size();
    const bool colored = pl.colors.size() == n;
    auto add = [&](size_t i, size_t j) {
      const glm::vec4 white{1.0f};
      segments.push_back({{local(pl.points[i]), local(pl.points[j])},
                          colored ? rgba(pl.colors[i]) : white,
                          colored ? rgba(pl.colors[j]) : white});
    };
    if (n == 1) add(0, 0);  // a dot
    for (size_t i = 0; i + 1 < n; ++i) add(i, i + 1);
    if (pl.closed && n > 2) add(n - 1, 0);
  }
  std::vector<glm::vec2> markers;
  for (const Marker& m : layer.markers) markers.push_back(local(m.position));
  std::vector<glm::vec2> fill;
  b.ring_first.clear();
  b.ring_count.clear();
  b.ring_color.clear();
  std::vector<Box> ring_bounds;
  const bool separate = layer.ring_colors.size() == layer.fill_rings.size();
  for (size_t r = 0; r < layer.fill_rings.size(); ++r) {
    const auto& ring = layer.fill_rings[r];
    if (ring.size() < 3) continue;
    b.ring_first.push_back(GLint(fill.size()));
    b.ring_count.push_back(GLsizei(ring.size()));
    Box rb;
    for (Vec2 p : ring) {
      fill.push_back(local(p));
      rb.add(p);
    }
    if (separate) {
      b.ring_color.push_back(layer.ring_colors[r]);
      ring_bounds.push_back(rb);
    }
  }
  b.cover_first = GLint(fill.size());
  // One cover quad for the whole layer, or one per ring when each ring has its own colour.
  if (!separate && !b.ring_first.empty()) ring_bounds.push_back(bounds);
  for (const Box& c : ring_bounds)
    for (Vec2 p : {c.min, Vec2{c.max.x, c.min.y}, c.max, Vec2{c.min.x, c.max.y}}) fill.push_back(local(p));
  auto send = [](GLuint vbo, const auto& data) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(data[0])), data.data(), GL_STATIC_DRAW);
  };
  send(b.vbo[0], segments);
  send(b.vbo[1], markers);
  send(b.vbo[2], fill);
  b.segments = GLsizei(segments.size());
  b.markers = GLsizei(markers.size());
  uploadTriangles(layer.triangles, b, local);
  b.revision = layer.revision;
}

Renderer::Buffers& Renderer::buffersOf(const Layer& layer) {
  Buffers& b = buffers_[layer.name];
  if (b.revision != layer.revision) upload(layer, b);
  return b;
}

void Renderer::setView(Program& p, const Buffers& b, const Camera& camera) {
  p.use();
  const Vec2 offset = b.origin - camera.center();
  glUniform2f(p.uniform("u_offset"), float(offset.x), float(offset.y));
  glUniform1f(p.uniform("u_scale"), float(camera.scale()));
  glUniform2f(p.uniform("u_viewport"), float(camera.viewport().x), float(camera.viewport().y));
}

void Renderer::draw(const Scene& scene, const Camera& camera, Color background, float pixel_ratio) {
  GLint target = 0;  // the window's framebuffer, or OSMesa's: where the cached pictures are laid
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  const Vec2 vp = camera.viewport();
  glViewport(0, 0, GLsizei(vp.x), GLsizei(vp.y));
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glStencilMask(0xFF);
  glClearColor(background.r, background.g, background.b, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  // Alpha stays 1 over the opaque background: the read-back image is the picture on screen.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  const std::list<Layer>& layers = scene.layers();
  for (auto it = layers.begin(); it != layers.end();) {
    if (!it->cached) {
      drawLayer(scene, *it, camera, pixel_ratio);
      ++it;
      continue;
    }
    const auto end = std::find_if(it, layers.end(), [](const Layer& l) { return !l.cached; });
    drawPicture(scene, it, end, camera, pixel_ratio, GLuint(target));
    it = end;
  }
  glBindVertexArray(0);
}

void Renderer::drawPicture(const Scene& scene, std::list<Layer>::const_iterator first,
                           std::list<Layer>::const_iterator end, const Camera& camera, float pixel_ratio,
                           GLuint target) {
  Picture& p = pictures_[first->name];
  const Vec2 vp = camera.viewport();
  // The picture is the view grown by kPictureMargin pixels on every side, so a pan by whole pixels
  // reuses it shifted until it has moved by the margin.
  std::vector<double> key{camera.scale(), vp.x, vp.y, pixel_ratio};
  for (auto l = first; l != end; ++l) {
    const LayerStyle& s = l->style;
    const Layer* source = l->edges_of.empty() ? nullptr : scene.find(l->edges_of);
    key.insert(key.end(),
               {double(l->revision), double(source ? source->revision : 0), s.color.r, s.color.g, s.color.b,
                s.color.a, l->fade, s.line_width_px, s.marker_size_px, double(s.marker), double(s.visible)});
  }
  Vec2 shift = (camera.center() - p.center) * camera.scale();  // pixels, y up like the framebuffer's
  const bool whole =
      std::abs(shift.x - std::round(shift.x)) < 1e-3 && std::abs(shift.y - std::round(shift.y)) < 1e-3;
  if (key != p.key || !whole || std::max(std::abs(shift.x), std::abs(shift.y)) > kPictureMargin) {
    Camera grown = camera;
    grown.setViewport(vp + Vec2{2.0 * kPictureMargin});  // the same centre and scale
    const Vec2 size = grown.viewport();
    if (!p.fbo || p.width != int(size.x) || p.height != int(size.y)) {
      if (!p.fbo) {
        glGenFramebuffers(1, &p.fbo);
        glGenTextures(1, &p.texture);
        glGenRenderbuffers(1, &p.stencil);
      }
      p.width = int(size.x);
      p.height = int(size.y);
      glBindTexture(GL_TEXTURE_2D, p.texture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, p.width, p.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glBindTexture(GL_TEXTURE_2D, 0);
      glBindRenderbuffer(GL_RENDERBUFFER, p.stencil);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, p.width, p.height);
      glBindRenderbuffer(GL_RENDERBUFFER, 0);
      glBindFramebuffer(GL_FRAMEBUFFER, p.fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, p.texture, 0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, p.stencil);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("the renderer cannot draw into a " + std::to_string(p.width) + "x" +
                                 std::to_string(p.height) + " texture");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, p.fbo);
    glViewport(0, 0, p.width, p.height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // The renderer's blending over transparent black leaves colours premultiplied by their alpha.
    for (auto l = first; l != end; ++l) drawLayer(scene, *l, grown, pixel_ratio);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, GLsizei(vp.x), GLsizei(vp.y));
    p.key = std::move(key);
    p.center = camera.center();
    shift = Vec2{0.0};
  }
  picture_.use();
  glUniform1i(picture_.uniform("u_picture"), 0);
  glUniform2i(picture_.uniform("u_offset"), kPictureMargin + int(std::lround(shift.x)),
              kPictureMargin + int(std::lround(shift.y)));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, p.texture);
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::drawLayer(const Scene& scene, const Layer& layer, const Camera& camera, float pixel_ratio) {
  if (!layer.style.visible || layer.fade <= 0.0f) return;
  LayerStyle s = layer.style;
  s.color.a *= layer.fade;
  if (!layer.edges_of.empty()) {
    const Layer* source = scene.find(layer.edges_of);
    if (source && !source->triangles.empty()) drawTriangles(buffersOf(*source), camera, s.color, false);
  }
  if (layer.empty()) return;
  const Buffers& b = buffersOf(layer);

  if (!b.ring_first.empty()) {
    setView(fill_, b, camera);
    glBindVertexArray(b.vao[2]);
    glEnable(GL_STENCIL_TEST);
    // Stencil pass (flip under every fan), then a cover pass that paints where the stencil is odd
    // and clears it again, leaving the stencil clear for the next ring or layer.
    auto fillPass = [&](const GLint* first, const GLsizei* count, GLsizei rings, GLint cover, Color c) {
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
      glMultiDrawArrays(GL_TRIANGLE_FAN, first, count, rings);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
      glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
      setColor(fill_, "u_color", c);
      glDrawArrays(GL_TRIANGLE_FAN, cover, 4);
    };
    if (b.ring_color.empty()) {
      fillPass(b.ring_first.data(), b.ring_count.data(), GLsizei(b.ring_first.size()), b.cover_first,
               s.color);
    } else {
      for (size_t r = 0; r < b.ring_first.size(); ++r)
        fillPass(&b.ring_first[r], &b.ring_count[r], 1, b.cover_first + GLint(4 * r),
                 times(s.color, b.ring_color[r]));
    }
    glDisable(GL_STENCIL_TEST);
  }
  if (b.mesh_indices > 0) drawTriangles(b, camera, s.color, true);
  if (b.segments > 0) {
    setView(line_, b, camera);
    glUniform1f(line_.uniform("u_half_width"), 0.5f * s.line_width_px * pixel_ratio);
    setColor(line_, "u_color", s.color);
    glBindVertexArray(b.vao[0]);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, b.segments);
  }
  if (b.markers > 0) {
    setView(marker_, b, camera);
    glUniform1f(marker_.uniform("u_radius"), 0.5f * s.marker_size_px * pixel_ratio);
    glUniform1i(marker_.uniform("u_shape"), int(s.marker));
    setColor(marker_, "u_color", s.color);
    setColor(marker_, "u_outline", kMarkerOutline);
    glBindVertexArray(b.vao[1]);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, b.markers);
  }
}

}  // namespace matmesh::viewer
