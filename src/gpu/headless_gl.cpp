// The hidden GLFW + EGL ES 3.0 context (see headless_gl.h).
#include "gpu/headless_gl.h"

#include <GLFW/glfw3.h>

#include "gpu/gpu_targets.h"

namespace sumyeon {
namespace {

std::string lastGlfwError() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown GLFW error";
}

}  // namespace

HeadlessGl::HeadlessGl() {
  if (!glfwInit()) {
    error_ = "no GL context: glfwInit failed (" + lastGlfwError() +
             "); without a display run under xvfb-run -a";
    return;
  }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  // NOTE: ES 3.0 through EGL is the one GL dialect: what WebGL2 is, and what Mesa gives.
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  window_ = glfwCreateWindow(16, 16, "sumyeon-headless", nullptr, nullptr);
  if (!window_) {
    error_ = "no GL ES 3.0 context: " + lastGlfwError() + " (needs EGL + GLES 3; under xvfb-run -a)";
    glfwTerminate();
    return;
  }
  glfwMakeContextCurrent(window_);
}

HeadlessGl::~HeadlessGl() {
  if (!window_) return;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::string HeadlessGl::renderer() const { return ok() ? glRendererString() : ""; }

}  // namespace sumyeon
