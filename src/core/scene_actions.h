// The action table's scene functions on a Scene (core/action_table.h): what water-sim and
// the native tests run actions on. The page and the window run them on App instead
// (app/app_actions.h), which adds the GPU's snapshot and context to each.
#pragma once

#include "core/action_table.h"
#include "core/custom_object.h"
#include "core/intensity.h"
#include "core/scene.h"

namespace sumyeon {

class SceneActionHost : public ActionHost {
 public:
  explicit SceneActionHost(Scene& scene) : scene_(scene) {}
  int fire(const ShotSpec& shot) override { return scene_.fire(shot); }
  int jumpFish(const FishSpec& fish) override { return scene_.jumpFish(fish); }
  int dropSphere(const SphereDropSpec& drop) override { return scene_.dropSphere(drop); }
  int addFloater(const FloatSpec& spec) override { return scene_.addFloater(spec); }
  void addDent(const DentSpec& d) override { scene_.addDent(d.x, d.z, d.depth, d.radius); }
  void step(int n) override {
    for (int i = 0; i < n; ++i) scene_.step();
  }
  std::vector<double> line(const LineSpec& spec) override {
    return readLine(scene_.water(), spec, scene_.params().grid(), scene_.params().size());
  }
  std::string loadMesh(const std::string& bytes, const std::string& name, const CustomObjectOptions& o) override {
    return adoptMesh(makeCustomObject(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), name, o));
  }
  // An object made elsewhere (the page's mesh worker, custom_object.h adoptCustomObject)
  // installed as loadMesh installs its own: "" or its error, which changes nothing.
  std::string adoptMesh(CustomObject obj) {
    if (obj.error.empty()) scene_.setCustomObject(std::move(obj.mesh), std::move(obj.spheres), obj.mass);
    return obj.error;
  }
  int addLabItem(const LabItem& item, std::string& error) override { return scene_.addLabItem(item, &error); }
  std::string moveLabItem(int id, double dx, double dz) override { return scene_.moveLabItem(id, dx, dz); }
  bool removeLabItem(int id) override { return scene_.removeLabItem(id); }
  void clearLab() override { scene_.clearLab(); }
  int addProbe(double x, double z, std::string& error) override { return scene_.addProbe(x, z, &error); }
  bool removeProbe(int id) override { return scene_.removeProbe(id); }
  void clearProbes() override { scene_.clearProbes(); }
  std::string startIntensity(int from) override { return scene_.startIntensity(from); }
  std::string intensityLine(const LineSpec& spec, std::vector<double>& out) override {
    return sceneIntensityLine(scene_, spec, out);
  }

 private:
  Scene& scene_;
};

}  // namespace sumyeon
