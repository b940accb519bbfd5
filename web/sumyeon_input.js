  // ---- part 4 of 9: input ----
  class InputMethods {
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

  }
