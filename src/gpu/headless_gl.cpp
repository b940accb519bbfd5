// The hidden GLFW + EGL ES 3.0 context (see headless_gl.h).
#include "gpu/headless_gl.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "gpu/gpu_targets.h"

namespace sumyeon {
namespace {

std::string lastGlfwError() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown GLFW error";
}

// glfwInit, asked again a few times over about a second when it fails while DISPLAY is set:
// under a busy xvfb-run the X server has once refused one connection among hundreds (CI: "Failed
// to open display :100", the tests before and after it connected). No display at all fails at once.
bool initGlfw() {
  if (glfwInit()) return true;
  if (!std::getenv("DISPLAY")) return false;
  for (int attempt = 0; attempt < 5; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (glfwInit()) return true;
  }
  return false;
}

}  // namespace

HeadlessGl::HeadlessGl() {
  if (!initGlfw()) {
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
