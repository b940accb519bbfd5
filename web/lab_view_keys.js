// The wave lab's top view by keyboard (web/lab_view.js): the canvas takes focus, a cross-hair
// stands for the pointer. Arrows move it by 1/40 of the square (Shift: 1/8); Enter or Space
// presses where it is: a point tool (source, probe, delete) acts at once, a drawing tool
// starts there and the next press ends it (the arrows drag meanwhile, as the pointer would);
// Escape lets go. Each press goes through the view's own commit(), the public API's calls,
// so a refusal says the core's message in the view's live status line, and so does each move.
(function (global) {
  'use strict';

  const MOVES = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
  const POINT = new Set(['source', 'probe', 'delete']);  // one press does it
  const metres = (v) => (Math.round(v * 100) / 100).toFixed(2);

  class Keys {
    constructor(view) {
      this.view = view;
      this.cursor = { x: 0, z: 0 };
      const c = view.canvas, t = view.t;
      c.setAttribute('tabindex', '0');
      c.setAttribute('role', 'application');
      c.setAttribute('aria-roledescription', t.topKeysRole);
      const help = view.doc.createElement('p');
      help.className = 'explain';
      help.id = view.id('top-keys');
      help.textContent = t.topKeys;
      view.status.insertAdjacentElement('afterend', help);
      c.setAttribute('aria-describedby', help.id);
      c.addEventListener('keydown', (e) => this.key(e));
      c.addEventListener('focus', () => view.draw());
      c.addEventListener('blur', () => view.draw());
    }
    key(e) {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const view = this.view, move = MOVES[e.key];
      if (move) {
        const size = view.p.get().size, half = size / 2, step = size / (e.shiftKey ? 8 : 40);
        const clamp = (v) => Math.max(-half, Math.min(half, v));
        this.cursor = { x: clamp(this.cursor.x + move[0] * step), z: clamp(this.cursor.z + move[1] * step) };
        if (view.drag) view.drag.to = Object.assign({}, this.cursor);
        this.sayWhere();
      } else if (e.key === 'Enter' || e.key === ' ') {
        this.press();
      } else if (e.key === 'Escape' && view.drag) {
        view.cancel();
        view.say(view.t.topKeysCancelled);
      } else {
        return;
      }
      e.preventDefault();
      view.draw();
    }
    // What a press at the cross-hair does: as a click, or a drag's start or end.
    press() {
      const view = this.view, at = Object.assign({}, this.cursor);
      if (view.drag) {
        const drag = view.drag;
        drag.to = at;
        view.drag = null;
        view.commit(drag);
      } else if (POINT.has(view.tool)) {
        view.commit({ tool: view.tool, from: at, to: at, id: null });
      } else {
        view.drag = { tool: view.tool, from: at, to: at, id: view.tool === 'move' ? view.pick(at) : null };
        if (view.tool === 'move' && view.drag.id === null) { view.drag = null; view.say(view.t.topNothing); return; }
        view.say(view.t.topKeysStarted(metres(at.x), metres(at.z)));
      }
    }
    sayWhere() {
      const view = this.view, c = this.cursor, d = view.drag;
      view.say(view.t.topKeysAt(metres(c.x), metres(c.z)) +
        (d ? ' · ' + view.t.topKeysFrom(metres(d.from.x), metres(d.from.z)) : ''));
    }
    // The cross-hair, while the canvas has focus (the view's draw() calls this last).
    draw(ctx, g) {
      if (this.view.doc.activeElement !== this.view.canvas) return;
      const x = g.px(this.cursor.x), z = g.pz(this.cursor.z), r = 9 * g.dpr;
      for (const [colour, width] of [['#0b1a26', 4], ['#ffffff', 1.5]]) {
        ctx.strokeStyle = colour;
        ctx.lineWidth = width * g.dpr;
        ctx.beginPath();
        ctx.moveTo(x - r, z); ctx.lineTo(x + r, z); ctx.moveTo(x, z - r); ctx.lineTo(x, z + r);
        ctx.stroke();
      }
    }
  }

  global.SumyeonLabViewKeys = { attach: (view) => new Keys(view) };
})(typeof window !== 'undefined' ? window : globalThis);
