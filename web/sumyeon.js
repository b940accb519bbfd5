// Sumyeon's JavaScript API (a classic script, so the page opens from file://): one function,
// `await Sumyeon.create(canvasOrElement, options)`, which loads the WASM core
// (sumyeon-wasm.js, loaded before this file) and returns a Playground. The panel, embedding
// pages and the browser tests all use this API and nothing else.
(function (global) {
  'use strict';

  let canvasCount = 0;

  // A canvas to draw into: the one given, or a new one filling the element given.
  function resolveCanvas(target) {
    const element = typeof target === 'string' ? document.querySelector(target) : target;
    if (!(element instanceof Element)) {
      throw new TypeError('Sumyeon.create: expected a canvas, an element or a selector');
    }
    if (element instanceof HTMLCanvasElement) return { canvas: element, created: false };
    const canvas = document.createElement('canvas');
    canvas.className = 'sumyeon-canvas';
    element.appendChild(canvas);
    return { canvas, created: true };
  }

  // The GPU's name, from a throwaway context; null where the browser has no WebGL2.
  function probeRenderer() {
    const gl = document.createElement('canvas').getContext('webgl2');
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
  // rasteriser (SwiftShader, llvmpipe) draws without multisampling: 4x MSAA costs it 4x.
  function makeContext(canvas, renderer) {
    const software = /SwiftShader|llvmpipe|softpipe|Software/i.test(renderer);
    return canvas.getContext('webgl2', {
      alpha: false, antialias: !software, depth: true, stencil: false, premultipliedAlpha: false,
    });
  }

  // Words where the canvas would be, when there is nothing to draw with.
  function showNoWebGL2(canvas) {
    const note = document.createElement('div');
    note.className = 'sumyeon-message';
    note.setAttribute('role', 'alert');
    note.textContent = 'This browser offers no WebGL2, so the 3D view of the water cannot be ' +
      'drawn. The simulation still runs on the CPU: the readouts and the API keep working.';
    canvas.style.display = 'none';
    canvas.insertAdjacentElement('afterend', note);
    return note;
  }

  // Parameter values from explicit options (strict) and from a URL query (lenient: a bad
  // value is left out with a message naming it, the rest still apply).
  function gatherValues(module, options) {
    const specs = toArray(module.paramSpecs());
    const names = new Set(specs.map((s) => s.name));
    names.add('weights');  // the custom filter's nine weights (w00..w22) as one list
    let values = Object.assign({}, options.params || {});
    for (const key of Object.keys(options)) if (names.has(key)) values[key] = options[key];
    const strict = module.checkValues(values);
    if (strict) throw new RangeError(strict);
    const messages = [];
    const query = new URLSearchParams(options.query || '');
    for (const [key, text] of query) {
      if (!names.has(key)) continue;  // other query keys belong to the page
      const trial = Object.assign({}, values, { [key]: text });
      const error = module.checkValues(trial);
      if (error) messages.push('URL: ' + error + '; the default is used');
      else values = trial;
    }
    return { specs, values, messages };
  }

  function toArray(list) {
    return Array.from({ length: list.length }, (_, i) => list[i]);
  }

  async function create(target, options) {
    options = options || {};
    if (typeof global.SumyeonWasm !== 'function') {
      throw new Error('Sumyeon: sumyeon-wasm.js must be loaded before sumyeon.js');
    }
    const { canvas, created } = resolveCanvas(target);
    try {
      return await start(canvas, created, options);
    } catch (error) {
      if (created) canvas.remove();  // a failed start leaves the page as it was
      throw error;
    }
  }

  async function start(canvas, created, options) {
    if (!canvas.id) canvas.id = 'sumyeon-canvas-' + ++canvasCount;
    const module = await global.SumyeonWasm({ canvas });
    const { specs, values, messages } = gatherValues(module, options);
    const renderer = probeRenderer();
    const gl = renderer && makeContext(canvas, renderer);
    const note = gl ? null : showNoWebGL2(canvas);
    const core = new module.WebPlayground('#' + CSS.escape(canvas.id));
    const error = core.start(values, gl ? renderer : '');
    if (error) {
      core.delete();
      if (note) note.remove();
      throw new Error('Sumyeon: ' + error);
    }
    return new Playground({ module, core, canvas, created, specs, messages, note, options });
  }

  // Pointer input (mouse, touch, pen) on the canvas goes to the core's orbit camera.
  function attachPointer(canvas, core) {
    const where = (e) => {
      const r = canvas.getBoundingClientRect();
      return [(e.clientX - r.left) / Math.max(r.width, 1), (e.clientY - r.top) / Math.max(r.height, 1)];
    };
    const handlers = {
      pointerdown: (e) => { canvas.setPointerCapture(e.pointerId); core.pointerDown(e.pointerId, ...where(e)); },
      pointermove: (e) => core.pointerMove(e.pointerId, ...where(e)),
      pointerup: (e) => core.pointerUp(e.pointerId, ...where(e)),
      pointercancel: (e) => core.pointerUp(e.pointerId, -1, -1),
      wheel: (e) => { e.preventDefault(); core.wheel(e.deltaY * (e.deltaMode === 1 ? 30 : 1)); },
    };
    for (const [type, fn] of Object.entries(handlers)) {
      canvas.addEventListener(type, fn, type === 'wheel' ? { passive: false } : undefined);
    }
    canvas.style.touchAction = 'none';
    return () => { for (const [type, fn] of Object.entries(handlers)) canvas.removeEventListener(type, fn); };
  }

  class Playground {
    constructor(parts) {
      this._core = parts.core;
      this._parts = parts;
      this._listeners = new Set();
      this._detach = attachPointer(parts.canvas, parts.core);
      /** Messages about options that were left out (bad URL values), for the page to show. */
      this.messages = parts.messages;
      this.canvas = parts.canvas;
      this.view(Object.assign({ spheres: false, trajectory: true }, parts.options.view || {}));
      if (parts.options.paused) this.pause();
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
      this._check(this._live().set(params));
      this._changed();
    }
    /** Fires a shell with the current launch parameters, or with those given ({elevation, ...}). */
    fire(shot) { this._check(this._live().fire(shot === undefined ? null : shot)); }
    /** The fish leaps ({x, z, heading, speed, angle}, all optional). */
    jumpFish(opts) { this._check(this._live().jumpFish(opts === undefined ? null : opts)); }
    /** Drops a sphere at ({x, z, radius, height, density}; x and z in metres on the water). */
    drop(opts) { this._check(this._live().drop(opts === undefined ? null : opts)); }
    /** Runs n fixed steps now, paused or not. */
    step(n) {
      if (n === undefined) n = 1;
      if (!Number.isInteger(n) || n < 0 || n > 100000) {
        throw new RangeError("step: '" + n + "' is out of range: an integer in [0, 100000]");
      }
      this._live().step(n);
    }
    pause() { this._live().pause(true); this._changed(); }
    resume() { this._live().pause(false); this._changed(); }
    reset() { this._live().reset(); this._changed(); }
    /** A copy of h[t]: grid x grid floats, row-major (row = z, column = x), metres from rest. */
    heights() { return new Float32Array(this._live().heights()); }
    /**
     * {backend, reason, renderer, grid, steps, bodies, stepMs, simMs, drawMs, frameMs, fps, paused,
     * stopped}; stopped: why an allowed unstable filter was stopped ("" while it runs).
     */
    stats() { return this._live().stats(); }
    /** The predicted shot: {start: [x, y, z], landing: {x, z} or null}. */
    shotLine() { return this._live().shotLine(); }
    /** What is drawn besides the scene: {spheres: bool, trajectory: bool}. */
    view(options) {
      for (const key of Object.keys(options || {})) {
        if (key !== 'spheres' && key !== 'trajectory') throw new RangeError("view: '" + key + "' is not spheres or trajectory");
        this._live().setDrawOption(key, Boolean(options[key]));
        this._view = Object.assign({}, this._view, { [key]: Boolean(options[key]) });
      }
      this._changed();
      return Object.assign({}, this._view);
    }
    /** Calls fn() after every change made through this API (the panel refreshes with it). */
    onChange(fn) { this._listeners.add(fn); return () => this._listeners.delete(fn); }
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
        throw new RangeError("benchmark: '" + iterations + "' is out of range: an integer in [1, 10000]");
      }
      const core = this._live();
      const copyMs = core.benchmarkPass(true, iterations);
      const convolveMs = core.benchmarkPass(false, iterations);
      core.reset();
      if (copyMs < 0 || convolveMs < 0) throw new Error('benchmark: the GPU backend is not in use (' + this.stats().reason + ')');
      return { convolveMs, copyMs, ratio: convolveMs / copyMs };
    }
    /** Stops the loop and frees the core, its GL objects and the canvas it made. */
    destroy() {
      if (!this._core) return;
      this._detach();
      this._core.destroy();
      this._core.delete();
      this._core = null;
      if (this._parts.note) this._parts.note.remove();
      if (this._parts.created) this._parts.canvas.remove();
      this._listeners.clear();
    }

    _live() {
      if (!this._core) throw new Error('Sumyeon: this playground was destroyed');
      return this._core;
    }
    _check(error) { if (error) throw new RangeError(error); }
    _changed() { for (const fn of this._listeners) fn(this); }
  }

  global.Sumyeon = { create, version: '0.1.0' };
})(typeof window !== 'undefined' ? window : globalThis);
