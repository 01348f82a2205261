#version 330 core
// The cached picture's pixel under this one, premultiplied by alpha (it was drawn over transparent
// black with the renderer's blending), for blending with GL_ONE, GL_ONE_MINUS_SRC_ALPHA. The picture is
// larger than the view: u_offset is where this frame's pixel (0, 0) lies in it (its margin plus the pan
// since it was drawn, whole pixels).
uniform sampler2D u_picture;
uniform ivec2 u_offset;

out vec4 o_color;

void main() { o_color = texelFetch(u_picture, ivec2(gl_FragCoord.xy) + u_offset, 0); }
