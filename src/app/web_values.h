// Conversions between JavaScript values and the core's data for the embind glue: parameter
// objects in and out (validated all-or-nothing), action overrides, stats, the spec table.
#pragma once

#include <emscripten/val.h>

#include <string>

#include "app/app.h"
#include "core/action_table.h"
#include "core/wave_lab.h"
#include "core/custom_object.h"

namespace sumyeon {

// Sets every key of `values` on a copy of `params`, then checks consistency; on success the
// copy replaces `params`, on error `params` is unchanged and the message names the key.
std::string applyValues(Params& params, const emscripten::val& values);
// The message applyValues() would give on the defaults, or "": for options before a start.
std::string checkValues(emscripten::val values);
// One value against its own range only (no relation to other values): "" or the message.
std::string checkValue(std::string key, emscripten::val value);
// Every parameter by its name (a choice as its label; "4" and "8" as numbers) and weights:
// the nine custom weights as a list.
emscripten::val valuesOf(const Params& params);
// An action's values as act() gets them: numbers, and its text argument (def.textArg:
// add's kind, loadMesh's name) a string; "" or the message naming the key (and, for a value
// of another type, the argument's range at `params`).
std::string actionInputOf(const ActionDef& def, const Params& params, const emscripten::val& values, ActionInput& out);
// What loadMesh made: {format, triangles, closed, volume, mass, spheres, coverage, excess,
// warnings: [text]}.
emscripten::val meshReport(const CustomObject& object);
// The action table (core/action_table.h) at the values `current` (undefined: the defaults):
// [{name, help, helpKo, text (the text argument's key or null), flag ('--drop' or null), key
// (the KeyboardEvent code or null), button (null or the panel's), args: [{key, name, unit,
// min, max, integer, default, range, help, helpKo}]}]; `name` is what messages call it.
emscripten::val actionSpecsValue(const emscripten::val& current);
// {backend, reason, renderer, grid, steps, bodies, stepMs, simMs, drawMs, frameMs, fps,
// paused, impacts, lastImpact: {x, z, step} or null, stopped, meshLevel, meshCells,
// floaterLag}.
emscripten::val statsOf(const AppStats& stats);
// {yaw, pitch, distance}: radians, radians, metres.
emscripten::val cameraOf(const OrbitCamera& camera);
// The live bodies: [{id, kind, x, y, z, vx, vy, vz, touching, contacts, spheres, accelFactor,
// motion, mass}], floaters also {tilt, heading (degrees), attitude: [x, y, z, w], waterLevel,
// waterSlopeX, waterSlopeZ}.
emscripten::val bodiesOf(const std::vector<Body>& bodies);
// The wave lab's items: [{id, kind, shape (a medium), wave (a source), and the keys the kind
// reads (core/wave_lab.h labKeys)}], in metres, Hz, seconds and degrees; a source's entry also
// has wavelength: what the core predicts at `params` (sourceWavelength, m; 0 past the filter).
emscripten::val labItemsOf(const std::vector<LabItem>& items, const Params& params);
// The gallery (core/setup.h): [{name, title, titleKo, about, text}].
emscripten::val setupsValue();
// The body kinds' table (body_kinds.h) for menus and docs: [{name, label, labelKo, motion,
// placeable, spheres, mass, help}].
emscripten::val kindsValue();
// The paper's presets from the core (scenarioPreset): [{name, values}], every value each
// preset names (af, dp, afMode), so applying one after the other leaves the paper's values.
emscripten::val presetsValue();
// The current filter: {kernel, dp, weights, sum, symbolMin, symbolMax, imagMax, growth,
// growthMode: [kx, ky], stable, marginal, problem, speedAxis, speedDiagonal, speeds:
// [{wavelength, axis, diagonal, groupAxis, groupDiagonal}]}.
emscripten::val filterOf(const Params& params);
// {start: [x, y, z], landing: {x, z} or null}.
emscripten::val shotLineOf(const Trajectory& shot, const Params& params);
// The parameter table: [{name, unit, min, max, integer, help, default, choices (a list or
// null), range}].
emscripten::val paramSpecsValue();

}  // namespace sumyeon
