// The wave meter and the stopwatch (issue 22 item 4), a part of the panel's "Wave lab" group:
// a plot of the first two probes' heights against simulated time (the last few seconds,
// scrolling), the probes with a remove button each and a way to add one by its x and z, the
// recording saved as CSV (p.probeCSV()) or shown as a data table, and a stopwatch that counts
// simulated time (steps x dt from the core, not the wall clock: several steps a frame count
// as several, a paused water does not count). SumyeonWaveMeter.part(panel) builds it.
(function (global) {
  'use strict';
  const WINDOW_S = 5;           // seconds of simulated time the plot shows
  const COLOURS = ['#d9480f', '#1971c2'];  // probe 1, probe 2
  const TABLE_ROWS = 50;        // the table's rows: the plot's window, evenly thinned

  // A stopwatch on the playground's simulated time: start(), stop(), reset(), lap(),
  // seconds(). It adds (steps now - steps last seen) x dt whenever it looks (every frame, and
  // at every seconds()), so steps run by p.step(n) count too; a reset scene (steps back to 0)
  // counts on from there.
  function stopwatch(p) {
    let running = false, total = 0, last = null, dt = p.get().dt;
    const laps = [];
    const offChange = p.onChange(() => { dt = p.get().dt; });
    const steps = () => p.stats().steps;
    const tick = () => {
      const now = steps();
      if (running && last !== null) total += (now >= last ? now - last : now) * dt;
      last = now;
    };
    return {
      tick,
      start() { tick(); running = true; },
      stop() { tick(); running = false; },
      reset() { tick(); total = 0; laps.length = 0; },
      lap() { laps.push(this.seconds()); return laps[laps.length - 1]; },
      seconds() { tick(); return total; },
      get running() { return running; },
      laps,
      destroy: offChange,
    };
  }

  // A nice step for an axis of half-height `max`: 1, 2 or 5 times a power of ten.
  function niceCeil(max) {
    const p = Math.pow(10, Math.floor(Math.log10(max)));
    for (const m of [1, 2, 5, 10]) if (m * p >= max) return m * p;
    return 10 * p;
  }

  // The frame, a light line each whole second, the dashed rest level, the labels in s and mm.
  function axes(ctx, canvas, t, g) {
    const { left, top, pw, ph, start, maxMm, x, y } = g;
    ctx.strokeStyle = 'rgba(134, 142, 150, 0.35)';
    ctx.lineWidth = 1;
    for (let sec = Math.ceil(start); sec <= start + WINDOW_S; ++sec) {  // a light line each whole second
      ctx.beginPath();
      ctx.moveTo(x(sec), top);
      ctx.lineTo(x(sec), top + ph);
      ctx.stroke();
    }
    ctx.strokeStyle = '#868e96';
    ctx.strokeRect(left, top, pw, ph);
    ctx.beginPath();
    ctx.moveTo(left, y(0));
    ctx.lineTo(left + pw, y(0));
    ctx.setLineDash([3, 3]);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = getComputedStyle(canvas).color || '#222';
    ctx.font = '11px system-ui, sans-serif';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (const mm of [maxMm, 0, -maxMm]) ctx.fillText(String(mm), left - 4, y(mm));
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    ctx.fillText(start.toFixed(1), left, top + ph + 3);
    ctx.textAlign = 'right';
    ctx.fillText((start + WINDOW_S).toFixed(1), left + pw, top + ph + 3);
    ctx.textAlign = 'center';
    ctx.fillText(t.meterAxisT, left + pw / 2, top + ph + 3);
    ctx.save();
    ctx.translate(10, top + ph / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(t.meterAxisH, 0, 0);
    ctx.restore();
  }

  // The first two probes' heights against time, the last WINDOW_S seconds; axes in s and mm.
  function draw(canvas, series, t) {
    const ctx = canvas.getContext('2d');
    const dpr = global.devicePixelRatio || 1, w = canvas.clientWidth || 300, h = canvas.clientHeight || 140;
    if (canvas.width !== Math.round(w * dpr)) { canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr); }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const left = 44, right = 8, top = 8, bottom = 26, pw = w - left - right, ph = h - top - bottom;
    const times = series.t, end = times.length ? times[times.length - 1] : 0, start = Math.max(0, end - WINDOW_S);
    const from = times.findIndex((v) => v >= start);
    const shown = series.series.slice(0, 2);
    let peak = 0;
    for (const s of shown) for (let i = Math.max(from, 0); i < times.length; ++i) if (Math.abs(s.h[i]) > peak) peak = Math.abs(s.h[i]);
    const maxMm = niceCeil(Math.max(peak * 1000, 0.1));
    const x = (tv) => left + ((tv - start) / WINDOW_S) * pw, y = (mm) => top + ph / 2 - (mm / maxMm) * (ph / 2);
    axes(ctx, canvas, t, { left, top, pw, ph, start, maxMm, x, y });
    shown.forEach((s, k) => {
      ctx.strokeStyle = COLOURS[k];
      ctx.lineWidth = 1.6;
      ctx.beginPath();
      let pen = false;
      for (let i = Math.max(from, 0); i < times.length; ++i) {
        if (!Number.isFinite(s.h[i])) { pen = false; continue; }
        const px = x(times[i]), py = y(s.h[i] * 1000);
        if (pen) ctx.lineTo(px, py); else ctx.moveTo(px, py);
        pen = true;
      }
      ctx.stroke();
      ctx.fillStyle = COLOURS[k];
      ctx.textAlign = 'left';
      ctx.textBaseline = 'top';
      ctx.font = 'bold 12px system-ui, sans-serif';
      ctx.fillText(String(k + 1), left + 6 + 16 * k, top + 4);
    });
  }

  // The recent samples as a data table: time (s) and each probe's height (mm).
  function table(doc, p, t) {
    const { t: times, series } = p.probeSeries();
    const end = times.length ? times[times.length - 1] : 0;
    const first = Math.max(0, times.findIndex((v) => v >= end - WINDOW_S));
    const every = Math.max(1, Math.ceil((times.length - first) / TABLE_ROWS));
    const make = (tag, text, attrs) => { const n = doc.createElement(tag); n.textContent = text; for (const [k, v] of Object.entries(attrs || {})) n.setAttribute(k, v); return n; };
    const tbl = doc.createElement('table');
    tbl.className = 'wave-meter-table';
    tbl.append(make('caption', t.meterTableCaption));
    const head = doc.createElement('tr');
    head.append(make('th', t.meterTime, { scope: 'col' }), ...series.map((s, k) => make('th', t.meterHeight(k + 1), { scope: 'col' })));
    const thead = doc.createElement('thead');
    thead.append(head);
    const body = doc.createElement('tbody');
    for (let i = times.length - 1; i >= first; i -= every) {
      const tr = doc.createElement('tr');
      tr.append(make('th', times[i].toFixed(3), { scope: 'row' }),
        ...series.map((s) => make('td', Number.isFinite(s.h[i]) ? (s.h[i] * 1000).toFixed(3) : '')));
      body.prepend(tr);
    }
    tbl.append(thead, body);
    return tbl;
  }

  // The stopwatch's block: its reading (role timer), start/stop, reset and lap.
  function watchBlock(panel, p, t) {
    const watch = stopwatch(p);
    const readout = panel.e('output', { id: panel.id('watch-time'), class: 'wave-meter-watch', role: 'timer', text: '0.00 s' });
    const laps = panel.e('ol', { id: panel.id('watch-laps'), class: 'wave-meter-laps' });
    const startStop = panel.button('watchStart', () => {
      if (watch.running) watch.stop(); else watch.start();
      startStop.textContent = watch.running ? t.watchStop : t.watchStart;
      startStop.setAttribute('aria-pressed', String(watch.running));
      show();
    }, { id: panel.id('watch-start'), 'aria-pressed': 'false' });
    const show = () => { readout.textContent = watch.seconds().toFixed(2) + ' s'; };
    const reset = panel.button('watchReset', () => { watch.reset(); laps.replaceChildren(); show(); }, { id: panel.id('watch-reset') });
    const lap = panel.button('watchLap', () => {
      const s = watch.lap();
      laps.append(panel.e('li', { text: t.watchLapN(watch.laps.length, s.toFixed(2)) }));
    }, { id: panel.id('watch-lap') });
    const nodes = [panel.e('h3', { class: 'wave-meter-title', text: t.watch }), readout,
      panel.e('div', { class: 'buttons' }, [startStop, reset, lap]), laps];
    return { watch, show, nodes };
  }

  // Adding a probe by x and z, saving the CSV and the table toggle.
  function meterControls(panel, p, t, refresh) {
    const doc = panel.panel.ownerDocument;
    const xIn = panel.e('input', { type: 'number', step: '0.1', value: '0', id: panel.id('meter-x'), class: 'wave-meter-xz' });
    const zIn = panel.e('input', { type: 'number', step: '0.1', value: '0', id: panel.id('meter-z'), class: 'wave-meter-xz' });
    const message = panel.line('', { id: panel.id('meter-message'), 'aria-live': 'polite' });
    const add = panel.button('meterAdd', () => {
      try { p.probe({ x: Number(xIn.value), z: Number(zIn.value) }); message.textContent = ''; } catch (err) { message.textContent = err.message; }
      refresh(true);
    }, { id: panel.id('meter-add') });
    const place = panel.e('div', { class: 'buttons wave-meter-place' }, [
      panel.e('label', { for: panel.id('meter-x'), text: t.meterX }), xIn,
      panel.e('label', { for: panel.id('meter-z'), text: t.meterZ }), zIn, add]);
    const holder = panel.e('div', { id: panel.id('meter-table-holder'), class: 'wave-meter-table-holder' });
    const shown = (on) => { toggle.textContent = on ? t.meterTableHide : t.meterTable; toggle.setAttribute('aria-expanded', String(on)); };
    const toggle = panel.button('meterTable', () => {
      if (holder.firstChild) { holder.replaceChildren(); shown(false); return; }
      holder.replaceChildren(table(doc, p, t));
      shown(true);
    }, { id: panel.id('meter-table'), 'aria-expanded': 'false', 'aria-controls': panel.id('meter-table-holder') });
    const csv = panel.button('meterCsv', () => {
      const a = doc.createElement('a');
      a.href = URL.createObjectURL(new Blob([p.probeCSV()], { type: 'text/csv' }));
      a.download = 'sumyeon-probes.csv';
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10000);
    }, { id: panel.id('meter-csv') });
    return [place, message, panel.e('div', { class: 'buttons' }, [csv, toggle]), holder];
  }

  // The part itself, from the panel (web/panel.js: its e(), button(), line(), id(), t and playground).
  function part(panel) {
    const p = panel.playground, t = panel.t;
    if (typeof p.probeSeries !== 'function') return panel.e('div', {});
    const canvas = panel.e('canvas', { class: 'wave-meter-plot', id: panel.id('meter-plot'), role: 'img', 'aria-label': t.meterPlot(false, false) });
    const list = panel.e('ul', { class: 'wave-meter-probes', id: panel.id('meter-probes') });
    const none = panel.line(t.meterNone, { id: panel.id('meter-none') });
    let listed = '', last = 0;
    const refresh = (force) => {
      const probes = p.probes(), key = probes.map((q) => q.id + ':' + q.x + ',' + q.z).join(' ');
      if (force || key !== listed) {
        listed = key;
        list.replaceChildren(...probes.map((q, k) => panel.e('li', { 'data-probe': String(q.id) }, [
          panel.e('span', { class: 'wave-meter-swatch' + (k < 2 ? ' wave-meter-c' + (k + 1) : ''), 'aria-hidden': 'true', text: '\u25cf ' }),
          panel.e('span', { text: t.meterProbe(k + 1) + ': (' + q.x + ', ' + q.z + ') m ' }),
          panel.e('button', { type: 'button', class: 'wave-meter-remove', 'aria-label': t.meterRemove(k + 1), text: '\u00d7',
            onclick: () => { p.removeProbe(q.id); refresh(true); } })])));
        none.hidden = probes.length > 0;
        canvas.setAttribute('aria-label', t.meterPlot(probes.length > 0, probes.length > 1));
      }
      draw(canvas, p.probeSeries(), t);
    };
    const watch = watchBlock(panel, p, t);
    const root = panel.e('div', { class: 'wave-meter', id: panel.id('meter') }, [
      panel.e('h3', { class: 'wave-meter-title', text: t.meter }), canvas, none, list, ...meterControls(panel, p, t, refresh),
      ...watch.nodes]);
    root.stopwatch = watch.watch;  // for tests and a page's own use
    refresh(true);
    let seen = false;
    const off = p.onFrame(() => {
      if (root.isConnected) seen = true;
      else if (seen) { off(); watch.watch.destroy(); return; }  // the panel took it away
      if (watch.watch.running) watch.watch.tick();  // stopped: start() reads the steps afresh
      const now = global.performance.now();
      if (now - last < 50) return;
      last = now;
      if (watch.watch.running) watch.show();
      const group = root.closest('details');
      if (!group || group.open) refresh(false);
    });
    return root;
  }

  global.SumyeonWaveMeter = { part, stopwatch, draw, table, WINDOW_S };
})(typeof window !== 'undefined' ? window : globalThis);
