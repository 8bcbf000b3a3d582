// OpenGL 3.3 core entry points: Mesa's libGL exports them, so the prototypes are enough.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
