#version 330 core
// Point markers of a fixed size in pixels: one instance per marker, a quad of four vertices around it;
// marker.frag.glsl draws the shape inside the quad.
layout(location = 0) in vec2 a_position;  // world units relative to the layer origin

uniform vec2 u_offset;    // layer origin minus camera centre, world units
uniform float u_scale;    // pixels per world unit
uniform vec2 u_viewport;  // framebuffer size, pixels
uniform float u_radius;   // half the marker size, pixels

out vec2 v_local;  // pixels from the marker's centre

vec2 toPixel(vec2 p) { return (p + u_offset) * u_scale + 0.5 * u_viewport; }

void main() {
  vec2 corner = vec2(float(gl_VertexID % 2) * 2.0 - 1.0, float(gl_VertexID / 2) * 2.0 - 1.0);
  v_local = corner * (u_radius + 2.5);  // room for the outline and the anti-aliasing fringe
  vec2 pixel = toPixel(a_position) + v_local;
  gl_Position = vec4(pixel / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
