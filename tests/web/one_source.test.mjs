// Issue 21 item 3, one source for each rule, on the JS side: dispersion.js reads the water
// only through p.line() (no bilinear formula of its own), and its rays' samples are the
// bilinear mix of heights() that it computed itself before; the API's one vertex position
// (intensityCSV's x_m, z_m) is where the core's vertices are; the mesh defaults the JSDoc and
// the package's declarations state are the core's (p.actions(), the loadMesh row).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launch, openPage, problems, closeLeftovers, repo } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// In the page: a ring from a dropped sphere, measured by SumyeonDispersion.measureRing with
// p.line() recorded, and the same measure by dispersion.js's former code on heights().
async function ringReads(page, backend, grid) {
  return page.evaluate(({ backend, grid }) => {
    const p = window.playground, D = window.SumyeonDispersion;
    p.pause();
    p.set({ backend, grid, size: 10, sponge: 4, kernel: 'iso', isoSpeed: 0.7, dp: 1, boundary: 'reflect' });
    p.reset();
    p.drop({ x: 0.4, z: -0.3, radius: 0.3, height: 0.3 });
    p.step(70);
    const h = p.heights(), n = p.get().grid, size = p.get().size, centre = { x: 0.4, z: -0.3 };
    // dispersion.js's own bilinear read before issue 21 (the expectation, from outside the core).
    const old = (x, z) => {
      if (x < 0 || z < 0 || x > n - 1 || z > n - 1) return null;
      const i = Math.min(Math.floor(x), n - 2), j = Math.min(Math.floor(z), n - 2), u = x - i, v = z - j;
      const f = (a, b) => h[b * n + a];
      return (f(i, j) * (1 - u) + f(i + 1, j) * u) * (1 - v) + (f(i, j + 1) * (1 - u) + f(i + 1, j + 1) * u) * v;
    };
    const oldRing = () => {
      const cx = (centre.x / size + 0.5) * (n - 1), cz = (centre.z / size + 0.5) * (n - 1);
      const ray = (angle) => {
        const dx = Math.cos(angle), dz = Math.sin(angle);
        let best = 0, bestR = null;
        for (let r = 2; ; r += 0.1) {
          const y = old(cx + r * dx, cz + r * dz);
          if (y === null) break;
          if (Math.abs(y) > best) { best = Math.abs(y); bestR = r; }
        }
        return best > 0 ? bestR : null;
      };
      const mean = (s) => [0, 1, 2, 3].map((q) => ray(s + q * Math.PI / 2)).reduce((a, b) => a + b, 0) / 4;
      return { axis: mean(0), diagonal: mean(Math.PI / 4) };
    };
    const calls = [], line = p.line;
    p.line = (spec) => { const r = line.call(p, spec); calls.push({ spec, r: Array.from(r) }); return r; };
    let ring;
    try { ring = D.measureRing(p, centre); } finally { delete p.line; }
    let peak = 0, worst = 0, points = 0, nanAgree = true, offRay = 0;
    for (const v of h) peak = Math.max(peak, Math.abs(v));
    // The points are the old ones: from 2 cells out from the centre, 0.1 cell apart (grid units).
    const g = (w) => (w / size + 0.5) * (n - 1), cx = g(centre.x), cz = g(centre.z);
    for (const { spec } of calls) {
      const r0 = Math.hypot(g(spec.x0) - cx, g(spec.z0) - cz), q = (r0 - 2) / 0.1;
      const step = Math.hypot(g(spec.x1) - g(spec.x0), g(spec.z1) - g(spec.z0)) / (spec.samples - 1);
      offRay = Math.max(offRay, Math.abs(step - 0.1), 0.1 * Math.abs(q - Math.round(q)));
    }
    for (const { spec, r } of calls) {
      for (let k = 0; k < r.length; ++k) {
        const t = spec.samples > 1 ? k / (spec.samples - 1) : 0;
        const x = spec.x0 + (spec.x1 - spec.x0) * t, z = spec.z0 + (spec.z1 - spec.z0) * t;
        const want = old((x / size + 0.5) * (n - 1), (z / size + 0.5) * (n - 1));
        if (want === null || Number.isNaN(r[k])) { nanAgree = nanAgree && want === null && Number.isNaN(r[k]); continue; }
        worst = Math.max(worst, Math.abs(r[k] - want));
        ++points;
      }
    }
    return { backend: p.stats().backend, ring, old: oldRing(), calls: calls.length, points, worst, peak, nanAgree, offRay };
  }, { backend, grid });
}

test('dispersion.js measures the ring through p.line(): the same samples and radii as its own bilinear read gave', async (t) => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=96&size=10&sponge=4');
  for (const [backend, grid] of [['cpu', 96], ['cpu', 129], ['gpu', 96]]) {
    const r = await ringReads(page, backend, grid);
    const what = `${r.backend} grid ${grid}`;
    t.diagnostic(`${what}: ${r.calls} line reads, ${r.points} samples, worst ${r.worst} of peak ${r.peak}, off the rays ${r.offRay} cells, radii ${JSON.stringify(r.ring)}`);
    assert.equal(r.backend, backend);
    assert.ok(r.peak > 1e-4, `${what}: waves to measure (peak ${r.peak})`);
    assert.ok(r.calls >= 8, `${what}: every ray is read with p.line() (${r.calls} reads)`);
    assert.ok(r.points > 8 * 30, `${what}: ${r.points} samples`);
    assert.ok(r.offRay < 1e-9, `${what}: the rays' points are 0.1 cell apart from 2 cells out (off by ${r.offRay} cells)`);
    assert.ok(r.nanAgree, `${what}: p.line() is NaN exactly where the old read was off the square`);
    assert.ok(r.worst <= 1e-12 * r.peak, `${what}: p.line() vs the old bilinear: ${r.worst} (peak ${r.peak})`);
    assert.ok(r.ring && r.old.axis > 2, `${what}: a ring`);
    assert.ok(Math.abs(r.ring.axis - r.old.axis) < 1e-9 && Math.abs(r.ring.diagonal - r.old.diagonal) < 1e-9,
      `${what}: radii ${JSON.stringify(r.ring)} vs ${JSON.stringify(r.old)}`);
  }
  assert.deepEqual(problems(console), []);
});

test('intensityCSV places a row\'s and a column\'s samples on the core\'s vertices', async (t) => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=97&size=7.3&sponge=4');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.source({ x: 0.7, z: -0.9, f: 1, a: 0.01 });
    p.startIntensity();
    p.step(150);
    const { grid, size } = p.get(), xArg = p.actions().find((a) => a.name === 'drop').args.find((a) => a.key === 'x');
    const rows = (spec) => p.intensityCSV(spec).trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
    const out = { grid, size, min: xArg.min, max: xArg.max, worst: 0, peak: 0, firstX: null, lastX: null, count: 0 };
    for (const spec of [{ row: 30 }, { column: 61 }]) {
      const line = p.intensityLine(spec), csv = rows(spec);
      out.count += csv.length;
      if ('row' in spec) { out.firstX = csv[0][1]; out.lastX = csv[csv.length - 1][1]; }
      for (let k = 0; k < csv.length; k += 4) {
        const [, x, z] = csv[k];
        const at = p.intensityLine({ x0: x, z0: z, x1: x, z1: z, samples: 1 })[0];
        out.peak = Math.max(out.peak, Math.abs(line[k]));
        out.worst = Math.max(out.worst, Math.abs(at - line[k]));
      }
    }
    return out;
  });
  t.diagnostic(`first ${r.firstX} (core ${r.min}), last ${r.lastX} (core ${r.max}), worst ${r.worst} of peak ${r.peak}`);
  assert.equal(r.count, 2 * 97);
  // The square's ends as the core's action table gives them, and its grid's vertices between.
  assert.ok(Math.abs(r.firstX - r.min) < 1e-6, `first vertex ${r.firstX} vs ${r.min}`);
  assert.ok(Math.abs(r.lastX - r.max) < 1e-6, `last vertex ${r.lastX} vs ${r.max}`);
  assert.ok(r.peak > 0, 'some intensity to compare');
  // x_m, z_m are printed to 6 decimals: the core's read there is the vertex's own within that.
  assert.ok(r.worst <= 1e-4 * r.peak, `core's read at the CSV's points vs the vertices: ${r.worst} (peak ${r.peak})`);
  assert.deepEqual(problems(console), []);
});

// The defaults a reader of the JSDoc or the package's types sees, against the core's table.
test('the mesh defaults in the JSDoc and the package declarations are the core\'s', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
  const args = await page.evaluate(() => window.playground.actions().find((a) => a.name === 'loadMesh').args);
  const core = Object.fromEntries(args.map((a) => [a.key, a]));
  for (const key of ['size', 'density', 'spheres']) assert.ok(core[key], `loadMesh has ${key}`);
  const read = (f) => fs.readFileSync(path.join(repo, f), 'utf8');
  // sumyeon_playground.js: the loadMesh JSDoc.
  const js = read('web/sumyeon_playground.js');
  const doc = js.slice(js.lastIndexOf('/**', js.indexOf('async loadMesh(')), js.indexOf('async loadMesh('));
  const flat = doc.replace(/\s*\*\s*/g, ' ');
  const jsDefaults = {
    size: flat.match(/size \(m, largest extent; default ([\d.]+)\)/),
    density: flat.match(/density \(kg\/m\^3; default ([\d.]+),/),
    spheres: flat.match(/spheres \((\d+)\.\.(\d+); default (\d+)\)/),
  };
  for (const [key, m] of Object.entries(jsDefaults)) assert.ok(m, `the loadMesh JSDoc states ${key}'s default`);
  assert.equal(Number(jsDefaults.size[1]), core.size.default);
  assert.equal(Number(jsDefaults.density[1]), core.density.default);
  assert.deepEqual(jsDefaults.spheres.slice(1).map(Number), [core.spheres.min, core.spheres.max, core.spheres.default]);
  // sumyeon.d.ts: MeshOptions.
  const dts = read('web/package/sumyeon.d.ts');
  const block = dts.slice(dts.indexOf('interface MeshOptions'), dts.indexOf('}', dts.indexOf('interface MeshOptions')));
  assert.equal(Number(block.match(/largest extent \(default ([\d.]+)\)/)[1]), core.size.default);
  assert.equal(Number(block.match(/kg\/m\^3 \(default ([\d.]+);/)[1]), core.density.default);
  assert.deepEqual(block.match(/(\d+)\.\.(\d+) \(default (\d+)\)/).slice(1).map(Number),
    [core.spheres.min, core.spheres.max, core.spheres.default]);
  // water-sim's reference (generated from --help, which prints the core's specs).
  const tools = read('src/tools/README.md');
  assert.match(tools, new RegExp(`--mesh-size M \\(default ${core.size.default} m\\), --mesh-density D kg/m\\^3 \\(default ${core.density.default}\\)`));
  assert.match(tools, new RegExp(`--mesh-spheres N \\(${core.spheres.min}\\.\\.${core.spheres.max}, default ${core.spheres.default}\\)`));
  assert.deepEqual(problems(console), []);
});

// No script of the web folder maps a vertex and metres by hand but the API's vertexAt: the
// forms the copies had (dispersion.js's (x / size + 0.5) * (n - 1), lecture.js's
// (x + size / 2) / spacing, intensityCSV's -size / 2 + k * spacing).
test('no web script but sumyeon_intensity.js\'s vertexAt states the vertex position', () => {
  const forms = /\+ 0\.5\) \* \((n|grid|p\.grid|v\.grid) - 1\)|\+ (p\.)?size \/ 2\) \/|-(p\.)?size \/ 2 \+ \w+ \*/;
  const bad = [];
  for (const f of fs.readdirSync(path.join(repo, 'web')).filter((f) => f.endsWith('.js'))) {
    fs.readFileSync(path.join(repo, 'web', f), 'utf8').split('\n').forEach((line, i) => {
      if (forms.test(line) && !line.includes('function vertexAt(')) bad.push(`${f}:${i + 1}: ${line.trim()}`);
    });
  }
  assert.deepEqual(bad, []);
});
