// water-sim: batch runs of the Sumyeon water for figures, tests and hashes.
// Flags and outputs are a public interface: see simUsage() and the README.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "core/fnv_hash.h"
#include "core/scene.h"
#include "tools/backend_factory.h"
#include "core/png_image.h"
#include "tools/sim_cli.h"

using namespace sumyeon;

namespace {

const char* kindName(BodyKind k) {
  switch (k) {
    case BodyKind::Shell: return "shell";
    case BodyKind::Fish: return "fish";
    case BodyKind::Sphere: return "sphere";
  }
  return "?";
}

// Bilinear height at a world point.
float probeHeight(const std::vector<float>& h, int n, float size, Probe p) {
  float spacing = size / static_cast<float>(n - 1);
  float gx = (p.x + 0.5f * size) / spacing, gz = (p.z + 0.5f * size) / spacing;
  int x0 = std::min(static_cast<int>(gx), n - 2), z0 = std::min(static_cast<int>(gz), n - 2);
  float fx = gx - x0, fz = gz - z0;
  auto at = [&](int x, int z) { return h[static_cast<size_t>(z) * n + x]; };
  float a = at(x0, z0) + fx * (at(x0 + 1, z0) - at(x0, z0));
  float b = at(x0, z0 + 1) + fx * (at(x0 + 1, z0 + 1) - at(x0, z0 + 1));
  return a + fz * (b - a);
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
  }
  if (o.sphereDrop) scene.dropSphere(*o.sphereDrop);
}

class CsvLog {
 public:
  CsvLog(const std::string& path, const SimOptions& o, const Scene& scene)
      : file_(path), options_(o), bodies_(scene.history().size()) {
    file_ << "step,time,min,max,mean,energy";
    for (const Probe& p : o.probes) file_ << ",probe_" << p.x << "_" << p.z;
    for (size_t b = 0; b < bodies_; ++b)
      file_ << ",b" << b << "_x,b" << b << "_y,b" << b << "_z,b" << b << "_touching";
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

}  // namespace

int main(int argc, char** argv) {
  SimOptions o;
  std::string error;
  if (!parseSimArgs(argc, argv, o, error)) {
    std::fprintf(stderr, "water-sim: %s\n", error.c_str());
    return 2;
  }
  if (o.help) { std::cout << simUsage(); return 0; }
  if (o.filterReport) std::cout << filterJson(o.params) << "\n";
  auto backend = makeToolBackend(o.params.backend(), o.params, error);
  if (!backend) { std::fprintf(stderr, "water-sim: %s\n", error.c_str()); return 2; }
  Scene scene(o.params, std::move(backend));
  for (const Dent& d : o.dents) scene.addDent(d.x, d.z, d.depth, d.radius);
  startBodies(scene, o);
  std::unique_ptr<CsvLog> csv;
  if (!o.csv.empty()) {
    csv = std::make_unique<CsvLog>(o.csv, o, scene);
    if (!csv->ok()) { std::fprintf(stderr, "water-sim: cannot write %s\n", o.csv.c_str()); return 1; }
    csv->row(scene);
  }
  bool perStep = !o.pngSteps.empty();
  if (perStep && isPngStep(o, 0) && !writeFigure(scene, o, true)) return 1;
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
