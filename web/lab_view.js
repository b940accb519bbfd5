// The wave lab's top view (issue 22): the water from above, its heights colour-mapped
// (p.heights() every ~100 ms on the cpu backend, ~500 ms on the gpu one, where it is a
// readback of the whole field), the lab's items over it (p.lab()), the cannon's wall marked:
// x right, z down, so the cannon's wall (z = -size/2) is at the top, as the 3D view's first
// camera, across the pool from the cannon, sees it. A tool bar draws with the pointer
// (pointer events): each placement is a call of the public API, so the core checks it and a
// refusal shows its message. Also a tape (metres and wavelengths of the first sine source,
// p.lab()'s `wavelength`), a cross-section along a drawn line (p.lineAsync, section_plot.js)
// with CSV and table, and probes where p.probe exists. `SumyeonLabView.attach(playground,
// {t, id, doc})` (the panel's words and id prefixer) returns {element, view, destroy()}.
(function (global) {
  'use strict';

  // The tools: the words' key ('top' + Name), the gesture, the API call and its fields.
  const TOOLS = [
    { name: 'wall', gesture: 'segment', call: 'wall', fields: ['t'] },
    { name: 'slits', gesture: 'segment', call: 'slits', fields: ['n', 'w', 'd'] },
    { name: 'block', gesture: 'box', call: 'block', fields: [] },
    { name: 'disc', gesture: 'disc', call: 'disc', fields: [] },
    { name: 'source', gesture: 'point', call: 'source', fields: ['f', 'a'] },
    { name: 'lineSource', gesture: 'segment', call: 'lineSource', fields: ['f', 'a'] },
    { name: 'mediumBox', gesture: 'box', call: 'medium', shape: 'box', fields: ['s'] },
    { name: 'mediumDisc', gesture: 'disc', call: 'medium', shape: 'disc', fields: ['s'] },
    { name: 'move', gesture: 'pick', fields: [] },
    { name: 'delete', gesture: 'pick', fields: [] },
    { name: 'tape', gesture: 'segment', fields: [] },
    { name: 'section', gesture: 'segment', fields: [] },
    { name: 'probe', gesture: 'point', fields: [] },
  ];
  // Whose action row gives a field's default, range and help (p.actions()).
  const FIELD_ACTION = { t: 'wall', n: 'slits', w: 'slits', d: 'slits', f: 'source', a: 'source', s: 'medium' };
  const MAX_TEXELS = 256;  // the field is drawn from at most this many samples a side
  const INK = { solid: '#2a2622', rim: '#f3efe4', medium: '#ffd24a', source: '#ff7a2f', tape: '#ffffff',
    section: '#7fffd4', probe: '#ff4fa3', preview: 'rgba(255,255,255,0.9)' };

  function el(doc, tag, attrs, children) {
    const node = doc.createElement(tag);
    for (const [key, value] of Object.entries(attrs || {})) {
      if (key === 'text') node.textContent = value;
      else node.setAttribute(key, value);
    }
    for (const child of children || []) node.appendChild(child);
    return node;
  }
  const words = (name) => 'top' + name[0].toUpperCase() + name.slice(1);
  const round = (v) => Math.round(v * 100) / 100;  // centimetres: what a pointer can mean
  const dist = (a, b) => Math.hypot(b.x - a.x, b.z - a.z);
  // Distance from point q to the segment a-b (metres).
  function segmentDistance(q, a, b) {
    const dx = b.x - a.x, dz = b.z - a.z, len2 = dx * dx + dz * dz;
    const u = len2 > 0 ? Math.max(0, Math.min(1, ((q.x - a.x) * dx + (q.z - a.z) * dz) / len2)) : 0;
    return Math.hypot(q.x - a.x - u * dx, q.z - a.z - u * dz);
  }

  class TopView {
    constructor(playground, options) {
      this.p = playground;
      this.t = options.t;
      this.id = options.id || ((x) => x);
      this.doc = options.doc || global.document;
      this.tool = 'wall';
      this.drag = null;     // the gesture under way: {tool, from, to, id}
      this.tape = null;     // the last tape: {from, to}
      this.section = null;  // the drawn cross-section: {x0, z0, x1, z1}
      this.scale = 0.01;    // the colour map's height for full colour (m), following the field
      this.lastRead = -Infinity;
      this.lastSection = -Infinity;
      this.actions = new Map(playground.actions().map((a) => [a.name, a]));
      this.element = this.build();  // the canvas above the fields: a tool's fields never move it
      this.keys = global.SumyeonLabViewKeys ? global.SumyeonLabViewKeys.attach(this) : null;  // lab_view_keys.js
      this.offFrame = playground.onFrame(() => this.tick());
      this.offChange = playground.onChange(() => this.draw());
    }
    build() {
      const t = this.t;
      this.canvas = el(this.doc, 'canvas', { class: 'top-view', id: this.id('top-view'), role: 'img', 'aria-label': t.topView });
      this.fieldCanvas = this.doc.createElement('canvas');
      this.status = el(this.doc, 'p', { class: 'explain top-status', id: this.id('top-status'), 'aria-live': 'polite' });
      for (const [type, fn] of [['pointerdown', 'down'], ['pointermove', 'move'], ['pointerup', 'up'], ['pointercancel', 'cancel']]) {
        this.canvas.addEventListener(type, (e) => this[fn](e));
      }
      const hint = el(this.doc, 'p', { class: 'explain', text: t.topHint + ' ' + t.topLegend });
      const block = el(this.doc, 'div', { class: 'top-block', id: this.id('top-block') },
        [this.toolBar(), this.canvas, this.fieldRow(), this.status, hint, this.sectionBlock()]);
      this.selectTool('wall');
      return block;
    }
    toolBar() {
      this.toolButtons = new Map();
      const bar = el(this.doc, 'div', { class: 'buttons top-tools', role: 'toolbar', 'aria-label': this.t.topTools });
      for (const tool of TOOLS) {
        const b = el(this.doc, 'button', { type: 'button', id: this.id('top-tool-' + tool.name), 'aria-pressed': 'false',
          text: this.t[words(tool.name)] });
        b.addEventListener('click', () => this.selectTool(tool.name));
        if (tool.name === 'probe') b.hidden = typeof this.p.probe !== 'function';
        this.toolButtons.set(tool.name, b);
        bar.append(b);
      }
      return bar;
    }
    // One number field per key, with the core's default, range and help (p.actions()).
    fieldRow() {
      this.fields = new Map();
      const row = el(this.doc, 'div', { class: 'top-fields' });
      const ko = this.t.lang === 'ko';
      for (const [key, action] of Object.entries(FIELD_ACTION)) {
        const arg = ((this.actions.get(action) || { args: [] }).args || []).find((a) => a.key === key) || {};
        const id = this.id('top-field-' + key), unit = arg.unit ? ' (' + arg.unit + ')' : '';
        const input = el(this.doc, 'input', { type: 'number', id, class: 'number', step: arg.integer ? '1' : 'any',
          value: arg.default !== undefined ? String(arg.default) : '' });
        if (Number.isFinite(arg.min)) input.min = String(arg.min);
        if (Number.isFinite(arg.max)) input.max = String(arg.max);
        const wrap = el(this.doc, 'span', { class: 'top-field', title: (ko ? arg.helpKo : arg.help) || '' },
          [el(this.doc, 'label', { for: id, text: key + unit }), input]);
        this.fields.set(key, { wrap, input });
        row.append(wrap);
      }
      return row;
    }
    sectionBlock() {
      const t = this.t, S = global.SumyeonSection;
      this.sectionCanvas = el(this.doc, 'canvas', { class: 'top-section', id: this.id('top-section'), role: 'img',
        'aria-label': t.topSectionLabel });
      const csv = el(this.doc, 'button', { type: 'button', id: this.id('top-csv'), text: t.topSaveCsv });
      csv.addEventListener('click', () => this.saveCsv());
      const parts = [this.sectionCanvas, el(this.doc, 'div', { class: 'buttons' }, [csv])];
      if (S && S.tableToggle) {
        parts.push(S.tableToggle(this.doc, this.p, t, { button: this.id('top-table-show'), holder: this.id('top-table') }, {
          segment: () => this.section, spacing: () => this.tableSpacing(),
          words: { button: t.topTable, hide: t.stripTableHide, caption: t.topTableCaption, distance: t.topTableDistance,
            height: t.stripTableHeight } }));
      }
      this.sectionHolder = el(this.doc, 'div', { class: 'top-section-block', id: this.id('top-section-block') }, parts);
      this.sectionHolder.hidden = true;
      return this.sectionHolder;
    }
    selectTool(name) {
      this.tool = name;
      for (const [n, b] of this.toolButtons) b.setAttribute('aria-pressed', String(n === name));
      const used = new Set(TOOLS.find((x) => x.name === name).fields);
      for (const [key, f] of this.fields) f.wrap.hidden = !used.has(key);
    }
    say(text) { this.status.textContent = text; }

    // ---- geometry: the canvas is the water's square, edge to edge, x right, z down ----
    metresAt(e) {
      const r = this.canvas.getBoundingClientRect(), size = this.p.get().size, half = size / 2;
      const clamp = (v) => Math.max(-half, Math.min(half, v));
      return { x: clamp(((e.clientX - r.left) / r.width - 0.5) * size), z: clamp(((e.clientY - r.top) / r.height - 0.5) * size) };
    }
    frame() {
      const dpr = global.devicePixelRatio || 1, c = this.canvas;
      const w = Math.max(1, Math.round(c.clientWidth * dpr)), h = Math.max(1, Math.round(c.clientHeight * dpr));
      if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
      const size = this.p.get().size, k = w / size;
      return { w, h, dpr, size, k, px: (x) => (x / size + 0.5) * w, pz: (z) => (z / size + 0.5) * h };
    }

    // On the page, its group open (a closed <details> keeps its content laid out: offsetParent is not enough).
    shown() { const g = this.canvas.closest('details'); return this.canvas.offsetParent !== null && (!g || g.open); }
    // ---- refresh: the field every ~100 ms (gpu: ~500 ms), only while the view is shown ----
    tick() {
      const now = global.performance.now();
      const probe = this.toolButtons.get('probe');
      if (probe) probe.hidden = typeof this.p.probe !== 'function';
      if (!this.shown()) return;
      const gpu = this.p.stats().backend === 'gpu';
      if (now - this.lastRead >= (gpu ? 500 : 100)) {
        this.lastRead = now;
        this.readField();
        this.draw();
      }
      if (this.section && now - this.lastSection >= 100 && global.SumyeonSection) {
        this.lastSection = now;
        global.SumyeonSection.draw(this.sectionCanvas, this.p, { segment: this.section, axis: this.t.topSectionAxis, minScale: 0.005 });
      }
    }
    // The heights into a small image: rest mid blue, crests pale, troughs dark, on a square-root
    // scale whose full height follows the field's 97th percentile of |h| (up at once, down
    // slowly), so a source's own cells do not hide the waves it makes.
    readField() {
      const h = this.p.heights(), n = Math.round(Math.sqrt(h.length));
      const step = Math.max(1, Math.ceil(n / MAX_TEXELS)), m = Math.ceil(n / step);
      if (this.fieldCanvas.width !== m) { this.fieldCanvas.width = m; this.fieldCanvas.height = m; this.image = null; }
      const ctx = this.fieldCanvas.getContext('2d');
      if (!this.image) this.image = ctx.createImageData(m, m);
      const stride = Math.max(1, Math.floor(h.length / 4096)), seen = [];
      for (let i = 0; i < h.length; i += stride) seen.push(Math.abs(h[i]) || 0);
      seen.sort((a, b) => a - b);
      const target = Math.max(0.002, 1.2 * seen[Math.floor(0.97 * (seen.length - 1))]);
      this.scale = target > this.scale ? target : 0.9 * this.scale + 0.1 * target;
      const data = this.image.data, inv = 1 / this.scale;
      for (let r = 0; r < m; r++) {
        for (let c = 0; c < m; c++) {
          const v = Math.max(-1, Math.min(1, (h[r * step * n + c * step] || 0) * inv)), o = 4 * (r * m + c);
          const lo = v < 0 ? Math.sqrt(-v) : 0, hi = v > 0 ? Math.sqrt(v) : 0;
          data[o] = 40 + 190 * hi - 35 * lo; data[o + 1] = 100 + 145 * hi - 80 * lo; data[o + 2] = 165 + 90 * hi - 110 * lo;
          data[o + 3] = 255;
        }
      }
      ctx.putImageData(this.image, 0, 0);
      this.fieldInfo = { n, step, m };
    }
    draw() {
      if (!this.shown()) return;
      const g = this.frame(), ctx = this.canvas.getContext('2d');
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = '#285aa5';
      ctx.fillRect(0, 0, g.w, g.h);
      if (this.fieldInfo) {
        // Texel j is the vertex j * step: its centre on that vertex (vertices span the square).
        const { n, step, m } = this.fieldInfo, texel = step * g.w / (n - 1);
        ctx.imageSmoothingEnabled = true;
        ctx.drawImage(this.fieldCanvas, -texel / 2, -texel / 2, m * texel, m * texel);
      }
      const lab = this.p.lab(), moving = this.drag && this.drag.tool === 'move' ? this.drag : null;
      for (const item of lab) {
        const off = moving && moving.id === item.id ? { x: moving.to.x - moving.from.x, z: moving.to.z - moving.from.z } : null;
        this.drawItem(ctx, g, item, off);
      }
      this.drawMarks(ctx, g);
      if (this.keys) this.keys.draw(ctx, g);
    }
    // One item of p.lab() (shifted by off while it is being moved).
    drawItem(ctx, g, it, off) {
      const dx = off ? off.x : 0, dz = off ? off.z : 0, X = (x) => g.px(x + dx), Z = (z) => g.pz(z + dz);
      const cell = g.size / (this.p.get().grid - 1), wide = (t) => Math.max(3 * g.dpr, Math.max(t || 0, 1.5 * cell) * g.k);
      ctx.save();
      ctx.globalAlpha = off ? 0.7 : 1;
      if (it.kind === 'wall') this.solidLine(ctx, [[X(it.x0), Z(it.z0), X(it.x1), Z(it.z1)]], wide(it.t));
      else if (it.kind === 'slits') this.solidLine(ctx, slitPieces(it).map((q) => [X(q[0]), Z(q[1]), X(q[2]), Z(q[3])]), wide(it.t));
      else if (it.kind === 'block' || it.kind === 'disc') {
        ctx.beginPath();
        if (it.kind === 'block') ctx.rect(X(Math.min(it.x0, it.x1)), Z(Math.min(it.z0, it.z1)), Math.abs(it.x1 - it.x0) * g.k, Math.abs(it.z1 - it.z0) * g.k);
        else ctx.arc(X(it.x), Z(it.z), it.r * g.k, 0, 2 * Math.PI);
        ctx.fillStyle = INK.solid; ctx.fill();
        ctx.strokeStyle = INK.rim; ctx.lineWidth = g.dpr; ctx.stroke();
      } else if (it.kind === 'medium') this.mediumOutline(ctx, g, it, X, Z);
      else if (it.kind === 'source') {
        const r = 5 * g.dpr;
        ctx.beginPath(); ctx.arc(X(it.x), Z(it.z), r, 0, 2 * Math.PI);
        ctx.fillStyle = INK.source; ctx.fill(); ctx.strokeStyle = INK.rim; ctx.lineWidth = g.dpr; ctx.stroke();
        if (it.vx || it.vz) this.line(ctx, [X(it.x), Z(it.z), X(it.x + it.vx), Z(it.z + it.vz)], INK.source, 2 * g.dpr);
      } else if (it.kind === 'lineSource') {
        this.line(ctx, [X(it.x0), Z(it.z0), X(it.x1), Z(it.z1)], INK.rim, 6 * g.dpr);
        this.line(ctx, [X(it.x0), Z(it.z0), X(it.x1), Z(it.z1)], INK.source, 4 * g.dpr);
      }
      ctx.restore();
    }
    solidLine(ctx, pieces, width) {
      ctx.lineCap = 'butt';
      for (const [colour, w] of [[INK.rim, width + 2], [INK.solid, width]]) for (const q of pieces) this.line(ctx, q, colour, w);
    }
    line(ctx, q, colour, width, dash) {
      ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.setLineDash(dash || []);
      ctx.beginPath(); ctx.moveTo(q[0], q[1]); ctx.lineTo(q[2], q[3]); ctx.stroke();
      ctx.setLineDash([]);
    }
    // A medium: its outline dashed, its speed factor written inside.
    mediumOutline(ctx, g, it, X, Z) {
      ctx.strokeStyle = INK.medium; ctx.lineWidth = 2 * g.dpr; ctx.setLineDash([6 * g.dpr, 4 * g.dpr]);
      ctx.beginPath();
      let at;
      if (it.shape === 'ramp') {  // s from 1 at (x0, z0) to s at (x1, z1): the segment, arrowed
        ctx.moveTo(X(it.x0), Z(it.z0)); ctx.lineTo(X(it.x1), Z(it.z1)); ctx.arc(X(it.x1), Z(it.z1), 3 * g.dpr, 0, 2 * Math.PI);
        at = [X(it.x1), Z(it.z1) - 6 * g.dpr];
      } else if (it.shape === 'box') {
        ctx.rect(X(Math.min(it.x0, it.x1)), Z(Math.min(it.z0, it.z1)), Math.abs(it.x1 - it.x0) * g.k, Math.abs(it.z1 - it.z0) * g.k);
        at = [X((it.x0 + it.x1) / 2), Z((it.z0 + it.z1) / 2)];
      } else if (it.shape === 'prism') {
        ctx.moveTo(X(it.x0), Z(it.z0)); ctx.lineTo(X(it.x1), Z(it.z1)); ctx.lineTo(X(it.x2), Z(it.z2)); ctx.closePath();
        at = [X((it.x0 + it.x1 + it.x2) / 3), Z((it.z0 + it.z1 + it.z2) / 3)];
      } else {  // disc, lens (axis along x: w thick, r the half-aperture)
        ctx.ellipse(X(it.x), Z(it.z), (it.shape === 'lens' ? it.w / 2 : it.r) * g.k, it.r * g.k, 0, 0, 2 * Math.PI);
        at = [X(it.x), Z(it.z)];
      }
      ctx.stroke();
      ctx.setLineDash([]);
      this.label(ctx, g, 's ' + it.s, at[0], at[1], INK.medium, 'center');
    }
    label(ctx, g, text, x, y, colour, align) {
      ctx.font = Math.round(11 * g.dpr) + 'px system-ui, sans-serif';
      ctx.textAlign = align || 'left';
      ctx.lineWidth = 3 * g.dpr; ctx.strokeStyle = 'rgba(0,0,0,0.6)'; ctx.strokeText(text, x, y);
      ctx.fillStyle = colour; ctx.fillText(text, x, y);
      ctx.textAlign = 'left';
    }
    // The cannon's wall, the axes, the probes, the tape, the section and the gesture under way.
    drawMarks(ctx, g) {
      const d = g.dpr, t = this.t;
      ctx.fillStyle = INK.solid;
      ctx.fillRect(g.w / 2 - 9 * d, 0, 18 * d, 7 * d);
      this.label(ctx, g, '▲ ' + t.topCannon, g.w / 2, 20 * d, INK.rim, 'center');
      this.label(ctx, g, 'x →', g.w - 6 * d, g.h - 6 * d, INK.rim, 'right');
      this.label(ctx, g, 'z ↓', 6 * d, g.h - 6 * d, INK.rim);
      if (typeof this.p.probes === 'function') {
        this.p.probes().forEach((q, i) => {
          ctx.beginPath(); ctx.arc(g.px(q.x), g.pz(q.z), 8 * d, 0, 2 * Math.PI);
          ctx.fillStyle = INK.probe; ctx.fill(); ctx.strokeStyle = INK.rim; ctx.lineWidth = d; ctx.stroke();
          this.label(ctx, g, String(i + 1), g.px(q.x), g.pz(q.z) + 4 * d, INK.rim, 'center');
        });
      }
      const seg = (s, colour) => this.line(ctx, [g.px(s.x0), g.pz(s.z0), g.px(s.x1), g.pz(s.z1)], colour, 2 * d, [4 * d, 3 * d]);
      if (this.section) {
        seg(this.section, INK.section);
        this.label(ctx, g, 'A', g.px(this.section.x0), g.pz(this.section.z0) - 5 * d, INK.section, 'center');
        this.label(ctx, g, 'B', g.px(this.section.x1), g.pz(this.section.z1) - 5 * d, INK.section, 'center');
      }
      const tape = this.drag && this.drag.tool === 'tape' ? this.drag : this.tape;
      if (tape) {  // its length on the view as it is drawn; the live region says it once, on release
        seg({ x0: tape.from.x, z0: tape.from.z, x1: tape.to.x, z1: tape.to.z }, INK.tape);
        this.label(ctx, g, dist(tape.from, tape.to).toFixed(2) + ' m', g.px(tape.to.x), g.pz(tape.to.z) - 8 * d, INK.tape, 'center');
      }
      if (this.drag) this.drawPreview(ctx, g, this.drag);
    }
    drawPreview(ctx, g, drag) {
      const tool = TOOLS.find((x) => x.name === drag.tool), a = drag.from, b = drag.to, d = g.dpr;
      ctx.strokeStyle = INK.preview; ctx.lineWidth = 2 * d; ctx.setLineDash([4 * d, 3 * d]);
      ctx.beginPath();
      if (tool.gesture === 'segment') { ctx.moveTo(g.px(a.x), g.pz(a.z)); ctx.lineTo(g.px(b.x), g.pz(b.z)); }
      else if (tool.gesture === 'box') ctx.rect(g.px(Math.min(a.x, b.x)), g.pz(Math.min(a.z, b.z)), Math.abs(b.x - a.x) * g.k, Math.abs(b.z - a.z) * g.k);
      else if (tool.gesture === 'disc') ctx.arc(g.px(a.x), g.pz(a.z), dist(a, b) * g.k, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }

    // ---- the pointer ----
    down(e) {
      if (e.pointerType === 'mouse' && e.button !== 0) return;
      const at = this.metresAt(e);
      this.drag = { tool: this.tool, from: at, to: at, id: this.tool === 'move' ? this.pick(at) : null };
      if (this.canvas.setPointerCapture) { try { this.canvas.setPointerCapture(e.pointerId); } catch (err) { /* synthetic */ } }
      e.preventDefault();
    }
    move(e) {
      if (!this.drag) return;
      this.drag.to = this.metresAt(e);
      this.draw();
    }
    up(e) {
      if (!this.drag) return;
      const drag = this.drag;
      drag.to = this.metresAt(e);
      this.drag = null;
      this.commit(drag);
      this.draw();
    }
    cancel() { this.drag = null; this.draw(); }
    // What a finished gesture does: the API call of its tool; a refusal is the core's message.
    commit(drag) {
      const tool = TOOLS.find((x) => x.name === drag.tool), t = this.t, a = drag.from, b = drag.to;
      try {
        if (tool.name === 'tape') { this.tape = { from: a, to: b }; this.sayTape(a, b); return; }
        if (tool.name === 'section') { this.setSection(a, b); return; }
        if (tool.name === 'move' || tool.name === 'delete') { this.commitPick(drag); return; }
        if (tool.name === 'probe') { this.p.probe({ x: round(b.x), z: round(b.z) }); this.say(t.topPlaced + ': ' + t.topProbe); return; }
        const values = Object.assign(tool.shape ? { shape: tool.shape } : {}, this.gestureValues(tool.gesture, a, b), this.fieldValues(tool));
        this.p[tool.call](values);
        this.say(t.topPlaced + ': ' + t[words(tool.name)]);
      } catch (err) {
        this.say(err.message);
      }
    }
    gestureValues(gesture, a, b) {
      if (gesture === 'point') return { x: round(b.x), z: round(b.z) };
      if (gesture === 'disc') return { x: round(a.x), z: round(a.z), r: round(dist(a, b)) };
      if (gesture === 'box') return { x0: round(Math.min(a.x, b.x)), z0: round(Math.min(a.z, b.z)), x1: round(Math.max(a.x, b.x)), z1: round(Math.max(a.z, b.z)) };
      return { x0: round(a.x), z0: round(a.z), x1: round(b.x), z1: round(b.z) };
    }
    // The tool's fields as numbers (a field that is not a number goes as typed: the core names it).
    fieldValues(tool) {
      const out = {};
      for (const key of tool.fields) {
        const text = this.fields.get(key).input.value.trim();
        if (text === '') continue;
        out[key] = Number.isFinite(Number(text)) ? Number(text) : text;
      }
      return out;
    }
    commitPick(drag) {
      const t = this.t;
      if (drag.id === null && drag.tool === 'move') { this.say(t.topNothing); return; }
      if (drag.tool === 'move') {
        const dx = round(drag.to.x - drag.from.x), dz = round(drag.to.z - drag.from.z);
        if (dx || dz) { this.p.moveLab({ id: drag.id, dx, dz }); this.say(t.topMoved); }
        return;
      }
      const id = this.pick(drag.to), probe = id === null ? this.pickProbe(drag.to) : null;
      if (id === null && probe === null) { this.say(t.topNothing); return; }
      if (id !== null) this.p.removeLab(id); else this.p.removeProbe(probe);
      this.say(t.topDeleted);
    }
    // A probe under a point (where the page has p.removeProbe), or null.
    pickProbe(q) {
      if (typeof this.p.removeProbe !== 'function' || typeof this.p.probes !== 'function') return null;
      const g = this.frame(), hit = this.p.probes().find((o) => dist(o, q) <= 10 * g.dpr / g.k);
      return hit ? hit.id : null;
    }
    // The item under a point: the nearest within a few pixels (inside a solid shape: 0), the
    // latest placed first where they tie; null when none.
    pick(q) {
      const g = this.frame(), slack = 8 * g.dpr / g.k;
      let best = null, bestD = Infinity;
      for (const it of this.p.lab()) {
        const d = itemDistance(it, q);
        if (d <= slack && d <= bestD) { best = it.id; bestD = d; }
      }
      return best;
    }

    // ---- the tape measure: metres, and wavelengths of the lab's first sine source ----
    sayTape(a, b) {
      const m = dist(a, b), t = this.t;
      const src = this.p.lab().find((it) => (it.kind === 'source' || it.kind === 'lineSource') && it.wave === 'sine' && it.wavelength > 0);
      this.say(src ? t.topTapeRead(m.toFixed(2), (m / src.wavelength).toFixed(2), src.wavelength.toFixed(3)) : t.topTapeMetres(m.toFixed(2)));
    }

    // ---- the cross-section along a drawn line ----
    setSection(a, b) {
      if (dist(a, b) <= 0) { this.say(this.t.topSectionNone); return; }
      this.section = { x0: round(a.x), z0: round(a.z), x1: round(b.x), z1: round(b.z) };
      this.sectionHolder.hidden = false;
      this.lastSection = -Infinity;
      this.say(this.t.topSectionLabel);
    }
    tableSpacing() {
      const s = this.section, len = Math.hypot(s.x1 - s.x0, s.z1 - s.z0);
      return Math.max(0.05, Math.round(len / 20 * 100) / 100);
    }
    // The section as CSV text: one sample a cell, columns distance, x, z, h (metres).
    sectionCsv() {
      const s = this.section, v = this.p.get(), cell = v.size / (v.grid - 1);
      const len = Math.hypot(s.x1 - s.x0, s.z1 - s.z0), samples = Math.max(2, Math.min(1024, Math.ceil(len / cell) + 1));
      return this.p.lineAsync(Object.assign({ samples }, s)).then((ys) => {
        const rows = ['distance_m,x_m,z_m,h_m'];
        for (let k = 0; k < samples; k++) {
          const u = k / (samples - 1);
          rows.push([u * len, s.x0 + u * (s.x1 - s.x0), s.z0 + u * (s.z1 - s.z0), ys[k]].map((x) => (Number.isFinite(x) ? String(x) : '')).join(','));
        }
        return rows.join('\n') + '\n';
      });
    }
    saveCsv() {
      if (!this.section) { this.say(this.t.topSectionNone); return; }
      this.sectionCsv().then((text) => {
        const a = this.doc.createElement('a');
        a.href = URL.createObjectURL(new Blob([text], { type: 'text/csv' }));
        a.download = 'sumyeon-section.csv';
        a.click();
        setTimeout(() => URL.revokeObjectURL(a.href), 10000);
      }, (err) => this.say(err.message));
    }

    destroy() { this.offFrame(); this.offChange(); this.element.remove(); }
  }

  // A slit barrier's solid pieces [x0, z0, x1, z1] (metres): n gaps of width w, centres d
  // apart, centred on the segment.
  function slitPieces(it) {
    const len = Math.hypot(it.x1 - it.x0, it.z1 - it.z0) || 1e-9, ux = (it.x1 - it.x0) / len, uz = (it.z1 - it.z0) / len;
    const cuts = [];
    for (let k = 0; k < it.n; k++) {
      const c = len / 2 + (k - (it.n - 1) / 2) * it.d;
      cuts.push([c - it.w / 2, c + it.w / 2]);
    }
    const pieces = [];
    let from = 0;
    for (const [a, b] of cuts) { if (a > from) pieces.push([from, a]); from = Math.max(from, b); }
    if (from < len) pieces.push([from, len]);
    return pieces.map(([a, b]) => [it.x0 + ux * a, it.z0 + uz * a, it.x0 + ux * b, it.z0 + uz * b]);
  }

  // Distance (m) from q to an item's shape: 0 inside a solid or a medium.
  function itemDistance(it, q) {
    const P = (x, z) => ({ x, z });
    if ('x0' in it && 'x1' in it && !('x2' in it)) {
      const box = it.kind === 'block' || (it.kind === 'medium' && it.shape === 'box');
      if (!box) return segmentDistance(q, P(it.x0, it.z0), P(it.x1, it.z1));
      const dx = Math.max(Math.min(it.x0, it.x1) - q.x, 0, q.x - Math.max(it.x0, it.x1));
      const dz = Math.max(Math.min(it.z0, it.z1) - q.z, 0, q.z - Math.max(it.z0, it.z1));
      return Math.hypot(dx, dz);
    }
    if ('x2' in it) {
      const a = P(it.x0, it.z0), b = P(it.x1, it.z1), c = P(it.x2, it.z2);
      const side = (u, v) => (v.x - u.x) * (q.z - u.z) - (v.z - u.z) * (q.x - u.x);
      const s1 = side(a, b), s2 = side(b, c), s3 = side(c, a);
      if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return 0;
      return Math.min(segmentDistance(q, a, b), segmentDistance(q, b, c), segmentDistance(q, c, a));
    }
    const r = it.r || 0;
    return Math.max(0, dist(q, P(it.x, it.z)) - r);
  }

  function attach(playground, options) {
    const view = new TopView(playground, options || {});
    return { element: view.element, view, destroy: () => view.destroy() };
  }
  global.SumyeonLabView = { attach };
})(typeof window !== 'undefined' ? window : globalThis);
