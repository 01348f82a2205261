#version 330 core
// A quad over the whole viewport (four vertices, a triangle strip, no attributes): the cached picture
// of a run of layers (picture.frag.glsl) laid over the frame.
void main() {
  vec2 corner = vec2(float(gl_VertexID % 2), float(gl_VertexID / 2)) * 2.0 - 1.0;
  gl_Position = vec4(corner, 0.0, 1.0);
}
