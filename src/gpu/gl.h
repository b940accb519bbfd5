// The one GL dialect of Sumyeon: OpenGL ES 3.0, which WebGL2 is. Natively Mesa's libGLESv2,
// under emscripten its WebGL2 bindings; both through the same header.
#pragma once

#include <GLES3/gl3.h>
