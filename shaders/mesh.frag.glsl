#version 330 core
// A triangle's own colour, fetched by its primitive index from a buffer texture (one RGBA8 texel per
// triangle), times the layer's; the wireframe pass uses the layer's colour alone.
uniform samplerBuffer u_colors;
uniform bool u_per_triangle;
uniform vec4 u_color;

out vec4 o_color;

void main() { o_color = u_per_triangle ? u_color * texelFetch(u_colors, gl_PrimitiveID) : u_color; }
