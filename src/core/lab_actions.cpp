// The wave lab's actions (lab_actions.h): the items from checked values, and the scene calls.
#include "core/lab_actions.h"

#include <cmath>

namespace sumyeon {
namespace {

bool given(const ActionValues& values, std::string_view key) {
  for (const auto& kv : values)
    if (kv.first == key) return true;
  return false;
}

ActionResult runLabItem(ActionHost& host, const Params& params, const ActionInput& in, const char* name) {
  LabItem item;
  ActionResult r{labItemWith(*findAction(name), params, in, item)};
  if (r.error.empty()) r.id = host.addLabItem(item, r.error);
  return r;
}

}  // namespace

ActionResult runWall(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "wall"); }
ActionResult runSlits(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "slits"); }
ActionResult runBlock(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "block"); }
ActionResult runDisc(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "disc"); }
ActionResult runMedium(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "medium"); }
ActionResult runSource(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "source"); }
ActionResult runLineSource(ActionHost& h, const Params& p, const ActionInput& in) { return runLabItem(h, p, in, "lineSource"); }
ActionResult runMoveLab(ActionHost& host, const Params& params, const ActionInput& in) {
  const ActionDef& def = *findAction("moveLab");
  ActionResult r{checkActionValues(def, params, in.values)};
  if (r.error.empty())
    r.error = host.moveLabItem(static_cast<int>(actionValue(def, params, in.values, "id")),
                               actionValue(def, params, in.values, "dx"), actionValue(def, params, in.values, "dz"));
  return r;
}
ActionResult runRemoveLab(ActionHost& host, const Params& params, const ActionInput& in) {
  const ActionDef& def = *findAction("removeLab");
  ActionResult r{checkActionValues(def, params, in.values)};
  int id = static_cast<int>(actionValue(def, params, in.values, "id"));
  if (r.error.empty() && !host.removeLabItem(id)) r.error = "id: " + std::to_string(id) + " is not an item of the lab";
  return r;
}
ActionResult runClearLab(ActionHost& host, const Params& params, const ActionInput& in) {
  ActionResult r{checkActionValues(*findAction("clearLab"), params, in.values)};
  if (r.error.empty()) host.clearLab();
  return r;
}

ActionResult runProbe(ActionHost& host, const Params& params, const ActionInput& in) {
  const ActionDef& def = *findAction("probe");
  ActionResult r{checkActionValues(def, params, in.values)};
  for (const char* key : {"x", "z"})
    if (r.error.empty() && !given(in.values, key)) r.error = std::string(key) + ": missing (probe takes x, z)";
  if (r.error.empty())
    r.id = host.addProbe(actionValue(def, params, in.values, "x"), actionValue(def, params, in.values, "z"), r.error);
  return r;
}
ActionResult runRemoveProbe(ActionHost& host, const Params& params, const ActionInput& in) {
  const ActionDef& def = *findAction("removeProbe");
  ActionResult r{checkActionValues(def, params, in.values)};
  int id = static_cast<int>(actionValue(def, params, in.values, "id"));
  if (r.error.empty() && !host.removeProbe(id)) r.error = "id: " + std::to_string(id) + " is not a probe";
  return r;
}
ActionResult runClearProbes(ActionHost& host, const Params& params, const ActionInput& in) {
  ActionResult r{checkActionValues(*findAction("clearProbes"), params, in.values)};
  if (r.error.empty()) host.clearProbes();
  return r;
}

std::string labItemWith(const ActionDef& def, const Params& params, const ActionInput& in, LabItem& out) {
  out = LabItem{};
  std::string name = def.name;
  for (LabKind k : {LabKind::Wall, LabKind::Slits, LabKind::Block, LabKind::Disc, LabKind::Medium, LabKind::Source,
                    LabKind::LineSource})
    if (name == labKindName(k)) out.kind = k;  // the row's name is the kind's
  if (out.kind == LabKind::Medium) {
    std::string shape = in.text.empty() ? "box" : in.text;
    bool found = false;
    for (MediumShape m : {MediumShape::Box, MediumShape::Disc, MediumShape::Lens, MediumShape::Prism, MediumShape::Ramp})
      if (shape == mediumShapeName(m)) { out.shape = m; found = true; }
    if (!found) return "shape: '" + printable(shape) + "' is not a medium's shape; shapes: box, disc, lens, prism, ramp";
  }
  if (out.kind == LabKind::Source || out.kind == LabKind::LineSource) {
    std::string wave = in.text.empty() ? "sine" : in.text;
    bool found = false;
    for (Waveform w : {Waveform::Sine, Waveform::Pulse, Waveform::Packet})
      if (wave == waveformName(w)) { out.wave = w; found = true; }
    if (!found) return "wave: '" + printable(wave) + "' is not a waveform; waveforms: sine, pulse, packet";
  }
  if (std::string e = checkActionValues(def, params, in.values); !e.empty()) return e;
  std::string keys = labKeys(out.kind, out.shape);
  std::string who = out.kind == LabKind::Medium ? std::string("a medium ") + mediumShapeName(out.shape) : name;
  auto reads = [&](std::string_view key) { return labReads(out.kind, out.shape, key); };
  for (const auto& kv : in.values)
    if (!reads(kv.first)) return "'" + printable(kv.first) + "' is not a key of " + who + "; its keys: " + keys;
  // The geometry has no default: every point of the shape, and a round shape's radius, is given.
  for (const char* key : {"x0", "z0", "x1", "z1", "x2", "z2", "x", "z", "r"})
    if (reads(key) && !given(in.values, key)) return std::string(key) + ": missing (" + who + " takes " + keys + ")";
  auto v = [&](const char* key) { return actionValue(def, params, in.values, key); };
  if (reads("x0")) out.x0 = v("x0"), out.z0 = v("z0"), out.x1 = v("x1"), out.z1 = v("z1");
  if (reads("x2")) out.x2 = v("x2"), out.z2 = v("z2");
  if (reads("x")) out.x0 = v("x"), out.z0 = v("z");
  if (reads("r")) out.r = v("r");
  if (reads("t")) out.t = v("t");
  if (reads("n")) out.n = static_cast<int>(v("n"));
  if (reads("w")) out.w = v("w");
  if (reads("d")) out.d = v("d");
  if (reads("s")) out.s = v("s");
  if (reads("f")) {
    out.f = v("f"), out.a = v("a"), out.phase = v("phase"), out.start = v("start"), out.stop = v("stop");
    if (reads("vx")) out.vx = v("vx"), out.vz = v("vz");
  }
  return checkLabItem(out, params);
}

}  // namespace sumyeon
