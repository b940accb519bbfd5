// Sumyeon's JavaScript API, part 1 of 5: value conversion. The API is one classic script,
// build/web/sumyeon.js, concatenated from web/sumyeon_values.js, sumyeon_registry.js,
// sumyeon_adaptive.js, sumyeon_input.js and sumyeon_playground.js (web/CMakeLists.txt,
// concat.cmake) so the page still opens from file://; the parts share one function scope.
// This part opens it and holds what only JavaScript can see of a value (bigint, arrays,
// getters, booleans): it reads and converts, and the core (core/params.h,
// core/action_table.h) checks ranges and words every message.
//
// Sumyeon's JavaScript API (a classic script, so the page opens from file://): one function,
// `await Sumyeon.create(canvasOrElement, options)`, which loads the WASM core
// (sumyeon-wasm.js, loaded before this file) and returns a Playground. The panel, the embed
// and lecture pages and the browser tests all use this API and nothing else.
//
// A playground is a good guest on someone else's page: it owns its canvas (passed, never
// looked up by id), its listeners, its frame loop and its core's memory, and destroy()
// gives all of them back. Any number of playgrounds, and of copies of these scripts, live
// on one page; they share one registry (window.__sumyeonRegistry) that refuses a second
// playground on a canvas and shares out the browser's WebGL contexts: a playground scrolled
// out of view or in a hidden tab pauses and gives its context back, showing its last frame.
(function (global) {
  'use strict';

  const VERSION = '@SUMYEON_VERSION@';  // the CMake project's version, put in by the build
  // NOTE: Chromium keeps at most 16 WebGL contexts a page and silently drops the oldest
  // beyond; the registry keeps its playgrounds under this many, leaving the page some.
  const CONTEXT_BUDGET = 12;
  const FIRE_INTERVAL_MS = 250;  // a held Space fires at most four shells a second
  // Copies the methods of `source` (a class) onto `target`'s prototype: the Playground is
  // one class written in several parts.
  function mixIn(target, source) {
    for (const name of Object.getOwnPropertyNames(source.prototype)) {
      if (name !== 'constructor') Object.defineProperty(target.prototype, name, Object.getOwnPropertyDescriptor(source.prototype, name));
    }
  }

  // A value as an error message shows it: what it is and what type.
  function describe(v) {
    if (typeof v === 'bigint') return v + 'n (a bigint)';
    if (Array.isArray(v)) return '[' + v.map(String).join(', ') + '] (an array)';
    if (v === null) return 'null';
    if (typeof v === 'object') return 'an object';
    if (typeof v === 'string') return "'" + v + "' (a string)";
    return String(v) + ' (a ' + typeof v + ')';
  }
  function messageOf(e) { return String((e && e.message) || e); }

  // Reads every own key of `obj` once, in JavaScript, so that a getter or a toString that
  // throws does so here and never inside the core (where it would leak the WASM stack).
  function readObject(obj, what) {
    if (obj === null || typeof obj !== 'object' || Array.isArray(obj)) {
      throw new TypeError(what + ': expected an object, got ' + describe(obj));
    }
    const out = {};
    for (const key of Object.keys(obj)) {
      let v;
      try { v = obj[key]; } catch (e) { throw new RangeError(key + ': reading the value threw: ' + messageOf(e)); }
      out[key] = v;
    }
    return out;
  }

  // Parameters as the core takes them (web_values.cpp applyValues checks them all: types,
  // ranges, choices and the message): each value read once here (getters), the custom
  // filter's nine weights copied out of their list (an array's entries read once).
  function plainParams(obj, what) {
    const values = readObject(obj, what);
    if (Array.isArray(values.weights)) values.weights = Array.from(values.weights);
    return values;
  }

  // An action's options for the core's act() (core/action_table.h checks their keys, types
  // and ranges): each value read once here; none given is none.
  function actionValues(obj, what) {
    if (obj === undefined || obj === null) return null;
    return readObject(obj, what);
  }

  // Camera and recorder options, which the core does not check: numbers only.
  function plainNumbers(obj, what) {
    if (obj === undefined || obj === null) return null;
    const values = readObject(obj, what);
    for (const [key, v] of Object.entries(values)) {
      if (typeof v !== 'number') throw new RangeError(key + ': ' + describe(v) + ' is not a number');
    }
    return values;
  }

  // line()'s spec ({row}, {column} or {x0, z0, x1, z1, samples}), read once; the core's
  // act('line') checks its shape and ranges.
  function lineValues(spec, what) {
    if (spec === null || typeof spec !== 'object') throw new TypeError(what + ': expected {row}, {column} or {x0, z0, x1, z1, samples}');
    return readObject(spec, what);
  }
  // A row or a column comes back as the grid's own floats, a segment as doubles.
  function lineResult(values, samples) {
    return 'row' in values || 'column' in values ? Float32Array.from(samples) : samples;
  }

  const VIEW_KEYS = ['spheres', 'trajectory', 'exaggeration'];
  // The drawn water's heights (and slopes) times this; the bodies and the caustics keep the
  // true heights (web/README.md, The look).
  const EXAGGERATION_MIN = 1, EXAGGERATION_MAX = 10;
  function exaggerationOf(v) {
    const x = typeof v === 'number' ? v : typeof v === 'string' && v.trim() !== '' ? Number(v) : NaN;
    if (!(x >= EXAGGERATION_MIN && x <= EXAGGERATION_MAX)) {
      const shown = typeof v === 'number' || typeof v === 'string' ? "'" + String(v) + "'" : describe(v);
      throw new RangeError('exaggeration: ' + shown +
        ' is out of range [' + EXAGGERATION_MIN + ', ' + EXAGGERATION_MAX + '] (1: the true heights)');
    }
    return x;
  }
  function plainView(view) {
    if (view === undefined) return {};
    const values = readObject(view, 'view');
    for (const key of Object.keys(values)) {
      if (!VIEW_KEYS.includes(key)) throw new RangeError("view: '" + key + "' is not spheres, trajectory or exaggeration");
      values[key] = key === 'exaggeration' ? exaggerationOf(values[key]) : Boolean(values[key]);
    }
    return values;
  }
  // exaggeration=4 from a query (lenient, as the parameters: a bad value is reported and 1 used).
  function exaggerationFromQuery(query, messages) {
    const text = new URLSearchParams(query || '').get('exaggeration');
    if (text === null) return undefined;
    try { return exaggerationOf(text); } catch (e) { messages.push('URL: ' + e.message + '; the default is used'); return undefined; }
  }

  // spheres=1|0, trajectory=1|0 from a query (the view's toggles, as a share link writes them;
  // lenient: a bad value is reported and the default kept).
  function toggleViewFromQuery(query, messages) {
    const out = {}, search = new URLSearchParams(query || '');
    for (const key of ['spheres', 'trajectory']) {
      const text = search.get(key);
      if (text === null) continue;
      if (text === '1' || text === '0') out[key] = text === '1';
      else messages.push('URL: ' + key + ": '" + text + "' is not one of 1|0; the default is used");
    }
    return out;
  }

  // Parameter values: the URL query's (lenient: a bad value is left out with a message naming
  // it), then the embedder's explicit options on top (strict: a bad one rejects create()).
  // Decisions about the query do not depend on the order of its keys.
  function gatherValues(module, options, specs) {
    // NOTE: 'weights' is the custom filter's nine weights (w00..w22) as one list.
    const names = specs.map((s) => s.name).concat(['weights']);
    const explicit = {};
    const given = Object.assign({}, options.params ? readObject(options.params, 'params') : {});
    for (const key of Object.keys(options)) if (names.includes(key)) given[key] = options[key];
    Object.assign(explicit, plainParams(given, 'options'));
    const strict = module.checkValues(explicit);
    if (strict) throw new RangeError(strict);
    const messages = [];
    const query = {};
    for (const [key, text] of new URLSearchParams(options.query || '')) {
      if (!names.includes(key)) continue;  // other query keys belong to the page
      if (key in explicit) { messages.push('URL: ' + key + ' is set by the page; the URL value is not used'); continue; }
      query[key] = text;  // a repeated key: the last one
    }
    // Each value against its own range alone, then the rest together; if they conflict
    // (the sponge must fit the grid), they are dropped in the table's order until they fit.
    for (const key of Object.keys(query)) {
      const error = module.checkValue(key, query[key]);
      if (error) { messages.push('URL: ' + error + '; the default is used'); delete query[key]; }
    }
    let error = module.checkValues(Object.assign({}, query, explicit));
    for (const key of names) {
      if (!error) break;
      if (!(key in query)) continue;
      messages.push('URL: ' + key + "='" + query[key] + "' is left out: " + error);
      delete query[key];
      error = module.checkValues(Object.assign({}, query, explicit));
    }
    return { values: Object.assign({}, query, explicit), messages };
  }

  // cam=yaw,pitch,distance (degrees, degrees, metres) from a query, as shareLink() writes it.
  function cameraFromQuery(query, messages) {
    const text = new URLSearchParams(query || '').get('cam');
    if (text === null) return null;
    const v = text.split(',').map(Number);
    if (v.length !== 3 || !v.every(Number.isFinite)) {
      messages.push("URL: cam '" + text + "' is not yaw,pitch,distance (three numbers); the default view is used");
      return null;
    }
    return { yaw: v[0], pitch: v[1], distance: v[2] };
  }

  function toArray(list) {
    return Array.from({ length: list.length }, (_, i) => list[i]);
  }
