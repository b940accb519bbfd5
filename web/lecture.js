// The paper, live (lecture.html): each figure a few small playgrounds made with the public
// API, an experiment each runs in the page when it starts (stepping the core, reading its
// field) whose numbers sit next to what the method predicts, then the same experiment
// animated on a loop. window.lecture = {figures: [{id, numbers: [{label, text, ok}]}], ready}.
(function () {
  'use strict';

  const main = document.getElementById('figures');
  const lecture = { figures: [], firstFrameMs: null, startedMs: performance.now() };
  window.lecture = lecture;

  // ---- measures on a field (row-major, n x n) ----
  // h[t] at world (x, z), as the core reads it (p.line(): bilinear between the vertices around).
  function at(p, x, z) { return p.line({ x0: x, z0: z, x1: x, z1: z, samples: 1 })[0]; }
  // Radius (cells) of the ring's outermost crest: the last local maximum of the radially
  // averaged |h| above a tenth of its largest value (as tests/test_height_field.cpp).
  function ringRadius(h, n, cx, cy) {
    const sum = new Float64Array(n), count = new Float64Array(n);
    for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) {
      const r = Math.round(Math.hypot(x - cx, y - cy));
      if (r >= n) continue;
      sum[r] += Math.abs(h[y * n + x]);
      count[r] += 1;
    }
    let top = 0;
    for (let r = 0; r < n; r++) if (count[r] > 0) { sum[r] /= count[r]; top = Math.max(top, sum[r]); }
    for (let r = n - 2; r > 0; r--) if (sum[r] > 0.1 * top && sum[r] >= sum[r - 1] && sum[r] >= sum[r + 1]) return r;
    return 0;
  }
  const peakOf = (h) => { let m = 0; for (const v of h) m = Math.max(m, Math.abs(v)); return m; };
  const fmt = (v, d = 3) => Number(v).toFixed(d);

  // ---- one figure ----
  // Its section: the title, caption, views, optional chart, numbers and buttons, in the page.
  function figureSection(spec) {
    const section = document.createElement('section');
    section.className = 'figure';
    section.id = spec.id;
    const h2 = document.createElement('h2');
    h2.textContent = spec.title;
    const caption = document.createElement('p');
    caption.className = 'caption';
    caption.textContent = spec.caption;
    const views = document.createElement('div');
    views.className = 'views';
    const numbers = document.createElement('div');
    numbers.className = 'numbers';
    numbers.setAttribute('aria-live', 'polite');
    section.append(h2, caption, views);
    let chart = null;
    if (spec.chart) {
      chart = document.createElement('canvas');
      chart.className = 'chart';
      chart.width = 600;
      chart.height = 140;
      chart.setAttribute('role', 'img');
      chart.setAttribute('aria-label', spec.chart);
      section.append(chart);
    }
    const buttons = document.createElement('div');
    buttons.className = 'buttons';
    section.append(numbers, buttons);
    main.appendChild(section);
    return { views, numbers, chart, buttons };
  }

  // One view of a figure: its canvas and label, and its playground (paused, on the CPU).
  async function addView(spec, v, views) {
    const wrap = document.createElement('div');
    wrap.className = 'view';
    const canvas = document.createElement('canvas');
    canvas.className = 'fig-canvas';
    canvas.setAttribute('aria-label', spec.title + ': ' + v.label);
    const label = document.createElement('p');
    label.className = 'label';
    label.textContent = v.label;
    wrap.append(canvas, label);
    views.appendChild(wrap);
    // NOTE: the cpu backend: the figures measure by stepping and reading the field at every
    // step, which a GPU readback would stall; their grids are small.
    const p = await Sumyeon.create(canvas, Object.assign({ paused: true, backend: 'cpu', view: { trajectory: false } }, v.options));
    p.onFrame(() => { if (lecture.firstFrameMs === null) lecture.firstFrameMs = performance.now() - lecture.startedMs; });
    return p;
  }

  // The filter lab's plot for each view's filter: speed against wavelength along the axis and
  // the diagonal, and by direction at 4 cells (web/dispersion.js).
  function labPlots(spec, views, ps) {
    [...views.children].forEach((wrap, i) => {
      const plot = document.createElement('canvas');
      plot.className = 'dispersion';
      plot.width = 300;
      plot.height = 470;
      plot.setAttribute('role', 'img');
      plot.setAttribute('aria-label', 'wave speed of ' + spec.views[i].label + ' against wavelength and direction');
      wrap.appendChild(plot);
      SumyeonDispersion.draw(plot, ps[i], { wavelength: 4 });
    });
  }

  const reducedMotion = () => !!(window.matchMedia && matchMedia('(prefers-reduced-motion: reduce)').matches);

  // Pause/Play, Step and Again for the figure's playgrounds, and its first run (or still).
  function figureButtons(spec, ps, buttons, rerun) {
    const again = () => { for (const p of ps) p.reset(); spec.animate(ps); for (const p of ps) p.resume(); };
    const add = (text, fn) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.addEventListener('click', fn);
      buttons.appendChild(b);
      return b;
    };
    const play = add('Pause', () => {
      const paused = ps[0].stats().paused;
      for (const p of ps) { if (paused) p.resume(); else p.pause(); }
      play.textContent = paused ? 'Pause' : 'Play';
    });
    add('Step', () => { for (const p of ps) { p.pause(); p.step(1); } play.textContent = 'Play'; });
    add('Again', again);
    if (rerun) {
      // NOTE: every button of the figure waits while it measures: Play or Step would add steps
      // between the measurement's own and spoil its numbers.
      const b = add(spec.rerun, async () => {
        const all = [...buttons.children];
        for (const x of all) x.disabled = true;
        try { await rerun(); } finally { for (const x of all) x.disabled = false; }
        for (const p of ps) p.resume();
        play.textContent = 'Pause';
      });
    }
    // prefers-reduced-motion: reduce: the figures are measured, then wait for Play (the water
    // does not go on by itself, and no shot is fired again on a timer until the reader asks).
    const still = () => { for (const p of ps) p.pause(); play.textContent = 'Play'; };
    if (spec.still) { spec.still(ps); play.textContent = 'Play'; }
    else if (rerun) { if (reducedMotion()) still(); else for (const p of ps) p.resume(); }  // the measured water goes on
    else {
      again();
      if (reducedMotion()) still();
      if (spec.every) setInterval(() => { if (!ps[0].stats().paused) again(); }, spec.every * 1000);
    }
  }

  async function figure(spec) {
    const { views, numbers, chart, buttons } = figureSection(spec);
    const entry = { id: spec.id, numbers: [], playgrounds: [], error: null };
    lecture.figures.push(entry);
    try {
      for (const v of spec.views) entry.playgrounds.push(await addView(spec, v, views));
      const ps = entry.playgrounds;
      const show = () => numbers.replaceChildren(...entry.numbers.map((n) => {
        const line = document.createElement('div');
        line.className = n.ok ? 'ok' : 'bad';
        line.textContent = (n.ok ? '✓ ' : '✗ ') + n.text;
        return line;
      }));
      entry.numbers = await spec.measure(ps, chart);
      if (spec.lab && window.SumyeonDispersion) labPlots(spec, views, ps);
      show();
      // The waves chapter (lecture_waves.js): its button runs the measurement again.
      entry.rerun = spec.rerun ? async () => { numbers.textContent = 'Measuring…'; entry.numbers = await spec.measure(ps, chart); show(); } : null;
      figureButtons(spec, ps, buttons, entry.rerun);
    } catch (error) {
      entry.error = String(error.message || error);
      numbers.textContent = 'This figure could not start: ' + entry.error;
    }
  }

  // A small line chart of several series (arrays of numbers), one colour each.
  function drawChart(canvas, series, colours) {
    const g = canvas.getContext('2d'), w = canvas.width, h = canvas.height;
    g.clearRect(0, 0, w, h);
    const max = Math.max(...series.flat(), 1e-12), len = Math.max(...series.map((s) => s.length));
    g.strokeStyle = '#3a5568';
    g.beginPath(); g.moveTo(30, h - 16); g.lineTo(w - 6, h - 16); g.moveTo(30, 6); g.lineTo(30, h - 16); g.stroke();
    series.forEach((s, i) => {
      g.strokeStyle = colours[i];
      g.lineWidth = 2;
      g.beginPath();
      s.forEach((v, k) => {
        const x = 30 + (k / Math.max(len - 1, 1)) * (w - 40), y = h - 16 - (v / max) * (h - 26);
        if (k === 0) g.moveTo(x, y); else g.lineTo(x, y);
      });
      g.stroke();
    });
  }

  lecture.drawChart = drawChart;  // for lecture_waves.js

  // ---- the figures ----
  const RING = { grid: 161, size: 20, dp: 1, boundary: 'reflect', camera: { yaw: 200, pitch: 62, distance: 17 } };  // 0.125 m cells
  const TOP = { yaw: 200, pitch: 58, distance: 9 };  // looking down on a 10 m square
  const specs = [
    {
      id: 'fig3', title: 'Figure 3 — a ripple spreads (equations 1 and 2)',
      caption: 'A smooth dent released from rest spreads as a ring. The 3x3 filter C(i,j) sets its speed: ' +
        '1/sqrt(2) = 0.707 cells a step for the 4-neighbour filter, sqrt(3)/2 = 0.866 for the 8-neighbour one. ' +
        'The number is the ring’s crest radius after 60 steps divided by 60; under each view, the filter lab’s plot of the ' +
        'wave speed against wavelength (short waves are slower) and by direction (the ring is not quite round).',
      views: [{ label: 'kernel 4 (1/2 on the axes)', options: Object.assign({ kernel: 4 }, RING) },
        { label: 'kernel 8 (1/4 on all eight)', options: Object.assign({ kernel: 8 }, RING) }],
      measure(ps) {
        return ps.map((p, i) => {
          const c = i === 0 ? Math.SQRT1_2 : Math.sqrt(3) / 2;
          p.reset(); p.dent({ x: 0, z: 0, depth: 0.3, radius: 0.5 }); p.step(60);
          const speed = ringRadius(p.heights(), 161, 80, 80) / 60;
          return { label: 'speed' + (i === 0 ? 4 : 8), value: speed, expected: c, ok: Math.abs(speed - c) <= 0.05 * c,
            text: 'kernel ' + (i === 0 ? 4 : 8) + ': front ' + fmt(speed) + ' cells/step, predicted ' + fmt(c) };
        });
      },
      animate(ps) { for (const p of ps) p.dent({ x: 0, z: 0, depth: 0.3, radius: 0.5 }); },
      every: 6,
      lab: true,
    },
    {
      id: 'fig4', title: 'Figure 4 — a sphere moving into the surface dents it',
      caption: 'A bounding sphere reshapes h[t] where it meets the water: moving down, the lower part of the sphere ' +
        'is pressed into the surface (Table 1, steps 3-4). The crater measured at the impact point, in radii.',
      views: [{ label: 'a 0.5 m sphere dropped from 1 m', options: { grid: 128, size: 10, dp: 0.95, view: { spheres: true, trajectory: false } } }],
      measure([p]) {
        p.reset(); p.drop({ x: 0, z: 0, radius: 0.5, height: 1 });
        let low = 0;
        for (let k = 0; k < 80; k++) { p.step(1); low = Math.min(low, at(p, 0, 0)); }
        const d = -low / 0.5;
        return [{ label: 'crater', value: d, ok: d > 1 && d <= 3, text: 'crater ' + fmt(-low) + ' m = ' + fmt(d, 2) + ' radii (a few radii at most)' }];
      },
      animate([p]) { p.drop({ x: 0, z: 0, radius: 0.5, height: 1 }); },
      every: 5,
    },
    {
      id: 'fig5', title: 'Figure 5 — the acceleration factor AF (equation 3)',
      caption: 'One vertical drop, three AF values. AF > 0: the wave change grows; AF < 0: it dies down sooner ' +
        '(the last figure, Equation (3), shows why this form was chosen). Dp = 1 here, so the wave energy is conserved once the sphere is under; ' +
        'the chart shows it over 120 steps (blue AF -0.3, white 0, red +0.3).',
      chart: 'wave energy over 120 steps for AF -0.3, 0 and +0.3',
      views: [-0.3, 0, 0.3].map((af) => ({ label: 'AF ' + af, options: { grid: 96, size: 10, dp: 1, af, camera: TOP } })),
      measure(ps, chart) {
        const series = ps.map((p) => {
          p.reset(); p.drop({ x: 0, z: 0, radius: 0.5, height: 2 });
          const e = [];
          for (let k = 0; k < 120; k++) { p.step(1); e.push(p.energy()); }
          return e;
        });
        drawChart(chart, series, ['#5aa0ff', '#ffffff', '#ff6a5a']);
        const last = series.map((s) => s[s.length - 1]);
        return [{ label: 'energy', value: last, ok: last[0] < last[1] && last[1] < last[2],
          text: 'energy once the sphere is under: ' + last.map((v) => fmt(v)).join(' < ') + ' (AF -0.3, 0, +0.3)' }];
      },
      animate(ps) { for (const p of ps) p.drop({ x: 0, z: 0, radius: 0.5, height: 2 }); },
      every: 6,
    },
    {
      id: 'fig6', title: 'Figure 6 — one contact, from first touch (B) to submersion (D)',
      caption: 'A shell flying obliquely deforms the surface from the moment its sphere first touches the water until it is ' +
        'completely under; fixHeight, saved at the first touch, is the reference throughout (Table 1). Paused at the first touch: press Step.',
      views: [{ label: 'cannon preset, paused at the first touch', options: { grid: 128, size: 10, force: 500, af: 0, dp: 0.95, view: { spheres: true, trajectory: true } } }],
      measure([p]) {
        p.reset(); p.fire();
        let k = 0;
        while (p.stats().impacts === 0 && k++ < 400) p.step(1);
        let touching = 0;
        for (let s = 0; s < 60; s++) { const b = p.bodies()[0]; if (!b || !b.touching) break; touching++; p.step(1); }
        return [{ label: 'contact', value: touching, ok: p.stats().impacts === 1 && touching >= 1 && touching <= 30,
          text: 'first touch at step ' + p.stats().lastImpact.step + '; the sphere changes the field for ' + touching + ' steps, then is under' }];
      },
      animate([p]) { p.fire(); },
      still([p]) {
        p.reset(); p.fire();
        let k = 0;
        while (p.stats().impacts === 0 && k++ < 400) p.step(1);
      },
    },
    {
      id: 'dp', title: 'Dp — the lifetime of the waves (equation 2)',
      caption: 'Dp in [0, 1] multiplies every step: 0 empties the field at the next step, 1 keeps the wave for ever ' +
        '(here between reflecting walls). The numbers: the wave energy after 60 steps over the energy at the start.',
      views: [0, 0.9, 1].map((dp) => ({ label: 'Dp ' + dp, options: { grid: 96, size: 10, dp, boundary: 'reflect', camera: TOP } })),
      measure(ps) {
        return ps.map((p, i) => {
          const dp = [0, 0.9, 1][i];
          p.reset(); p.dent({ x: 0, z: 0, depth: 0.3, radius: 0.8 });
          const e0 = p.energy();
          p.step(1);
          const peak1 = peakOf(p.heights());
          p.step(59);
          const ratio = p.energy() / e0;
          const ok = dp === 0 ? peak1 === 0 : dp === 1 ? Math.abs(ratio - 1) < 0.01 : ratio < 0.01 && ratio > 0;
          return { label: 'dp' + dp, value: ratio, ok,
            text: 'Dp ' + dp + ': ' + (dp === 0 ? 'largest |h| after one step ' + peak1 + '; ' : '') + 'energy after 60 steps ' + ratio.toExponential(2) + ' of the start' };
        });
      },
      animate(ps) { for (const p of ps) p.dent({ x: 0, z: 0, depth: 0.3, radius: 0.8 }); },
      every: 5,
    },
    {
      id: 'fig7', title: 'Figures 7 and 8 — the cannon: crater, column, the wave moving on',
      caption: 'The paper’s cannon preset (AF 0, Dp 0.95). On impact the shell digs a crater, the crater rises into a column, ' +
        'and a wave moves on in the shell’s direction of travel. Measured where the shell went under.',
      views: [{ label: 'cannon preset on a 10 m square', options: { grid: 160, size: 10, force: 500, af: 0, dp: 0.95, view: { trajectory: true } } }],
      measure([p]) {
        p.reset(); p.fire();
        let under = null, low = 0, lowStep = 0, high = 0, k = 0;
        const r = p.get().radius;
        while (p.stats().impacts === 0 && k++ < 400) p.step(1);
        for (let s = 0; s < 60; s++) {
          p.step(1);
          const b = p.bodies().find((x) => x.kind === 'shell');
          if (b && b.y + r > 0) under = b;
          const pos = under || p.stats().lastImpact;
          const v = at(p, pos.x, pos.z);
          if (v < low) { low = v; lowStep = s; }
          if (lowStep > 0 && s > lowStep) high = Math.max(high, v);
        }
        const ok1 = -low > 1 * r && -low <= 3 * r, ok2 = high > 0.1 * r;
        return [{ label: 'crater', value: -low / r, ok: ok1, text: 'crater ' + fmt(-low) + ' m = ' + fmt(-low / r, 2) + ' r' },
          { label: 'column', value: high / r, ok: ok2, text: 'then a column of +' + fmt(high) + ' m = ' + fmt(high / r, 2) + ' r at the same point' }];
      },
      animate([p]) { p.fire(); },
      every: 6,
    },
    {
      id: 'fig9', title: 'Figure 9 — the fish and its bounding spheres',
      caption: 'One sphere around the whole fish would cover much that is not fish; three spheres of different sizes cover ' +
        'its head, middle and rear, not its tail (drawn as rings).',
      views: [{ label: 'fish preset, spheres shown', options: { grid: 128, size: 10, af: -0.3, dp: 0.9, view: { spheres: true, trajectory: false } } }],
      measure([p]) {
        p.reset(); p.jumpFish({ x: 0, z: 0, heading: -90 });
        const b = p.bodies()[0];
        return [{ label: 'spheres', value: b.spheres, ok: b.kind === 'fish' && b.spheres === 3, text: 'the fish carries ' + b.spheres + ' bounding spheres' }];
      },
      animate([p]) { p.jumpFish({ x: 0, z: 0, heading: -90 }); },
      every: 3,
    },
    {
      id: 'fig10', title: 'Figure 10 — the jumping fish',
      caption: 'Rising, the upper part of its spheres lifts the water; falling, the lower part dents it. The fish is lighter than ' +
        'the shell: AF -0.3, Dp 0.90 (section V).',
      views: [{ label: 'fish preset', options: { grid: 128, size: 10, af: -0.3, dp: 0.9 } }],
      measure([p]) {
        p.reset(); p.jumpFish({ x: 0, z: 0, heading: -90 });
        let up = 0, down = 0, contacts = 0;
        for (let k = 0; k < 200; k++) {
          p.step(1);
          const b = p.bodies()[0];
          if (!b) break;
          contacts = b.contacts;
          if (!b.touching) continue;
          const h = p.heights();
          if (b.vy > 0) up = Math.max(up, Math.max(...h)); else down = Math.min(down, Math.min(...h));
        }
        return [{ label: 'bulge', value: up, ok: up > 0.05 && down < -0.05 && contacts === 2,
          text: 'rising bulge +' + fmt(up) + ' m, falling dent ' + fmt(down) + ' m, ' + contacts + ' contacts (out, then back in)' }];
      },
      animate([p]) { p.jumpFish({ x: 0, z: 0, heading: -90 }); },
      every: 3,
    },
    {
      id: 'eq3', title: 'Equation (3) — the rejected form and the chosen one',
      caption: 'Equation (3) can be read in two ways. The first (offset) makes AF = 0 the energy ' +
        'minimum, so AF = -0.3 adds waves; the chosen form (body) starts from the water at rest and adds the body’s velocity times ' +
        '(1 + AF), so the energy grows with AF. Both views: AF -0.3. Numbers: energy once the sphere is under, AF -0.3 against AF 0.',
      views: ['offset', 'body'].map((afForm) => ({ label: 'afForm ' + afForm + ', AF -0.3', options: { grid: 96, size: 10, dp: 1, af: -0.3, afForm, camera: TOP } })),
      measure(ps) {
        return ps.map((p, i) => {
          const energyAt = (af) => { p.reset(); p.set({ af }); p.drop({ x: 0, z: 0, radius: 0.5, height: 2 }); p.step(80); return p.energy(); };
          const e0 = energyAt(0), eneg = energyAt(-0.3);
          p.set({ af: -0.3 });
          const form = i === 0 ? 'offset' : 'body';
          const ok = i === 0 ? eneg > e0 : eneg < e0;
          return { label: form, value: eneg / e0, ok, text: form + ': E(AF -0.3) / E(AF 0) = ' + fmt(eneg / e0) +
            (i === 0 ? ' (more waves: the opposite of the paper)' : ' (fewer waves, as the paper says)') };
        });
      },
      animate(ps) { for (const p of ps) p.drop({ x: 0, z: 0, radius: 0.5, height: 2 }); },
      every: 6,
    },
  ];

  if (window.LectureWaves) specs.push(...window.LectureWaves.specs);

  lecture.ready = (async () => {
    for (const spec of specs) await figure(spec);
    lecture.readyMs = performance.now() - lecture.startedMs;
  })();
})();
