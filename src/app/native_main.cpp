// The native glue: a GLFW window with an OpenGL ES 3.0 context (EGL) and a while loop, keys
// and mouse fed to the App. Mirrors web_main.cpp: both only create a context and call
// App::frame(). Usage: sumyeon-app [--name value ...] with the parameters' API names.
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "app/actions.h"
#include "app/app.h"
#include "gpu/gpu_targets.h"

using namespace sumyeon;

namespace {

struct State {
  App* app = nullptr;
  GLFWwindow* window = nullptr;
  bool paused = false;
};
State state;

// Cursor position as viewport fractions.
void cursor(double& u, double& v) {
  double x = 0, y = 0;
  int w = 1, h = 1;
  glfwGetCursorPos(state.window, &x, &y);
  glfwGetWindowSize(state.window, &w, &h);
  u = x / std::max(w, 1);
  v = y / std::max(h, 1);
}

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  App& app = *state.app;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (key == GLFW_KEY_SPACE) app.fire(shotFrom(app.params()));
  if (key == GLFW_KEY_F) {
    FishSpec fish;
    if (fishWith(app.params(), {}, fish).empty()) app.jumpFish(fish);
  }
  if (key == GLFW_KEY_P) app.setPaused(state.paused = !state.paused);
  if (key == GLFW_KEY_N) app.step(1);
  if (key == GLFW_KEY_R) app.reset();
  if (key == GLFW_KEY_B) app.drawOptions().showSpheres = !app.drawOptions().showSpheres;
}

void onButton(GLFWwindow*, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  double u, v;
  cursor(u, v);
  if (action == GLFW_PRESS) state.app->pointerDown(0, static_cast<float>(u), static_cast<float>(v));
  else state.app->pointerUp(0, static_cast<float>(u), static_cast<float>(v));
}

void onMove(GLFWwindow*, double, double) {
  double u, v;
  cursor(u, v);
  state.app->pointerMove(0, static_cast<float>(u), static_cast<float>(v));
}

void onScroll(GLFWwindow*, double, double dy) { state.app->wheel(static_cast<float>(-dy * 100.0)); }

// --name value pairs through the one parameter set; "" or the message.
std::string parseArgs(int argc, char** argv, Params& params, int& frames) {
  for (int i = 1; i < argc; i += 2) {
    std::string key = argv[i];
    if (key.rfind("--", 0) != 0 || i + 1 >= argc) return key + ": expected --name value";
    key = key.substr(2);
    if (key == "frames") { frames = std::atoi(argv[i + 1]); continue; }  // for scripted runs
    auto id = findParam(key);
    if (!id) return "--" + key + ": not a parameter";
    if (std::string e = params.setText(*id, argv[i + 1]); !e.empty()) return withFlagNames(e);
  }
  return params.checkConsistency();
}

}  // namespace

int main(int argc, char** argv) {
  Params params;
  int frames = -1;
  if (std::string e = parseArgs(argc, argv, params, frames); !e.empty()) {
    std::fprintf(stderr, "sumyeon-app: %s\n", e.c_str());
    return 2;
  }
  if (!glfwInit()) { std::fprintf(stderr, "sumyeon-app: no display (glfwInit failed)\n"); return 1; }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, 4);
  state.window = glfwCreateWindow(1280, 720, "Sumyeon", nullptr, nullptr);
  if (!state.window) { std::fprintf(stderr, "sumyeon-app: no GL ES 3.0 context\n"); glfwTerminate(); return 1; }
  glfwMakeContextCurrent(state.window);
  glfwSwapInterval(1);
  GpuSupport support = detectGpuSupport();
  GlCaps caps;
  caps.floatTargets = support.float32;
  caps.halfFloatTargets = support.float16;
  caps.renderer = support.renderer;
  {
    App app(params, caps);
    if (!app.error().empty()) { std::fprintf(stderr, "sumyeon-app: %s\n", app.error().c_str()); return 1; }
    state.app = &app;
    glfwSetKeyCallback(state.window, onKey);
    glfwSetMouseButtonCallback(state.window, onButton);
    glfwSetCursorPosCallback(state.window, onMove);
    glfwSetScrollCallback(state.window, onScroll);
    std::printf("sumyeon-app: %s on %s\n", app.stats().reason.c_str(), caps.renderer.c_str());
    auto last = std::chrono::steady_clock::now();
    for (int frame = 0; !glfwWindowShouldClose(state.window) && frame != frames; ++frame) {
      glfwPollEvents();
      auto now = std::chrono::steady_clock::now();
      double seconds = std::chrono::duration<double>(now - last).count();
      last = now;
      int width = 1, height = 1;
      glfwGetFramebufferSize(state.window, &width, &height);
      app.frame(seconds, width, height);
      glfwSwapBuffers(state.window);
    }
    AppStats s = app.stats();
    std::printf("sumyeon-app: %d steps, sim %.2f ms, draw %.2f ms per frame\n", s.steps, s.simMs, s.drawMs);
    state.app = nullptr;
  }
  glfwDestroyWindow(state.window);
  glfwTerminate();
  return 0;
}
