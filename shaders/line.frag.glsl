#version 330 core
// Coverage of a pixel by the capsule of half-width u_half_width around the segment: 1 within the
// width, falling linearly to 0 over one pixel, so edges are anti-aliased without multisampling. The
// colour is the layer's times the end points' colours blended along the segment.
flat in vec2 v_p0;
flat in vec2 v_p1;
flat in vec4 v_c0;
flat in vec4 v_c1;

uniform vec4 u_color;
uniform float u_half_width;

out vec4 o_color;

void main() {
  vec2 p = gl_FragCoord.xy;
  vec2 d = v_p1 - v_p0;
  float t = clamp(dot(p - v_p0, d) / max(dot(d, d), 1e-12), 0.0, 1.0);
  float dist = length(p - (v_p0 + t * d));
  float coverage = clamp(u_half_width + 0.5 - dist, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec4 c = u_color * mix(v_c0, v_c1, t);
  o_color = vec4(c.rgb, c.a * coverage);
}
