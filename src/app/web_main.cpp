// The web glue: the canvas's WebGL2 context and the embind class that the JS API
// (web/sumyeon_*.js, built into build/web/sumyeon.js) wraps
// as the public JavaScript API. Mirrors native_main.cpp: both create a context and call
// App::frame(). Built with -sDYNAMIC_EXECUTION=0: embind makes no code with new Function,
// so the page runs under a strict Content-Security-Policy.
#include <emscripten/bind.h>
#include <emscripten/emscripten.h>
#include <emscripten/heap.h>
#include <emscripten/html5.h>
#include <emscripten/val.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "app/app_actions.h"
#include "app/backend_choice.h"
#include "core/setup.h"
#include "core/custom_object.h"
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

// One playground's core. It owns no DOM listener and no frame loop: the JS API owns
// those (and removes them on destroy), calls frame() from its own requestAnimationFrame, and
// forwards the canvas's webglcontextlost / restored events. The canvas is this module
// instance's Module.canvas, reached through the selector "!canvas" (web_post.js), never
// looked up in the document by id: two playgrounds, two copies of the scripts or a canvas
// in shadow DOM each draw into their own canvas.
class WebPlayground {
 public:
  WebPlayground() = default;
  ~WebPlayground() { destroy(); }

  // Creates the context and the App from `options` (the parameters as the JS API read them;
  // applyValues checks them). Returns "" or why it could not start; no WebGL2 is not an
  // error (the water runs on the CPU, unseen).
  std::string start(val options, std::string renderer) {
    Params params;
    if (std::string e = applyValues(params, options); !e.empty()) return e;
    GlCaps caps;
    caps.webgl2 = false;
    if (!renderer.empty()) {
      EmscriptenWebGLContextAttributes attrs;
      emscripten_webgl_init_context_attributes(&attrs);
      attrs.majorVersion = 2;
      attrs.alpha = false;
      attrs.antialias = true;
      attrs.premultipliedAlpha = false;
      ctx_ = emscripten_webgl_create_context(kCanvas, &attrs);
      caps.webgl2 = ctx_ > 0;
    }
    if (caps.webgl2) {
      emscripten_webgl_make_context_current(ctx_);
      enableExtensions(ctx_);
      GpuSupport support = detectGpuSupport();  // render targets that are really complete
      caps.floatTargets = support.float32;
      caps.halfFloatTargets = support.float16;
      caps.renderer = renderer.empty() ? support.renderer : renderer;
    }
    app_ = std::make_unique<App>(params, caps);
    host_ = std::make_unique<AppActionHost>(*app_);
    if (!app_->error().empty()) {
      std::string e = app_->error();
      destroy();
      return e;
    }
    return "";
  }

  // One displayed frame: `seconds` since the last, drawn at width x height pixels.
  void frame(double seconds, int width, int height) {
    if (!app_) return;
    if (ctx_ > 0) emscripten_webgl_make_context_current(ctx_);
    app_->frame(seconds, width, height);
  }

  val get() const { return valuesOf(app_->params()); }
  val filter() const { return filterOf(app_->params()); }
  std::string set(val values) {
    Params next = app_->params();
    if (std::string e = applyValues(next, values); !e.empty()) return e;
    current();
    app_->setParams(next);
    return "";
  }
  // The one entry for every action of the core's table (core/action_table.h): act(name,
  // values, bytes) -> {error: "" or the message, id (add), samples (line: a Float64Array)};
  // `values` as the JS method got them (web_values.h: actionInputOf), `bytes` loadMesh's file.
  val act(std::string name, val values, std::string bytes) {
    val out = val::object();
    const ActionDef* def = findAction(name);
    ActionInput input;
    std::string e = def ? actionInputOf(*def, app_->params(), values, input) : "";
    input.bytes = std::move(bytes);
    current();
    ActionResult r = e.empty() ? runAction(name, *host_, app_->params(), input) : ActionResult{e};
    out.set("error", r.error);
    out.set("id", r.id);
    if (r.error.empty() && (name == "line" || name == "intensityLine")) out.set("samples", samplesOf(r.samples));
    if (r.error.empty() && name == "loadMesh") lastMesh_ = meshReport(host_->lastMesh());
    return out;
  }
  val lastMesh() const { return lastMesh_; }
  // The mesh worker's result (parseMesh below, in the worker's own module) installed as
  // loadMesh would install it, nothing computed again: "" or why it was refused.
  std::string adoptMesh(val r) {
    FlatCustomObject flat;
    flat.positions = emscripten::convertJSArrayToNumberVector<float>(r["positions"]);
    flat.normals = emscripten::convertJSArrayToNumberVector<float>(r["normals"]);
    flat.indices = emscripten::convertJSArrayToNumberVector<uint32_t>(r["indices"]);
    flat.spheres = emscripten::convertJSArrayToNumberVector<float>(r["spheres"]);
    val report = r["report"], warnings = report["warnings"];
    CustomObject& o = flat.object;
    o.format = report["format"].as<std::string>();
    o.triangles = static_cast<size_t>(report["triangles"].as<double>());
    o.closed = report["closed"].as<bool>();
    o.volume = report["volume"].as<double>();
    o.mass = report["mass"].as<float>();
    o.quality = {report["coverage"].as<double>(), report["excess"].as<double>(), r["meshVolume"].as<double>(), r["unionVolume"].as<double>()};
    for (int i = 0, n = warnings["length"].as<int>(); i < n; ++i) o.warnings.push_back(warnings[i].as<std::string>());
    current();
    std::string e = host_->adoptMesh(adoptCustomObject(flat));
    if (e.empty()) lastMesh_ = meshReport(host_->lastMesh());
    return e;
  }
  // The kinds, for menus: [{name, label, labelKo, motion, placeable, spheres, mass, help}].
  val kinds() const { return kindsValue(); }
  double energy() { current(); return app_->energy(); }
  val bodies() const { return bodiesOf(app_->bodies()); }
  val lab() { return labItemsOf(app_->scene().lab(), app_->params()); }
  // The time-averaged intensity (core/intensity.h): {on, from, steps, field: grid * grid
  // means of h^2 as a Float32Array (empty before startIntensity), lines: the view's
  // d sin(theta) = m lambda lines [{m, x0, z0, x1, z1}], reference: its a^2 / 2 (m^2)}.
  val intensity() {
    current();
    std::vector<float> mean;
    int steps = app_->scene().intensity(mean);
    val out = val::object();
    out.set("on", app_->scene().intensityOn());
    out.set("from", app_->scene().intensityFrom());
    out.set("steps", steps);
    out.set("field", val::global("Float32Array").new_(val(emscripten::typed_memory_view(mean.size(), mean.data()))));
    val lines = val::array();
    for (const TheoryLine& l : theoryLines(app_->scene().lab(), app_->params())) {
      val o = val::object();
      o.set("m", l.m), o.set("x0", l.x0), o.set("z0", l.z0), o.set("x1", l.x1), o.set("z1", l.z1);
      lines.call<void>("push", o);
    }
    out.set("lines", lines);
    out.set("reference", intensityReference(app_->scene().lab()));
    return out;
  }
  // A setup (core/setup.h) as JSON text: the whole scene replaced, or with actionsOnly its
  // "do" list run on the scene as it is (the share link's lab=). "" or the message; a bad
  // setup changes nothing.
  std::string setup(std::string text, bool actionsOnly) {
    Setup s;
    if (std::string e = parseSetup(text, s); !e.empty()) return e;
    current();
    if (!actionsOnly) {
      Params next = app_->params();
      if (std::string e = setupParams(s, next); !e.empty()) return "setup: " + e;
      app_->setParams(next);
      app_->scene().clearLab();
      app_->scene().clearProbes();
      app_->reset();
    }
    return runSetupActions(s, *host_, app_->params());
  }
  // The probes now: [{id, x, z, h}], h the latest recorded height (NaN before the first step;
  // on the gpu backend the step a frame or two back, whose read-back has come).
  val probes() {
    current();
    const ProbeRecorder& log = app_->scene().probeLog(false);
    val out = val::array();
    for (size_t k = 0; k < log.probes().size(); ++k) {
      val o = probeOf(log.probes()[k]);
      o.set("h", log.latest(k));
      out.call<void>("push", o);
    }
    return out;
  }
  // The recording: {t: Float64Array (s, step x dt), series: [{id, x, z, h: Float32Array}]}.
  val probeSeries() {
    current();
    const ProbeRecorder& log = app_->scene().probeLog(false);
    std::vector<double> t;
    for (int s : log.steps()) t.push_back(s * app_->params().dt());
    val out = val::object(), series = val::array();
    out.set("t", samplesOf(t));
    for (size_t k = 0; k < log.probes().size(); ++k) {
      val o = probeOf(log.probes()[k]);
      std::vector<float> h = log.heights(k);
      o.set("h", val::global("Float32Array").new_(val(emscripten::typed_memory_view(h.size(), h.data()))));
      series.call<void>("push", o);
    }
    out.set("series", series);
    return out;
  }
  std::string setupText() const { return sumyeon::setupText(setupOf(app_->params(), app_->scene().lab(), app_->scene().probes())); }
  void pause(bool paused) { app_->setPaused(paused); }
  void reset() { current(); app_->reset(); }
  val heights() {
    current();
    app_->heights(heights_);
    return val(emscripten::typed_memory_view(heights_.size(), heights_.data()));
  }
  // NOTE: issue 11: heights() hands JS a view; JS copies it and this frees the copy's source
  // (4 B a cell that would otherwise stay allocated until the next call).
  void releaseHeights() { std::vector<float>().swap(heights_); }
  // act('line', spec) asynchronously: "" once asked, "busy" while one is pending, or the error.
  std::string requestLine(val values) {
    ActionInput input;
    LineSpec spec;
    std::string e = actionInputOf(*findAction("line"), app_->params(), values, input);
    if (e.empty()) e = lineWith(app_->params(), input.values, spec);
    if (!e.empty()) return e;
    current();
    return app_->requestLine(spec) ? "" : "busy";
  }
  // A Float64Array once the samples are there, 0 while pending, -1 if nothing was asked.
  val pollLine() {
    current();
    std::vector<double> out;
    int r = app_->pollLine(out);
    if (r != 1) return val(r);
    return samplesOf(out);
  }
  val memory() const {
    App::Memory m = app_->memory();
    val o = val::object();
    o.set("snapshotBytes", m.snapshotBytes);
    o.set("gpuBytes", m.gpuBytes);
    o.set("snapshotSeconds", m.snapshotSeconds);
    o.set("snapshotMs", m.snapshotMs);
    o.set("snapshots", m.snapshots);
    o.set("snapshotStep", m.snapshotStep);
    o.set("snapshotWorstMs", m.snapshotWorstMs);
    o.set("snapshotSource", m.snapshotSource);
    o.set("seconds", m.seconds);
    o.set("wasmBytes", static_cast<double>(emscripten_get_heap_size()));
    // The bytes the core's allocator holds for live objects now (dlmalloc's uordblks): what a
    // refused or replaced mesh gives back shows here; the WebAssembly memory itself never shrinks.
    o.set("heapUsedBytes", static_cast<double>(mallinfo().uordblks));
    return o;
  }
  val stats() const { return statsOf(app_->stats()); }
  val shotLine() const { return shotLineOf(app_->predictedShot(), app_->params()); }
  // {yaw, pitch, distance} (radians, metres) and where the eye and the target are ([x, y, z]).
  val camera() const {
    val out = cameraOf(app_->camera());
    glm::vec3 e = app_->camera().eye(), t = app_->camera().target;
    out.set("eye", val::array(std::vector<float>{e.x, e.y, e.z}));
    out.set("target", val::array(std::vector<float>{t.x, t.y, t.z}));
    return out;
  }
  void setCamera(double yaw, double pitch, double distance) { app_->setCamera(yaw, pitch, distance); }
  void resetView() { app_->resetView(); }
  void setDrawOption(std::string name, bool on) {
    if (name == "spheres") app_->drawOptions().showSpheres = on;
    if (name == "trajectory") app_->drawOptions().showTrajectory = on;
    if (name == "intensity") {  // the intensity view: the mean starts now if it had not started
      current();
      app_->drawOptions().intensity = on;
      if (on && !app_->scene().intensityOn()) app_->scene().startIntensity();
    }
  }
  // The drawn water's heights times x (the JS API checks [1, 10]; render/scene_renderer.h).
  void setExaggeration(double x) { app_->drawOptions().exaggeration = static_cast<float>(x); }
  void setSyncTiming(bool on) { app_->setSyncTiming(on); }
  // NOTE: for tests (tests/web/look.test.mjs): one droplet of the spray, held while paused.
  void addDroplet(double x, double y, double z, double radius) {
    app_->splash().addDroplet(glm::vec3(x, y, z), static_cast<float>(radius), 60.0f);
  }
  // The adaptive frame budget's water-mesh level (0 = full; web/README.md, Adaptive resolution).
  void setMeshLevel(int level) { app_->drawOptions().meshLevel = std::clamp(level, 0, sumyeon::WaterRenderer::kMaxMeshLevel); }
  void setSnapshotBand(int cells) { app_->setSnapshotBand(cells); }
  double benchmarkPass(bool copy, int iterations) { current(); return app_->benchmarkPass(copy, iterations); }
  double benchmarkMediumPass(int iterations) { current(); return app_->benchmarkMediumPass(iterations); }
  void pointerDown(int id, float u, float v) { app_->pointerDown(id, u, v); }
  void pointerMove(int id, float u, float v) { app_->pointerMove(id, u, v); }
  bool pointerUp(int id, float u, float v) { current(); return app_->pointerUp(id, u, v); }
  void wheel(float delta) { app_->wheel(delta); }
  // The GPU water's state, read now: a suspended playground gives its context back after it.
  void snapshotNow() { current(); app_->snapshotNow(); }
  void contextLost() { app_->contextLost(); }
  std::string contextRestored() {
    if (ctx_ <= 0) return "no WebGL2 context";
    emscripten_webgl_make_context_current(ctx_);
    enableExtensions(ctx_);
    return app_->contextRestored();
  }

  void destroy() {
    if (ctx_ > 0) {
      emscripten_webgl_make_context_current(ctx_);
      host_.reset();
      app_.reset();  // frees the GL objects while their context is current
      emscripten_webgl_destroy_context(ctx_);
      ctx_ = 0;
    }
    host_.reset();
    app_.reset();
    std::vector<float>().swap(heights_);
  }

 private:
  static constexpr const char* kCanvas = "!canvas";
  static val samplesOf(const std::vector<double>& v) {
    // NOTE: a copy into a JS-owned array: the view into WASM memory would not outlive the call.
    val view(emscripten::typed_memory_view(v.size(), v.data()));
    return val::global("Float64Array").new_(view);
  }
  static val probeOf(const ProbePoint& p) {
    val o = val::object();
    o.set("id", p.id);
    o.set("x", p.x);
    o.set("z", p.z);
    return o;
  }
  void current() { if (ctx_ > 0) emscripten_webgl_make_context_current(ctx_); }

  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx_ = 0;
  std::unique_ptr<App> app_;
  std::unique_ptr<AppActionHost> host_;  // the action table's scene functions on app_
  val lastMesh_ = val::null();
  std::vector<float> heights_;
};

// loadMesh's work without a playground, for the page's mesh worker (web/sumyeon_mesh_worker.js):
// the same checks and messages as act('loadMesh', values, bytes), then {error, report (as
// lastMesh), positions, normals, spheres (Float32Array), indices (Uint32Array), meshVolume,
// unionVolume}, JS-owned copies the worker can transfer.
val parseMesh(val values, std::string bytes) {
  const ActionDef& def = *findAction("loadMesh");
  Params params;  // loadMesh's arguments do not depend on the parameters
  ActionInput input;
  CustomObjectOptions options;
  std::string e = actionInputOf(def, params, values, input);
  if (e.empty()) e = meshOptionsWith(params, input.values, options);
  CustomObject obj;
  if (e.empty()) {
    obj = makeCustomObject(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), input.text.empty() ? "mesh" : input.text, options);
    e = obj.error;
  }
  val out = val::object();
  out.set("error", e);
  if (!e.empty()) return out;
  FlatCustomObject flat = flattenCustomObject(obj);
  auto copy = [](const char* type, auto& v) { return val::global(type).new_(val(emscripten::typed_memory_view(v.size(), v.data()))); };
  out.set("report", meshReport(obj));
  out.set("positions", copy("Float32Array", flat.positions));
  out.set("normals", copy("Float32Array", flat.normals));
  out.set("indices", copy("Uint32Array", flat.indices));
  out.set("spheres", copy("Float32Array", flat.spheres));
  out.set("meshVolume", obj.quality.meshVolume);
  out.set("unionVolume", obj.quality.unionVolume);
  return out;
}

}  // namespace sumyeon

EMSCRIPTEN_BINDINGS(sumyeon) {
  using namespace emscripten;
  using sumyeon::WebPlayground;
  function("paramSpecs", &sumyeon::paramSpecsValue);
  function("checkValues", &sumyeon::checkValues);
  function("checkValue", &sumyeon::checkValue);
  function("presets", &sumyeon::presetsValue);
  function("actionSpecs", &sumyeon::actionSpecsValue);
  function("isSoftwareRenderer", &sumyeon::isSoftwareRenderer);
  function("setups", &sumyeon::setupsValue);
  function("parseMesh", &sumyeon::parseMesh);
  class_<WebPlayground>("WebPlayground")
      .constructor<>()
      .function("start", &WebPlayground::start)
      .function("get", &WebPlayground::get)
      .function("set", &WebPlayground::set)
      .function("filter", &WebPlayground::filter)
      .function("act", &WebPlayground::act)
      .function("lastMesh", &WebPlayground::lastMesh)
      .function("kinds", &WebPlayground::kinds)
      .function("pause", &WebPlayground::pause)
      .function("reset", &WebPlayground::reset)
      .function("heights", &WebPlayground::heights)
      .function("stats", &WebPlayground::stats)
      .function("releaseHeights", &WebPlayground::releaseHeights)
      .function("requestLine", &WebPlayground::requestLine)
      .function("pollLine", &WebPlayground::pollLine)
      .function("memory", &WebPlayground::memory)
      .function("shotLine", &WebPlayground::shotLine)
      .function("setDrawOption", &WebPlayground::setDrawOption)
      .function("setExaggeration", &WebPlayground::setExaggeration)
      .function("setSyncTiming", &WebPlayground::setSyncTiming)
      .function("addDroplet", &WebPlayground::addDroplet)
      .function("setMeshLevel", &WebPlayground::setMeshLevel)
      .function("setSnapshotBand", &WebPlayground::setSnapshotBand)
      .function("benchmarkPass", &WebPlayground::benchmarkPass)
      .function("pointerDown", &WebPlayground::pointerDown)
      .function("pointerMove", &WebPlayground::pointerMove)
      .function("pointerUp", &WebPlayground::pointerUp)
      .function("wheel", &WebPlayground::wheel)
      .function("frame", &WebPlayground::frame)
      .function("energy", &WebPlayground::energy)
      .function("bodies", &WebPlayground::bodies)
      .function("lab", &WebPlayground::lab)
      .function("setup", &WebPlayground::setup)
      .function("setupText", &WebPlayground::setupText)
      .function("probes", &WebPlayground::probes)
      .function("probeSeries", &WebPlayground::probeSeries)
      .function("camera", &WebPlayground::camera)
      .function("setCamera", &WebPlayground::setCamera)
      .function("resetView", &WebPlayground::resetView)
      .function("snapshotNow", &WebPlayground::snapshotNow)
      .function("contextLost", &WebPlayground::contextLost)
      .function("contextRestored", &WebPlayground::contextRestored)
      .function("destroy", &WebPlayground::destroy)
      .function("intensity", &WebPlayground::intensity)
      .function("benchmarkMediumPass", &WebPlayground::benchmarkMediumPass)
      .function("adoptMesh", &WebPlayground::adoptMesh);
}
