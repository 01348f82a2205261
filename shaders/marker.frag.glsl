#version 330 core
// Marker shapes as signed distance functions in pixels (negative inside), with a one-pixel dark
// outline so markers stay visible on top of lines of their own colour. u_shape follows
// viewer::MarkerShape: 0 circle, 1 ring, 2 square, 3 diamond, 4 cross.
in vec2 v_local;

uniform int u_shape;
uniform float u_radius;
uniform vec4 u_color;
uniform vec4 u_outline;

out vec4 o_color;

float shapeDistance() {
  vec2 a = abs(v_local);
  if (u_shape == 0) return length(v_local) - u_radius;
  if (u_shape == 1) return abs(length(v_local) - u_radius + 1.0) - 1.0;
  if (u_shape == 2) return max(a.x, a.y) - u_radius * 0.8;
  if (u_shape == 3) return (a.x + a.y) * 0.70710678 - u_radius * 0.75;
  float bar = min(abs(v_local.x - v_local.y), abs(v_local.x + v_local.y)) * 0.70710678;
  return max(bar - 1.5, max(a.x, a.y) - u_radius * 0.75);
}

void main() {
  float d = shapeDistance();
  float outer = clamp(1.5 - d, 0.0, 1.0);  // shape grown by the outline
  if (outer <= 0.0) discard;
  float inner = clamp(0.5 - d, 0.0, 1.0);
  vec4 c = mix(u_outline, u_color, inner);
  o_color = vec4(c.rgb, c.a * outer);
}
