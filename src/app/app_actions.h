// The action table's scene functions on the App (core/action_table.h): the page
// (web_main.cpp's act()) and the native window's keys run every action through this.
#pragma once

#include <utility>

#include "app/app.h"
#include "core/action_table.h"
#include "core/custom_object.h"
#include "core/intensity.h"

namespace sumyeon {

class AppActionHost : public ActionHost {
 public:
  explicit AppActionHost(App& app) : app_(app) {}
  int fire(const ShotSpec& shot) override { app_.fire(shot); return -1; }
  int jumpFish(const FishSpec& fish) override { app_.jumpFish(fish); return -1; }
  int dropSphere(const SphereDropSpec& drop) override { app_.drop(drop); return -1; }
  int addFloater(const FloatSpec& spec) override { return app_.addFloater(spec); }
  void addDent(const DentSpec& d) override { app_.dent(d.x, d.z, d.depth, d.radius); }
  void step(int n) override { app_.step(n); }
  std::vector<double> line(const LineSpec& spec) override { return app_.line(spec); }
  // The object's report (format, triangles, volume, ...) stays in lastMesh(); its mesh and
  // spheres go to the App.
  std::string loadMesh(const std::string& bytes, const std::string& name, const CustomObjectOptions& o) override {
    return adoptMesh(makeCustomObject(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), name, o));
  }
  // An object made elsewhere (the page's mesh worker: custom_object.h adoptCustomObject).
  std::string adoptMesh(CustomObject obj) {
    if (!obj.error.empty()) return obj.error;
    app_.setCustomObject(std::move(obj.mesh), obj.spheres, obj.mass);
    obj.mesh = Mesh{};
    lastMesh_ = std::move(obj);
    return "";
  }
  int addLabItem(const LabItem& item, std::string& error) override { return app_.scene().addLabItem(item, &error); }
  std::string moveLabItem(int id, double dx, double dz) override { return app_.scene().moveLabItem(id, dx, dz); }
  bool removeLabItem(int id) override { return app_.scene().removeLabItem(id); }
  void clearLab() override { app_.scene().clearLab(); }
  int addProbe(double x, double z, std::string& error) override { return app_.scene().addProbe(x, z, &error); }
  bool removeProbe(int id) override { return app_.scene().removeProbe(id); }
  void clearProbes() override { app_.scene().clearProbes(); }
  std::string startIntensity(int from) override { return app_.scene().startIntensity(from); }
  std::string intensityLine(const LineSpec& spec, std::vector<double>& out) override {
    return sceneIntensityLine(app_.scene(), spec, out);
  }
  const CustomObject& lastMesh() const { return lastMesh_; }

 private:
  App& app_;
  CustomObject lastMesh_;
};

}  // namespace sumyeon
