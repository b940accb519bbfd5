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
  // Adaptive resolution (web/README.md, Adaptive resolution): the frame's cost is cut in
  // steps, each [drawing-buffer scale, water-mesh level] (a level halves the water's and the
  // caustics' mesh cells a side); the floor is ADAPT_FLOOR x devicePixelRatio, below which the
  // view blurs. A frame slower than ADAPT_SLOW_MS (under 40 fps) takes a step down; frames
  // faster than ADAPT_FAST_MS for ADAPT_UP_WAIT_MS take one up. A step up that proves slow
  // doubles the wait before that step is tried again (up to ADAPT_UP_WAIT_MAX_MS), so the
  // controller settles instead of swinging between two steps.
  // NOTE: the last step, 0.4 with the coarsest mesh, only a software rasteriser reaches: there
  // the pixels' shading is most of a frame, and 0.4 against 0.5 took the default page's frame
  // from 32-36 to 25-27 ms on SwiftShader (tests/web/bench/README.md, Fourth round).
  const ADAPT_FLOOR = 0.4, ADAPT_SLOW_MS = 25, ADAPT_FAST_MS = 18;
  const ADAPT_STEPS = [[1, 0], [0.85, 0], [0.85, 1], [0.7, 1], [0.7, 2], [0.6, 2], [0.5, 2], [0.5, 3], [ADAPT_FLOOR, 3]];
  const ADAPT_WINDOW_MS = 400;     // frame time averaged over this much of it (and 3 frames) per decision
  const ADAPT_UP_WAIT_MS = 1000, ADAPT_UP_WAIT_MAX_MS = 32000;
  const ADAPT_PROVE_MS = 2500;     // a step up slow within this long counts against that step

  const registry = global.__sumyeonRegistry || (global.__sumyeonRegistry = {
    canvases: new WeakMap(),  // canvas -> playground (or 'starting')
    instances: new Set(),     // live playgrounds, all copies of the scripts
    budget: CONTEXT_BUDGET,
  });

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

  // Parameters take numbers or strings (a choice's label, or a number as text).
  function plainParams(obj, specs, what) {
    const values = readObject(obj, what);
    for (const [key, v] of Object.entries(values)) {
      if (typeof v === 'number' || typeof v === 'string') continue;
      if (key === 'weights' && Array.isArray(v)) {
        // The custom filter's nine weights: a list of numbers (its entries read here, once).
        const list = Array.from(v);
        const bad = list.findIndex((x) => typeof x !== 'number');
        if (bad >= 0) throw new RangeError('weights: weight ' + bad + ' is ' + describe(list[bad]) + ', not a number');
        values[key] = list;
        continue;
      }
      const spec = specs.find((s) => s.name === key);
      if (typeof v === 'boolean' && spec && spec.choices && spec.choices.join('|') === 'no|yes') {
        values[key] = v ? 'yes' : 'no';  // a yes/no choice takes a boolean too
        continue;
      }
      const range = spec ? '; valid: ' + spec.range + (spec.unit && !spec.choices ? ' ' + spec.unit : '') : '';
      throw new RangeError(key + ': ' + describe(v) + ' is not a number or a string' + range);
    }
    return values;
  }

  // Action options take numbers only.
  function plainNumbers(obj, what) {
    if (obj === undefined || obj === null) return null;
    const values = readObject(obj, what);
    for (const [key, v] of Object.entries(values)) {
      if (typeof v !== 'number') throw new RangeError(key + ': ' + describe(v) + ' is not a number');
    }
    return values;
  }

  // line()'s spec as the core's arguments: (kind 0 row | 1 column | 2 segment, index, x0, z0,
  // x1, z1, samples); a wrong shape or type throws a RangeError naming it.
  function lineArgs(spec, what) {
    if (spec === null || typeof spec !== 'object') throw new TypeError(what + ': expected {row}, {column} or {x0, z0, x1, z1, samples}');
    const keys = Object.keys(spec);
    const int = (key) => {
      const v = spec[key];
      if (!Number.isInteger(v)) throw new RangeError(what + ': ' + key + ' ' + describe(v) + ' is not an integer');
      return v;
    };
    if (keys.length === 1 && keys[0] === 'row') return [0, int('row'), 0, 0, 0, 0, 0];
    if (keys.length === 1 && keys[0] === 'column') return [1, int('column'), 0, 0, 0, 0, 0];
    const want = ['x0', 'z0', 'x1', 'z1', 'samples'];
    for (const key of keys) if (!want.includes(key)) throw new RangeError(what + ": '" + key + "' is not row, column, x0, z0, x1, z1 or samples");
    for (const key of want) {
      if (!(key in spec)) throw new RangeError(what + ': ' + key + ' is missing (give {row}, {column} or {x0, z0, x1, z1, samples})');
      if (key !== 'samples' && !Number.isFinite(spec[key])) throw new RangeError(what + ': ' + key + ' ' + describe(spec[key]) + ' is not a finite number (metres)');
    }
    int('samples');
    return [2, 0, spec.x0, spec.z0, spec.x1, spec.z1, spec.samples];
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

  // A canvas to draw into: the one given, or a new one filling the element given.
  function resolveCanvas(target) {
    let element = target;
    if (typeof target === 'string') {
      if (typeof document === 'undefined') throw new TypeError('Sumyeon.create: no document to find ' + target + ' in');
      element = document.querySelector(target);
    }
    if (!element || typeof element !== 'object' || element.nodeType !== 1) {
      throw new TypeError('Sumyeon.create: expected a canvas, an element or a selector, got ' + describe(target));
    }
    if (element.tagName === 'CANVAS') return { canvas: element, created: false };
    const canvas = element.ownerDocument.createElement('canvas');
    canvas.className = 'sumyeon-canvas';
    return { canvas, created: true, host: element };
  }

  // The GPU's name, from a throwaway context; null where the browser has no WebGL2.
  function probeRenderer(doc) {
    const gl = doc.createElement('canvas').getContext('webgl2');
    if (!gl) return null;
    let renderer = gl.getParameter(gl.RENDERER);
    // NOTE: browsers that mask RENDERER still answer through the debug extension.
    if (!renderer || renderer === 'WebKit WebGL') {
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      if (info) renderer = gl.getParameter(info.UNMASKED_RENDERER_WEBGL);
    }
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();  // frees it now rather than at garbage collection
    return String(renderer || 'unknown');
  }

  // The WebGL2 context the core will draw with (emscripten gets this same one). A software
  // rasteriser (SwiftShader, llvmpipe: the core's isSoftwareRenderer, which also makes backend
  // auto take the CPU core there) draws without multisampling: 4x MSAA costs it 4x.
  function makeContext(module, canvas, renderer) {
    const software = module.isSoftwareRenderer(renderer);
    return canvas.getContext('webgl2', {
      alpha: false, antialias: !software, depth: true, stencil: false, premultipliedAlpha: false,
    });
  }

  // Words where the canvas would be, when there is nothing to draw with.
  function showNote(canvas, text) {
    const note = canvas.ownerDocument.createElement('div');
    note.className = 'sumyeon-message';
    note.setAttribute('role', 'alert');
    note.textContent = text;
    canvas.insertAdjacentElement('afterend', note);
    return note;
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
    Object.assign(explicit, plainParams(given, specs, 'options'));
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

  // One compiled WebAssembly.Module per copy of sumyeon-wasm.js, shared by all its
  // playgrounds: a new playground then instantiates in milliseconds instead of decoding and
  // compiling the embedded binary again (0.6-1 s each on a laptop CPU). NOTE: the embedded
  // binary reaches WebAssembly.instantiate as bytes only; the first start catches it there.
  const compiled = registry.compiled || (registry.compiled = new WeakMap());
  async function instantiateCore(factory, canvas) {
    const cached = compiled.get(factory);
    if (cached) {
      const module = await cached;
      return factory({ canvas, instantiateWasm(imports, receive) {
        WebAssembly.instantiate(module, imports).then((instance) => receive(instance, module));
        return {};
      } });
    }
    const original = WebAssembly.instantiate, originalFetch = global.fetch;
    let resolveModule;
    compiled.set(factory, new Promise((resolve) => { resolveModule = resolve; }));
    WebAssembly.instantiate = function (source, imports) {
      if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) {
        WebAssembly.instantiate = original;
        return WebAssembly.compile(source).then((module) => {
          resolveModule(module);
          return original.call(WebAssembly, module, imports).then((instance) => ({ module, instance }));
        });
      }
      return original.apply(WebAssembly, arguments);
    };
    // NOTE: the loader first tries fetch() on the embedded data: URL, which a strict CSP
    // (connect-src 'self') refuses with a console error; refused here at once, it decodes
    // the embedded binary itself.
    if (typeof originalFetch === 'function') {
      global.fetch = function (input, init) {
        if (typeof input === 'string' && input.startsWith('data:')) return Promise.reject(new TypeError('Sumyeon: the core decodes its own binary'));
        return originalFetch.call(this, input, init);
      };
    }
    try {
      return await factory({ canvas });
    } catch (error) {
      compiled.delete(factory);
      throw error;
    } finally {
      WebAssembly.instantiate = original;
      if (typeof originalFetch === 'function') global.fetch = originalFetch;
    }
  }

  function toArray(list) {
    return Array.from({ length: list.length }, (_, i) => list[i]);
  }

  async function create(target, options) {
    options = options === undefined ? {} : readObject(options, 'Sumyeon.create options');
    const view = plainView(options.view);  // checked before anything starts
    if (options.camera !== undefined) plainNumbers(options.camera, 'camera');
    if (options.keys !== undefined && options.keys !== 'view' && options.keys !== 'page') {
      throw new RangeError("keys: " + describe(options.keys) + " is not 'view' or 'page'");
    }
    if (typeof global.SumyeonWasm !== 'function') {
      throw new Error('Sumyeon: sumyeon-wasm.js must be loaded before sumyeon.js');
    }
    const found = resolveCanvas(target);
    const { canvas } = found;
    if (registry.canvases.has(canvas)) {
      throw new Error('Sumyeon.create: this canvas already has a playground; destroy() it first');
    }
    registry.canvases.set(canvas, 'starting');
    if (found.created) found.host.appendChild(canvas);
    let module = null, core = null, note = null;
    try {
      module = await instantiateCore(global.SumyeonWasm, canvas);
      const specs = toArray(module.paramSpecs());
      const { values, messages } = gatherValues(module, options, specs);
      makeRoom(null);
      const renderer = probeRenderer(canvas.ownerDocument);
      const gl = renderer && makeContext(module, canvas, renderer);
      if (!gl) {
        canvas.style.display = 'none';
        note = showNote(canvas, 'This browser offers no WebGL2, so the 3D view of the water cannot be ' +
          'drawn. The simulation still runs on the CPU: the readouts and the API keep working.');
      }
      core = new module.WebPlayground();
      const error = core.start(values, gl ? renderer : '');
      if (error) throw new Error('Sumyeon: ' + error);
      const playground = new Playground({ module, core, canvas, created: found.created, specs, messages, note,
        options, view, gl });
      registry.canvases.set(canvas, playground);
      // No unseen playground could give its context back: this one waits (a still saying so)
      // until one does, so the page never holds more than the budget.
      if (gl && activeCount() > registry.budget) playground._doSuspend('no room', true);
      return playground;
    } catch (error) {
      // A failed start leaves the page as it was: no core, no canvas it made, no note.
      if (core) { try { core.destroy(); core.delete(); } catch (e) { /* already gone */ } }
      if (note) note.remove();
      if (found.created) canvas.remove();
      else canvas.style.display = '';
      registry.canvases.delete(canvas);
      throw error;
    }
  }

  // Contexts in use by live playgrounds; before a new one is made, an unseen playground gives
  // its context back (the least recently seen first).
  function activeCount() {
    let n = 0;
    for (const p of registry.instances) if (p._holdsContext()) n++;
    return n;
  }
  // Whether an element is within the viewport now (IntersectionObserver reports later).
  function onScreen(element) {
    const view = element.ownerDocument.defaultView;
    if (element.ownerDocument.visibilityState === 'hidden') return false;
    if (element.style.display === 'none') return false;
    const r = element.getBoundingClientRect();
    // NOTE: before the page's first layout a canvas may measure 0 x 0: counted as seen (the
    // IntersectionObserver reports soon after), so a playground never starts as a still.
    if (r.width === 0 && r.height === 0) return true;
    return r.bottom > 0 && r.right > 0 && r.top < view.innerHeight && r.left < view.innerWidth;
  }
  function makeRoom(except) {
    while (activeCount() >= registry.budget) {
      let victim = null;
      for (const p of registry.instances) {
        if (p === except || p._state !== 'running' || !p._loseExt || onScreen(p._canvas)) continue;
        if (!victim || p._seenAt < victim._seenAt) victim = p;
      }
      if (!victim) return false;
      victim._doSuspend('unseen');
      if (victim._state === 'running') return false;  // could not give it back
    }
    return true;
  }
  function offerRoom() {
    for (const p of registry.instances) if (p._wantsContext()) p._resume();
  }
  // NOTE: the browser drops the oldest context beyond its limit; such a playground is "lost"
  // until the page has room again, when it asks for its context back.
  function reclaimLost() {
    for (const p of registry.instances) {
      if (p._state !== 'lost' || !p._loseExt || !onScreen(p._canvas) || activeCount() > registry.budget) continue;
      try { p._loseExt.restoreContext(); } catch (e) { /* not restorable yet */ }
    }
  }

  class Playground {
    constructor(parts) {
      this._core = parts.core;
      this._parts = parts;
      this._canvas = parts.canvas;
      this._listeners = new Set();
      this._domListeners = [];
      this._visible = onScreen(parts.canvas);
      this._seenAt = performance.now();
      this._state = parts.gl ? 'running' : 'no-webgl';  // running | suspended | waiting | lost | no-webgl
      this._contextNote = '';
      this._still = null;
      this._lastFire = -Infinity;
      this._lastTime = 0;
      this._frameHooks = new Set();
      this._scale = 1;
      this._resolution = 0;
      this._adaptReset();
      /** Messages about options that were left out (bad URL values), for the page to show. */
      this.messages = parts.messages;
      this.canvas = parts.canvas;
      this._loseExt = parts.gl ? parts.gl.getExtension('WEBGL_lose_context') : null;
      this._attachInput();
      this._attachVisibility();
      registry.instances.add(this);
      this._syncResolution();
      const exaggeration = exaggerationFromQuery(parts.options.query, this.messages);
      this.view(Object.assign({ spheres: false, trajectory: true, exaggeration: 1 },
        exaggeration !== undefined && !(parts.view && 'exaggeration' in parts.view) ? { exaggeration } : {}, parts.view));
      const cam = parts.options.camera !== undefined ? parts.options.camera : cameraFromQuery(parts.options.query, this.messages);
      if (cam) this.setCamera(cam);
      if (parts.options.paused) this.pause();
      // Out of view from the start: the first frame is drawn (for the still), then it pauses.
      if (!this._visible && this._loseExt) this._pendingSuspend = 'out of view';
      this._loop = this._loop.bind(this);
      this._raf = requestAnimationFrame(this._loop);
    }

    /** The parameter table: [{name, unit, min, max, default, integer, choices, help, range}]. */
    specs() { return this._parts.specs.map((s) => Object.assign({}, s)); }
    /** Every parameter's current value, by its name. */
    get() { return this._live().get(); }
    /**
     * The current filter at the current Dp (the filter lab): {kernel, dp, weights (the nine
     * C(i,j) in use, row-major), sum, symbolMin, symbolMax, growth, growthMode: [kx, ky],
     * stable, marginal, problem, speedAxis, speedDiagonal, speeds: [{wavelength, axis,
     * diagonal, groupAxis, groupDiagonal}]}; speeds in cells per step.
     */
    filter() { return this._live().filter(); }
    /** Sets some parameters, all or none: a bad one throws a RangeError naming it and its range. */
    set(params) {
      if (params === null || typeof params !== 'object') throw new TypeError('set: expected an object of parameters');
      const values = plainParams(params, this._parts.specs, 'set');
      this._check(this._live().set(values));
      this._syncResolution();
      this._changed();
    }
    _syncResolution() {
      const before = this._resolution;
      this._resolution = this._live().get().resolution || 0;
      if (this._resolution > 0) this._scale = this._resolution;
      else if (before > 0) this._adaptReset();  // adaptive again: from the full view
    }
    /** Fires a shell with the current launch parameters, or with those given ({elevation, ...}). */
    fire(shot) { const v = plainNumbers(shot, 'fire'); this._check(this._live().fire(v)); }
    /** The fish leaps ({x, z, heading, speed, angle}, all optional). */
    jumpFish(opts) { const v = plainNumbers(opts, 'jumpFish'); this._check(this._live().jumpFish(v)); }
    /** Drops a sphere at ({x, z, radius, height, density}; x and z in metres on the water). */
    drop(opts) { const v = plainNumbers(opts, 'drop'); this._check(this._live().drop(v)); }
    /**
     * Places a body of a kind that floats ({kind: 'buoy' | 'boat' | 'duck' | 'mesh', x, z,
     * heading, height, vx, vy, vz}; all but kind optional; x, z in metres on the water,
     * height of the centre of mass above the rest level (default: at its draft), v a throw).
     * Returns its id; a bad value throws a RangeError naming it.
     */
    add(opts) {
      const values = readObject(opts === undefined ? {} : opts, 'add');
      let kind = 'buoy';
      if ('kind' in values) {
        kind = values.kind;
        delete values.kind;
        if (typeof kind !== 'string') throw new RangeError('kind: ' + describe(kind) + ' is not a string');
      }
      for (const [key, v] of Object.entries(values)) {
        if (typeof v !== 'number') throw new RangeError(key + ': ' + describe(v) + ' is not a number');
      }
      const live = this._live();
      this._check(live.add(kind, values));
      return live.lastId();
    }
    /**
     * Your own object: a mesh file (a File or Blob, an ArrayBuffer or a Uint8Array; OBJ, STL,
     * glTF with embedded buffers or GLB) and {name, size (m, largest extent; default 1),
     * density (kg/m^3; default 500, below 1000 it floats), spheres (1..64; default 8)}.
     * Resolves to {format, triangles, closed, volume, mass, spheres, coverage, excess,
     * warnings}; then p.add({kind: 'mesh', ...}) places it. A bad or huge file rejects with a
     * RangeError naming the problem and changes nothing.
     */
    async loadMesh(file, opts) {
      const o = opts === undefined ? {} : readObject(opts, 'loadMesh');
      let name = typeof o.name === 'string' ? o.name : (file && typeof file.name === 'string' ? file.name : 'mesh');
      const num = (key, def) => {
        if (!(key in o)) return def;
        if (typeof o[key] !== 'number') throw new RangeError(key + ': ' + describe(o[key]) + ' is not a number');
        return o[key];
      };
      const size = num('size', 1), density = num('density', 500), spheres = num('spheres', 8);
      let bytes;
      if (file instanceof ArrayBuffer) bytes = new Uint8Array(file);
      else if (ArrayBuffer.isView(file)) bytes = new Uint8Array(file.buffer, file.byteOffset, file.byteLength);
      else if (file && typeof file.arrayBuffer === 'function') {
        if (file.size > 32 * 1024 * 1024) throw new RangeError('mesh: ' + name + ' is ' + file.size + ' bytes; the limit is 33554432 (32 MiB)');
        bytes = new Uint8Array(await file.arrayBuffer());
      } else throw new TypeError('loadMesh: expected a File, a Blob, an ArrayBuffer or a Uint8Array, got ' + describe(file));
      const live = this._live();
      this._check(live.loadMesh(bytes, name, size, density, spheres));
      return Object.assign({}, live.lastMesh(), { warnings: toArray(live.lastMesh().warnings) });
    }
    /** The body kinds: [{name, label, labelKo, motion, placeable, spheres, mass, help}]. */
    kinds() { return toArray(this._live().kinds()).map((k) => Object.assign({}, k)); }
    /** A smooth cosine dent started from rest ({x, z, depth, radius} in metres; all optional). */
    dent(opts) { const v = plainNumbers(opts, 'dent'); this._check(this._live().dent(v)); }
    /**
     * The live bodies: [{id, kind, motion, mass, x, y, z, vx, vy, vz, touching, contacts,
     * spheres, accelFactor}], floaters also {tilt, heading (degrees), attitude: [x, y, z, w],
     * waterLevel}.
     */
    bodies() { return toArray(this._live().bodies()).map((b) => Object.assign({}, b)); }
    /** The wave energy that equations (1)-(2) conserve at Dp = 1 (src/core/README.md, Energy), now. */
    energy() { return this._live().energy(); }
    /** The paper's presets from the core: [{name: 'cannon' | 'fish', values: {af, dp, afMode}}]. */
    presets() { return toArray(this._parts.module.presets()).map((p) => ({ name: p.name, values: Object.assign({}, p.values) })); }
    /** Runs n fixed steps now, paused or not. */
    step(n) {
      if (n === undefined) n = 1;
      if (!Number.isInteger(n) || n < 0 || n > 100000) {
        throw new RangeError("step: '" + String(n) + "' is out of range: an integer in [0, 100000]");
      }
      this._live().step(n);
    }
    pause() { this._live().pause(true); this._changed(); }
    resume() { this._live().pause(false); this._changed(); }
    reset() { this._live().reset(); this._changed(); }
    /** A copy of h[t]: grid x grid floats, row-major (row = z, column = x), metres from rest. */
    heights() {
      const core = this._live(), copy = new Float32Array(core.heights());
      core.releaseHeights();
      return copy;
    }
    /**
     * One line of h[t], reading only its vertices (a strided read on the cpu backend, a small
     * gather pass on the GPU): {row: r} or {column: c} gives the grid's own floats of that row
     * (z index) or column (x index) as a Float32Array of grid values; {x0, z0, x1, z1, samples}
     * gives `samples` points from (x0, z0) to (x1, z1) in metres, both ends included, each the
     * bilinear mix of the four vertices around it, as a Float64Array (NaN off the square).
     */
    line(spec) {
      const args = lineArgs(spec, 'line');
      const r = this._live().line(...args);
      if (typeof r === 'string') throw new RangeError(r);
      return args[0] === 2 ? r : Float32Array.from(r);
    }
    /**
     * line(spec) without waiting for the GPU: the gather pass's texels come back through a
     * pixel-pack buffer behind a fence, checked after each frame (a frame or a few late).
     * Resolves with what line(spec) returns at the time of the request.
     */
    lineAsync(spec) {
      const args = lineArgs(spec, 'lineAsync');
      const finish = (r) => (args[0] === 2 ? r : Float32Array.from(r));
      if (this._state !== 'running' || this._lineWait) {
        // Nothing polls a suspended loop; a request already pending answers first.
        if (this._state !== 'running') return Promise.resolve(this.line(spec));
        return this._lineWait.promise.then(() => this.lineAsync(spec));
      }
      const e = this._live().requestLine(...args);
      if (e === 'busy') return Promise.resolve(this.line(spec));
      if (e) return Promise.reject(new RangeError(e));
      let resolve;
      const promise = new Promise((r) => { resolve = r; });
      this._lineWait = { promise, resolve: (r) => resolve(finish(r)), spec, frames: 0 };
      this._pollLine();
      return promise;
    }
    _pollLine() {
      const w = this._lineWait;
      if (!w || !this._core) return;
      const r = this._core.pollLine();
      if (typeof r === 'number' && r === 0) { w.frames++; return; }
      this._lineWait = null;
      this.lineFrames = w.frames;  // frames the last async line read took (benchmarks, tests)
      w.resolve(typeof r === 'number' ? this._core.line(...lineArgs(w.spec, 'lineAsync')) : r);
    }
    /**
     * Memory the playground holds: {wasmBytes, snapshotBytes, gpuBytes, snapshotSeconds,
     * snapshots, snapshotMsPerSecond, snapshotSource}: the WebAssembly heap, the context-loss
     * snapshot in it, the GPU water's targets (from their sizes), the interval between snapshots
     * at this grid (seconds), how many were taken and the time they cost per second of the
     * water's life; snapshotSource 'read' (read back from the GPU), 'mirror' (a CPU copy of the
     * water that follows every step: its fields and steps are counted above) or '' (cpu water).
     */
    memory() {
      const m = this._live().memory();
      return { wasmBytes: m.wasmBytes, snapshotBytes: m.snapshotBytes,
        gpuBytes: m.gpuBytes, snapshotSeconds: m.snapshotSeconds,
        snapshots: m.snapshots, snapshotStep: m.snapshotStep, snapshotWorstMs: m.snapshotWorstMs, snapshotMsPerSecond: m.seconds > 0 ? m.snapshotMs / m.seconds : 0,
        snapshotSource: m.snapshotSource };
    }
    /**
     * {backend, reason, renderer, grid, steps, bodies, stepMs, simMs, drawMs, frameMs, fps,
     * paused, impacts, lastImpact, stopped, resolution, meshLevel, meshCells, adaptStep, floaterLag,
     * exaggeration, context, contextNote}: resolution is the drawing buffer's share of
     * devicePixelRatio now; exaggeration the drawn heights' scale (view({exaggeration}));
     * meshLevel the water mesh's coarsening (0 = full; each level halves its cells a side),
     * meshCells its cells a side, adaptStep the adaptive controller's step (0 = full quality;
     * 0 whenever `resolution` is fixed); floaterLag the age in steps of the oldest water
     * samples a floater moves by (1 on the cpu backend: the last step's water); stopped says why an allowed
     * unstable filter was stopped ("" while it runs); context is running | suspended | waiting |
     * lost | no-webgl.
     */
    stats() {
      const s = this._live().stats();
      s.resolution = this._scale;
      s.exaggeration = this._view.exaggeration;
      s.adaptStep = this._resolution > 0 ? 0 : this._adaptState.step;
      s.context = this._state;
      s.contextNote = this._contextNote;
      return s;
    }
    /** The predicted shot: {start: [x, y, z], landing: {x, z} or null}. */
    shotLine() { return this._live().shotLine(); }
    /**
     * The orbit camera: {yaw, pitch, distance} in degrees, degrees and metres, and where the
     * eye and the target it turns around are (eye, target: [x, y, z] in metres).
     */
    camera() {
      const c = this._live().camera();
      const deg = 180 / Math.PI;
      return { yaw: c.yaw * deg, pitch: c.pitch * deg, distance: c.distance, eye: toArray(c.eye), target: toArray(c.target) };
    }
    /**
     * Places the camera ({yaw, pitch, distance}, any of them; clamped to their ranges). What
     * camera() gives is taken as it is: its eye and target are left out.
     */
    setCamera(c) {
      if (c !== null && typeof c === 'object' && !Array.isArray(c)) {
        c = readObject(c, 'setCamera');
        delete c.eye;
        delete c.target;
      }
      const v = plainNumbers(c, 'setCamera') || {};
      for (const key of Object.keys(v)) {
        if (!['yaw', 'pitch', 'distance'].includes(key)) throw new RangeError("setCamera: '" + key + "' is not yaw, pitch or distance");
        if (!Number.isFinite(v[key])) throw new RangeError('setCamera: ' + key + " '" + v[key] + "' is not a finite number");
      }
      const now = this.camera(), rad = Math.PI / 180;
      this._live().setCamera((v.yaw ?? now.yaw) * rad, (v.pitch ?? now.pitch) * rad, v.distance ?? now.distance);
      this._changed();
    }
    /** Back to the default view: the shot's landing area with the cannon in view, as at the start. */
    resetView() { this._live().resetView(); this._changed(); }
    /**
     * What is drawn besides the scene and how: {spheres: bool, trajectory: bool, exaggeration:
     * the drawn water heights and slopes times 1..10 (default 1; the bodies, the physics and
     * the caustics keep the true heights)}. Returns all three.
     */
    view(options) {
      const values = plainView(options);
      for (const key of Object.keys(values)) {
        if (key === 'exaggeration') this._live().setExaggeration(values[key]);
        else this._live().setDrawOption(key, values[key]);
        this._view = Object.assign({}, this._view, { [key]: values[key] });
      }
      this._changed();
      return Object.assign({}, this._view);
    }
    /** Calls fn() after every change made through this API (the panel refreshes with it). */
    onChange(fn) { this._listeners.add(fn); return () => this._listeners.delete(fn); }
    /** Calls fn(playground) after every drawn frame (recorders and plots); returns an off(). */
    onFrame(fn) { this._frameHooks.add(fn); return () => this._frameHooks.delete(fn); }
    /** Waits for the GPU after simulating and after drawing, so stats() splits time truly. */
    syncTiming(on) { this._live().setSyncTiming(Boolean(on)); }
    /**
     * Times the GPU backend's convolution pass against a pass-through copy over the same
     * targets at the current grid: {convolveMs, copyMs, ratio} per pass. Changes the water
     * (it is reset after); throws on the cpu backend.
     */
    benchmark(iterations) {
      if (iterations === undefined) iterations = 50;
      if (!Number.isInteger(iterations) || iterations < 1 || iterations > 10000) {
        throw new RangeError("benchmark: '" + String(iterations) + "' is out of range: an integer in [1, 10000]");
      }
      const core = this._live();
      const copyMs = core.benchmarkPass(true, iterations);
      const convolveMs = core.benchmarkPass(false, iterations);
      core.reset();
      if (copyMs < 0 || convolveMs < 0) throw new Error('benchmark: the GPU backend is not in use (' + this.stats().reason + ')');
      return { convolveMs, copyMs, ratio: convolveMs / copyMs };
    }
    /**
     * A link that restores this setup: `base` (default: this page's address without its
     * query) with every parameter that differs from its default, the camera (`cam=yaw,
     * pitch,distance`) and an exaggeration other than 1 as query values.
     */
    shareLink(base) {
      const url = new URL(base || (typeof location !== 'undefined' ? location.href : 'embed.html'), typeof location !== 'undefined' ? location.href : undefined);
      const query = new URLSearchParams(url.search);
      const values = this.get();
      for (const spec of this._parts.specs) {
        query.delete(spec.name);
        if (String(values[spec.name]) !== String(spec.default)) query.set(spec.name, String(values[spec.name]));
      }
      query.delete('exaggeration');
      if (this._view.exaggeration !== 1) query.set('exaggeration', String(this._view.exaggeration));
      const c = this.camera();
      query.set('cam', [c.yaw, c.pitch, c.distance].map((v) => Number(v.toFixed(3))).join(','));
      url.search = query.toString();
      return url.href;
    }
    /** An <iframe> snippet of the embed player (`embedUrl`: where embed.html is) with this setup. */
    embedSnippet(embedUrl, title) {
      const base = embedUrl || new URL('embed.html', typeof location !== 'undefined' ? location.href : 'file:///').href;
      const src = this.shareLink(base);
      const esc = (t) => String(t).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
      return '<iframe src="' + esc(src) + '" title="' + esc(title || 'Sumyeon water surface playground') +
        '" width="800" height="500" loading="lazy" allow="fullscreen" style="border:0"></iframe>';
    }
    /** The view as a PNG: a Promise of a Blob, taken right after the next frame is drawn. */
    savePNG() {
      this._live();
      return new Promise((resolve, reject) => {
        const off = this.onFrame(() => {
          off();
          this._canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('savePNG: the canvas gave no image'))), 'image/png');
        });
        if (this._state !== 'running') { off(); reject(new Error('savePNG: the view is not drawn (' + this._state + ')')); }
      });
    }
    /**
     * Records the view as WebM through MediaRecorder: returns {stop(), elapsed(), done} where
     * done is a Promise of the Blob; `seconds` (optional) stops it by itself.
     */
    record(options) {
      this._live();
      const o = plainNumbers(options, 'record') || {};
      if (typeof MediaRecorder !== 'function' || !this._canvas.captureStream) throw new Error('record: this browser cannot record a canvas');
      if (o.seconds !== undefined && !(o.seconds > 0 && o.seconds <= 600)) throw new RangeError("record: seconds '" + o.seconds + "' is out of range (0, 600]");
      const type = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((t) => MediaRecorder.isTypeSupported(t));
      if (!type) throw new Error('record: this browser records no WebM');
      // NOTE: the clip records a 2D copy of each drawn frame, made right after it is drawn:
      // Chromium 156 records nothing from a WebGL canvas's own stream on SwiftShader (0 bytes),
      // and a copy taken in the frame never depends on preserveDrawingBuffer.
      const source = this._canvas, copy = source.ownerDocument.createElement('canvas');
      copy.width = source.width;
      copy.height = source.height;
      const g = copy.getContext('2d');
      g.drawImage(source, 0, 0);
      const offFrame = this.onFrame(() => {
        if (copy.width !== source.width || copy.height !== source.height) { copy.width = source.width; copy.height = source.height; }
        g.drawImage(source, 0, 0);
      });
      const stream = copy.captureStream(30);
      const recorder = new MediaRecorder(stream, { mimeType: type });
      const chunks = [];
      const started = performance.now();
      recorder.ondataavailable = (e) => { if (e.data && e.data.size) chunks.push(e.data); };
      const done = new Promise((resolve) => {
        recorder.onstop = () => { offFrame(); for (const t of stream.getTracks()) t.stop(); resolve(new Blob(chunks, { type: 'video/webm' })); };
      });
      recorder.start(250);
      let timer = null;
      const stop = () => { if (timer) clearTimeout(timer); if (recorder.state !== 'inactive') recorder.stop(); return done; };
      if (o.seconds) timer = setTimeout(stop, o.seconds * 1000);
      this._recorders = (this._recorders || new Set()).add(stop);
      return { stop, done, elapsed: () => (performance.now() - started) / 1000, get recording() { return recorder.state === 'recording'; } };
    }
    /** Stops the loop, removes every listener, frees the core, its GL objects and its canvas. */
    destroy() {
      if (!this._core) return;
      cancelAnimationFrame(this._raf);
      for (const [target, type, fn, opts] of this._domListeners) target.removeEventListener(type, fn, opts);
      this._domListeners = [];
      if (this._observer) this._observer.disconnect();
      for (const stop of this._recorders || []) stop();
      const core = this._core;
      this._core = null;
      core.destroy();
      core.delete();
      if (this._still) this._still.remove();
      if (this._parts.note) this._parts.note.remove();
      if (this._parts.created) this._canvas.remove();
      else this._canvas.style.display = '';
      this._listeners.clear();
      this._frameHooks.clear();
      registry.instances.delete(this);
      registry.canvases.delete(this._canvas);
      offerRoom();
    }

    // ---- the frame loop, owned here and cancelled by destroy() ----
    _loop(timeMs) {
      if (!this._core) return;
      this._raf = requestAnimationFrame(this._loop);
      const seconds = this._lastTime > 0 ? (timeMs - this._lastTime) / 1000 : 0;
      this._lastTime = timeMs;
      if (this._state === 'suspended' || this._state === 'waiting') return;
      this._adapt(seconds);
      const [w, h] = this._fitCanvas();
      this._core.frame(Math.min(seconds, 0.25), w, h);
      if (this._lineWait) this._pollLine();
      if (this._pendingSuspend) { const why = this._pendingSuspend; this._pendingSuspend = null; this._doSuspend(why); }
      for (const fn of this._frameHooks) { try { fn(this); } catch (e) { this._frameHooks.delete(fn); } }
    }
    // The drawing buffer follows the canvas's CSS size times devicePixelRatio times the
    // resolution scale: fixed (the `resolution` parameter, with the full water mesh), or with
    // resolution 0 adapted to the measured frame time in ADAPT_STEPS (web/README.md,
    // Adaptive resolution). The controller runs on its own clock, the sum of the frame
    // intervals it was given, so a test can give it made-up ones (_fakeFrameMs).
    _adapt(seconds) {
      const fixed = this._resolution;
      if (fixed > 0) {
        this._scale = fixed;
        if (this._adaptState.step !== 0) this._adaptReset();
        this._applyMeshLevel(0);
        return;
      }
      // NOTE: the first frame, or back from a pause or a hidden tab (a slow renderer's frames
      // may take over half a second: those still count).
      if (!(seconds > 0) || seconds > 2) return;
      const a = this._adaptState;
      // NOTE: tests only: _fakeFrameMs, a number or a function of the step, stands for the
      // measured interval (tests/web/adaptive.test.mjs).
      const fake = typeof this._fakeFrameMs === 'function' ? this._fakeFrameMs(a.step) : this._fakeFrameMs;
      const ms = fake > 0 ? fake : seconds * 1000;
      if (a.skip > 0) { a.skip--; return; }  // the frames after a change pay for it (a new buffer, a new mesh)
      a.clock += ms;
      a.sum += ms;
      a.frames++;
      if (a.clock - a.windowStart < ADAPT_WINDOW_MS || a.frames < 3) return;
      const avg = a.sum / a.frames, span = a.clock - a.windowStart;
      a.sum = 0;
      a.frames = 0;
      a.windowStart = a.clock;
      a.frameMs = avg;
      if (avg > ADAPT_SLOW_MS && a.step < ADAPT_STEPS.length - 1) {
        // The step up to here was too much: wait longer before trying it again.
        if (a.upTo === a.step && a.clock - a.upAt < ADAPT_PROVE_MS) a.wait[a.step] = Math.min(ADAPT_UP_WAIT_MAX_MS, a.wait[a.step] * 2);
        a.fastFor = 0;
        // NOTE: far too slow (a software renderer at full size): two steps at once.
        this._adaptTo(Math.min(ADAPT_STEPS.length - 1, a.step + (avg > 3 * ADAPT_SLOW_MS ? 2 : 1)));
      } else if (avg < ADAPT_FAST_MS && a.step > 0) {
        a.fastFor += span;
        if (a.fastFor >= a.wait[a.step - 1]) {
          a.fastFor = 0;
          a.upTo = a.step - 1;
          a.upAt = a.clock;
          this._adaptTo(a.step - 1);
        }
      } else {
        a.fastFor = 0;
      }
    }
    _adaptTo(step) {
      const a = this._adaptState;
      a.step = step;
      a.changes++;
      a.skip = 2;
      this._scale = ADAPT_STEPS[step][0];
      this._applyMeshLevel(ADAPT_STEPS[step][1]);
    }
    _adaptReset() {
      this._adaptState = { step: 0, clock: 0, windowStart: 0, sum: 0, frames: 0, skip: 0, fastFor: 0,
        upTo: -1, upAt: 0, changes: 0, frameMs: 0, wait: ADAPT_STEPS.map(() => ADAPT_UP_WAIT_MS) };
      if (this._resolution === 0) this._scale = ADAPT_STEPS[0][0];
      this._applyMeshLevel(ADAPT_STEPS[0][1]);
    }
    _applyMeshLevel(level) {
      if (this._meshLevel === level || !this._core) return;
      this._meshLevel = level;
      this._core.setMeshLevel(level);
    }
    _fitCanvas() {
      const c = this._canvas;
      const dpr = (global.devicePixelRatio || 1) * this._scale;
      const w = Math.max(1, Math.round((c.clientWidth || 300) * dpr));
      const h = Math.max(1, Math.round((c.clientHeight || 150) * dpr));
      if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
      return [w, h];
    }

    // ---- input: pointer on the canvas; keys while the canvas has focus (or, with the option
    // keys: 'page', anywhere on the page but in a text field) ----
    _on(target, type, fn, opts) {
      target.addEventListener(type, fn, opts);
      this._domListeners.push([target, type, fn, opts]);
    }
    _attachInput() {
      const canvas = this._canvas, core = () => this._core;
      const where = (e) => {
        const r = canvas.getBoundingClientRect();
        return [(e.clientX - r.left) / Math.max(r.width, 1), (e.clientY - r.top) / Math.max(r.height, 1)];
      };
      this._on(canvas, 'pointerdown', (e) => { canvas.setPointerCapture(e.pointerId); core().pointerDown(e.pointerId, ...where(e)); });
      this._on(canvas, 'pointermove', (e) => core().pointerMove(e.pointerId, ...where(e)));
      this._on(canvas, 'pointerup', (e) => core().pointerUp(e.pointerId, ...where(e)));
      this._on(canvas, 'pointercancel', (e) => core().pointerUp(e.pointerId, -1, -1));
      this._on(canvas, 'wheel', (e) => { e.preventDefault(); core().wheel(e.deltaY * (e.deltaMode === 1 ? 30 : 1)); }, { passive: false });
      canvas.style.touchAction = 'none';
      // NOTE: the canvas takes keyboard focus (with a visible ring, style.css) so its keys act
      // only for it: Space in a page's editor, input or scrolling is never taken.
      if (!canvas.hasAttribute('tabindex')) canvas.setAttribute('tabindex', '0');
      if (this._parts.options.keys === 'page') this._on(canvas.ownerDocument, 'keydown', (e) => this._pageKey(e));
      else this._on(canvas, 'keydown', (e) => this._key(e));
      // On a touch screen the view's own hint ("Water surface; drag to turn, wheel ... to zoom,
      // click ...") speaks of pinching and tapping instead.
      const label = canvas.getAttribute('aria-label');
      if (label && label.startsWith('Water surface; drag to turn') && global.matchMedia && global.matchMedia('(pointer: coarse)').matches) {
        canvas.setAttribute('aria-label', label.replace(/wheel( or pinch)? to zoom/, 'pinch to zoom').replace(/\bclick\b/, 'tap'));
      }
      this._on(canvas, 'webglcontextlost', (e) => {
        const ours = this._losing;  // the loss our own loseContext() asked for
        this._losing = false;
        e.preventDefault();  // or the browser never restores it
        core().contextLost();
        if (ours) {
          // Resumed between our loseContext() and this event: restore it now (before this
          // event the browser refuses: "context restoration not allowed").
          if (this._state === 'running') this._loseExt.restoreContext();
          return;
        }
        if (this._state === 'running') {
          this._state = 'lost';
          this._contextNote = 'the WebGL context was lost (the browser may hold too many); waiting for it';
          // NOTE: a loss the browser will undo itself (a GPU reset) is restored by it; one it
          // will not (too many contexts) is asked back here, later, when there is room.
          setTimeout(reclaimLost, 2000);
        }
      });
      this._on(canvas, 'webglcontextrestored', () => {
        const error = core().contextRestored();
        this._contextNote = error ? 'the view could not be rebuilt: ' + error : '';
        if (this._state !== 'suspended') this._state = error ? 'lost' : 'running';
      });
    }
    // keys: 'page' (the playground's own page): a key from anywhere on it, except while a text
    // field has the focus (the key types there) and, for Space, while a control that Space
    // presses has it (a button: it is pressed, once, and nothing is fired besides).
    _pageKey(e) {
      if (e.defaultPrevented) return;
      const t = e.composedPath ? e.composedPath()[0] : e.target;
      if (t && t.nodeType === 1 && t !== this._canvas) {
        if (t.isContentEditable || t.closest('input, textarea, select')) return;
        if (e.code === 'Space' && t.closest('button, a[href], summary, [role="button"], [role="checkbox"], ' +
          '[role="switch"], [role="radio"], [role="tab"], [role="menuitem"], [role="option"], [role="link"]')) return;
      }
      this._key(e);
    }
    /** Handles a key meant for this playground: Space fires, F makes the fish jump, P pauses. */
    _key(e) {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      if (e.code === 'Space') {
        e.preventDefault();
        const now = performance.now();
        if (now - this._lastFire < FIRE_INTERVAL_MS) return;
        this._lastFire = now;
        this.fire();
      } else if (e.code === 'KeyF' && !e.repeat) {
        this.jumpFish();
      } else if (e.code === 'KeyP' && !e.repeat) {
        if (this.stats().paused) this.resume(); else this.pause();
      }
    }

    // ---- many playgrounds: pause and give the context back when unseen ----
    _attachVisibility() {
      const doc = this._canvas.ownerDocument;
      if (typeof IntersectionObserver === 'function') {
        this._observer = new IntersectionObserver((entries) => {
          for (const entry of entries) {
            if (entry.target === this._canvas || entry.target === this._still) this._setVisible(entry.isIntersecting);
          }
        });
        this._observer.observe(this._canvas);
      }
      this._on(doc, 'visibilitychange', () => this._setVisible(this._visible));
    }
    _setVisible(visible) {
      if (!this._core) return;
      this._visible = visible;
      const seen = visible && this._canvas.ownerDocument.visibilityState !== 'hidden';
      if (seen) { this._seenAt = performance.now(); this._resume(); }
      else if (this._state === 'running') this._suspend(this._canvas.ownerDocument.visibilityState === 'hidden' ? 'hidden tab' : 'out of view');
    }
    _holdsContext() { return this._state === 'running' || this._state === 'lost'; }
    _wantsContext() {
      if (!this._core) return false;
      const seen = this._visible && this._canvas.ownerDocument.visibilityState !== 'hidden';
      return this._state === 'waiting' || (this._state === 'suspended' && seen);
    }
    _suspend(why) {
      if (this._state !== 'running' || !this._loseExt) return;
      // The next frame is drawn, copied as a still, then the context is given back.
      this._pendingSuspend = why;
      if (why === 'unseen') this._doSuspend(why);
    }
    // waiting: given back at once because the page has no room (create() over the budget).
    _doSuspend(why, waiting) {
      this._pendingSuspend = null;
      if (!this._core || this._state !== 'running' || !this._loseExt) return;
      const c = this._canvas, doc = c.ownerDocument;
      const still = doc.createElement('canvas');
      still.className = 'sumyeon-still ' + (c.className || '');
      still.width = c.width;
      still.height = c.height;
      still.style.width = c.clientWidth + 'px';
      still.style.height = c.clientHeight + 'px';
      still.setAttribute('aria-label', 'The water, paused (' + why + ')');
      try { still.getContext('2d').drawImage(c, 0, 0); } catch (e) { /* a blank still */ }
      this._core.snapshotNow();
      c.insertAdjacentElement('beforebegin', still);
      c.style.display = 'none';
      this._still = still;
      if (this._observer) this._observer.observe(still);
      this._state = 'suspended';
      this._contextNote = 'paused and its WebGL context given back (' + why + ')';
      this._losing = true;
      this._loseExt.loseContext();
      if (waiting) {
        this._state = 'waiting';
        this._contextNote = 'waiting for a WebGL context: ' + activeCount() + ' playgrounds on this page hold one';
        this._noteOnStill('Waiting for a WebGL context: this page has many playgrounds');
        return;
      }
      offerRoom();
      setTimeout(reclaimLost, 300);
    }
    // Words on the still where the view would be: why it is not drawn now.
    _noteOnStill(text) {
      if (!this._still) return;
      const g = this._still.getContext('2d'), w = this._still.width, h = this._still.height;
      const size = Math.max(12, Math.round(Math.min(w, h) / 14));
      g.fillStyle = 'rgba(8, 16, 24, 0.72)';
      g.fillRect(0, h - size * 2.2, w, size * 2.2);
      g.fillStyle = '#e6eef4';
      g.font = size + 'px system-ui, sans-serif';
      g.textBaseline = 'middle';
      g.fillText(text, size * 0.6, h - size * 1.1, w - size * 1.2);
    }
    _resume() {
      if (!this._core || !(this._state === 'suspended' || this._state === 'waiting')) return;
      if (!makeRoom(this)) {
        if (this._state !== 'waiting') this._noteOnStill('Waiting for a WebGL context: this page has many playgrounds');
        this._state = 'waiting';
        this._contextNote = 'waiting for a WebGL context: ' + activeCount() + ' playgrounds on this page hold one';
        return;
      }
      this._state = 'running';
      this._contextNote = '';
      this._pendingSuspend = null;
      if (this._still) {
        if (this._observer) this._observer.unobserve(this._still);
        this._still.remove();
        this._still = null;
      }
      this._canvas.style.display = '';
      // webglcontextrestored rebuilds the view. NOTE: a context given back a moment ago whose
      // webglcontextlost has not come yet cannot be restored until it comes: that event
      // restores it then.
      if (!this._losing) this._loseExt.restoreContext();
    }

    _live() {
      if (!this._core) throw new Error('Sumyeon: this playground was destroyed');
      return this._core;
    }
    _check(error) { if (error) throw new RangeError(error); }
    _changed() { for (const fn of this._listeners) fn(this); }
  }

  global.Sumyeon = { create, version: VERSION, registry };
})(typeof window !== 'undefined' ? window : globalThis);
