// Issue 24 item 4: loadMesh parses in a worker (web/sumyeon_mesh_worker.js). A 150,000-triangle
// OBJ written here: the page's timer keeps ticking while it loads (its longest gap against the
// same page's synchronous load, window.__sumyeonNoMeshWorker = true); both paths give the same
// report (and it is the shape's closed-form volume and mass) on a box, a sphere and an
// off-centre shape, and the same refusals; under a policy without worker-src blob: the file
// still loads, on the page, and with worker-src blob: it loads in the worker; the offline file
// from file:// loads in a worker too.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openPage, openUrl, problems, closeLeftovers, serve, STRICT_CSP, webDir } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// Before the page's scripts: counts the workers made, and gives the page
//  - measure(body): runs body() while a 5 ms setInterval records its ticks: {value, longestGapMs};
//  - shapes: OBJ text of a box (a x b x c, n x n squares a face), a UV sphere (radius r,
//    `rings` bands of `segments`: 2 segments (rings - 1) triangles) and both moved by (dx, dy, dz);
//  - load(text, opts, worker): p.loadMesh in the worker or, worker false, on the page; the
//    report or the error's name and message.
function pageTools() {
  window.workersMade = 0;
  const Made = window.Worker;
  if (Made) {
    window.Worker = class extends Made {
      constructor(url, options) { super(url, options); window.workersMade++; }
    };
  }
  window.violations = [];
  document.addEventListener('securitypolicyviolation', (e) => window.violations.push(e.effectiveDirective));
  window.measure = async (body) => {
    const ticks = [performance.now()];
    const id = setInterval(() => ticks.push(performance.now()), 5);
    await new Promise((r) => setTimeout(r, 20));
    const value = await body();
    ticks.push(performance.now());
    clearInterval(id);
    let longest = 0;
    for (let i = 1; i < ticks.length; i++) longest = Math.max(longest, ticks[i] - ticks[i - 1]);
    return { value, longestGapMs: longest, durationMs: ticks[ticks.length - 1] - ticks[0] };
  };
  const faces = (lines, fs) => lines.concat(fs.map((f) => 'f ' + f.join(' '))).join('\n') + '\n';
  window.shapes = {
    box(a, b, c, n, [dx, dy, dz] = [0, 0, 0]) {
      const v = [], f = [], size = [a, b, c], shift = [dx, dy, dz];
      for (const axis of [0, 1, 2]) {
        for (const sign of [1, -1]) {
          const first = v.length + 1;
          for (let i = 0; i <= n; i++) {
            for (let j = 0; j <= n; j++) {
              const p = [0, 0, 0];
              p[axis] = sign * 0.5; p[(axis + 1) % 3] = i / n - 0.5; p[(axis + 2) % 3] = j / n - 0.5;
              v.push('v ' + p.map((x, k) => x * size[k] + shift[k]).join(' '));
            }
          }
          for (let i = 0; i < n; i++) {
            for (let j = 0; j < n; j++) {
              const q = first + i * (n + 1) + j, r = q + n + 1;
              f.push(sign > 0 ? [q, r, r + 1] : [q, r + 1, r], sign > 0 ? [q, r + 1, q + 1] : [q, q + 1, r + 1]);
            }
          }
        }
      }
      return faces(v, f);
    },
    sphere(radius, rings, segments, [dx, dy, dz] = [0, 0, 0]) {
      const v = ['v ' + [dx, dy + radius, dz].join(' ')];
      for (let r = 1; r < rings; r++) {
        const t = Math.PI * r / rings;
        for (let s = 0; s < segments; s++) {
          const u = 2 * Math.PI * s / segments;
          v.push('v ' + [dx + radius * Math.sin(t) * Math.cos(u), dy + radius * Math.cos(t), dz + radius * Math.sin(t) * Math.sin(u)].join(' '));
        }
      }
      v.push('v ' + [dx, dy - radius, dz].join(' '));
      const at = (r, s) => 2 + (r - 1) * segments + (s % segments), bottom = 2 + (rings - 1) * segments, f = [];
      for (let s = 0; s < segments; s++) f.push([1, at(1, s + 1), at(1, s)], [bottom, at(rings - 1, s), at(rings - 1, s + 1)]);
      for (let r = 1; r < rings - 1; r++) {
        for (let s = 0; s < segments; s++) f.push([at(r, s), at(r, s + 1), at(r + 1, s + 1)], [at(r, s), at(r + 1, s + 1), at(r + 1, s)]);
      }
      return faces(v, f);
    },
  };
  window.load = async (text, opts, worker) => {
    window.__sumyeonNoMeshWorker = !worker;
    try {
      return await window.playground.loadMesh(typeof text === 'string' ? new TextEncoder().encode(text) : text, opts);
    } catch (e) {
      return e.name + ': ' + e.message;
    } finally {
      window.__sumyeonNoMeshWorker = false;
    }
  };
}

test('a 150,000-triangle OBJ loads in a worker: the page keeps ticking, far less held than parsed on the page', async (t) => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&resolution=0.5', { init: pageTools, viewport: { width: 480, height: 320 } });
  await page.evaluate(() => window.playground.pause());
  const r = await page.evaluate(async () => {
    const bytes = new TextEncoder().encode(window.shapes.sphere(0.5, 193, 390));  // 149,760 triangles
    const opts = { name: 'big.obj', spheres: 8 };
    const idle = await window.measure(() => new Promise((done) => setTimeout(done, 500)));
    const inWorker = await window.measure(() => window.load(bytes, opts, true));
    const made = window.workersMade;
    const onPage = await window.measure(() => window.load(bytes, opts, false));
    return { idle, inWorker, onPage, made, after: window.workersMade, megabytes: bytes.length / 1048576 };
  });
  t.diagnostic(`${r.megabytes.toFixed(1)} MB OBJ, ${r.onPage.value.triangles} triangles: longest gap of the page's 5 ms timer: ` +
    `idle ${r.idle.longestGapMs.toFixed(0)} ms; in the worker ${r.inWorker.longestGapMs.toFixed(0)} ms (load ${r.inWorker.durationMs.toFixed(0)} ms); ` +
    `on the page ${r.onPage.longestGapMs.toFixed(0)} ms (load ${r.onPage.durationMs.toFixed(0)} ms)`);
  assert.equal(typeof r.inWorker.value, 'object', String(r.inWorker.value));
  assert.equal(r.made, 1, 'one worker was made for the load');
  assert.equal(r.after, 1, 'none with the switch set');
  assert.equal(r.inWorker.value.triangles, 149760);
  assert.deepEqual(r.inWorker.value, r.onPage.value, 'the same report either way');
  // A UV sphere of radius 0.5 scaled to 1 m: its polyhedron holds a little less than pi/6 m^3.
  assert.ok(Math.abs(r.inWorker.value.volume - Math.PI / 6) < 1e-3 * Math.PI / 6, `volume ${r.inWorker.value.volume}`);
  // On the page the core holds the page for the whole parse; from the worker only the
  // adoption and the copies do (and the page's own frames: SwiftShader on shared cores).
  assert.ok(r.onPage.longestGapMs > 200, `parsed on the page it held the page ${r.onPage.longestGapMs.toFixed(0)} ms`);
  assert.ok(r.inWorker.longestGapMs < r.onPage.longestGapMs / 4,
    `in the worker the page waited at most ${r.inWorker.longestGapMs.toFixed(0)} ms (on the page: ${r.onPage.longestGapMs.toFixed(0)} ms)`);
  assert.deepEqual(problems(console), []);
});

test('the worker and the page give the same report, the same bodies and the same refusals', async (t) => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64', { init: pageTools, viewport: { width: 480, height: 320 } });
  await page.evaluate(() => window.playground.pause());
  const r = await page.evaluate(async () => {
    const s = window.shapes, p = window.playground, out = [];
    const cases = [
      [s.box(2, 1, 0.5, 4), { name: 'box.obj', density: 800 }],
      [s.sphere(1, 24, 32), { name: 'ball.obj', spheres: 12, size: 0.5 }],
      // Off centre and lopsided: a ball far from the origin with a slab beside it, one file.
      // x from 6 to 9.1 (3.1 units: size 3.1 keeps the file's scale), y 2 and z 3 units.
      [s.sphere(1, 12, 16, [7, -3, 2]) + s.box(1, 0.2, 3, 2, [8.6, -3, 2]).replace(/^f (\d+) (\d+) (\d+)$/gm,
        (_, a, b, c) => `f ${+a + 2 + 11 * 16} ${+b + 2 + 11 * 16} ${+c + 2 + 11 * 16}`), { name: 'lopsided.obj', spheres: 6, size: 3.1 }],
      ['this is not a mesh', { name: 'junk.obj' }],
      [s.box(1, 1, 1, 1), { name: 'box.obj', density: 5 }],
      [s.box(1, 1, 1, 1), { name: 'box.obj', spheres: 65 }],
      [s.box(1, 1, 1, 1), { name: 'box.obj', size: '2' }],
      ['v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n', { name: 'flat.obj' }],
    ];
    for (const [text, opts] of cases) {
      const made = window.workersMade;
      const worker = await window.load(text, opts, true);
      const usedWorker = window.workersMade - made;
      const place = () => { p.add({ kind: 'mesh', x: 0 }); const b = p.bodies(); return b[b.length - 1]; };
      const bodyWorker = typeof worker === 'object' ? place() : null;
      const onPage = await window.load(text, opts, false);
      const bodyPage = typeof onPage === 'object' ? place() : null;
      const pick = (b) => b && { mass: b.mass, spheres: b.spheres, y: b.y };
      out.push({ name: opts.name, worker, onPage, usedWorker, bodyWorker: pick(bodyWorker), bodyPage: pick(bodyPage) });
    }
    return out;
  });
  for (const c of r) {
    assert.equal(c.usedWorker, 1, `${c.name}: loaded in a worker`);
    assert.deepEqual(c.worker, c.onPage, `${c.name}: the same report or refusal`);
    assert.deepEqual(c.bodyWorker, c.bodyPage, `${c.name}: the same body placed`);
  }
  const [box, ball, lop, junk, light, many, text, flat] = r.map((c) => c.worker);
  t.diagnostic('refusals: ' + [junk, light, many, text, flat].join(' | '));
  // The box: 2 x 1 x 0.5 scaled to a 1 m largest extent, 1 x 0.5 x 0.25 = 0.125 m^3; 800 kg/m^3.
  assert.equal(box.triangles, 12 * 16);
  assert.equal(box.closed, true);
  assert.ok(Math.abs(box.volume - 0.125) < 1e-6, `box volume ${box.volume}`);
  assert.ok(Math.abs(box.mass - 100) < 1e-3, `box mass ${box.mass}`);
  // The ball: 0.5 m across, a polyhedron a little inside the sphere of 0.25 m.
  const sphereVolume = 4 / 3 * Math.PI * 0.25 ** 3;
  assert.equal(ball.triangles, 2 * 32 * 23);
  assert.ok(ball.volume < sphereVolume && ball.volume > 0.97 * sphereVolume, `ball volume ${ball.volume}`);
  assert.ok(ball.spheres >= 1 && ball.spheres <= 12);
  assert.ok(ball.coverage > 0.5 && ball.coverage <= 1, `coverage ${ball.coverage}`);
  // Lopsided: two closed parts at the file's scale, a coarse ball of radius 1 and a 0.6 m^3 slab.
  assert.equal(lop.triangles, 2 * 16 * 11 + 12 * 4);
  assert.ok(lop.volume > 0.9 * 4 / 3 * Math.PI + 0.6 && lop.volume < 4 / 3 * Math.PI + 0.6, `lopsided volume ${lop.volume}`);
  assert.ok(lop.spheres >= 1 && lop.spheres <= 6);
  assert.equal(junk, 'RangeError: junk.obj: the file holds no triangles');
  assert.equal(light, "RangeError: density: '5' is out of range [10, 20000] kg/m^3");
  assert.equal(many, "RangeError: sphereCount: '65' is out of range [1, 64] (an integer)");
  assert.equal(text, "RangeError: meshSize: a string ('2') is not a number; range [0.01, 100] m");
  assert.equal(flat, 'RangeError: flat.obj: degenerate: the mesh encloses no volume (0 m^3 at size 1 m)');
  assert.deepEqual(problems(console), []);
});

test('under a policy without worker-src blob: the mesh still loads, on the page; with it, in the worker', async (t) => {
  const strict = await serve({ csp: STRICT_CSP });
  const open = await serve({ csp: STRICT_CSP + '; worker-src blob:' });
  try {
    const results = [];
    for (const server of [strict, open]) {
      const { page, console } = await openUrl(browser, server.url('/index.html?backend=cpu&grid=64'), { init: pageTools, viewport: { width: 480, height: 320 } });
      await page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
      const r = await page.evaluate(async () => {
        window.playground.pause();
        const first = await window.load(window.shapes.box(1, 1, 1, 3), { name: 'cube.obj' }, true);
        const second = await window.load(window.shapes.box(1, 1, 1, 3), { name: 'cube.obj' }, true);
        const refused = await window.load('nothing here', { name: 'junk.obj' }, true);
        return { first, second, refused, made: window.workersMade, violations: window.violations };
      });
      results.push(Object.assign(r, { console }));
      t.diagnostic(JSON.stringify({ made: r.made, violations: r.violations, console: problems(console) }));
    }
    const [fallback, worker] = results;
    for (const r of results) {
      assert.equal(typeof r.first, 'object', String(r.first));
      assert.equal(r.first.triangles, 108);
      assert.ok(Math.abs(r.first.volume - 1) < 1e-6);
      assert.deepEqual(r.second, r.first);
      assert.match(r.refused, /^RangeError: junk\.obj: /);
    }
    // NOTE: Chromium makes the Worker object and refuses its script after: one try, then the
    // page's core parses every file.
    assert.equal(fallback.made, 1, 'one worker tried, none after it was refused');
    assert.deepEqual(fallback.violations, ['worker-src'], 'the policy refused it once, and it was not asked again');
    assert.equal(worker.made, 3, 'one worker a file');
    assert.deepEqual(worker.violations, []);
    assert.equal(worker.refused, fallback.refused, 'the same refusal');
    assert.deepEqual(problems(worker.console), []);
    // The one console line is the browser's own report of the refused worker.
    assert.ok(problems(fallback.console).every((m) => /worker|Content Security Policy/i.test(m.text)), JSON.stringify(problems(fallback.console)));
  } finally {
    await strict.close();
    await open.close();
  }
});

test('the offline file, opened from file://, loads a mesh in a worker too', async () => {
  const offline = pathToFileURL(path.join(webDir, 'sumyeon-offline.html')).href;
  const { page, console } = await openUrl(browser, offline + '?backend=cpu&grid=64', { init: pageTools, viewport: { width: 480, height: 320 } });
  await page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
  const r = await page.evaluate(async () => {
    window.playground.pause();
    const report = await window.load(window.shapes.box(1, 2, 1, 2), { name: 'tall.obj', density: 250 }, true);
    return { report, made: window.workersMade, refused: Boolean(window.Sumyeon.registry.meshWorkerRefused) };
  });
  assert.equal(r.made, 1);
  assert.equal(r.refused, false);
  assert.equal(r.report.triangles, 48);
  assert.ok(Math.abs(r.report.volume - 0.25) < 1e-6, `volume ${r.report.volume}`);  // 0.5 x 1 x 0.5
  assert.ok(Math.abs(r.report.mass - 62.5) < 1e-3, `mass ${r.report.mass}`);
  assert.deepEqual(problems(console), []);
});
