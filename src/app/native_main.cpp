// The native glue: a GLFW window with an OpenGL ES 3.0 context (EGL) and a while loop, keys
// and mouse fed to the App. Mirrors web_main.cpp: both only create a context and call
// App::frame(). Usage: sumyeon-app [--name value ...] [--fire] [--fish] [--frames N]
// [--float] [--mesh FILE] [--setup NAME|FILE] [--screenshot FILE.png], parameters by their API
// names (a setup's parameters first; the ones given win). Keys: Space fires, F the
// fish, O places a floater (the kinds in turn), B the bounding spheres, P pause, N step, R reset,
// Home the default view.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <iterator>
#include <vector>
#include <set>
#include <string>

#include "app/app_actions.h"
#include "app/app.h"
#include "core/custom_object.h"
#include "core/png_image.h"
#include "core/setup.h"
#include "gpu/gpu_targets.h"

using namespace sumyeon;

namespace {

struct State {
  App* app = nullptr;
  GLFWwindow* window = nullptr;
  bool paused = false;
};

// What the command line asks for besides parameters.
struct Script {
  int frames = -1;  // -1: until the window closes
  bool fire = false, fish = false, floaters = false;
  std::string screenshot;
  std::string mesh;  // --mesh FILE: your own object (the O key places it in turn)
  std::optional<Setup> setup;  // --setup NAME|FILE: a setup of the gallery or a file (core/setup.h)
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

// O (add): the next placeable kind of the core's table (mesh only once one is loaded),
// around where the shot lands.
ActionInput nextFloater(App& app) {
  static int count = 0;
  std::vector<const BodyKindDef*> kinds;
  for (const BodyKindDef& d : bodyKinds())
    if (d.placeable && (d.kind != BodyKind::Mesh || app.scene().hasCustomObject())) kinds.push_back(&d);
  const BodyKindDef& kind = *kinds[static_cast<size_t>(count) % kinds.size()];
  Trajectory shot = app.predictedShot();
  glm::vec3 at = shot.landing.value_or(glm::vec3(0.0f));
  float size = static_cast<float>(app.params().size()), edge = 0.5f * size - 1.5f, angle = 2.4f * static_cast<float>(count++);
  float reach = std::min(2.5f, 0.2f * size);
  ActionInput input;
  input.text = kind.name;
  input.values = {{"x", std::clamp(at.x + reach * std::cos(angle), -edge, edge)},
                  {"z", std::clamp(at.z + reach * std::sin(angle), -edge, edge)}};
  return input;
}

// The action table's keys (Space fires, F the fish, O a floater, N a step: core/action_table.h;
// GLFW's codes for Space and the letters are their ASCII codes), then the window's own.
void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  App& app = *state.app;
  for (const ActionDef& def : allActions()) {
    if (def.key == 0 || def.key != key) continue;
    AppActionHost host(app);
    ActionInput input = std::string(def.name) == "add" ? nextFloater(app) : ActionInput{};
    ActionResult r = runAction(def.name, host, app.params(), input);
    if (!r.error.empty()) std::fprintf(stderr, "sumyeon-app: %s\n", r.error.c_str());
  }
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (key == GLFW_KEY_P) app.setPaused(state.paused = !state.paused);
  if (key == GLFW_KEY_R) app.reset();
  if (key == GLFW_KEY_HOME) app.resetView();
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

// --setup NAME|FILE: the gallery's setup or a file's, read and checked whole; its parameters
// go into `params` (the flags parsed after it win: main() parses them again on top).
std::string readSetup(const std::string& value, Params& params, Script& script) {
  if (script.setup) return "";  // main()'s second pass: read already
  std::string text;
  if (const char* g = findGallerySetup(value)) {
    text = g;
  } else {
    std::ifstream f(value, std::ios::binary);
    if (!f) return "--setup: '" + printable(value) + "' is neither a setup of the gallery nor a file that can be read";
    text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  Setup s;
  if (std::string e = parseSetup(text, s); !e.empty()) return "--" + e;
  Params given;
  if (std::string e = setupParams(s, given); !e.empty()) return "--setup: " + e;
  params = given;
  script.setup = std::move(s);
  return "";
}

// A setup's actions and camera (degrees, as the page's) on the window's app.
std::string applySetup(App& app, const Setup& s) {
  AppActionHost host(app);
  if (std::string e = runSetupActions(s, host, app.params()); !e.empty()) return "--setup: " + e;
  const OrbitCamera& c = app.camera();
  double yaw = c.yaw, pitch = c.pitch, distance = c.distance;
  for (const auto& [key, v] : s.camera) {
    if (key == "yaw") yaw = v * (3.14159265358979323846 / 180.0);
    if (key == "pitch") pitch = v * (3.14159265358979323846 / 180.0);
    if (key == "distance") distance = v;
  }
  app.setCamera(yaw, pitch, distance);
  return "";
}

// --name value pairs through the one parameter set, and the script flags; "" or the message.
std::string parseArgs(int argc, char** argv, Params& params, Script& script) {
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    std::string key = argv[i];
    if (!seen.insert(key).second) return key + ": given twice; give it once";
    if (key == "--fire") { script.fire = true; continue; }
    if (key == "--fish") { script.fish = true; continue; }
    if (key == "--float") { script.floaters = true; continue; }
    if (key.rfind("--", 0) != 0 || i + 1 >= argc) return key + ": expected --name value";
    std::string value = argv[++i];
    key = key.substr(2);
    if (key == "frames") {
      ParamSpec spec{ParamId::Count, "frames", "frames", "", 0, 0, 1e7, true, nullptr, ""};
      double d;
      if (!parseDecimal(value, d)) return valueError("--frames", value, spec, Problem::NotNumber);
      if (std::string e = checkRange("--frames", d, spec); !e.empty()) return e;
      script.frames = static_cast<int>(d);
      continue;
    }
    if (key == "screenshot") { script.screenshot = value; continue; }
    if (key == "mesh") { script.mesh = value; continue; }
    if (key == "setup") {
      if (std::string e = readSetup(value, params, script); !e.empty()) return e;
      continue;
    }
    auto id = findParam(key);
    if (!id) return "--" + key + ": not a parameter";
    if (std::string e = params.setText(*id, value); !e.empty()) return withFlagNames(e);
  }
  return params.checkConsistency();
}

// The window's last frame as a PNG (rows flipped: GL reads bottom-up).
bool saveScreenshot(const std::string& path, int width, int height) {
  std::vector<uint8_t> rgba(static_cast<size_t>(width) * height * 4), rgb;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  rgb.reserve(static_cast<size_t>(width) * height * 3);
  for (int row = height - 1; row >= 0; --row)
    for (int col = 0; col < width; ++col) {
      const uint8_t* p = &rgba[(static_cast<size_t>(row) * width + col) * 4];
      rgb.insert(rgb.end(), {p[0], p[1], p[2]});
    }
  return writePng(path, width, height, rgb);
}

// The window with a GL ES 3.0 context over EGL, current, or null (the reason printed).
GLFWwindow* openWindow() {
  if (!glfwInit()) { std::fprintf(stderr, "sumyeon-app: no display (glfwInit failed)\n"); return nullptr; }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(1280, 720, "Sumyeon", nullptr, nullptr);
  if (!window) { std::fprintf(stderr, "sumyeon-app: no GL ES 3.0 context\n"); glfwTerminate(); return nullptr; }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return window;
}

// --mesh FILE: the app's own object; false (the reason printed) if it cannot be read.
bool loadMesh(App& app, const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  CustomObject obj = makeCustomObject(bytes.data(), bytes.size(), path, CustomObjectOptions{});
  if (!file || !obj.error.empty()) {
    std::fprintf(stderr, "sumyeon-app: --mesh: %s\n", file ? obj.error.c_str() : ("cannot read '" + printable(path) + "'").c_str());
    return false;
  }
  app.setCustomObject(std::move(obj.mesh), std::move(obj.spheres), obj.mass);
  return true;
}

// The frame loop, until the window closes or the script's frames are done.
void runFrames(App& app, const Script& script) {
  auto last = std::chrono::steady_clock::now();
  int width = 1, height = 1;
  for (int frame = 0; !glfwWindowShouldClose(state.window) && frame != script.frames; ++frame) {
    glfwPollEvents();
    auto now = std::chrono::steady_clock::now();
    double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    glfwGetFramebufferSize(state.window, &width, &height);
    app.frame(seconds, width, height);
    bool last = frame + 1 == script.frames;
    if (last && !script.screenshot.empty() && !saveScreenshot(script.screenshot, width, height))
      std::fprintf(stderr, "sumyeon-app: could not write %s\n", script.screenshot.c_str());
    glfwSwapBuffers(state.window);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Params params;
  Script script;
  std::string e = parseArgs(argc, argv, params, script);
  if (e.empty() && script.setup) {  // the flags given win over the setup's parameters
    Script again;
    again.setup = script.setup;
    e = parseArgs(argc, argv, params, again);
  }
  if (!e.empty()) {
    std::fprintf(stderr, "sumyeon-app: %s\n", e.c_str());
    return 2;
  }
  state.window = openWindow();
  if (!state.window) return 1;
  GpuSupport support = detectGpuSupport();
  GlCaps caps;
  caps.floatTargets = support.float32;
  caps.halfFloatTargets = support.float16;
  caps.renderer = support.renderer;
  {
    App app(params, caps);
    if (!app.error().empty()) { std::fprintf(stderr, "sumyeon-app: %s\n", app.error().c_str()); return 1; }
    state.app = &app;
    if (!script.mesh.empty() && !loadMesh(app, script.mesh)) return 2;
    if (script.setup) {
      if (std::string se = applySetup(app, *script.setup); !se.empty()) { std::fprintf(stderr, "sumyeon-app: %s\n", se.c_str()); return 2; }
      std::printf("sumyeon-app: setup %s: %zu lab items, grid %d\n", script.setup->name.empty() ? "(file)" : script.setup->name.c_str(),
                  app.scene().lab().size(), app.params().grid());
    }
    glfwSetKeyCallback(state.window, onKey);
    glfwSetMouseButtonCallback(state.window, onButton);
    glfwSetCursorPosCallback(state.window, onMove);
    glfwSetScrollCallback(state.window, onScroll);
    std::printf("sumyeon-app: %s on %s\n", app.stats().reason.c_str(), caps.renderer.c_str());
    if (script.fire) onKey(state.window, GLFW_KEY_SPACE, 0, GLFW_PRESS, 0);
    if (script.fish) onKey(state.window, GLFW_KEY_F, 0, GLFW_PRESS, 0);
    if (script.floaters)
      for (int i = 0; i < 3; ++i) onKey(state.window, GLFW_KEY_O, 0, GLFW_PRESS, 0);  // a buoy, a boat and a duck
    runFrames(app, script);
    AppStats s = app.stats();
    std::printf("sumyeon-app: %d steps, sim %.2f ms, draw %.2f ms per frame\n", s.steps, s.simMs, s.drawMs);
    state.app = nullptr;
  }
  glfwDestroyWindow(state.window);
  glfwTerminate();
  return 0;
}
