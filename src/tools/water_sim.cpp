// water-sim: batch runs of the Sumyeon water for figures, tests and hashes.
// Flags and outputs are a public interface: see simUsage() and src/tools/README.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "core/custom_object.h"
#include "core/fnv_hash.h"
#include "core/scene.h"
#include "core/scene_actions.h"
#include "tools/backend_factory.h"
#include "core/png_image.h"
#include "tools/sim_cli.h"

using namespace sumyeon;

namespace {

const char* kindName(BodyKind k) { return kindDef(k).name; }

// Bilinear height at a world point (the floaters' sampler).
float probeHeight(const std::vector<float>& h, int n, float size, Probe p) {
  return sampleHeight(h.data(), n, size, p.x, p.z);
}

void startBodies(Scene& scene, const SimOptions& o) {
  switch (o.scenario) {
    case Scenario::None: break;
    case Scenario::Cannon: scene.fire(); break;
    case Scenario::Fish: scene.jumpFish(fishFrom(scene.params(), o.fishX, o.fishZ, o.fishHeading)); break;
    case Scenario::Drop:
      // The action table's drop (radius 0.3 m from 2 m) unless --drop-sphere says otherwise.
      if (!o.sphereDrop) scene.dropSphere(defaultSphereDrop(scene.params()));
      break;
    case Scenario::Float: {
      // A buoy, a boat and a duck around where the default shot lands, then the shot.
      const Params& p = scene.params();
      Trajectory t = predictShot(shotFrom(p), p.size(), p.dt());
      glm::vec3 at = t.landing.value_or(glm::vec3(0.0f));
      float ring = std::min(2.5f, 0.2f * p.size());
      FloatSpec buoy{BodyKind::Buoy, at.x + ring, at.z, 0.0f, std::nullopt, glm::vec3(0.0f)};
      FloatSpec boat{BodyKind::Boat, at.x - ring, at.z + 0.5f * ring, 60.0f, std::nullopt, glm::vec3(0.0f)};
      FloatSpec duck{BodyKind::Duck, at.x + 0.3f * ring, at.z - ring, -90.0f, std::nullopt, glm::vec3(0.0f)};
      for (FloatSpec f : {buoy, boat, duck}) {
        float edge = 0.5f * p.size() - 1.5f;
        f.x = std::clamp(f.x, -edge, edge);
        f.z = std::clamp(f.z, -edge, edge);
        scene.addFloater(f);
      }
      scene.fire();
      break;
    }
  }
  if (o.sphereDrop) scene.dropSphere(*o.sphereDrop);
  bool meshPlaced = false;
  for (const FloatSpec& f : o.floats) {
    scene.addFloater(f);
    meshPlaced = meshPlaced || f.kind == BodyKind::Mesh;
  }
  if (scene.hasCustomObject() && !meshPlaced) {
    FloatSpec drop;  // --mesh alone: dropped at (0, 0), its centre of mass 1 m up
    drop.kind = BodyKind::Mesh;
    drop.height = 1.0f;
    scene.addFloater(drop);
  }
}

class CsvLog {
 public:
  CsvLog(const std::string& path, const SimOptions& o, const Scene& scene)
      : file_(path), options_(o), bodies_(scene.history().size()) {
    file_ << "step,time,min,max,mean,energy";
    for (const Probe& p : o.probes) file_ << ",probe_" << p.x << "_" << p.z;
    for (size_t b = 0; b < bodies_; ++b)
      file_ << ",b" << b << "_x,b" << b << "_y,b" << b << "_z,b" << b << "_touching";
    // Floaters add their tilt from upright (degrees), heading (degrees) and the level of the
    // water around them, after every other column.
    for (size_t b = 0; b < bodies_; ++b)
      if (scene.history()[b].motion == Motion::Float)
        file_ << ",b" << b << "_tilt,b" << b << "_heading,b" << b << "_level";
    file_ << "\n";
  }
  bool ok() const { return static_cast<bool>(file_); }

  void row(Scene& scene) {
    FieldState s = scene.water().readState();
    float lo = s.current[0], hi = s.current[0];
    double sum = 0.0;
    for (float v : s.current) { lo = std::min(lo, v); hi = std::max(hi, v); sum += v; }
    const Params& p = scene.params();
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d,%.6f,%.9g,%.9g,%.9g,%.9g", scene.steps(), scene.time(), lo,
                  hi, sum / static_cast<double>(s.current.size()),
                  waveEnergy(s.current, s.previous, s.n, p.kernel(), p.filterWeights().data()));
    file_ << buf;
    for (const Probe& pr : options_.probes)
      file_ << "," << probeHeight(s.current, s.n, p.size(), pr);
    for (size_t id = 0; id < bodies_; ++id) {
      const Body* b = scene.body(static_cast<int>(id));
      if (b) file_ << "," << b->position.x << "," << b->position.y << "," << b->position.z << ","
                   << (b->touching ? 1 : 0);
      else file_ << ",,,,";
    }
    for (size_t id = 0; id < bodies_; ++id) {
      if (scene.history()[id].motion != Motion::Float) continue;
      const Body* b = scene.body(static_cast<int>(id));
      if (!b) { file_ << ",,,"; continue; }
      glm::mat3 r = b->orientation();
      file_ << "," << std::acos(std::clamp(r[1][1], -1.0f, 1.0f)) * 57.29578f << ","
            << std::atan2(r[0][0], r[0][2]) * 57.29578f << "," << b->waterLevel;
    }
    file_ << "\n";
  }

 private:
  std::ofstream file_;
  const SimOptions& options_;
  size_t bodies_;
};

std::string jsonReport(const Scene& scene, const SimOptions& o, const std::string& hash) {
  std::ostringstream j;
  j.precision(9);
  j << "{\"scenario\":\"" << scenarioName(o.scenario) << "\",\"steps\":" << scene.steps()
    << ",\"hash\":\"" << hash << "\",\"bodies\":[";
  for (size_t i = 0; i < scene.history().size(); ++i) {
    const Body& b = scene.history()[i];
    j << (i ? "," : "") << "{\"id\":" << b.id << ",\"kind\":\"" << kindName(b.kind)
      << "\",\"contacts\":" << b.contacts << ",\"impact\":";
    if (b.firstImpact)
      j << "{\"x\":" << b.firstImpact->x << ",\"z\":" << b.firstImpact->z
        << ",\"step\":" << b.firstImpact->step << "}";
    else
      j << "null";
    j << "}";
  }
  j << "]}";
  return j.str();
}

// --filter-report: the filter's weights, sum, symbol range, growth and wave speeds.
std::string filterJson(const Params& p) {
  FilterReport r = p.filterReport();
  std::ostringstream j;
  j.precision(9);
  j << "{\"kernel\":\"" << p.text(ParamId::Kernel) << "\",\"dp\":" << r.damping << ",\"weights\":[";
  for (size_t i = 0; i < 9; ++i) j << (i ? "," : "") << r.weights[i];
  j << "],\"sum\":" << r.sum << ",\"symbolMin\":" << r.symbolMin << ",\"symbolMax\":" << r.symbolMax
    << ",\"growth\":" << r.growth << ",\"growthMode\":[" << r.growthKx << "," << r.growthKy
    << "],\"stable\":" << (r.stable ? "true" : "false") << ",\"marginal\":" << (r.marginal ? "true" : "false")
    << ",\"speedAxis\":" << r.speedAxis << ",\"speedDiagonal\":" << r.speedDiagonal << ",\"speeds\":[";
  const double lengths[] = {2, 3, 4, 6, 8, 12, 16, 32};
  for (size_t i = 0; i < std::size(lengths); ++i) {
    WaveSpeed a = waveSpeed(r.weights, r.damping, lengths[i], 0.0);
    WaveSpeed d = waveSpeed(r.weights, r.damping, lengths[i], 0.7853981633974483);
    j << (i ? "," : "") << "{\"wavelength\":" << lengths[i] << ",\"axis\":" << a.phase
      << ",\"diagonal\":" << d.phase << ",\"groupAxis\":" << a.group << ",\"groupDiagonal\":" << d.group << "}";
  }
  j << "]}";
  return j.str();
}

bool writeFigure(Scene& scene, const SimOptions& o, bool perStep) {
  std::vector<float> h;
  scene.heights(h);
  std::string path = pngPathFor(o.png, scene.steps(), perStep);
  if (writePng(path, scene.params().grid(), scene.params().grid(),
               colourMap(h, scene.params().grid(), 0.0f)))
    return true;
  std::fprintf(stderr, "water-sim: cannot write %s\n", path.c_str());
  return false;
}

bool isPngStep(const SimOptions& o, int step) {
  for (int k : o.pngSteps)
    if (k == step) return true;
  return false;
}

// --mesh FILE: your own object in the scene; false (the reason printed) if it is refused.
bool loadMesh(Scene& scene, const SimOptions& o) {
  // Your own object: a bad or huge file is refused with the importer's message.
  std::ifstream file(o.mesh, std::ios::binary | std::ios::ate);
  if (!file) { std::fprintf(stderr, "water-sim: --mesh: cannot read '%s'\n", printable(o.mesh).c_str()); return false; }
  std::streamsize bytes = file.tellg();
  if (bytes > static_cast<std::streamsize>(MeshImportOptions{}.maxBytes)) {
    std::fprintf(stderr, "water-sim: --mesh: '%s' is %lld bytes; the limit is %zu (32 MiB)\n", printable(o.mesh).c_str(),
                 static_cast<long long>(bytes), MeshImportOptions{}.maxBytes);
    return false;
  }
  std::vector<uint8_t> data(static_cast<size_t>(std::max<std::streamsize>(bytes, 0)));
  file.seekg(0);
  file.read(reinterpret_cast<char*>(data.data()), bytes);
  CustomObjectOptions co;
  co.size = o.meshSize;
  co.density = o.meshDensity;
  co.spheres = o.meshSpheres;
  CustomObject obj = makeCustomObject(data.data(), data.size(), o.mesh, co);
  if (!obj.error.empty()) { std::fprintf(stderr, "water-sim: --mesh: %s\n", obj.error.c_str()); return false; }
  for (const std::string& w : obj.warnings) std::fprintf(stderr, "water-sim: --mesh: %s\n", w.c_str());
  if (o.json)
    std::fprintf(stderr, "water-sim: --mesh: %s, %zu triangles, %.4g m^3, %.4g kg, %zu spheres, coverage %.3f, excess %.3f\n",
                 obj.format.c_str(), obj.triangles, obj.volume, static_cast<double>(obj.mass), obj.spheres.size(),
                 obj.quality.coverage, obj.quality.excess);
  scene.setCustomObject(std::move(obj.mesh), std::move(obj.spheres), obj.mass);
  return true;
}

}  // namespace

// The wave lab's items, checked when parsed; the scene refuses them on a backend without it.
bool addLab(Scene& scene, const SimOptions& o) {
  if (o.setup) {
    SceneActionHost host(scene);
    if (std::string e = runSetupActions(*o.setup, host, scene.params()); !e.empty()) {
      std::fprintf(stderr, "water-sim: %s\n", e.c_str());
      return false;
    }
  }
  for (const LabItem& item : o.labItems) {
    std::string e;
    if (scene.addLabItem(item, &e) < 0) { std::fprintf(stderr, "water-sim: %s\n", e.c_str()); return false; }
  }
  return true;
}

// --intensity FILE: the scene's mean of h^2 (Scene::startIntensity, through the action table's
// startIntensity at --intensity-from) over the steps after it, raw float32 like --out.
bool startIntensity(Scene& scene, const SimOptions& o) {
  if (o.intensity.empty()) return true;
  SceneActionHost host(scene);
  ActionResult r = runAction("startIntensity", host, scene.params(), ActionInput{{{"from", o.intensityFrom}}, "", ""});
  if (!r.error.empty()) std::fprintf(stderr, "water-sim: --intensity-from: %s\n", r.error.c_str());
  return r.error.empty();
}
bool writeIntensity(Scene& scene, const SimOptions& o) {
  if (o.intensity.empty()) return true;
  std::vector<float> mean;
  scene.intensity(mean);
  std::ofstream f(o.intensity, std::ios::binary);
  f.write(reinterpret_cast<const char*>(mean.data()), static_cast<std::streamsize>(mean.size() * 4));
  if (!f) std::fprintf(stderr, "water-sim: cannot write %s\n", o.intensity.c_str());
  return static_cast<bool>(f);
}

int main(int argc, char** argv) {
  SimOptions o;
  std::string error;
  if (!parseSimArgs(argc, argv, o, error)) {
    std::fprintf(stderr, "water-sim: %s\n", error.c_str());
    return 2;
  }
  if (o.help) { std::cout << simUsage(); return 0; }
  if (o.version) { std::cout << "water-sim " << SUMYEON_VERSION << "\n"; return 0; }
  if (o.filterReport) std::cout << filterJson(o.params) << "\n";
  auto backend = makeToolBackend(o.params.backend(), o.params, error);
  if (!backend) { std::fprintf(stderr, "water-sim: %s\n", error.c_str()); return 2; }
  Scene scene(o.params, std::move(backend));
  if (!addLab(scene, o)) return 2;
  for (const Dent& d : o.dents) scene.addDent(d.x, d.z, d.depth, d.radius);
  if (!o.mesh.empty() && !loadMesh(scene, o)) return 2;
  startBodies(scene, o);
  std::unique_ptr<CsvLog> csv;
  if (!o.csv.empty()) {
    csv = std::make_unique<CsvLog>(o.csv, o, scene);
    if (!csv->ok()) { std::fprintf(stderr, "water-sim: cannot write %s\n", o.csv.c_str()); return 1; }
    csv->row(scene);
  }
  bool perStep = !o.pngSteps.empty();
  if (perStep && isPngStep(o, 0) && !writeFigure(scene, o, true)) return 1;
  if (!startIntensity(scene, o)) return 2;
  for (int k = 0; k < o.steps && scene.stopped().empty(); ++k) {
    scene.step();
    if (csv) csv->row(scene);
    if (perStep && isPngStep(o, scene.steps()) && !writeFigure(scene, o, true)) return 1;
  }
  // NOTE: issue 11: the CPU field is hashed and written in place (no 4 B a cell copy).
  std::vector<float> copy;
  const float* h = scene.water().currentData();
  size_t cells = static_cast<size_t>(scene.params().grid()) * scene.params().grid();
  if (!h) { scene.heights(copy); h = copy.data(); cells = copy.size(); }
  if (!o.out.empty()) {
    std::ofstream f(o.out, std::ios::binary);
    f.write(reinterpret_cast<const char*>(h), static_cast<std::streamsize>(cells * 4));
    if (!f) { std::fprintf(stderr, "water-sim: cannot write %s\n", o.out.c_str()); return 1; }
  }
  if (!writeIntensity(scene, o)) return 1;
  if (!o.png.empty() && !perStep && !writeFigure(scene, o, false)) return 1;
  std::string hash = hex16(fnv1a64(h, cells * sizeof(float)));
  if (o.hash) std::cout << hash << "\n";
  if (o.json) std::cout << jsonReport(scene, o, hash) << "\n";
  if (!scene.stopped().empty()) {
    // --allow-unstable yes: the blow-up was stopped before it overflowed (exit code 3).
    std::fprintf(stderr, "water-sim: %s\n", scene.stopped().c_str());
    return 3;
  }
  return 0;
}
