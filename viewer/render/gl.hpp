// The one way the viewer reaches OpenGL: core-profile prototypes straight from <GL/glcorearb.h>, no
// loader. libGL (window) and libOSMesa (headless) both export every core function, and each binary
// links exactly one of them (TOOLCHAIN.md: an OSMesa binary that also links libGL renders black).
// Also force-included into the ImGui OpenGL3 backend, compiled with IMGUI_IMPL_OPENGL_LOADER_CUSTOM.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
