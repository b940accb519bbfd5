// water-soak: a long run of the core at extreme parameters with random bodies. Every step the
// field must stay finite and within a bound; the resident memory must stay flat. The short
// versions run in CTest (native and sanitizer builds), the long one from scripts/soak.sh.
//
// usage: water-soak [--steps K] [--grid N] [--seed S] [--segment K] [--bound M] [--open 0|1]
// Each segment of K steps draws new parameters from the extremes (Dp 1 or 0.9, kernel 4 or 8,
// reflect or absorb, AF -1, 0 or +1 fixed or physical at coefficient 0 or 1, each form of
// equation (3), softness 0 or 4, volume keep or free) and keeps the water (but a segment with
// Dp 1 and a reflecting border, where energy only adds up, hands on the water at rest);
// bodies (shells at any angle and force, fish, dropped spheres) start at random steps.
// --params "afForm=body ..." pins parameters for every segment; --open 1 leaves out the closed
// segments (Dp 1 with walls: there the bodies' energy only adds up and heights grow without a
// bound, so such a run checks only that every value stays finite: --bound 1e30).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/scene.h"

using namespace sumyeon;

namespace {

long residentKb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4;  // 4 KiB pages
}

struct Options {
  long steps = 100000;
  int grid = 64;
  unsigned seed = 1;
  long segment = 5000;
  double bound = 1000.0;  // metres: heights beyond this are a failure
  std::string fixed;    // "name=value ..." set after every draw (pins those parameters)
  bool open = false;    // --open 1: no segment with Dp 1 and walls (energy can always leave)
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string k = argv[i];
    double v;
    if (k == "--params") { o.fixed = argv[i + 1]; continue; }
    if (!parseDecimal(argv[i + 1], v)) return false;
    if (k == "--steps") o.steps = static_cast<long>(v);
    else if (k == "--grid") o.grid = static_cast<int>(v);
    else if (k == "--seed") o.seed = static_cast<unsigned>(v);
    else if (k == "--segment") o.segment = static_cast<long>(v);
    else if (k == "--bound") o.bound = v;
    else if (k == "--open") o.open = v != 0;
    else return false;
  }
  return argc % 2 == 1 && o.steps > 0 && o.grid >= 16 && o.segment > 0;
}

template <typename T>
T pick(std::mt19937& rng, std::initializer_list<T> options) {
  std::uniform_int_distribution<size_t> d(0, options.size() - 1);
  return *(options.begin() + d(rng));
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Parameters from the extremes of their ranges; "" or the message of a refused value.
std::string drawParams(std::mt19937& rng, Params& p, std::string& label, const std::string& fixed,
                       bool open) {
  struct Choice { ParamId id; std::string text; };
  std::vector<Choice> c = {
      {ParamId::Damping, pick(rng, {"1", "1", "0.999", "0.9"})},
      {ParamId::Kernel, pick(rng, {"4", "8"})},
      {ParamId::Boundary, pick(rng, {"reflect", "absorb"})},
      {ParamId::AccelFactor, pick(rng, {"-1", "0", "1"})},
      {ParamId::AfMode, pick(rng, {"fixed", "physical"})},
      {ParamId::AfCoeff, pick(rng, {"0", "0.075", "1"})},
      {ParamId::AfForm, pick(rng, {"offset", "push", "body", "share"})},
      {ParamId::Softness, pick(rng, {"0", "3", "4"})},
      {ParamId::Volume, pick(rng, {"keep", "free"})},
      {ParamId::Sponge, pick(rng, {"1", "4", "16"})},
  };
  label.clear();
  for (const Choice& x : c) {
    if (std::string e = p.setText(x.id, x.text); !e.empty()) return e;
    label += std::string(paramSpec(x.id).name) + "=" + x.text + " ";
  }
  size_t start = 0;
  while (start < fixed.size()) {
    size_t end = fixed.find(' ', start);
    if (end == std::string::npos) end = fixed.size();
    std::string item = fixed.substr(start, end - start);
    start = end + 1;
    size_t eq = item.find('=');
    auto id = eq == std::string::npos ? std::nullopt : findParam(item.substr(0, eq));
    if (!id) return "--params: '" + item + "' is not name=value";
    if (std::string e = p.setText(*id, item.substr(eq + 1)); !e.empty()) return e;
    label += "(" + item + ") ";
  }
  if (open && p.damping() == 1.0f && p.boundary() == Boundary::Reflect) {
    p.setText(ParamId::Boundary, "absorb");
    label += "(boundary=absorb: --open) ";
  }
  if (p.boundary() == Boundary::Absorb && p.sponge() * 4 > p.grid()) p.setText(ParamId::Sponge, "1");
  return p.checkConsistency();
}

void spawn(std::mt19937& rng, Scene& scene) {
  const Params& p = scene.params();
  float half = 0.5f * p.size();
  switch (pick(rng, {0, 1, 2})) {
    case 0: {
      ShotSpec s{static_cast<float>(uniform(rng, 0, 89)), static_cast<float>(uniform(rng, -80, 80)),
                 static_cast<float>(uniform(rng, 10, 5000)), static_cast<float>(uniform(rng, 0.05, 1)),
                 static_cast<float>(pick(rng, {1100.0, 1500.0, 11340.0, 20000.0}))};
      scene.fire(s);
      break;
    }
    case 1:
      scene.jumpFish({static_cast<float>(uniform(rng, -half, half)), static_cast<float>(uniform(rng, -half, half)),
                      static_cast<float>(uniform(rng, -360, 360)), static_cast<float>(uniform(rng, 0.5, 15)),
                      static_cast<float>(uniform(rng, 10, 85))});
      break;
    default:
      scene.dropSphere({static_cast<float>(uniform(rng, -half, half)), static_cast<float>(uniform(rng, -half, half)),
                        static_cast<float>(uniform(rng, 0.05, 1)), static_cast<float>(uniform(rng, 0, 50)),
                        static_cast<float>(uniform(rng, 1100, 20000))});
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: water-soak [--steps K] [--grid N] [--seed S] [--segment K] [--bound M] [--open 0|1] [--params 'name=value ...']\n");
    return 2;
  }
  std::mt19937 rng(o.seed);
  Params p;
  p.set(ParamId::Grid, o.grid);
  p.set(ParamId::Size, 10);
  std::string label;
  if (std::string e = drawParams(rng, p, label, o.fixed, o.open); !e.empty()) {
    std::fprintf(stderr, "water-soak: %s\n", e.c_str());
    return 1;
  }
  Scene scene(p);
  std::vector<float> h;
  double peak = 0.0, segPeak = 0.0;
  long bodies = 0, rssStart = 0, rssMax = 0;
  for (long step = 1; step <= o.steps; ++step) {
    if (step % o.segment == 0) {
      if (std::getenv("SOAK_TRACE")) std::fprintf(stderr, "segment peak %.3g: %s\n", segPeak, label.c_str());
      segPeak = 0;
      Params next = scene.params();
      if (std::string e = drawParams(rng, next, label, o.fixed, o.open); !e.empty()) {
        std::fprintf(stderr, "water-soak: %s\n", e.c_str());
        return 1;
      }
      // NOTE: with Dp 1 and a reflecting border no energy ever leaves, so the bodies' energy
      // adds up without bound; such a closed segment hands on a water at rest.
      const Params& was = scene.params();
      bool closed = was.damping() == 1.0f && was.boundary() == Boundary::Reflect;
      scene.setParams(next);
      if (closed) scene.reset();
    }
    // About one new body every 40 steps, at most 12 at a time.
    if (scene.bodies().size() < 12 && std::uniform_int_distribution<int>(0, 39)(rng) == 0) {
      spawn(rng, scene);
      ++bodies;
    }
    scene.step();
    scene.heights(h);
    for (size_t i = 0; i < h.size(); ++i) {
      float v = h[i];
      if (!std::isfinite(v) || std::fabs(v) > o.bound) {
        std::fprintf(stderr, "water-soak: step %ld: h[%zu] = %g (bound %g); segment: %s\n", step, i,
                     static_cast<double>(v), o.bound, label.c_str());
        return 1;
      }
      peak = std::max(peak, static_cast<double>(std::fabs(v)));
      segPeak = std::max(segPeak, static_cast<double>(std::fabs(v)));
    }
    for (const Body& b : scene.bodies())
      if (!std::isfinite(b.position.x + b.position.y + b.position.z + b.velocity.x + b.velocity.y + b.velocity.z)) {
        std::fprintf(stderr, "water-soak: step %ld: body %d not finite\n", step, b.id);
        return 1;
      }
    // NOTE: the scene keeps every body ever made (history) for reports; a soak resets it
    // now and then, as the page's reset would, so that memory can be flat.
    if (step % o.segment == o.segment / 2 && scene.bodies().empty()) scene.reset();
    if (step == std::min(o.steps, 2 * o.segment)) rssStart = residentKb();
    rssMax = std::max(rssMax, residentKb());
  }
  long growth = rssMax - rssStart;
  std::printf("water-soak: %ld steps, grid %d, seed %u, %ld bodies, peak |h| %.4g m, "
              "resident %ld kB (growth after warm-up %ld kB)\n",
              o.steps, o.grid, o.seed, bodies, peak, rssMax, growth);
#if defined(__SANITIZE_ADDRESS__)
  // NOTE: AddressSanitizer's quarantine holds freed memory on purpose: no check here.
  std::printf("water-soak: memory not checked under AddressSanitizer\n");
  growth = 0;
#endif
  if (rssStart > 0 && growth > 4096) {
    std::fprintf(stderr, "water-soak: memory grew by %ld kB after warm-up\n", growth);
    return 1;
  }
  return 0;
}
