#version 330 core
// The cached picture's pixel under this one, premultiplied by alpha (it was drawn over transparent
// black with the renderer's blending), for blending with GL_ONE, GL_ONE_MINUS_SRC_ALPHA.
uniform sampler2D u_picture;

out vec4 o_color;

void main() { o_color = texelFetch(u_picture, ivec2(gl_FragCoord.xy), 0); }
