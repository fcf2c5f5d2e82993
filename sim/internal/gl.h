#pragma once

// For sim/*.cpp only: the OpenGL API as exported by libOSMesa (no libGL, no loader).

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
