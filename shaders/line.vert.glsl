#version 330 core
// Thick anti-aliased segments for the core profile, which has no wide lines: one instance per segment,
// four vertices each (a triangle strip) making a quad around the segment in pixel space, half the
// width plus a pixel of fringe on every side. line.frag.glsl cuts the quad down to a capsule, so the
// segments of a polyline join with round joins.
layout(location = 0) in vec4 a_segment;  // the two end points, world units relative to the layer origin
layout(location = 1) in vec4 a_color0;   // the end points' colours (white: the layer's colour alone)
layout(location = 2) in vec4 a_color1;

uniform vec2 u_offset;       // layer origin minus camera centre, world units
uniform float u_scale;       // pixels per world unit
uniform vec2 u_viewport;     // framebuffer size, pixels
uniform float u_half_width;  // half the line width, pixels

flat out vec2 v_p0;  // end points in window pixels, the frame of gl_FragCoord (y up)
flat out vec2 v_p1;
flat out vec4 v_c0;
flat out vec4 v_c1;

vec2 toPixel(vec2 p) { return (p + u_offset) * u_scale + 0.5 * u_viewport; }

void main() {
  v_p0 = toPixel(a_segment.xy);
  v_p1 = toPixel(a_segment.zw);
  v_c0 = a_color0;
  v_c1 = a_color1;
  vec2 d = v_p1 - v_p0;
  float len = length(d);
  vec2 along = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);
  float r = u_half_width + 1.0;
  // Vertices 0 and 1 sit behind the start, 2 and 3 beyond the end; even ones on the right.
  vec2 base = gl_VertexID < 2 ? v_p0 - along * r : v_p1 + along * r;
  float side = gl_VertexID % 2 == 0 ? -1.0 : 1.0;
  vec2 pixel = base + across * side * r;
  gl_Position = vec4(pixel / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
