// The OpenGL 3.3 core renderer of a Scene: layers bottom first, each as its fill (stencil even-odd, all
// rings together or each ring alone in its own colour), its triangles (indexed, a colour per triangle
// from a buffer texture), then its lines (instanced capsule quads, anti-aliased in the fragment shader,
// coloured per point), then its markers. A layer that draws another's triangle edges (Layer::edges_of)
// draws that layer's buffers again as lines (glPolygonMode), so a wireframe costs no upload of its own.
// A run of layers marked `cached` (a mesh of 10^5 triangles, which a software rasteriser takes a tenth
// of a second to draw) is drawn into a texture once and the texture laid over the frame while the
// layers, their styles and the zoom stay the same; the texture is larger than the view, so a pan by whole
// pixels only shifts it until it has moved by its margin; a zoom draws them again.
// Geometry is uploaded once per layer revision, relative to the layer's own origin so float keeps the
// precision of far-from-zero coordinates; colour, width and visibility are uniforms, so changing them
// costs nothing. Needs a current GL 3.3 core context for its whole life.
#pragma once

#include <string>
#include <unordered_map>

#include "render/gl.hpp"
#include "render/program.hpp"
#include "scene/scene.hpp"

namespace matmesh::viewer {

class Renderer {
 public:
  /// Compiles the shaders; throws std::runtime_error with the driver's log if one fails.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Clears the bound framebuffer (colour and stencil) to `background` and draws the visible layers
  /// of `scene` through `camera`, whose viewport is the framebuffer size in pixels. `pixel_ratio`
  /// (default 1) multiplies the layers' widths and marker sizes, which are in logical pixels.
  void draw(const Scene& scene, const Camera& camera, Color background, float pixel_ratio = 1.0f);

 private:
  struct Buffers {
    std::uint64_t revision = 0;
    Vec2 origin{0.0};
    GLuint vao[3] = {0, 0, 0};  // lines, markers, fill
    GLuint vbo[3] = {0, 0, 0};
    GLsizei segments = 0;
    GLsizei markers = 0;
    std::vector<GLint> ring_first;
    std::vector<GLsizei> ring_count;
    std::vector<Color> ring_color;  // per ring, when each ring is filled alone
    GLint cover_first = 0;          // after the rings: four vertices of the layer's bounds, or of each ring's
    GLuint mesh_vao = 0, mesh_vbo = 0, mesh_ebo = 0;  // triangles: nodes and corner indices
    GLuint color_buffer = 0, color_texture = 0;       // one RGBA8 texel per triangle
    GLsizei mesh_indices = 0;
  };
  /// The buffers of a layer, uploaded when its revision changed.
  Buffers& buffersOf(const Layer& layer);
  /// A picture of a run of cached layers: its texture, and what it was drawn from.
  struct Picture {
    GLuint fbo = 0, texture = 0, stencil = 0;
    int width = 0, height = 0;
    Vec2 center{0.0};         // the view's centre it was drawn about
    std::vector<double> key;  // the view's scale and size, and every layer's revision and style
  };
  /// Pixels a picture extends beyond the view on every side: pans within it cost no redraw.
  static constexpr int kPictureMargin = 256;
  void drawLayer(const Scene& scene, const Layer& layer, const Camera& camera, float pixel_ratio);
  void drawPicture(const Scene& scene, std::list<Layer>::const_iterator first,
                   std::list<Layer>::const_iterator end, const Camera& camera, float pixel_ratio,
                   GLuint target);
  void upload(const Layer& layer, Buffers& b);
  template <class Local>
  void uploadTriangles(const Triangles& t, Buffers& b, const Local& local);
  /// The triangles' fill in their own colours times `color`, or (per_triangle false) their edges in it.
  void drawTriangles(const Buffers& b, const Camera& camera, Color color, bool per_triangle);
  void setView(Program& p, const Buffers& b, const Camera& camera);

  Program line_;
  Program marker_;
  Program fill_;
  Program mesh_;
  Program picture_;
  GLuint empty_vao_ = 0;  // the picture quad has no attributes, but the core profile wants a vertex array
  std::unordered_map<std::string, Picture> pictures_;  // by the name of the run's first layer
  std::unordered_map<std::string, Buffers> buffers_;
};

}  // namespace matmesh::viewer
