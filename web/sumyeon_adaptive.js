  // ---- part 3 of 9: the adaptive controller (resolution and water-mesh level from the
  // measured frame time) ----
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

  class AdaptiveMethods {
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
    // NOTE: a canvas its page gives no CSS size (width/height attributes only, or none) is laid
    // out at its drawing buffer's size: sizing the buffer to the layout times the scale would
    // shrink it frame by frame (issue 24: 640x400 became 133x67 at scale 0.4). So when a new
    // buffer size moves the layout, the layout size it had is kept as the canvas's own CSS
    // size (that dimension only; destroy() gives the canvas its own style back).
    _fitCanvas() {
      const c = this._canvas;
      const cw = c.clientWidth, ch = c.clientHeight;
      // savePNG's frame: its own scale of the full resolution.
      const dpr = (global.devicePixelRatio || 1) * (this._shot ? this._shot.scale : this._scale);
      const w = Math.max(1, Math.round((cw || 300) * dpr));
      const h = Math.max(1, Math.round((ch || 150) * dpr));
      if (c.width !== w || c.height !== h) {
        c.width = w;
        c.height = h;
        const keep = (side, was, now) => {
          if (!was || Math.abs(now - was) <= 1) return;
          if (!this._keptSize) this._keptSize = { width: c.style.width, height: c.style.height };
          c.style[side] = was + 'px';
        };
        const nw = c.clientWidth, nh = c.clientHeight;  // both read before either is kept
        keep('width', cw, nw);
        keep('height', ch, nh);
      }
      return [w, h];
    }

  }
