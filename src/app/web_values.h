// Conversions between JavaScript values and the core's data for the embind glue: parameter
// objects in and out (validated all-or-nothing), action overrides, stats, the spec table.
#pragma once

#include <emscripten/val.h>

#include <string>

#include "app/actions.h"
#include "app/app.h"

namespace sumyeon {

// Sets every key of `values` on a copy of `params`, then checks consistency; on success the
// copy replaces `params`, on error `params` is unchanged and the message names the key.
std::string applyValues(Params& params, const emscripten::val& values);
// The message applyValues() would give on the defaults, or "": for options before a start.
std::string checkValues(emscripten::val values);
// One value against its own range only (no relation to other values): "" or the message.
std::string checkValue(std::string key, emscripten::val value);
emscripten::val valuesOf(const Params& params);
// Numbers only; undefined or null gives no overrides.
std::string overridesOf(const emscripten::val& values, Overrides& out);
emscripten::val statsOf(const AppStats& stats);
// {yaw, pitch, distance}: radians, radians, metres.
emscripten::val cameraOf(const OrbitCamera& camera);
// The live bodies: [{id, kind, x, y, z, vx, vy, vz, touching, contacts, spheres, accelFactor}].
emscripten::val bodiesOf(const std::vector<Body>& bodies);
// The body kinds' table (body_kinds.h) for menus and docs.
emscripten::val kindsValue();
// The paper's presets from the core (scenarioPreset): [{name, values}], every value each
// preset names (af, dp, afMode), so applying one after the other leaves the paper's values.
emscripten::val presetsValue();
// The current filter: weights, sum, symbol range, growth, stability, wave speeds.
emscripten::val filterOf(const Params& params);
emscripten::val shotLineOf(const Trajectory& shot, const Params& params);
// The parameter table: name, unit, min, max, default, integer, choices, help.
emscripten::val paramSpecsValue();

}  // namespace sumyeon
