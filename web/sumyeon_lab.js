  // ---- part 5 of 9: the wave lab, setups and sliced steps ----
  class LabMethods {
    // ---- the wave lab (src/core/wave_lab.h): each placing call returns the item's id ----
    /** A wall from (x0, z0) to (x1, z1), thickness t (m; 0: the thinnest that blocks): it holds the water at rest. */
    wall(opts) { return this._act('wall', actionValues(opts, 'wall')).id; }
    /** A barrier from (x0, z0) to (x1, z1) with n slits of width w, centres d apart (m). */
    slits(opts) { return this._act('slits', actionValues(opts, 'slits')).id; }
    /** A solid box from corner (x0, z0) to corner (x1, z1). */
    block(opts) { return this._act('block', actionValues(opts, 'block')).id; }
    /** A solid disc {x, z, r}. */
    disc(opts) { return this._act('disc', actionValues(opts, 'disc')).id; }
    /**
     * A region of slower waves (shallow water): {shape: 'box' | 'disc' | 'lens' | 'prism' | 'ramp',
     * its points (box, ramp: x0, z0, x1, z1; disc: x, z, r; lens: x, z, r, w; prism: x0..z2),
     * s: the speed factor in (0, 1]}.
     */
    medium(opts) { return this._act('medium', actionValues(opts, 'medium')).id; }
    /** A point source {x, z, f (Hz), a (m), phase (degrees), wave: 'sine' | 'pulse' | 'packet', vx, vz (m/s), start, stop (s)}. */
    source(opts) { return this._act('source', actionValues(opts, 'source')).id; }
    /** A line source (a plane wave) {x0, z0, x1, z1, f, a, phase, wave, start, stop}. */
    lineSource(opts) { return this._act('lineSource', actionValues(opts, 'lineSource')).id; }
    /** Moves a lab item by {id, dx, dz} metres. */
    moveLab(opts) { this._act('moveLab', actionValues(opts, 'moveLab')); }
    /** Removes the lab item with this id. */
    removeLab(id) { this._act('removeLab', id !== null && typeof id === 'object' ? actionValues(id, 'removeLab') : { id }); }
    /** Removes every wall, medium and source. */
    clearLab() { this._act('clearLab', {}); }
    /** The lab's items: [{id, kind, shape | wave, and the keys of their kind}]. */
    lab() { return toArray(this._live().lab()).map((it) => Object.assign({}, it)); }
    /** The gallery of setups: [{name, title, titleKo, about, text (its JSON)}]. */
    setups() { return toArray(this._parts.module.setups()).map((g) => Object.assign({}, g)); }
    /**
     * Opens a setup (src/core/setup.h): a gallery name ('double-slit'), a setup's JSON text or
     * the object itself. The whole scene is replaced; a bad setup throws a RangeError naming
     * the field and changes nothing. Its camera ({yaw, pitch, distance}) is applied too.
     */
    setup(what) {
      let text = what;
      if (what !== null && typeof what === 'object') text = JSON.stringify(what);
      else if (typeof what !== 'string') throw new TypeError('setup: expected a gallery name, a JSON text or an object, got ' + describe(what));
      const named = this.setups().find((g) => g.name === text);
      if (named) text = named.text;
      else if (!/^\s*[{[]/.test(text)) throw new RangeError("setup: '" + String(text).slice(0, 80) + "' is not a setup of the gallery (" + this.setups().map((g) => g.name).join(', ') + ')');
      const e = this._live().setup(text, false);
      if (e) throw new RangeError(e);
      const camera = JSON.parse(text).camera;
      if (camera) this.setCamera(camera);
      this._changed();
    }
    /** The scene as a setup's JSON text: the parameters that differ from their defaults and the lab's items. */
    setupText() { return this._live().setupText(); }
    // ?setup=NAME opens a gallery setup (the URL's own parameters then win over its); ?lab=
    // runs a setup's "do" list on the scene (what shareLink() writes). A bad one is a message.
    _labFromQuery(search) {
      const query = new URLSearchParams(search || '');
      try {
        if (query.has('setup')) {
          const given = {}, values = this.get();
          for (const spec of this._parts.specs) if (query.has(spec.name)) given[spec.name] = values[spec.name];
          this.setup(query.get('setup'));
          if (Object.keys(given).length) this.set(given);
        }
        if (query.has('lab')) {
          const e = this._live().setup(query.get('lab'), true);
          if (e) throw new RangeError(e);
        }
      } catch (e) {
        this.messages.push('URL: ' + e.message);
      }
    }
  }

  // ---- the steps a call asks for, now or in slices across frames ----
  class StepMethods {
    /**
     * Runs n fixed steps, paused or not (default 1; an integer in [0, 100000]) and returns a
     * Promise of n once they are done. Up to STEP_NOW_MAX (400) steps run now, done when it
     * returns, as before; more run in slices of about SLICE_MS (8 ms) a task across frames, so
     * the page's own timers and input go on (await it). `{now: true}` asks for the steps now,
     * and refuses more than STEP_NOW_MAX saying so. Sliced steps run in the order asked.
     */
    step(n, options) {
      const count = n === undefined ? 1 : n;
      const o = options === undefined ? {} : readObject(options, 'step options');
      for (const key of Object.keys(o)) if (key !== 'now') throw new RangeError("step: '" + quote(key) + "' is not an option; options: now");
      if (!(Number.isInteger(count) && count > STEP_NOW_MAX && count <= STEP_MAX)) {
        this._act('step', { n: count });  // the core checks the value and words the message
        return Promise.resolve(count);
      }
      if (o.now) {
        throw new RangeError('step: ' + count + ' steps at once are more than the ' + STEP_NOW_MAX + ' that run now ' +
          '(the page would wait for them); without {now: true} they run across frames: await p.step(' + count + ')');
      }
      this._live();
      return new Promise((resolve, reject) => {
        (this._stepJobs || (this._stepJobs = [])).push({ count, left: count, resolve, reject });
        if (!this._stepTimer) this._stepTimer = setTimeout(() => this._pumpSteps(), 0);
      });
    }
    // One slice of the queued steps: chunks sized from a running mean of a step's time to
    // fill what is left of SLICE_MS (growing at most twofold a chunk), then the next slice in
    // a new task, so the page's timers, input and frames come in between.
    _pumpSteps() {
      this._stepTimer = null;
      const job = this._stepJobs && this._stepJobs[0];
      if (!job || !this._core) return;
      const start = performance.now();
      let chunk = this._stepMs ? Math.max(1, Math.min(STEP_NOW_MAX, Math.floor(SLICE_MS / 2 / this._stepMs))) : 1;
      try {
        while (job.left > 0) {
          const k = Math.min(chunk, job.left), t = performance.now();
          this._act('step', { n: k });
          job.left -= k;
          const now = performance.now(), each = (now - t) / k;
          this._stepMs = this._stepMs === undefined ? each : 0.7 * this._stepMs + 0.3 * each;
          const left = SLICE_MS - (now - start);
          if (left <= 0) break;
          chunk = Math.max(1, Math.min(2 * k + 1, STEP_NOW_MAX, Math.floor(left / Math.max(this._stepMs, 0.001))));
          if (chunk * this._stepMs > left * 1.5) break;  // even one more step would overrun the slice
        }
      } catch (error) {
        this._stepJobs.shift();
        job.reject(error);
      }
      if (job.left === 0 && this._stepJobs[0] === job) { this._stepJobs.shift(); job.resolve(job.count); }
      if (this._stepJobs.length) this._stepTimer = setTimeout(() => this._pumpSteps(), 0);
    }
  }
