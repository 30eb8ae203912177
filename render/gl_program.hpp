// A GL shader program from its sources, and the shaders more than one renderer draws with
// (the 2-D overlay: pixel positions, one colour per vertex). Needs a current GL context.
#pragma once
#include <glad/gl.h>

namespace triax::render {

// Compiles and links; throws RenderError naming `what` with the driver's log.
GLuint link_program(const char* vertex_src, const char* fragment_src, const char* what);

// Pixel positions (origin top left, uniform `size` in pixels) and a colour per vertex.
extern const char* const kOverlayVertexShader;
// The interpolated vertex colour.
extern const char* const kVertexColorFragmentShader;

}  // namespace triax::render
