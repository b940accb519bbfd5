// Issue 11 item 3: the cross-section reads only its line. line({row}), line({column}) must be
// the same floats as that row / column of heights(); line({x0, z0, x1, z1, samples}) the
// bilinear mix of heights() at each point (computed here, in the page, from the full field
// with section_plot's old formula); lineAsync() the same a few frames later; on both backends,
// several grids, lines at the edges and off the square.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// In the page: a field with waves everywhere (two drops, some steps), then every check.
async function compareLines(page, backend, grid, snapshot) {
  return page.evaluate(({ backend, grid, snapshot }) => {
    const p = window.playground;
    p.pause();
    p.set({ backend, grid, sponge: 4, snapshot });
    p.reset();
    p.drop({ x: 1, z: -1, radius: 0.4 });
    p.drop({ x: -p.get().size / 2 + 0.5, z: p.get().size / 2 - 0.7, radius: 0.3 });
    p.step(60);
    const h = p.heights(), n = p.get().grid, size = p.get().size;
    const out = { backend: p.stats().backend, n, bad: [] };
    const same = (what, a, b) => {
      if (a.length !== b.length) { out.bad.push(what + ': length ' + a.length + ' vs ' + b.length); return; }
      for (let k = 0; k < a.length; ++k) {
        const x = a[k], y = b[k];
        if (!(Object.is(x, y) || x === y)) { out.bad.push(what + ' [' + k + ']: ' + x + ' vs ' + y); return; }
      }
    };
    let peak = 0;
    for (const v of h) peak = Math.max(peak, Math.abs(v));
    out.peak = peak;
    for (const r of [0, 1, n >> 1, n - 2, n - 1]) {
      same('row ' + r, p.line({ row: r }), h.subarray(r * n, r * n + n));
      const col = new Float32Array(n);
      for (let k = 0; k < n; ++k) col[k] = h[k * n + r];
      same('column ' + r, p.line({ column: r }), col);
    }
    // The reference: the old section_plot sample(), in doubles, from the whole field.
    const sample = (x, z) => {
      const fx = (x / size + 0.5) * (n - 1), fz = (z / size + 0.5) * (n - 1);
      if (fx < 0 || fz < 0 || fx > n - 1 || fz > n - 1) return NaN;
      const i = Math.min(Math.floor(fx), n - 2), j = Math.min(Math.floor(fz), n - 2);
      const u = fx - i, v = fz - j, at = (a, b) => h[b * n + a];
      return (at(i, j) * (1 - u) + at(i + 1, j) * u) * (1 - v) + (at(i, j + 1) * (1 - u) + at(i + 1, j + 1) * u) * v;
    };
    const L = size / 2;
    const segments = [
      [-L, -L, L, L, 241],          // the diagonal, corner to corner (both ends on the last cell)
      [L, -L, -L, L, 97],           // the other one
      [-L, 0.3, L, 0.3, n],         // along x, between rows
      [0.77, -L - 1, 0.77, L + 1, 300],  // along z, both ends off the square
      [1, -1, 1, -1, 1],            // one point
      [-3 * L, 0, -2 * L, 0, 5],    // wholly off the square: all NaN
    ];
    for (const [x0, z0, x1, z1, samples] of segments) {
      const got = p.line({ x0, z0, x1, z1, samples });
      const want = new Float64Array(samples);
      for (let k = 0; k < samples; ++k) {
        const t = samples === 1 ? 0 : k / (samples - 1);
        want[k] = sample(x0 + (x1 - x0) * t, z0 + (z1 - z0) * t);
      }
      same('segment ' + [x0, z0, x1, z1, samples].join(','), got, want);
    }
    return out;
  }, { backend, grid, snapshot });
}

// NOTE: snapshot=read keeps the GPU's own async line read; with the snapshot's CPU copy
// (snapshot=mirror, auto on a software rasteriser) lineAsync() answers from the copy.
for (const [backend, snapshot] of [['gpu', 'read'], ['cpu', 'auto'], ['gpu', 'mirror']]) {
  const label = backend === 'gpu' ? `gpu, snapshot=${snapshot}` : backend;
  test(`${label}: line() is that line of heights(), rows, columns and segments, grids 64, 101, 256`, async () => {
    const { page, console } = await openPage(browser, '?grid=64&sponge=4');
    for (const grid of [64, 101, 256]) {
      const r = await compareLines(page, backend, grid, snapshot);
      assert.equal(r.backend, backend);
      assert.equal(r.n, grid);
      assert.ok(r.peak > 1e-3, `waves to compare (peak ${r.peak})`);
      assert.deepEqual(r.bad, [], `${backend} grid ${grid}`);
    }
    assert.deepEqual(problems(console), []);
    await page.context().close();
  });

  test(`${label}: lineAsync() delivers the same line within a few frames, while the water runs`, async () => {
    const { page, console } = await openPage(browser, '?grid=128&sponge=4');
    const r = await page.evaluate(async ({ backend, snapshot }) => {
      const p = window.playground;
      p.pause();
      p.set({ backend, snapshot });
      p.reset();
      p.drop({ x: 0.5, z: 0.5, radius: 0.5 });
      p.step(40);
      const spec = { x0: -3, z0: -4, x1: 4, z1: 3.5, samples: 241 };
      const want = p.line(spec), wantRow = p.line({ row: 70 });
      const got = await p.lineAsync(spec);
      const frames = p.lineFrames;
      const gotRow = await p.lineAsync({ row: 70 });
      // Running: the answer is the state of its request, and it still comes within a few frames.
      p.resume();
      const frames2 = [];
      for (let k = 0; k < 5; ++k) { await p.lineAsync({ column: 3 }); frames2.push(p.lineFrames); }
      p.pause();
      // From the CPU copy: the GPU's water to float32 rounding (1e-5 of the peak), not its floats.
      let peak = 0;
      for (const v of p.heights()) peak = Math.max(peak, Math.abs(v));
      const tol = snapshot === 'mirror' ? 1e-5 * peak : 0;
      const close = (a, b) => Object.is(a, b) || Math.abs(a - b) <= tol;
      let diff = 0;
      for (let k = 0; k < want.length; ++k) if (!close(want[k], got[k])) diff++;
      for (let k = 0; k < wantRow.length; ++k) if (!close(wantRow[k], gotRow[k])) diff++;
      return { diff, frames, frames2, peak, kinds: [got.constructor.name, gotRow.constructor.name], backend: p.stats().backend,
        source: p.memory().snapshotSource };
    }, { backend, snapshot });
    assert.equal(r.backend, backend);
    assert.equal(r.source, backend === 'cpu' ? '' : snapshot);
    assert.ok(r.peak > 1e-3, `waves to compare (peak ${r.peak})`);
    assert.equal(r.diff, 0, 'the async line equals line() of the same state');
    assert.deepEqual(r.kinds, ['Float64Array', 'Float32Array']);
    for (const f of [r.frames, ...r.frames2]) assert.ok(f <= 4, `delivered after ${f} frames (${JSON.stringify(r)})`);
    if (snapshot === 'read') assert.ok(Math.max(r.frames, ...r.frames2) >= 1, 'the GPU answer waits for its fence (a frame at least)');
    else assert.deepEqual([r.frames, ...r.frames2], [0, 0, 0, 0, 0, 0], 'the copy (or the cpu water) answers at once');
    assert.deepEqual(problems(console), []);
    await page.context().close();
  });
}

test('line(): bad specs are refused with the parameter and its range', async () => {
  const { page } = await openPage(browser, '?grid=64&sponge=4');
  const errors = await page.evaluate(() => {
    const p = window.playground, out = [];
    const specs = [{ row: 64 }, { column: -1 }, { row: 1.5 }, { x0: 0, z0: 0, x1: 1, z1: 1, samples: 0 },
      { x0: 0, z0: 0, x1: 1, z1: 1, samples: 9000 }, { x0: NaN, z0: 0, x1: 1, z1: 1, samples: 3 },
      { x0: 0, z0: 0, x1: 1, samples: 3 }, { row: 1, column: 2 }, null];
    for (const s of specs) { try { p.line(s); out.push('accepted'); } catch (e) { out.push(e.name + ': ' + e.message); } }
    return out;
  });
  assert.match(errors[0], /RangeError: line: row '64' is out of range: an integer in \[0, 63\]/);
  assert.match(errors[1], /RangeError: line: column '-1' is out of range: an integer in \[0, 63\]/);
  assert.match(errors[2], /RangeError: line: row 1\.5 .*is not an integer/);
  assert.match(errors[3], /RangeError: line: samples '0' is out of range: an integer in \[1, 8192\]/);
  assert.match(errors[4], /samples '9000' is out of range/);
  assert.match(errors[5], /x0 NaN.* is not a finite number/);
  assert.match(errors[6], /z1 is missing/);
  assert.match(errors[7], /'row' is not row, column|'column' is not|is missing/);
  assert.match(errors[8], /TypeError: line: expected/);
  await page.context().close();
});
