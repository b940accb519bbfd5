// The lecture page's waves chapter (lecture.html): four setups of the wave lab's gallery (the
// double slit, refraction at a step, a lens, the Doppler effect) on their own 20 m tank, each
// measured with the public API only (line() samples read between steps, the steps awaited in
// slices so the page goes on) against its closed form. lecture.js appends these figures.
(function () {
  'use strict';

  const fmt = (v, d = 3) => Number(v).toFixed(d);
  const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));
  // Steps n times, calling read(k) after step k (1..n), and lets the page draw and take input
  // every `slice` steps.
  async function run(p, n, read, slice = 10) {
    for (let k = 1; k <= n; k++) {
      await p.step(1);
      read(k);
      if (k % slice === 0) await nextTask();
    }
  }
  // Opens the gallery's setup and returns its lab items.
  function open(p, name) {
    p.pause();
    p.setup(name);
    return p.lab();
  }
  const item = (lab, kind) => lab.find((it) => it.kind === kind);
  // One number of a figure: measured against the closed form, within tol (a fraction).
  function claim(label, what, value, expected, tol, d = 3) {
    const off = Math.abs(value - expected) / Math.abs(expected);
    return { label, value, expected, tolerance: tol, ok: off <= tol,
      text: what + ': measured ' + fmt(value, d) + ', theory ' + fmt(expected, d) + ', ' + fmt(100 * off, 1) + '% off (within ' + 100 * tol + '%)' };
  }
  // The x of the smallest value of ys over [lo, hi) (indices), refined by a parabola.
  function minimumAt(xs, ys, lo, hi) {
    let best = lo;
    for (let i = lo; i < hi; i++) if (ys[i] < ys[best]) best = i;
    const i = Math.min(Math.max(best, 1), ys.length - 2), a = ys[i - 1], b = ys[i], c = ys[i + 1];
    const shift = a - 2 * b + c > 0 ? 0.5 * (a - c) / (a - 2 * b + c) : 0;
    return xs[i] + shift * (xs[1] - xs[0]);
  }
  // The wave number along a line of complex amplitudes (re, im): the mean phase step a sample.
  function waveNumber(re, im, spacing) {
    let sr = 0, si = 0;
    for (let i = 0; i + 1 < re.length; i++) {
      sr += re[i + 1] * re[i] + im[i + 1] * im[i];
      si += im[i + 1] * re[i] - re[i + 1] * im[i];
    }
    return Math.abs(Math.atan2(si, sr)) / spacing;
  }

  const view = (label) => [{ label, options: { grid: 256, size: 20 } }];
  const specs = [
    {
      id: 'slits', setup: 'double-slit', title: 'Waves 1 — the double slit',
      caption: 'The four figures of this chapter use the same water as a ripple tank: walls that hold it still, ' +
        'patches of shallow water where waves are slower, and sources that bob up and down. ' +
        'Here a plane wave from the far side meets a wall with two narrow slits. Each slit sends out its own ' +
        'half rings, and where they meet they add up or cancel. The water is quiet where the paths from the two slits ' +
        'differ by half a wavelength: d sin θ = (m + ½) λ, with d the distance between the slits. ' +
        'The measurement: the mean of h² along a line 7 m past the slits (the chart, left to right), and the angle of its ' +
        'first quiet place on each side of the bright middle.',
      chart: 'mean of h squared along a line 7 m past the slits, from left to right',
      views: view('two 0.5 m slits 2.5 m apart, waves of 3 Hz'),
      async measure([p], chart) {
        const lab = open(p, 'double-slit'), slits = item(lab, 'slits'), lambda = item(lab, 'lineSource').wavelength;
        const L = 7, n = 301, line = { x0: -7.5, z0: slits.z0 + L, x1: 7.5, z1: slits.z0 + L, samples: n };
        const sum = new Float64Array(n);
        await run(p, 700, (k) => { if (k > 400) p.line(line).forEach((h, i) => { sum[i] += h * h; }); });
        const xs = Array.from({ length: n }, (_, i) => line.x0 + (i * (line.x1 - line.x0)) / (n - 1));
        const bright = L * Math.tan(Math.asin(Math.min(0.99, lambda / slits.d)));  // the first bright line's x
        const inside = (x) => Math.abs(x) > 0.1 && Math.abs(x) < bright;
        const left = xs.findIndex((x) => x > -bright), mid = (n - 1) / 2;
        const xl = minimumAt(xs, sum, left, mid - 2), xr = minimumAt(xs, sum, mid + 3, xs.findIndex((x) => x >= bright));
        if (chart) window.lecture.drawChart(chart, [Array.from(sum)], ['#8fd0ff']);
        const sinOf = (x) => Math.abs(x) / Math.hypot(x, L);
        const s = inside(xl) && inside(xr) ? 0.5 * (sinOf(xl) + sinOf(xr)) : NaN;
        return [claim('minimum', 'first quiet line, sin θ (mean of both sides; ' + fmt(xl, 2) + ' m and ' + fmt(xr, 2) + ' m)',
          s, 0.5 * lambda / slits.d, 0.05, 4)];
      },
    },
    {
      id: 'refraction', setup: 'refraction', title: 'Waves 2 — refraction at a step',
      caption: 'Past the yellow line the water is shallow and waves go at half the speed (s = 0.5). The wave keeps its ' +
        'frequency, so its wavelength shrinks to s λ, and it bends toward the normal: sin θ₂ / sin θ₁ = s, with θ₁ and θ₂ ' +
        'the angles between the wave’s direction and the normal to the yellow line, before and after it. ' +
        'The measurement: the phase of the water at each point over 10 periods, and from it the wave’s direction ' +
        'and wavelength in the shallow part. (On the grid a wave of 8 cells, as here, is a little slower than a long one: ' +
        'expect the wavelength about 2% short.)',
      views: view('a plane wave onto water of half the speed'),
      async measure([p]) {
        const lab = open(p, 'refraction'), src = item(lab, 'lineSource'), medium = item(lab, 'medium');
        const n = 101, row = { x0: -2, z0: 3, x1: 3, z1: 3, samples: n }, column = { x0: 0.5, z0: 1.5, x1: 0.5, z1: 4.5, samples: n };
        const acc = [row, column].map(() => ({ re: new Float64Array(n), im: new Float64Array(n) }));
        const w = 2 * Math.PI * src.f * p.get().dt;  // radians a step
        await run(p, 500, (k) => {
          if (k <= 300) return;
          [row, column].forEach((l, j) => p.line(l).forEach((h, i) => { acc[j].re[i] += h * Math.cos(w * k); acc[j].im[i] -= h * Math.sin(w * k); }));
        });
        const kx = waveNumber(acc[0].re, acc[0].im, 5 / (n - 1)), kz = waveNumber(acc[1].re, acc[1].im, 3 / (n - 1));
        const dx = src.x1 - src.x0, dz = src.z1 - src.z0, sin1 = Math.abs(dz) / Math.hypot(dx, dz);  // the line's normal against z
        const sin2 = kx / Math.hypot(kx, kz);
        return [claim('wavelength', 'wavelength in the shallow water (m)', 2 * Math.PI / Math.hypot(kx, kz), medium.s * src.wavelength, 0.03),
          claim('snell', 'sin θ₂ / sin θ₁ (θ₁ ' + fmt(Math.asin(sin1) * 180 / Math.PI, 1) + '°, θ₂ ' + fmt(Math.asin(sin2) * 180 / Math.PI, 1) + '°)',
            sin2 / sin1, medium.s, 0.05)];
      },
    },
    {
      id: 'lens', setup: 'lens', title: 'Waves 3 — a lens of shallow water',
      caption: 'A plane wave from the left crosses a lens-shaped patch of shallow water (s = 0.6). The middle of the ' +
        'patch is thickest, so the middle of the wave is held back most and the wave front curves: it converges to a ' +
        'focus. The lensmaker’s formula for a thick lens of refractive index n = 1/s puts the focus of the rays near ' +
        'the axis at f (1 − (n − 1) w / (n R)) behind the lens; this lens is wide, and the rays through its edge ' +
        'cross the axis sooner (spherical aberration), so the brightest point lies between the lens and that focus. ' +
        'The measurement: the mean of h² along the axis behind the lens (the chart, from the lens to the right).',
      chart: 'mean of h squared along the axis behind the lens, from the lens to the right',
      views: view('a lens of slow water, 10 m across, 3 m thick'),
      async measure([p], chart) {
        const lab = open(p, 'lens'), lens = item(lab, 'medium');
        const back = lens.x + lens.w / 2, n = 211, axis = { x0: back, z0: lens.z, x1: back + 10.5, z1: lens.z, samples: n };
        const before = { x0: lens.x - lens.w / 2 - 1.5, z0: -3, x1: lens.x - lens.w / 2 - 1.5, z1: 3, samples: 61 };
        const sum = new Float64Array(n);
        let incoming = 0;
        await run(p, 700, (k) => {
          if (k <= 400) return;
          p.line(axis).forEach((h, i) => { sum[i] += h * h; });
          p.line(before).forEach((h) => { incoming += h * h / 61; });
        });
        let top = 0;
        for (let i = 0; i < n; i++) if (sum[i] > sum[top]) top = i;
        const focus = axis.x0 + (top * (axis.x1 - axis.x0)) / (n - 1);
        // The thick lens: two faces of radius R, refractive index 1/s; its back focal distance.
        const h = lens.w / 2, R = (lens.r * lens.r + h * h) / lens.w, ni = 1 / lens.s;
        const f = 1 / ((ni - 1) * (2 / R - ((ni - 1) * lens.w) / (ni * R * R))), bfd = f * (1 - ((ni - 1) * lens.w) / (ni * R));
        const gain = sum[top] / incoming, d = focus - back, ok = d > 0.5 * bfd && d < bfd;
        if (chart) window.lecture.drawChart(chart, [Array.from(sum)], ['#8fd0ff']);
        return [{ label: 'focus', value: d, expected: bfd, ok, text: 'brightest point on the axis: ' + fmt(d, 2) +
          ' m behind the lens; the lensmaker’s focus of the rays near the axis: ' + fmt(bfd, 2) + ' m (nearer, but past half of it)' },
          { label: 'gain', value: gain, ok: gain > 2, text: 'there the water moves ' + fmt(gain, 1) + ' times as much (mean h²) as in the wave before the lens (more than 2)' }];
      },
    },
    {
      id: 'doppler', setup: 'doppler', title: 'Waves 4 — the Doppler effect',
      caption: 'A source bobbing at f = 3 Hz moves to the right at v = 1.6 m/s, 40% of the wave speed c. Each crest ' +
        'starts a little further on than the one before, so ahead the crests crowd together and behind they spread out. ' +
        'A point ahead bobs at f / (1 − v/c), a point behind at f / (1 + v/c). The measurement: the times at which ' +
        'the water at x = 7 m (ahead) and x = −9 m (behind) passes upward through rest. The chart: the last second ' +
        'of each (ahead pale, behind orange; each scaled to its own height).',
      chart: 'the height of the water ahead of the source and behind it over the last second',
      views: view('a 3 Hz source moving right at 1.6 m/s'),
      every: 9,  // then the source has crossed the tank: again from the start
      async measure([p], chart) {
        const lab = open(p, 'doppler'), src = item(lab, 'source'), dt = p.get().dt;
        const probes = { x0: 7, z0: src.z, x1: -9, z1: src.z, samples: 2 };
        const up = [[], []], last = [0, 0], series = [[], []];
        await run(p, 400, (k) => {
          p.line(probes).forEach((h, j) => {
            if (k > 340) series[j].push(h);
            if (last[j] < 0 && h >= 0) up[j].push(k - h / (h - last[j]));
            last[j] = h;
          });
        });
        // Hz, over the later half of the crossings (after the first waves' arrival).
        const frequency = (t) => { const a = Math.floor(t.length / 2); return (t.length - 1 - a) / ((t[t.length - 1] - t[a]) * dt); };
        const c = src.wavelength * src.f, ratio = src.vx / c;
        if (chart) {
          const scaled = series.map((s) => { const m = Math.max(...s.map(Math.abs), 1e-12); return s.map((h) => 0.5 + 0.5 * h / m); });
          window.lecture.drawChart(chart, scaled, ['#dfefff', '#ffa040']);
        }
        return [claim('ahead', 'ahead, the water bobs at (Hz)', frequency(up[0]), src.f / (1 - ratio), 0.05),
          claim('behind', 'behind, at (Hz)', frequency(up[1]), src.f / (1 + ratio), 0.05)];
      },
    },
  ];
  for (const spec of specs) {
    spec.animate = (ps) => { for (const p of ps) p.setup(spec.setup); };
    spec.rerun = 'Run the measurement';
  }
  window.LectureWaves = { specs };
})();
