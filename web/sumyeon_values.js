// Sumyeon's JavaScript API, part 1 of 9: value conversion. The API is one classic script,
// build/web/sumyeon.js, concatenated from web/sumyeon_values.js, sumyeon_registry.js,
// sumyeon_adaptive.js, sumyeon_input.js, sumyeon_lab.js, sumyeon_probes.js,
// sumyeon_intensity.js, sumyeon_mesh_worker.js and sumyeon_playground.js (web/CMakeLists.txt,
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
  const FIRE_INTERVAL_MS = 250;
  // step(n): up to STEP_NOW_MAX steps run at once; more in slices of SLICE_MS across frames.
  const STEP_NOW_MAX = 400, STEP_MAX = 100000, SLICE_MS = 8;
  const SHARE_SCHEMES = ['http:', 'https:', 'file:'];  // the bases shareLink() takes  // a held Space fires at most four shells a second
  // Copies the methods of `source` (a class) onto `target`'s prototype: the Playground is
  // one class written in several parts.
  function mixIn(target, source) {
    for (const name of Object.getOwnPropertyNames(source.prototype)) {
      if (name !== 'constructor') Object.defineProperty(target.prototype, name, Object.getOwnPropertyDescriptor(source.prototype, name));
    }
  }

  // Text of the input as a message quotes it: at most QUOTE_MAX characters, then how long it
  // was (as the core's printable(), core/params.h kQuoteMax), so a 20 MB value gives a short message.
  const QUOTE_MAX = 80;
  function quote(text) {
    text = String(text);
    return text.length > QUOTE_MAX ? text.slice(0, QUOTE_MAX) + '... (' + text.length + ' characters in all)' : text;
  }
  // A value as an error message shows it: what it is and what type.
  function describe(v) {
    if (typeof v === 'bigint') return quote(v) + 'n (a bigint)';
    if (Array.isArray(v)) return '[' + quote(v.slice(0, QUOTE_MAX).map((x) => quote(x)).join(', ')) + '] (an array)';
    if (v === null) return 'null';
    if (typeof v === 'object') return 'an object';
    if (typeof v === 'string') return "'" + quote(v) + "' (a string)";
    return quote(v) + ' (a ' + typeof v + ')';
  }
  // A plain object: {...} or Object.create(null), of any realm (a frame's objects too); not a
  // Date, a Map, an array or a class's instance, whose keys are not what it holds.
  function isPlainObject(v) {
    if (v === null || typeof v !== 'object' || Array.isArray(v)) return false;
    if (Object.prototype.toString.call(v) !== '[object Object]') return false;
    const proto = Object.getPrototypeOf(v);
    return proto === null || Object.getPrototypeOf(proto) === null;
  }
  // What kind of object a refused one is: 'a Date', 'a Map', 'an object with a prototype of its own'.
  function kindOf(v) {
    const tag = Object.prototype.toString.call(v).slice(8, -1);
    if (tag !== 'Object') return (/^[AEIOU]/.test(tag) ? 'an ' : 'a ') + tag;
    return 'an object with a prototype of its own (not a plain {...})';
  }
  function messageOf(e) { return String((e && e.message) || e); }

  // Reads every own key of `obj` once, in JavaScript, so that a getter or a toString that
  // throws does so here and never inside the core (where it would leak the WASM stack).
  function readObject(obj, what) {
    if (obj === null || typeof obj !== 'object' || Array.isArray(obj)) {
      throw new TypeError(what + ': expected an object, got ' + describe(obj));
    }
    if (!isPlainObject(obj)) throw new TypeError(what + ': expected a plain object {...}, got ' + kindOf(obj));
    const out = {};
    for (const key of Object.keys(obj)) {
      // NOTE: out['__proto__'] = v would set out's prototype, not a key: refused by name.
      if (key === '__proto__') throw new RangeError(what + ": '__proto__' is not a key it takes");
      let v;
      try { v = obj[key]; } catch (e) { throw new RangeError(quote(key) + ': reading the value threw: ' + quote(messageOf(e))); }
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
      if (typeof v !== 'number') throw new RangeError(quote(key) + ': ' + describe(v) + ' is not a number');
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

  const VIEW_KEYS = ['spheres', 'trajectory', 'exaggeration', 'intensity'];
  // The drawn water's heights (and slopes) times this; the bodies and the caustics keep the
  // true heights (web/README.md, The look).
  const EXAGGERATION_MIN = 1, EXAGGERATION_MAX = 10;
  function exaggerationOf(v) {
    const x = typeof v === 'number' ? v : typeof v === 'string' && v.trim() !== '' ? Number(v) : NaN;
    if (!(x >= EXAGGERATION_MIN && x <= EXAGGERATION_MAX)) {
      const shown = typeof v === 'number' || typeof v === 'string' ? "'" + quote(v) + "'" : describe(v);
      throw new RangeError('exaggeration: ' + shown +
        ' is out of range [' + EXAGGERATION_MIN + ', ' + EXAGGERATION_MAX + '] (1: the true heights)');
    }
    return x;
  }
  function plainView(view) {
    if (view === undefined) return {};
    const values = readObject(view, 'view');
    for (const key of Object.keys(values)) {
      if (!VIEW_KEYS.includes(key)) throw new RangeError("view: '" + quote(key) + "' is not spheres, trajectory, exaggeration or intensity");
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
    for (const key of ['spheres', 'trajectory', 'intensity']) {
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
      messages.push('URL: ' + quote(key) + "='" + quote(query[key]) + "' is left out: " + error);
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
      messages.push("URL: cam '" + quote(text) + "' is not yaw,pitch,distance (three numbers); the default view is used");
      return null;
    }
    return { yaw: v[0], pitch: v[1], distance: v[2] };
  }

  // A mesh file's triangles as the core will count them (core/mesh_formats.cpp, before
  // welding): a binary STL's header count; an OBJ's faces, k - 2 for a face of k corners; an
  // ASCII STL's facets; 0 for anything else (glTF: the core counts). Read in slices of
  // MESH_SCAN_BYTES, each its own task, so a 32 MiB file never holds the page for long.
  const MESH_MAX_BYTES = 32 * 1024 * 1024, MESH_MAX_TRIANGLES = 500000, MESH_SCAN_BYTES = 2 * 1024 * 1024;
  async function countTriangles(bytes) {
    const n = bytes.length;
    if (n >= 84) {
      const count = new DataView(bytes.buffer, bytes.byteOffset + 80, 4).getUint32(0, true);
      if (84 + 50 * count === n) return count;
    }
    if (n >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) return 0;  // GLB
    let triangles = 0, facets = 0, lineStart = true, face = false, corners = 0, inToken = false;
    for (let from = 0; from < n; from += MESH_SCAN_BYTES) {
      if (from > 0) await new Promise((resolve) => setTimeout(resolve, 0));
      const end = Math.min(n, from + MESH_SCAN_BYTES);
      for (let i = from; i < end; i++) {
        const c = bytes[i];
        if (c === 10 || c === 13) {
          if (face && corners > 2) triangles += corners - 2;
          lineStart = true; face = false; corners = 0; inToken = false;
          continue;
        }
        const space = c === 32 || c === 9;
        if (lineStart) {
          if (space) continue;
          lineStart = false;
          // 'f ' starts an OBJ face; 'facet' an ASCII STL triangle
          const next = i + 1 < n ? bytes[i + 1] : 10;
          if (c === 0x66 && (next === 32 || next === 9)) { face = true; corners = 0; inToken = false; i++; continue; }
          if (c === 0x66 && next === 0x61 && bytes[i + 2] === 0x63 && bytes[i + 3] === 0x65 && bytes[i + 4] === 0x74) facets++;
          continue;
        }
        if (face) {
          if (space) inToken = false;
          else if (!inToken) { inToken = true; corners++; }
        }
      }
    }
    if (face && corners > 2) triangles += corners - 2;
    return triangles + facets;
  }

  function toArray(list) {
    return Array.from({ length: list.length }, (_, i) => list[i]);
  }
