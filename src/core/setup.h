// Setups: a scene as a small JSON text, and the gallery of named ones (the double slit, the
// lens, the Doppler effect, the paper's cannon and fish, ...). Every front end opens them
// the same way: water-sim --setup NAME|FILE, the page's ?setup=NAME and ?lab=TEXT and
// p.setup(), the native window's --setup.
//
//   {
//     "name": "double-slit",                       (optional; a gallery setup's key)
//     "title": "Double slit", "titleKo": "...",     (optional)
//     "about": "one line on what it shows",        (optional; "aboutKo" in Korean)
//     "params": {"grid": 256, "size": 20, "dp": 1, "kernel": "8", ...},
//     "do": [ {"action": "slits", "x0": -10, "z0": 0, ...}, {"action": "fire"}, ... ],
//     "probes": [[0, 6], [2.5, 6]],                 (optional; x, z in metres)
//     "camera": {"yaw": 0, "pitch": 60, "distance": 30}   (optional; the page's camera)
//   }
//
// "params" are the parameter table's API names (params.h) with numbers or a choice's label;
// every other parameter takes its default. "do" runs rows of the action table in order
// (action_table.h), each key one of the row's arguments or its text argument (a medium's
// shape, a source's wave, a floater's kind). Applying a setup replaces the whole scene.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/action_table.h"
#include "core/params.h"
#include "core/probes.h"

namespace sumyeon {

struct SetupAction {
  std::string action;  // a row of allActions()
  ActionInput input;
};

struct Setup {
  std::string name, title, titleKo, about, aboutKo;
  std::vector<std::pair<ParamId, std::string>> params;  // as Params::setText takes them
  std::vector<SetupAction> actions;
  std::vector<std::pair<double, double>> probes;
  std::vector<std::pair<std::string, double>> camera;   // yaw, pitch, distance, ...
};

// Reads and checks a setup: "" or the message naming the field and why ("do[2] (slits): d:
// ..."). The check runs every parameter and every action's values against the final
// parameters (a lab item's own check too), so a setup that reads is one that applies.
std::string parseSetup(std::string_view text, Setup& out);
// The parameters a setup gives (every other one at its default): "" or the message.
std::string setupParams(const Setup& setup, Params& out);
// Runs the setup's actions on `host` with these parameters (the scene already reset to
// them): "" or the first action's message.
std::string runSetupActions(const Setup& setup, ActionHost& host, const Params& params);
// The scene's setup now: every parameter that differs from its default (not the device's
// and the view's: backend, resolution, caustics, underwater), the lab's items in order and
// the probes. runSetupActions() places a setup's probes after its actions, in place of the
// scene's (a setup without probes leaves the scene's as they are).
Setup setupOf(const Params& params, const std::vector<LabItem>& lab, const std::vector<ProbePoint>& probes = {});
// The setup as JSON text (the form parseSetup reads).
std::string setupText(const Setup& setup);

struct GallerySetup {
  const char* name;
  const char* text;  // its JSON
};
const std::vector<GallerySetup>& setupGallery();
// A gallery setup's text by name, or nullptr.
const char* findGallerySetup(std::string_view name);
// "one-source, two-sources, ...": the gallery's names.
std::string galleryNames();

}  // namespace sumyeon
