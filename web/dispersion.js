// The filter lab's plots (src/core/README.md, "The filter lab"): for the playground's current 3x3 filter
// and Dp, the wave speed against wavelength along the axis and the diagonal, a polar plot of
// the speed by direction at one wavelength, the stability numbers, and the ring's radius
// measured from the running field beside the predicted one. A classic script; it uses only
// the public API (build/web/sumyeon.js), so any page can drop it in:
//
//   <canvas id="lab" width="320" height="300"></canvas>
//   <script src="dispersion.js"></script>
//   const lab = SumyeonDispersion.attach(playground, document.getElementById('lab'), {wavelength: 4});
//   lab.ringTest();     // reset, drop a sphere at the centre: the measured ring is then shown
//   lab.destroy();      // stops redrawing
//
// SumyeonDispersion.draw(canvas, playground, options) draws once; SumyeonDispersion.speeds()
// and .measureRing() give the numbers without drawing.
(function (global) {
  'use strict';

  // The plots' words, English and Korean (opts.lang).
  const PLOT_WORDS = {
    en: { speedBy: 'speed (cells/step) by wavelength (cells), Dp ', axis: 'axis', diagonal: 'diagonal',
      legend: 'solid: phase, dashed: group',
      polar: (l, a, b) => 'phase speed by direction at wavelength ' + l + ' (rings ' + a + ', ' + b + ')',
      kernel: (name, sum) => 'kernel ' + name + ', weights sum ' + sum, growth: 'growth/step ',
      marginal: ' (marginal)', stable: ' (stable)', unstable: ' (UNSTABLE)',
      longWaves: (a, d) => 'long waves: ' + a + ' axis, ' + d + ' diag', wavelength: 'wavelength ',
      ring: (n) => 'ring, ' + n + ' steps after the drop:',
      radius: (a, d) => '  radius axis ' + a + ', diag ' + d, ratio: (r) => ' (ratio ' + r + ')',
      measured: (m, p) => '  speed measured ' + m + ', predicted ' + p },
    ko: { speedBy: '파장(칸)별 속도(칸/스텝), Dp ', axis: '축 방향', diagonal: '대각선',
      legend: '실선: 위상 속도, 점선: 군속도',
      polar: (l, a, b) => '파장 ' + l + '에서 방향별 위상 속도 (원 ' + a + ', ' + b + ')',
      kernel: (name, sum) => '필터 ' + name + ', 가중치 합 ' + sum, growth: '스텝당 증가율 ',
      marginal: ' (경계 안정)', stable: ' (안정)', unstable: ' (불안정)',
      longWaves: (a, d) => '긴 파동: 축 ' + a + ', 대각선 ' + d, wavelength: '파장 ',
      ring: (n) => '고리, 떨어뜨린 뒤 ' + n + '스텝:',
      radius: (a, d) => '  반지름 축 ' + a + ', 대각선 ' + d, ratio: (r) => ' (비율 ' + r + ')',
      measured: (m, p) => '  속도 측정 ' + m + ', 예측 ' + p },
  };
  const DIAGONAL = Math.PI / 4;
  const RAY_SAMPLES = 1024;  // a ray's samples per p.line() read

  // Re S(k) = sum C(i,j) cos(i kx + j ky), weights row-major: index (j + 1) * 3 + (i + 1).
  function symbol(w, kx, ky) {
    let s = 0;
    for (let j = -1; j <= 1; ++j) for (let i = -1; i <= 1; ++i) s += w[(j + 1) * 3 + (i + 1)] * Math.cos(i * kx + j * ky);
    return s;
  }

  // A mode's frequency: the roots of lambda^2 - Dp S lambda + Dp = 0 are sqrt(Dp) e^{+-i omega},
  // cos omega = sqrt(Dp) S / 2; null where they are real (the mode does not travel).
  function omega(w, dp, k, direction) {
    const c = Math.sqrt(dp) * symbol(w, k * Math.cos(direction), k * Math.sin(direction)) / 2;
    return c > -1 && c < 1 ? Math.acos(c) : null;
  }

  /**
   * Phase speed omega / k and group speed d omega / dk in cells per step, for a wavelength in
   * cells and a direction in radians from +x (filter.cpp waveSpeed, the same formula).
   */
  function speeds(weights, dp, wavelength, direction) {
    const k = 2 * Math.PI / wavelength, o = omega(weights, dp, k, direction);
    if (o === null) return { phase: 0, group: 0 };
    const h = 1e-4 * k, a = omega(weights, dp, k - h, direction), b = omega(weights, dp, k + h, direction);
    return { phase: o / k, group: a === null || b === null ? 0 : Math.abs(b - a) / (2 * h) };
  }

  /**
   * The ring measured from the field: along each of the four axis rays and the four diagonal
   * rays from the centre (world x, z; default the middle), the radius of the largest |h|
   * beyond `from` cells (default 2: outside the drop's footprint), averaged per direction.
   * {axis, diagonal} in cells, or null where the field is flat there.
   */
  function measureRing(playground, centre, from) {
    const p = playground.get(), cell = p.size / (p.grid - 1);
    const c = centre || { x: 0, z: 0 };
    const start = from === undefined ? 2 : from;
    // Each ray read with p.line() (the core's bilinear read, line_read.h): samples 0.1 cell
    // apart from `start` cells out, in segments of RAY_SAMPLES, until one is off the square (NaN).
    const ray = (angle) => {
      const dx = Math.cos(angle), dz = Math.sin(angle), x = (r) => c.x + r * dx * cell, z = (r) => c.z + r * dz * cell;
      let best = 0, bestR = null, r = start;
      for (;;) {
        const end = r + (RAY_SAMPLES - 1) * 0.1;
        const h = playground.line({ x0: x(r), z0: z(r), x1: x(end), z1: z(end), samples: RAY_SAMPLES });
        for (let k = 0; k < RAY_SAMPLES; ++k, r += 0.1) {
          if (Number.isNaN(h[k])) return best > 0 ? bestR : null;
          if (Math.abs(h[k]) > best) { best = Math.abs(h[k]); bestR = r; }
        }
      }
    };
    const mean = (start) => {
      const r = [0, 1, 2, 3].map((q) => ray(start + q * Math.PI / 2));
      return r.some((v) => v === null) ? null : r.reduce((a, b) => a + b, 0) / 4;
    };
    const axis = mean(0), diagonal = mean(DIAGONAL);
    return axis === null || diagonal === null ? null : { axis, diagonal };
  }

  function fmt(v, digits) { return Number.isFinite(v) ? v.toFixed(digits === undefined ? 3 : digits) : '-'; }

  /**
   * Draws the lab into the canvas: options {wavelength (cells, for the polar plot; default 4),
   * ring (a ringTest record, for the measured radii), filter (playground.filter(), if the
   * caller has it)}. Returns what it drew: {filter, axis, diagonal (the curves' points),
   * polar, ring}.
   */
  function draw(canvas, playground, options) {
    const opts = Object.assign({ wavelength: 4 }, options || {});
    const f = opts.filter || playground.filter(), w = f.weights, dp = f.dp;
    const dpr = global.devicePixelRatio || 1;
    const cw = Math.max(1, Math.round((canvas.clientWidth || canvas.width) * dpr));
    const ch = Math.max(1, Math.round((canvas.clientHeight || canvas.height) * dpr));
    if (canvas.width !== cw || canvas.height !== ch) { canvas.width = cw; canvas.height = ch; }
    const g = canvas.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    const W = cw / dpr, H = ch / dpr;
    g.clearRect(0, 0, W, H);
    g.font = '10px sans-serif';
    g.lineWidth = 1;
    // Text in the page's colour (the panel is dark, a lecture page may be light).
    const ink = (global.getComputedStyle && global.getComputedStyle(canvas).color) || '#333';
    const k = PLOT_WORDS[opts.lang] || PLOT_WORDS.en;
    const lab = { g, W, H, ink, k, f, w, dp, opts, playground };
    const speedPlot = drawSpeeds(lab);
    const polarPlot = drawPolar(lab, speedPlot);
    const ring = drawNumbers(lab, polarPlot.oy + polarPlot.R + 18);
    return { filter: f, axis: speedPlot.curves.axis, diagonal: speedPlot.curves.diagonal, polar: polarPlot.polar, ring };
  }

  // Speed against wavelength (2 to 64 cells, log scale), axis and diagonal: the lab's top plot.
  // Returns {plot (its box), curves, top (the speed axis's top)}.
  function drawSpeeds(lab) {
    const { g, W, H, ink, k, w, dp } = lab;
    const plot = { x: 30, y: 14, w: W - 40, h: H * 0.34 };
    const lengths = [];
    for (let l = 2; l <= 64.0001; l *= Math.pow(2, 1 / 24)) lengths.push(l);
    const curve = (dir, kind) => lengths.map((l) => [l, speeds(w, dp, l, dir)[kind]]);
    const curves = { axis: curve(0, 'phase'), diagonal: curve(DIAGONAL, 'phase'),
      groupAxis: curve(0, 'group'), groupDiagonal: curve(DIAGONAL, 'group') };
    let top = 0.2;
    for (const c of Object.values(curves)) for (const [, v] of c) if (v < 3) top = Math.max(top, v);
    top = Math.ceil(top * 5 * 1.05) / 5;
    const px = (l) => plot.x + plot.w * Math.log(l / 2) / Math.log(32);
    const py = (v) => plot.y + plot.h * (1 - Math.min(v, top) / top);
    g.strokeStyle = '#889'; g.fillStyle = ink;
    g.strokeRect(plot.x, plot.y, plot.w, plot.h);
    for (const l of [2, 4, 8, 16, 32, 64]) g.fillText(String(l), px(l) - 4, plot.y + plot.h + 11);
    g.fillText(top.toFixed(1), 2, plot.y + 8);
    g.fillText('0', 18, plot.y + plot.h);
    g.fillText(k.speedBy + fmt(dp, 3), plot.x + 2, plot.y - 4);
    const line = (pts, colour, dash) => {
      g.strokeStyle = colour; g.setLineDash(dash || []); g.beginPath();
      let pen = false;
      for (const [l, v] of pts) {
        if (!(v > 0)) { pen = false; continue; }
        if (pen) g.lineTo(px(l), py(v)); else g.moveTo(px(l), py(v));
        pen = true;
      }
      g.stroke(); g.setLineDash([]);
    };
    line(curves.axis, '#4f8fef'); line(curves.diagonal, '#e2793e');
    line(curves.groupAxis, '#4f8fef', [3, 3]); line(curves.groupDiagonal, '#e2793e', [3, 3]);
    g.fillStyle = '#4f8fef'; g.fillText(k.axis, plot.x + plot.w - 70, plot.y + plot.h - 16);
    g.fillStyle = '#e2793e'; g.fillText(k.diagonal, plot.x + plot.w - 70, plot.y + plot.h - 5);
    g.fillStyle = ink; g.fillText(k.legend, plot.x + 4, plot.y + plot.h - 5);
    return { plot, curves, top };
  }

  // Polar plot of the phase speed by direction at the chosen wavelength, under the top plot.
  // Returns {polar (its points), oy, R (its centre's height and radius)}.
  function drawPolar(lab, speedPlot) {
    const { g, W, H, ink, k, w, dp, opts } = lab;
    const { plot, top } = speedPlot;
    const R = Math.min(H * 0.16, W * 0.3), ox = 12 + R, oy = plot.y + plot.h + 34 + R;
    const polar = [];
    for (let a = 0; a <= 2 * Math.PI + 1e-9; a += Math.PI / 90) polar.push([a, speeds(w, dp, opts.wavelength, a).phase]);
    const pmax = Math.max(top, 1e-6);
    g.strokeStyle = '#778';
    for (const frac of [0.5, 1]) { g.beginPath(); g.arc(ox, oy, R * frac, 0, 2 * Math.PI); g.stroke(); }
    g.strokeStyle = '#3fbf8f'; g.beginPath();
    polar.forEach(([a, v], i) => {
      const x = ox + R * (v / pmax) * Math.cos(a), y = oy - R * (v / pmax) * Math.sin(a);
      if (i) g.lineTo(x, y); else g.moveTo(x, y);
    });
    g.stroke();
    g.fillStyle = ink;
    g.fillText(k.polar(fmt(opts.wavelength, 1), fmt(pmax / 2, 1), fmt(pmax, 1)), 4, oy - R - 6);
    return { polar, oy, R };
  }

  // The numbers from height ty down: stability, predicted and measured ring. Returns the ring
  // record (null without options.ring).
  function drawNumbers(lab, ty) {
    const { g, ink, k, f, w, dp, opts, playground } = lab;
    const tx = 6;
    const text = (s, colour) => { g.fillStyle = colour || ink; g.fillText(s, tx, ty); ty += 13; };
    text(k.kernel(f.kernel, fmt(f.sum, 4)));
    text('S(k) in [' + fmt(f.symbolMin) + ', ' + fmt(f.symbolMax) + ']');
    text(k.growth + fmt(f.growth, 4) + (f.stable ? (f.marginal ? k.marginal : k.stable) : k.unstable),
      f.stable ? ink : '#f55');
    text(k.longWaves(fmt(f.speedAxis), fmt(f.speedDiagonal)));
    const at = speeds(w, dp, opts.wavelength, 0), atd = speeds(w, dp, opts.wavelength, DIAGONAL);
    text(k.wavelength + fmt(opts.wavelength, 1) + ': ' + fmt(at.phase) + ' / ' + fmt(atd.phase));
    let ring = null;
    if (opts.ring) {
      // The measured ring: its radii now, and its speed since the last reading (cells/step),
      // beside the predicted long-wave speeds.
      const steps = playground.stats().steps - opts.ring.start;
      const measured = measureRing(playground, opts.ring.centre, opts.ring.radius + 2);
      const last = opts.ring.last;
      let speed = null;
      if (measured && last && steps > last.steps) {
        speed = { axis: (measured.axis - last.axis) / (steps - last.steps),
          diagonal: (measured.diagonal - last.diagonal) / (steps - last.steps) };
      }
      if (measured && (!last || steps >= last.steps + 10)) opts.ring.last = Object.assign({ steps }, measured);
      else if (last && speed === null) speed = last.speed || null;
      if (opts.ring.last && speed) opts.ring.last.speed = speed;
      ring = { steps, measured, speed, predictedSpeed: { axis: f.speedAxis, diagonal: f.speedDiagonal } };
      text(k.ring(steps));
      text(k.radius(measured ? fmt(measured.axis, 1) : '-', measured ? fmt(measured.diagonal, 1) : '-') +
        (measured ? k.ratio(fmt(measured.diagonal / measured.axis, 3)) : ''));
      text(k.measured(speed ? fmt(speed.axis, 2) + ' / ' + fmt(speed.diagonal, 2) : '-', fmt(f.speedAxis, 2) + ' / ' + fmt(f.speedDiagonal, 2)));
    }
    return ring;
  }

  /**
   * Keeps the canvas drawn for the playground (on each change through the API, and every
   * `every` ms, default 250, while a ring test runs). Returns {draw, ringTest, set, destroy,
   * last}: set({wavelength}) changes the polar plot's wavelength; ringTest({radius}) resets the water and drops a
   * sphere (default radius 0.3 m) at the centre, then the ring's measured radii follow it.
   */
  function attach(playground, canvas, options) {
    const state = Object.assign({ wavelength: 4, every: 250 }, options || {});
    let stopped = false, timer = null, ring = null, filter = null;
    const lab = {
      last: null,
      draw() {
        if (stopped) return lab.last;
        try {
          if (!filter) filter = playground.filter();
          lab.last = draw(canvas, playground, { wavelength: state.wavelength, ring, filter, lang: state.lang });
        } catch (e) { stopped = true; }
        return lab.last;
      },
      set(values) { Object.assign(state, values || {}); return lab.draw(); },
      ringTest(opts) {
        const radius = (opts && opts.radius) || 0.3;
        playground.reset();
        playground.drop({ x: 0, z: 0, radius, height: radius });
        // The step at which the sphere first moves the water starts the ring's clock.
        const start = playground.stats().steps;
        let first = start;
        for (let k = 0; k < 120; ++k) {
          playground.step(1);
          if (playground.heights().some((v) => v !== 0)) { first = playground.stats().steps; break; }
        }
        const p = playground.get();
        ring = { start: first, centre: { x: 0, z: 0 }, radius: radius * (p.grid - 1) / p.size };
        return lab.draw();
      },
      destroy() { stopped = true; if (timer) clearTimeout(timer); off(); },
    };
    // The filter's numbers change only through the API (set()): fetched again then. The
    // timer redraws only while a ring test runs (it reads the field).
    const off = playground.onChange(() => { filter = null; lab.draw(); });
    const tick = () => {
      if (stopped) return;
      if (ring) lab.draw();
      timer = setTimeout(tick, state.every);
    };
    lab.draw();
    tick();
    return lab;
  }

  global.SumyeonDispersion = { attach, draw, speeds, measureRing, symbol };
})(typeof window !== 'undefined' ? window : globalThis);

// The panel's "Filter lab" group (web/panel.js calls this when the script is loaded): the
// iso speed, the iwave gain, the nine custom weights as a 3x3 grid of number fields (typing
// one selects kernel custom), allowUnstable, and the plots with a ring test.
(function (global) {
  'use strict';
  if (!global.SumyeonDispersion || typeof document === 'undefined') return;

  function el(tag, attrs, children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attrs || {})) {
      if (key === 'text') node.textContent = value;
      else if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
      else node.setAttribute(key, value);
    }
    for (const child of children || []) node.appendChild(child);
    return node;
  }

  const NAMES = ['w00', 'w01', 'w02', 'w10', 'w11', 'w12', 'w20', 'w21', 'w22'];

  const WORDS = {
    en: { weight: (n, c) => 'weight ' + n + ': ' + c, use: 'Use these weights (filter custom)',
      weights: 'Custom weights C(i,j): row z-1 on top, columns x-1, x, x+1',
      plot: 'Wave speed of the current filter against wavelength, and by direction',
      ring: 'Ring test (reset, drop at the centre)', lab: 'Filter lab', wavelength: 'Polar plot wavelength (cells, 2 to 64)',
      badWavelength: 'The wavelength must be from 2 to 64 cells.' },
    ko: { weight: (n, c) => '가중치 ' + n + ': ' + c, use: '이 가중치 쓰기 (사용자 지정 필터)',
      weights: '사용자 지정 가중치 C(i,j): 위가 z-1 행, 열은 x-1, x, x+1',
      plot: '지금 필터의 파장별, 방향별 파동 속도',
      ring: '고리 시험 (초기화 후 가운데에 떨어뜨리기)', lab: '필터 실험실', wavelength: '극좌표 그림의 파장 (칸, 2에서 64까지)',
      badWavelength: '파장은 2에서 64칸 사이여야 합니다.' },
  };

  // The custom weights: a number field per weight (each a control of its parameter, w00 ..
  // w22), the button that uses them, and their error line.
  function weightsBlock(playground, register, refreshAll, id, words) {
    const error = el('div', { class: 'error', role: 'alert', id: id('p-weights-error') });
    error.hidden = true;
    const show = (message, field) => {
      error.textContent = message || '';
      error.hidden = !message;
      if (field) { if (message) field.setAttribute('aria-invalid', 'true'); else field.removeAttribute('aria-invalid'); }
    };
    const cells = NAMES.map((name, i) => {
      const field = el('input', { type: 'text', inputmode: 'decimal', class: 'number weight', id: id('p-' + name),
        'aria-label': words.weight(name, 'C(' + ((i % 3) - 1) + ', ' + (Math.floor(i / 3) - 1) + ')'),
        'aria-describedby': id('p-weights-error') });
      field.addEventListener('change', () => {
        const text = field.value.trim();
        try {
          playground.set({ [name]: text });  // the core reads the number (one syntax everywhere)
          show('', field);
          refreshAll();
        } catch (e) { show(e.message, field); }
      });
      const cell = el('div', { class: 'control weight', 'data-param': name }, [field]);
      cell.refresh = (v) => {
        if (document.activeElement !== field && field.getAttribute('aria-invalid') !== 'true') field.value = String(Number(Number(v).toPrecision(6)));
      };
      return register(cell);
    });
    const use = el('button', { type: 'button', id: id('use-custom'), text: words.use,
      onclick: () => {
        try { playground.set({ kernel: 'custom' }); show(''); refreshAll(); } catch (e) { show(e.message); }
      } });
    return el('div', { class: 'weights' }, [
      el('div', { class: 'label', text: words.weights }),
      el('div', { class: 'weight-grid' }, cells),
      el('div', { class: 'buttons' }, [use]), error]);
  }

  // The polar plot's wavelength field (2 to 64 cells) and its error line, for the lab drawn
  // (lab.current, while the group is open).
  function wavelengthControl(id, words, lab) {
    const wavelength = el('input', { type: 'text', inputmode: 'decimal', class: 'number', id: id('lab-wavelength'), value: '4' });
    const wavelengthError = el('div', { class: 'error', role: 'alert', id: id('lab-wavelength-error'), text: words.badWavelength });
    wavelengthError.hidden = true;
    wavelength.addEventListener('change', () => {
      const v = Number(wavelength.value);
      if (v >= 2 && v <= 64) {
        wavelength.removeAttribute('aria-invalid');
        wavelengthError.hidden = true;
        if (lab.current) lab.current.set({ wavelength: v });
      } else {
        wavelength.setAttribute('aria-invalid', 'true');
        wavelengthError.hidden = false;
      }
    });
    return { wavelength, wavelengthError };
  }

  /**
   * Builds the group. make(name) is the panel's control maker for a table parameter,
   * register(control) adds a control the panel refreshes with get()[control.dataset.param],
   * refreshAll() refreshes every control, idOf(id) gives the panel's prefixed id. Returns the
   * group's element.
   */
  function panelGroup(playground, make, register, refreshAll, idOf, lang) {
    const id = idOf || ((x) => x);  // the panel's id prefix: two panels on a page never clash
    const words = WORDS[lang] || WORDS.en;
    const weights = weightsBlock(playground, register, refreshAll, id, words);
    const canvas = el('canvas', { class: 'dispersion', id: id('dispersion'), width: 300, height: 470, role: 'img',
      'aria-label': words.plot });
    const lab = { current: null };
    const { wavelength, wavelengthError } = wavelengthControl(id, words, lab);
    const ringButton = el('button', { type: 'button', id: id('ring-test'), text: words.ring,
      onclick: () => { if (lab.current) lab.current.ringTest(); } });
    const group = el('details', { class: 'group', id: id('filter-lab') }, [el('summary', { text: words.lab }),
      make('isoSpeed'), make('iwaveGain'), weights, make('allowUnstable'),
      el('div', { class: 'control' }, [el('label', { for: id('lab-wavelength'), text: words.wavelength }), wavelength, wavelengthError]),
      el('div', { class: 'buttons' }, [ringButton]), canvas]);
    // Drawn only while the group is open.
    const sync = () => {
      if (group.open && !lab.current) lab.current = global.SumyeonDispersion.attach(playground, canvas, { wavelength: Number(wavelength.value) || 4, lang });
      else if (!group.open && lab.current) { lab.current.destroy(); lab.current = null; }
    };
    group.addEventListener('toggle', sync);
    setTimeout(sync, 0);
    group.lab = lab;
    return group;
  }

  global.SumyeonDispersion.panelGroup = panelGroup;
  global.SumyeonDispersion.labParams = ['isoSpeed', 'iwaveGain', 'allowUnstable'].concat(NAMES);
})(typeof window !== 'undefined' ? window : globalThis);
