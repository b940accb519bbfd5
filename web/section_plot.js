// The live cross-section: the height of the water along the shot's line, from the cannon
// across the square, so the crater, the column and the outgoing wave read as a curve.
// draw(canvas, playground, options): options.scale (metres above and below rest; fixed, so
// one shot compares with the next; default: follows the field, never below 5 cm),
// options.axis (the distance axis' words, e.g. 'distance from the cannon'), options.landing,
// options.segment ({x0, z0, x1, z1} in metres: that line instead of the shot's; the top view's),
// options.minScale (the least scale that follows the field, m; default 0.05).
(function (global) {
  'use strict';

  const followed = new WeakMap();  // canvas -> the scale that follows the field (no options.scale)

  // NOTE: issue 11: the plot reads only its line (playground.lineAsync: a strided read on the
  // cpu backend, a 1 x N gather pass read back through a fence on the GPU), never the field.
  const pending = new WeakMap();  // canvas -> a read under way: one at a time
  // The shot's line: from the cannon along the steering angle to where it leaves the square.
  function shotSegment(playground) {
    const p = playground.get(), line = playground.shotLine();
    const size = p.size, az = p.azimuth * Math.PI / 180;
    const dir = [Math.sin(az), Math.cos(az)], start = [line.start[0], line.start[2]];
    const exit = (o, d) => (d > 1e-6 ? (size / 2 - o) / d : d < -1e-6 ? (-size / 2 - o) / d : Infinity);
    const reach = Math.max(1, Math.min(exit(start[0], dir[0]), exit(start[1], dir[1])));
    const landingT = line.landing ? Math.hypot(line.landing.x - start[0], line.landing.z - start[1]) : null;
    return { start, dir, reach, landingT };
  }
  // A line drawn on the top view (web/lab_view.js): from (x0, z0) to (x1, z1), no landing.
  function segmentLine(g) {
    const reach = Math.hypot(g.x1 - g.x0, g.z1 - g.z0) || 1e-9;
    return { start: [g.x0, g.z0], dir: [(g.x1 - g.x0) / reach, (g.z1 - g.z0) / reach], reach, landingT: null };
  }
  function draw(canvas, playground, options) {
    const o = options || {};
    if (pending.get(canvas)) return;
    const { start, dir, reach, landingT } = o.segment ? segmentLine(o.segment) : shotSegment(playground);
    const samples = 241;
    pending.set(canvas, true);
    playground.lineAsync({ x0: start[0], z0: start[1], x1: start[0] + dir[0] * reach, z1: start[1] + dir[1] * reach, samples })
      .then((ys) => {
        pending.delete(canvas);
        const points = [];
        let peak = 0;
        for (let k = 0; k < samples; ++k) {
          const y = ys[k];
          if (!Number.isFinite(y)) continue;
          points.push([(k / (samples - 1)) * reach, y]);
          peak = Math.max(peak, Math.abs(y));
        }
        let scale = o.scale;
        if (!(scale > 0)) {
          const floor = o.minScale > 0 ? o.minScale : 0.05;  // the top view's sections: 5 mm
          scale = Math.max(floor, 0.8 * (followed.get(canvas) || floor) + 0.2 * peak * 1.2);
          followed.set(canvas, scale);
        }
        render(canvas, points, reach, landingT, scale, o);
      }, () => { pending.delete(canvas); });
  }

  // A tick spacing of 1, 2 or 5 times a power of ten giving about `count` ticks over `span`.
  function tickStep(span, count) {
    const raw = span / Math.max(1, count), p = Math.pow(10, Math.floor(Math.log10(raw)));
    return [1, 2, 5, 10].map((m) => m * p).find((m) => m >= raw) || 10 * p;
  }

  function render(canvas, points, reach, landingT, scale, o) {
    // The drawing buffer follows the element's size and devicePixelRatio, like the view.
    const dpr = window.devicePixelRatio || 1;
    const cw = Math.max(1, Math.round(canvas.clientWidth * dpr)), ch = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== cw || canvas.height !== ch) { canvas.width = cw; canvas.height = ch; }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const w = cw / dpr, hgt = ch / dpr, axisH = o.axis ? 14 : 0, plotH = hgt - axisH, mid = plotH / 2;
    const ink = 'rgba(255,255,255,0.75)', faint = 'rgba(255,255,255,0.22)';
    const x = (t) => t / reach * w, y = (h) => mid - (h / scale) * (plotH * 0.45);
    ctx.clearRect(0, 0, w, hgt);
    ctx.font = '11px system-ui, sans-serif';
    ctx.lineWidth = 1;
    // Rest level and the scale's two bounds.
    ctx.strokeStyle = faint;
    ctx.beginPath(); ctx.moveTo(0, mid); ctx.lineTo(w, mid); ctx.stroke();
    ctx.setLineDash([2, 3]);
    ctx.beginPath(); ctx.moveTo(0, y(scale)); ctx.lineTo(w, y(scale)); ctx.moveTo(0, y(-scale)); ctx.lineTo(w, y(-scale)); ctx.stroke();
    ctx.setLineDash([]);
    if (landingT !== null) {
      ctx.strokeStyle = 'rgba(255,160,60,0.85)';
      ctx.setLineDash([4, 4]);
      ctx.beginPath(); ctx.moveTo(x(landingT), 0); ctx.lineTo(x(landingT), plotH); ctx.stroke();
      ctx.setLineDash([]);
    }
    // The water: filled below the curve so a crater reads as a hollow, a column as a bump.
    if (points.length > 1) {
      ctx.beginPath();
      points.forEach(([t, h], i) => { if (i) ctx.lineTo(x(t), y(h)); else ctx.moveTo(x(t), y(h)); });
      ctx.strokeStyle = '#7fd3ff';
      ctx.lineWidth = 2;
      ctx.stroke();
      ctx.lineTo(x(points[points.length - 1][0]), plotH);
      ctx.lineTo(x(points[0][0]), plotH);
      ctx.closePath();
      ctx.fillStyle = 'rgba(60,150,210,0.28)';
      ctx.fill();
      ctx.lineWidth = 1;
    }
    ctx.fillStyle = ink;
    ctx.fillText('±' + Number(scale.toPrecision(2)) + ' m', 4, 12);
    if (!o.axis) {
      const label = reach.toFixed(0) + ' m →';
      ctx.fillText(label, w - ctx.measureText(label).width - 4, hgt - 4);
      return;
    }
    // The distance axis: ticks in metres from the cannon, and what it measures.
    const step = tickStep(reach, Math.max(2, Math.floor(w / 70)));
    ctx.strokeStyle = faint;
    ctx.beginPath();
    for (let t = 0; t <= reach + 1e-9; t += step) { ctx.moveTo(x(t), plotH); ctx.lineTo(x(t), plotH + 4); }
    ctx.stroke();
    const title = o.axis + ' (m)', titleX = w - ctx.measureText(title).width - 4;
    ctx.fillText(title, titleX, hgt - 2);
    for (let t = step; t < reach - step * 0.4; t += step) {
      const label = String(Math.round(t * 100) / 100), lw = ctx.measureText(label).width;
      if (x(t) + lw / 2 + 6 < titleX) ctx.fillText(label, x(t) - lw / 2, hgt - 2);
    }
    if (landingT !== null && o.landing) ctx.fillText(o.landing, Math.min(x(landingT) + 4, w - 60), 12);
  }

  // The cross-section as a data table, on request (issue 24 item 7): a Promise of a <table>
  // of the water's height (cm) every `spacing` metres (default 0.5) along the shot's line,
  // read when asked (not live). words: {caption, distance, height} (panel_text.js's
  // stripTableCaption, stripTableDistance, stripTableHeight); a row at the predicted landing is marked.
  // segment: {x0, z0, x1, z1}: along that line instead of the shot's (the top view's).
  function table(doc, playground, words, spacing, segment) {
    const step = spacing > 0 ? spacing : 0.5;
    const { start, dir, reach, landingT } = segment ? segmentLine(segment) : shotSegment(playground);
    const n = Math.floor(reach / step + 1e-9);
    const end = n * step;
    return playground.lineAsync({ x0: start[0], z0: start[1], x1: start[0] + dir[0] * end, z1: start[1] + dir[1] * end, samples: n + 1 })
      .then((ys) => {
        const make = (tag, text, attrs) => {
          const e = doc.createElement(tag);
          if (text !== undefined) e.textContent = text;
          for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
          return e;
        };
        const t = make('table', undefined, { class: 'section-table' });
        t.append(make('caption', words.caption));
        const head = make('tr');
        head.append(make('th', words.distance, { scope: 'col' }), make('th', words.height, { scope: 'col' }));
        t.append(make('thead'));
        t.tHead.append(head);
        const body = make('tbody');
        const near = landingT === null ? -1 : Math.round(landingT / step);
        for (let k = 0; k <= n; k++) {
          const y = ys[k];
          const row = make('tr');
          row.append(make('th', (k * step).toFixed(1), { scope: 'row' }),
            make('td', Number.isFinite(y) ? (y * 100).toFixed(1) : '—'));
          if (k === near && words.landing) row.cells[0].textContent += ' (' + words.landing + ')';
          body.append(row);
        }
        t.append(body);
        return t;
      });
  }

  // The panel's block for the table: one button that shows it (read when pressed) and hides
  // it again (aria-expanded says which). t: the panel's words; ids: {button, holder}.
  // line (the top view's drawn section): {segment() ({x0, z0, x1, z1} or null), spacing(),
  // words: {button, hide, caption, distance, height}} in place of the shot's line and words.
  function tableToggle(doc, playground, t, ids, line) {
    const w = line ? line.words : { button: t.stripTable, hide: t.stripTableHide, caption: t.stripTableCaption,
      distance: t.stripTableDistance, height: t.stripTableHeight, landing: t.stripLanding };
    const holder = doc.createElement('div');
    holder.className = 'section-table-holder';
    holder.id = ids.holder;
    const toggle = doc.createElement('button');
    toggle.type = 'button';
    toggle.id = ids.button;
    toggle.textContent = w.button;
    toggle.setAttribute('aria-expanded', 'false');
    toggle.setAttribute('aria-controls', ids.holder);
    const shown = (on) => { toggle.textContent = on ? w.hide : w.button; toggle.setAttribute('aria-expanded', String(on)); };
    toggle.addEventListener('click', () => {
      if (holder.firstChild) { holder.replaceChildren(); shown(false); return; }
      const segment = line ? line.segment() : null;
      if (line && !segment) return;
      table(doc, playground, w, line ? line.spacing() : undefined, segment)
        .then((element) => { holder.replaceChildren(element); shown(true); }, () => {});
    });
    const buttons = doc.createElement('div');
    buttons.className = 'buttons';
    buttons.append(toggle);
    const block = doc.createElement('div');
    block.className = 'section-table-block';
    block.append(buttons, holder);
    return block;
  }

  global.SumyeonSection = { draw, table, tableToggle };
})(window);
