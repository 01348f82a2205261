#version 330 core
// Filled regions by the stencil method: each ring drawn as a triangle fan flips the stencil under it,
// so after all rings the stencil is odd exactly inside the region (even-odd rule, holes included);
// then a cover quad over the layer's bounds paints where the stencil is set. No triangulation needed.
// The triangles of a mesh (mesh.frag.glsl) go through it too, indexed: fill and wireframe from one upload.
layout(location = 0) in vec2 a_position;  // world units relative to the layer origin

uniform vec2 u_offset;    // layer origin minus camera centre, world units
uniform float u_scale;    // pixels per world unit
uniform vec2 u_viewport;  // framebuffer size, pixels

vec2 toPixel(vec2 p) { return (p + u_offset) * u_scale + 0.5 * u_viewport; }

void main() { gl_Position = vec4(toPixel(a_position) / u_viewport * 2.0 - 1.0, 0.0, 1.0); }
