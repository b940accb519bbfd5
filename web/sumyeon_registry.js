  // ---- part 2 of 9: the context registry, shared by every copy of these scripts on a page:
  // one playground a canvas, the WebGL contexts shared out, create() ----
  const registry = global.__sumyeonRegistry || (global.__sumyeonRegistry = {
    canvases: new WeakMap(),  // canvas -> playground (or 'starting')
    instances: new Set(),     // live playgrounds, all copies of the scripts
    budget: CONTEXT_BUDGET,
  });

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
  // NOTE: while one playground makes room, a context given back is not offered round (offerRoom):
  // the one making room takes it; offered, a waiting `except` would take it inside the loop, which
  // would then give back one more.
  let makingRoom = false;
  function makeRoom(except) {
    makingRoom = true;
    try {
      return evict(except);
    } finally {
      makingRoom = false;
    }
  }
  function evict(except) {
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
    if (makingRoom) return;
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

  // The Playground's side of the registry: pause and give the context back when unseen.
  class ContextMethods {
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
    // NOTE: a suspended one asks again only while its still is on screen now, not just as the
    // IntersectionObserver last reported: a page scrolled at its budget would otherwise hand
    // one context back and forth between playgrounds just scrolled away (without end).
    _wantsContext() {
      if (!this._core) return false;
      const seen = this._visible && this._canvas.ownerDocument.visibilityState !== 'hidden';
      return this._state === 'waiting' || (this._state === 'suspended' && seen && onScreen(this._still || this._canvas));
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
  }
