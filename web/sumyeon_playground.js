  // ---- part 9 of 9: the playground, the API's one class ----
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
      this.view(Object.assign({ spheres: false, trajectory: true, exaggeration: 1, intensity: false },
        exaggeration !== undefined && !(parts.view && 'exaggeration' in parts.view) ? { exaggeration } : {},
        toggleViewFromQuery(parts.options.query, this.messages), parts.view));
      const cam = parts.options.camera !== undefined ? parts.options.camera : cameraFromQuery(parts.options.query, this.messages);
      if (cam) this.setCamera(cam);
      this._labFromQuery(parts.options.query);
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
      const values = plainParams(params, 'set');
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
    // ---- the actions: rows of the core's action table (core/action_table.h), one call,
    // act(name, values); the core checks the keys, types and ranges and words the message ----
    _act(name, values, bytes) {
      const r = this._live().act(name, values, bytes || '');
      if (r.error) throw new RangeError(r.error);
      return r;
    }
    /**
     * The action table: [{name, help, helpKo, text, flag, key, button, args: [{key, name,
     * unit, min, max, integer, default, range, help, helpKo}]}] at the current parameters
     * (x and z span the square; an argument a parameter gives defaults to its value).
     */
    actions() { return toArray(this._parts.module.actionSpecs(this.get())).map((a) => Object.assign({}, a, { args: toArray(a.args) })); }
    /** Fires a shell with the current launch parameters, or with those given ({elevation, ...}). */
    fire(shot) { this._act('fire', actionValues(shot, 'fire')); }
    /** The fish leaps ({x, z, heading, speed, angle}, all optional). */
    jumpFish(opts) { this._act('jumpFish', actionValues(opts, 'jumpFish')); }
    /** Drops a sphere at ({x, z, radius, height, density}; x and z in metres on the water). */
    drop(opts) { this._act('drop', actionValues(opts, 'drop')); }
    /**
     * Places a body of a kind that floats ({kind: 'buoy' | 'boat' | 'duck' | 'mesh', x, z,
     * heading, height, vx, vy, vz}; all but kind optional; x, z in metres on the water,
     * height of the centre of mass above the rest level (default: at its draft), v a throw).
     * Returns its id; a bad value throws a RangeError naming it.
     */
    add(opts) { return this._act('add', actionValues(opts === undefined ? {} : opts, 'add')).id; }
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
      o.name = typeof o.name === 'string' ? o.name : (file && typeof file.name === 'string' ? file.name : 'mesh');
      let bytes;
      const size = file instanceof ArrayBuffer || ArrayBuffer.isView(file) ? file.byteLength
        : file && typeof file.arrayBuffer === 'function' ? file.size : -1;
      if (size < 0) throw new TypeError('loadMesh: expected a File, a Blob, an ArrayBuffer or a Uint8Array, got ' + describe(file));
      // Checked here, before a byte is read or copied into the core's memory (which never shrinks).
      if (size > MESH_MAX_BYTES) {
        throw new RangeError('mesh: ' + quote(o.name) + ' is ' + size + ' bytes; the limit is ' + MESH_MAX_BYTES + ' (32 MiB)');
      }
      if (file instanceof ArrayBuffer) bytes = new Uint8Array(file);
      else if (ArrayBuffer.isView(file)) bytes = new Uint8Array(file.buffer, file.byteOffset, file.byteLength);
      else bytes = new Uint8Array(await file.arrayBuffer());
      // The triangles counted in slices across frames: a file over the core's limit is refused
      // before the core parses it (a refused 2M-face OBJ grew its memory by 445 MB).
      const triangles = await countTriangles(bytes);
      this._live();
      if (triangles > MESH_MAX_TRIANGLES) {
        throw new RangeError(quote(o.name) + ': too many triangles: ' + triangles + ' (the limit is ' + MESH_MAX_TRIANGLES + ')');
      }
      const info = await this._meshIntoCore(o, bytes);  // in a worker where one can be made
      return Object.assign({}, info, { warnings: toArray(info.warnings) });
    }
    /** The body kinds: [{name, label, labelKo, motion, placeable, spheres, mass, help}]. */
    kinds() { return toArray(this._live().kinds()).map((k) => Object.assign({}, k)); }
    /** A smooth cosine dent started from rest ({x, z, depth, radius} in metres; all optional). */
    dent(opts) { this._act('dent', actionValues(opts, 'dent')); }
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
      const values = lineValues(spec, 'line');
      return lineResult(values, this._act('line', values).samples);
    }
    /**
     * line(spec) without waiting for the GPU: the gather pass's texels come back through a
     * pixel-pack buffer behind a fence, checked after each frame (a frame or a few late).
     * Resolves with what line(spec) returns at the time of the request.
     */
    lineAsync(spec) {
      const values = lineValues(spec, 'lineAsync');
      if (this._state !== 'running' || this._lineWait) {
        // Nothing polls a suspended loop; a request already pending answers first.
        if (this._state !== 'running') return Promise.resolve(this.line(values));
        return this._lineWait.promise.then(() => this.lineAsync(values));
      }
      const e = this._live().requestLine(values);
      if (e === 'busy') return Promise.resolve(this.line(values));
      if (e) return Promise.reject(new RangeError(e));
      let resolve;
      const promise = new Promise((r) => { resolve = r; });
      this._lineWait = { promise, resolve: (r) => resolve(lineResult(values, r)), values, frames: 0 };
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
      w.resolve(typeof r === 'number' ? this._core.act('line', w.values, '').samples : r);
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
      return { wasmBytes: m.wasmBytes, heapUsedBytes: m.heapUsedBytes, snapshotBytes: m.snapshotBytes,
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
        if (!['yaw', 'pitch', 'distance'].includes(key)) throw new RangeError("setCamera: '" + quote(key) + "' is not yaw, pitch or distance");
        if (!Number.isFinite(v[key])) throw new RangeError('setCamera: ' + key + " '" + quote(v[key]) + "' is not a finite number");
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
     * targets at the current grid: {convolveMs, copyMs, ratio, mediumMs (the wave lab's pass
     * with s = 0.5 over half the square), mediumRatio (mediumMs / convolveMs)} per pass. Changes the water
     * (it is reset after); throws on the cpu backend.
     */
    benchmark(iterations) {
      if (iterations === undefined) iterations = 50;
      if (!Number.isInteger(iterations) || iterations < 1 || iterations > 10000) {
        throw new RangeError("benchmark: '" + quote(iterations) + "' is out of range: an integer in [1, 10000]");
      }
      const core = this._live();
      const copyMs = core.benchmarkPass(true, iterations);
      const convolveMs = core.benchmarkPass(false, iterations);
      const mediumMs = core.benchmarkMediumPass(iterations);  // the wave lab's pass, s = 0.5 over half
      core.reset();
      if (copyMs < 0 || convolveMs < 0) throw new Error('benchmark: the GPU backend is not in use (' + this.stats().reason + ')');
      return { convolveMs, copyMs, ratio: convolveMs / copyMs, mediumMs, mediumRatio: mediumMs / convolveMs };
    }
    /**
     * A link that restores this setup: `base` (default: this page's address without its
     * query) with every parameter that differs from its default, the camera (`cam=yaw,
     * pitch,distance`), an exaggeration other than 1 and the view's toggles that differ from
     * their defaults (`spheres=1`, `trajectory=0`) as query values.
     */
    shareLink(base) {
      if (base !== undefined && base !== null && base !== '' && typeof base !== 'string' && !(base instanceof URL)) {
        throw new TypeError('shareLink: base: expected an http, https or file address (a string), got ' + describe(base));
      }
      const here = typeof location !== 'undefined' ? location.href : undefined;
      let url;
      try { url = new URL(base || here || 'embed.html', here); } catch (e) { url = null; }
      // Only a page's address: a javascript:, data: or blob: base would make a link that runs or hides something.
      if (!url || !SHARE_SCHEMES.includes(url.protocol)) {
        throw new RangeError("shareLink: base '" + quote(base || here) + "' is not an http, https or file address");
      }
      const query = new URLSearchParams(url.search);
      const values = this.get();
      for (const spec of this._parts.specs) {
        query.delete(spec.name);
        if (String(values[spec.name]) !== String(spec.default)) query.set(spec.name, String(values[spec.name]));
      }
      query.delete('exaggeration');
      if (this._view.exaggeration !== 1) query.set('exaggeration', String(this._view.exaggeration));
      // The view's toggles where they differ from the default (spheres off, trajectory on).
      query.delete('spheres');
      query.delete('trajectory');
      if (this._view.spheres) query.set('spheres', '1');
      if (!this._view.trajectory) query.set('trajectory', '0');
      query.delete('intensity');
      if (this._view.intensity) query.set('intensity', '1');
      const c = this.camera();
      query.set('cam', [c.yaw, c.pitch, c.distance].map((v) => Number(v.toFixed(3))).join(','));
      // The wave lab's items as a setup's "do" list (the parameters are already in the query).
      query.delete('setup');
      query.delete('lab');
      const written = JSON.parse(this.setupText()), lab = written.do, probes = written.probes;  // and the probes
      if (lab.length || probes) query.set('lab', JSON.stringify(probes ? { do: lab, probes } : { do: lab }));
      url.search = query.toString();
      if (url.href.length > 2000) {
        const warning = 'shareLink: the link is ' + url.href.length + ' characters; some sites cut links past 2000 (save the setup as a file instead: setupText())';
        if (!this.messages.includes(warning)) this.messages.push(warning);
        if (typeof console !== 'undefined') console.warn(warning);
      }
      return url.href;
    }
    /**
     * An <iframe> snippet of the embed player (`embedUrl`: where embed.html is) with this setup:
     * its size in width/height attributes, no inline style (a strict style-src refuses one);
     * class "sumyeon-frame" for the host's stylesheet (`iframe.sumyeon-frame { border: 0 }`).
     */
    embedSnippet(embedUrl, title) {
      const base = embedUrl || new URL('embed.html', typeof location !== 'undefined' ? location.href : 'file:///').href;
      const src = this.shareLink(base);
      const esc = (t) => String(t).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
      return '<iframe src="' + esc(src) + '" title="' + esc(title || 'Sumyeon water surface playground') +
        '" width="800" height="500" class="sumyeon-frame" loading="lazy" allow="fullscreen"></iframe>';
    }
    /**
     * The view as a PNG: a Promise of a Blob, taken right after the next frame is drawn. That
     * frame is drawn at the view's full resolution (its CSS size times devicePixelRatio), not
     * the adaptive scale, times `scale` (0.25 to 4, default 1: 2 for a slide twice as sharp),
     * at most the GPU's largest viewport a side, with the full water mesh; the view goes back
     * to its scale and mesh after it.
     */
    savePNG(options) {
      this._live();
      let scale;
      try {
        const o = plainNumbers(options, 'savePNG') || {};
        for (const key of Object.keys(o)) if (key !== 'scale') throw new RangeError("savePNG: '" + key + "' is not an option (scale)");
        scale = o.scale === undefined ? 1 : o.scale;
        if (!(scale >= 0.25 && scale <= 4)) throw new RangeError("savePNG: scale '" + scale + "' is out of range [0.25, 4] (1: the view's full resolution)");
      } catch (error) {
        return Promise.reject(error);
      }
      return new Promise((resolve, reject) => {
        if (this._state !== 'running') { reject(new Error('savePNG: the view is not drawn (' + this._state + ')')); return; }
        const c = this._canvas, gl = c.getContext('webgl2');
        const most = gl ? Math.min(8192, ...gl.getParameter(gl.MAX_VIEWPORT_DIMS)) : 4096;
        const side = Math.max(c.clientWidth || 300, c.clientHeight || 150) * (global.devicePixelRatio || 1);
        this._shot = { scale: Math.min(scale, most / side) };
        const off = this.onFrame(() => {
          off();
          this._shot = null;
          if (this._meshLevel && this._core) this._core.setMeshLevel(this._meshLevel);
          c.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('savePNG: the canvas gave no image'))), 'image/png');
        });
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
      // NOTE: the copy keeps the view's size at the start (its page size times devicePixelRatio
      // times the scale, not a savePNG frame's) and each frame is drawn into it at that size: a
      // stream whose size changes mid-clip gave an empty clip.
      const source = this._canvas, copy = source.ownerDocument.createElement('canvas');
      const dpr = (global.devicePixelRatio || 1) * this._scale;
      copy.width = Math.max(1, Math.round((source.clientWidth || source.width) * dpr));
      copy.height = Math.max(1, Math.round((source.clientHeight || source.height) * dpr));
      const g = copy.getContext('2d');
      g.drawImage(source, 0, 0, copy.width, copy.height);
      const offFrame = this.onFrame(() => {
        if (!this._shot) g.drawImage(source, 0, 0, copy.width, copy.height);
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
      if (this._stepTimer) clearTimeout(this._stepTimer);
      for (const job of this._stepJobs || []) job.reject(new Error('Sumyeon: this playground was destroyed'));
      this._stepJobs = [];
      const core = this._core;
      this._core = null;
      core.destroy();
      core.delete();
      if (this._still) this._still.remove();
      if (this._parts.note) this._parts.note.remove();
      if (this._parts.created) this._canvas.remove();
      else {
        this._canvas.style.display = '';
        if (this._keptSize) Object.assign(this._canvas.style, this._keptSize);
      }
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
      if (this._shot && this._meshLevel) this._core.setMeshLevel(0);  // savePNG's frame: the full water mesh too
      this._core.frame(Math.min(seconds, 0.25), w, h);
      if (this._lineWait) this._pollLine();
      if (this._pendingSuspend) { const why = this._pendingSuspend; this._pendingSuspend = null; this._doSuspend(why); }
      for (const fn of this._frameHooks) { try { fn(this); } catch (e) { this._frameHooks.delete(fn); } }
    }

    _live() {
      if (!this._core) throw new Error('Sumyeon: this playground was destroyed');
      return this._core;
    }
    _check(error) { if (error) throw new RangeError(error); }
    _changed() { for (const fn of this._listeners) fn(this); }
  }
  mixIn(Playground, AdaptiveMethods);
  mixIn(Playground, InputMethods);
  mixIn(Playground, ContextMethods);
  mixIn(Playground, LabMethods);
  mixIn(Playground, StepMethods);
  mixIn(Playground, ProbeMethods);
  mixIn(Playground, IntensityMethods);
  mixIn(Playground, MeshWorkerMethods);


  global.Sumyeon = { create, version: VERSION, registry };
})(typeof window !== 'undefined' ? window : globalThis);
