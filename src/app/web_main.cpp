// The web glue: the canvas's WebGL2 context, the requestAnimationFrame loop, context loss,
// and the embind class that web/sumyeon.js wraps as the public JavaScript API. Mirrors
// native_main.cpp: both only create a context and call App::frame().
#include <emscripten/bind.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <emscripten/val.h>

#include <cmath>
#include <memory>

#include "app/actions.h"
#include "app/app.h"
#include "app/web_values.h"
#include "gpu/gpu_targets.h"

using emscripten::val;

namespace sumyeon {
namespace {

// NOTE: extensions are objects of one context: after a restore they must be asked for again.
void enableExtensions(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx) {
  for (const char* name : {"EXT_color_buffer_float", "EXT_color_buffer_half_float", "EXT_float_blend"})
    emscripten_webgl_enable_extension(ctx, name);
}

}  // namespace

class WebPlayground {
 public:
  explicit WebPlayground(std::string selector) : selector_(std::move(selector)) {}
  ~WebPlayground() { destroy(); }

  // Creates the context and the App from `options` (parameter values, checked by set() in
  // JS first). Returns "" or why it could not start; no WebGL2 is not an error (headless).
  std::string start(val options, std::string renderer) {
    Params params;
    if (std::string e = applyValues(params, options); !e.empty()) return e;
    EmscriptenWebGLContextAttributes attrs;
    emscripten_webgl_init_context_attributes(&attrs);
    attrs.majorVersion = 2;
    attrs.alpha = false;
    attrs.antialias = true;
    attrs.premultipliedAlpha = false;
    ctx_ = emscripten_webgl_create_context(selector_.c_str(), &attrs);
    GlCaps caps;
    caps.webgl2 = ctx_ > 0;
    if (caps.webgl2) {
      emscripten_webgl_make_context_current(ctx_);
      enableExtensions(ctx_);
      GpuSupport support = detectGpuSupport();  // render targets that are really complete
      caps.floatTargets = support.float32;
      caps.halfFloatTargets = support.float16;
      caps.renderer = renderer.empty() ? support.renderer : renderer;
      emscripten_set_webglcontextlost_callback(selector_.c_str(), this, true, onLost);
      emscripten_set_webglcontextrestored_callback(selector_.c_str(), this, true, onRestored);
    }
    app_ = std::make_unique<App>(params, caps);
    if (!app_->error().empty()) return app_->error();
    running_ = true;
    emscripten_request_animation_frame_loop(onFrame, this);
    return "";
  }

  val get() const { return valuesOf(app_->params()); }
  val filter() const { return filterOf(app_->params()); }
  std::string set(val values) {
    Params next = app_->params();
    if (std::string e = applyValues(next, values); !e.empty()) return e;
    app_->setParams(next);
    return "";
  }
  std::string fire(val shot) {
    ShotSpec spec;
    Overrides given;
    std::string e = overridesOf(shot, given);
    if (e.empty()) e = shotWith(app_->params(), given, spec);
    if (e.empty()) app_->fire(spec);
    return e;
  }
  std::string jumpFish(val opts) {
    FishSpec spec;
    Overrides given;
    std::string e = overridesOf(opts, given);
    if (e.empty()) e = fishWith(app_->params(), given, spec);
    if (e.empty()) app_->jumpFish(spec);
    return e;
  }
  std::string drop(val opts) {
    SphereDropSpec spec;
    Overrides given;
    std::string e = overridesOf(opts, given);
    if (e.empty()) e = dropWith(app_->params(), given, spec);
    if (e.empty()) app_->drop(spec);
    return e;
  }
  void step(int n) { app_->step(n); }
  void pause(bool paused) { app_->setPaused(paused); }
  void reset() { app_->reset(); }
  val heights() {
    app_->heights(heights_);
    return val(emscripten::typed_memory_view(heights_.size(), heights_.data()));
  }
  val stats() const { return statsOf(app_->stats()); }
  val shotLine() const { return shotLineOf(app_->predictedShot(), app_->params()); }
  void setDrawOption(std::string name, bool on) {
    if (name == "spheres") app_->drawOptions().showSpheres = on;
    if (name == "trajectory") app_->drawOptions().showTrajectory = on;
  }
  void setSyncTiming(bool on) { app_->setSyncTiming(on); }
  double benchmarkPass(bool copy, int iterations) { return app_->benchmarkPass(copy, iterations); }
  void pointerDown(int id, float u, float v) { app_->pointerDown(id, u, v); }
  void pointerMove(int id, float u, float v) { app_->pointerMove(id, u, v); }
  bool pointerUp(int id, float u, float v) { return app_->pointerUp(id, u, v); }
  void wheel(float delta) { app_->wheel(delta); }
  std::string restoreError() const { return restoreError_; }

  void destroy() {
    running_ = false;
    if (ctx_ > 0) {
      emscripten_webgl_make_context_current(ctx_);
      app_.reset();
      emscripten_webgl_destroy_context(ctx_);
      ctx_ = 0;
    }
    app_.reset();
  }

 private:
  static EM_BOOL onFrame(double timeMs, void* user) {
    auto* self = static_cast<WebPlayground*>(user);
    if (!self->running_) return EM_FALSE;
    double seconds = self->lastMs_ > 0.0 ? (timeMs - self->lastMs_) / 1000.0 : 0.0;
    self->lastMs_ = timeMs;
    int width = 1, height = 1;
    self->fitCanvas(width, height);
    self->app_->frame(seconds, width, height);
    return EM_TRUE;
  }

  // The canvas's drawing buffer follows its CSS size times devicePixelRatio.
  void fitCanvas(int& width, int& height) {
    double cssW = 0, cssH = 0;
    emscripten_get_element_css_size(selector_.c_str(), &cssW, &cssH);
    double dpr = emscripten_get_device_pixel_ratio();
    int w = std::max(1, static_cast<int>(std::lround(cssW * dpr)));
    int h = std::max(1, static_cast<int>(std::lround(cssH * dpr)));
    emscripten_get_canvas_element_size(selector_.c_str(), &width, &height);
    if (w != width || h != height) emscripten_set_canvas_element_size(selector_.c_str(), w, h);
    width = w;
    height = h;
  }

  static EM_BOOL onLost(int, const void*, void* user) {
    static_cast<WebPlayground*>(user)->app_->contextLost();
    return EM_TRUE;  // NOTE: preventDefault, or the browser never restores the context
  }

  static EM_BOOL onRestored(int, const void*, void* user) {
    auto* self = static_cast<WebPlayground*>(user);
    emscripten_webgl_make_context_current(self->ctx_);
    enableExtensions(self->ctx_);
    self->restoreError_ = self->app_->contextRestored();
    return EM_TRUE;
  }

  std::string selector_;
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx_ = 0;
  std::unique_ptr<App> app_;
  std::vector<float> heights_;
  std::string restoreError_;
  double lastMs_ = 0.0;
  bool running_ = false;
};

}  // namespace sumyeon

EMSCRIPTEN_BINDINGS(sumyeon) {
  using namespace emscripten;
  using sumyeon::WebPlayground;
  function("paramSpecs", &sumyeon::paramSpecsValue);
  function("checkValues", &sumyeon::checkValues);
  class_<WebPlayground>("WebPlayground")
      .constructor<std::string>()
      .function("start", &WebPlayground::start)
      .function("get", &WebPlayground::get)
      .function("set", &WebPlayground::set)
      .function("filter", &WebPlayground::filter)
      .function("fire", &WebPlayground::fire)
      .function("jumpFish", &WebPlayground::jumpFish)
      .function("drop", &WebPlayground::drop)
      .function("step", &WebPlayground::step)
      .function("pause", &WebPlayground::pause)
      .function("reset", &WebPlayground::reset)
      .function("heights", &WebPlayground::heights)
      .function("stats", &WebPlayground::stats)
      .function("shotLine", &WebPlayground::shotLine)
      .function("setDrawOption", &WebPlayground::setDrawOption)
      .function("setSyncTiming", &WebPlayground::setSyncTiming)
      .function("benchmarkPass", &WebPlayground::benchmarkPass)
      .function("pointerDown", &WebPlayground::pointerDown)
      .function("pointerMove", &WebPlayground::pointerMove)
      .function("pointerUp", &WebPlayground::pointerUp)
      .function("wheel", &WebPlayground::wheel)
      .function("restoreError", &WebPlayground::restoreError)
      .function("destroy", &WebPlayground::destroy);
}
