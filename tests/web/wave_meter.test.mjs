// Issue 22 item 4: probes, the wave meter and the stopwatch in the page. Probes through the
// API and the embed protocol with the table's refusals; a source of known frequency seen by a
// probe with the period 1/f (zero crossings, the test's own count); the cpu and gpu backends'
// series equal at every step; the CSV and the data table against the series; the stopwatch's
// reading against steps x dt, still while paused; the words in Korean; a probe's pin in the 3D view.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { launch, openPage, problems, closeLeftovers, openPlayerHost } from './page_helpers.mjs';

let browser;
const contexts = new Set();
before(async () => { browser = await launch(); });
afterEach(async () => {
  for (const c of contexts) await c.close();
  contexts.clear();
  await closeLeftovers();
});
after(async () => { await browser.close(); });

const QUERY = 'grid=64&size=20&sponge=8&dp=1&caustics=off';
const F = 0.8;  // Hz

// A source at (-3, 0) of F Hz and two probes 4 and 6 m from it, run `steps` steps, paused.
function runSource(f, steps) {
  const p = window.playground;
  p.pause();
  p.reset();
  p.clearLab();
  p.clearProbes();
  p.source({ x: -3, z: 0, f, a: 0.02 });
  const ids = [p.probe({ x: 1.03, z: 0.37 }), p.probe({ x: -3.21, z: 6.02 })];
  for (let left = steps; left > 0; left -= 400) p.step(Math.min(400, left));
  return ids;
}

// Upward zero crossings (linear between samples) of h against t after `from` seconds: the
// mean period between them.
function period(t, h, from) {
  const ups = [];
  for (let i = 1; i < t.length; ++i) {
    if (t[i] < from || !(h[i - 1] < 0 && h[i] >= 0)) continue;
    ups.push(t[i - 1] + (t[i] - t[i - 1]) * (-h[i - 1] / (h[i] - h[i - 1])));
  }
  return { ups: ups.length, period: (ups[ups.length - 1] - ups[0]) / (ups.length - 1) };
}

test('probes through the API: ids, heights, refusals in the table\'s words; a source of f Hz gives the period 1/f', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&' + QUERY);
  const r = await page.evaluate(`(() => {
    const p = window.playground, ids = (${runSource})(${F}, 600), out = { ids, dt: p.get().dt };
    out.probes = p.probes();
    const s = p.probeSeries();
    out.t = Array.from(s.t);
    out.h = s.series.map((q) => Array.from(q.h));
    out.field = Array.from(p.heights());
    const errors = [];
    for (let k = 0; k < 6; ++k) p.probe({ x: k, z: -5 });
    for (const bad of [{ x: 0, z: 0 }, { x: 11, z: 0 }, { x: 0 }, { x: 0, z: 0, y: 1 }]) {
      try { p.probe(bad); errors.push('accepted'); } catch (e) { errors.push(e.name + ': ' + e.message); }
    }
    try { p.removeProbe(99); } catch (e) { errors.push(e.message); }
    out.count = p.probes().length;
    p.removeProbe(ids[0]);
    out.after = p.probes().map((q) => q.id);
    out.errors = errors;
    return out;
  })()`);
  assert.deepEqual(r.ids, [0, 1]);
  assert.equal(r.probes.length, 2);
  assert.deepEqual(r.probes.map((q) => [q.id, q.x, q.z]), [[0, 1.03, 0.37], [1, -3.21, 6.02]]);
  // Every step recorded, t = step x dt.
  assert.equal(r.t.length, 600);
  for (let i = 0; i < 600; i += 97) assert.ok(Math.abs(r.t[i] - (i + 1) * r.dt) < 1e-12, `t[${i}] ${r.t[i]}`);
  // The newest sample is the field now, bilinear by hand at (1.03, 0.37).
  const n = 64, cell = 20 / 63, gx = (1.03 + 10) / cell, gz = (0.37 + 10) / cell, i = Math.floor(gx), j = Math.floor(gz);
  const u = gx - i, v = gz - j, at = (c, rr) => r.field[rr * n + c];
  const hand = at(i, j) * (1 - u) * (1 - v) + at(i + 1, j) * u * (1 - v) + at(i, j + 1) * (1 - u) * v + at(i + 1, j + 1) * u * v;
  assert.ok(Math.abs(r.probes[0].h - hand) < 1e-7, `probe ${r.probes[0].h} vs by hand ${hand}`);
  assert.equal(r.h[0][599], r.probes[0].h);
  // The period at both probes, after the front has passed (4 s on).
  for (const k of [0, 1]) {
    const { ups, period: T } = period(r.t, r.h[k], 4);
    assert.ok(ups >= 4, `probe ${k}: ${ups} crossings`);
    assert.ok(Math.abs(T * F - 1) < 0.03, `probe ${k}: period ${T} s against 1/f ${1 / F} s`);
    globalThis.console.log(`[measured] probe ${k}: ${ups} upward crossings, period ${T.toFixed(4)} s, 1/f ${(1 / F).toFixed(4)} s`);
  }
  assert.equal(r.count, 8);
  assert.deepEqual(r.errors, [
    'RangeError: probe: at most 8 probes at once; remove one first',
    "RangeError: x: '11' is out of range [-10, 10] m",
    'RangeError: z: missing (probe takes x, z)',
    "RangeError: 'y' is not a known key; known: x, z",
    'id: 99 is not a probe']);
  assert.deepEqual(r.after, [1, 2, 3, 4, 5, 6, 7]);
  assert.deepEqual(problems(console), []);
});

test('the cpu and gpu backends record the same series, every step', async () => {
  const { page } = await openPage(browser, '?backend=gpu&' + QUERY);
  assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
  await page.evaluate(`(${runSource})(${F}, 500)`);
  // The gpu's rows come back behind a fence, a frame or two later: wait for them.
  await page.waitForFunction(() => window.playground.probeSeries().t.length === 500, null, { timeout: 30000 });
  const gpu = await page.evaluate(() => { const s = window.playground.probeSeries(); return { t: Array.from(s.t), h: s.series.map((q) => Array.from(q.h)) }; });
  const cpu = await page.evaluate(`(() => { window.playground.set({ backend: 'cpu' }); (${runSource})(${F}, 500);
    const s = window.playground.probeSeries(); return { backend: window.playground.stats().backend, t: Array.from(s.t), h: s.series.map((q) => Array.from(q.h)) }; })()`);
  assert.equal(cpu.backend, 'cpu');
  assert.deepEqual(gpu.t, cpu.t);
  let worst = 0, peak = 0;
  for (const k of [0, 1]) for (let i = 0; i < 500; ++i) {
    worst = Math.max(worst, Math.abs(gpu.h[k][i] - cpu.h[k][i]));
    peak = Math.max(peak, Math.abs(cpu.h[k][i]));
  }
  globalThis.console.log(`[measured] gpu vs cpu over 500 steps: worst ${worst} m, peak ${peak.toFixed(5)} m`);
  assert.ok(peak > 1e-3, `the wave reached the probes: ${peak}`);
  assert.ok(worst <= 1e-6 * peak, `gpu vs cpu: worst ${worst} m of ${peak} m`);
});

test('probeCSV: the header names each probe, a row a step equal to the series', async () => {
  const { page } = await openPage(browser, '?backend=cpu&' + QUERY);
  const r = await page.evaluate(`(() => { (${runSource})(${F}, 120); const p = window.playground;
    const s = p.probeSeries(); return { csv: p.probeCSV(), t: Array.from(s.t), h: s.series.map((q) => Array.from(q.h)) }; })()`);
  const lines = r.csv.trimEnd().split('\n');
  assert.equal(lines[0], 't,probe_0_x1.03_z0.37,probe_1_x-3.21_z6.02');
  assert.equal(lines.length, 121);
  for (const i of [0, 59, 119]) {
    const cells = lines[i + 1].split(',').map(Number);
    assert.equal(cells[0], r.t[i]);
    assert.equal(cells[1], r.h[0][i]);
    assert.equal(cells[2], r.h[1][i]);
  }
});

// The embed player at https://player.example inside a host page at https://a.example, as
// tests/web/actions.test.mjs opens it.
async function openPlayer() { return openPlayerHost(browser, 'backend=cpu&' + QUERY, contexts); }

test('the embed protocol places, reads and removes probes', async () => {
  const page = await openPlayer();
  const calls = [['pause', []], ['probe', [{ x: 1.5, z: -2 }]], ['probe', [{ x: 30, z: 0 }]], ['dent', [{ depth: 0.1 }]],
    ['step', [30]], ['probes', []], ['probeSeries', []], ['probeCSV', []], ['removeProbe', [0]], ['probes', []]];
  const replies = await page.evaluate(async (calls) => {
    const out = [];
    for (let k = 0; k < calls.length; ++k) {
      window.send({ type: 'sumyeon:' + calls[k][0], id: 100 + k, args: calls[k][1] });
      const t = Date.now();
      let reply;
      while (!(reply = window.received.find((m) => m && m.id === 100 + k)) && Date.now() - t < 20000) await new Promise((r) => setTimeout(r, 20));
      out.push(reply);
    }
    return out;
  }, calls);
  assert.deepEqual(replies.map((r) => r && r.ok), [true, true, false, true, true, true, true, true, true, true]);
  assert.equal(replies[1].value, 0);
  assert.equal(replies[2].error, "x: '30' is out of range [-10, 10] m");
  const probes = replies[5].value;
  assert.equal(probes.length, 1);
  assert.deepEqual([probes[0].id, probes[0].x, probes[0].z], [0, 1.5, -2]);
  assert.ok(Number.isFinite(probes[0].h) && probes[0].h !== 0, `h ${probes[0].h}`);
  const series = replies[6].value;
  assert.equal(Object.keys(series.t).length || series.t.length, 30);
  assert.ok(replies[7].value.startsWith('t,probe_0_x1.5_z-2\n'), replies[7].value.slice(0, 60));
  assert.equal(replies[7].value.trimEnd().split('\n').length, 31);
  assert.deepEqual(replies[9].value, []);
});

test('the panel: the meter\'s list, remove buttons, the data table; the stopwatch counts steps x dt and not while paused', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&' + QUERY);
  await page.click('#group-waveLab summary');
  await page.evaluate(`(${runSource})(${F}, 240)`);
  await page.waitForFunction(() => document.querySelectorAll('#meter-probes li').length === 2, null, { timeout: 10000 });
  // The table: a caption, a header a column, rows of the plot's window against the series.
  await page.click('#meter-table');
  const table = await page.evaluate(() => {
    const tbl = document.querySelector('#meter-table-holder table'), s = window.playground.probeSeries();
    const rows = [...tbl.querySelectorAll('tbody tr')].map((tr) => [...tr.children].map((c) => c.textContent));
    return { caption: tbl.querySelector('caption').textContent, heads: [...tbl.querySelectorAll('thead th')].map((th) => th.getAttribute('scope') + ':' + th.textContent),
      rows, last: [s.t[s.t.length - 1], s.series[0].h[s.t.length - 1], s.series[1].h[s.t.length - 1]],
      expanded: document.querySelector('#meter-table').getAttribute('aria-expanded') };
  });
  assert.equal(table.caption, 'Recent heights at the probes (mm) against simulated time (s)');
  assert.deepEqual(table.heads, ['col:Time (s)', 'col:Probe 1 (mm)', 'col:Probe 2 (mm)']);
  assert.ok(table.rows.length >= 40 && table.rows.length <= 50, `${table.rows.length} rows`);
  assert.deepEqual(table.rows[table.rows.length - 1], [table.last[0].toFixed(3), (table.last[1] * 1000).toFixed(3), (table.last[2] * 1000).toFixed(3)]);
  assert.equal(table.expanded, 'true');
  // A remove button takes its probe away.
  await page.click('#meter-probes li[data-probe="0"] button');
  assert.deepEqual(await page.evaluate(() => window.playground.probes().map((q) => q.id)), [1]);
  // The stopwatch: started while paused, 90 steps of p.step (many in one frame), then frames.
  const dt = await page.evaluate(() => window.playground.get().dt);
  await page.click('#watch-start');
  await page.evaluate(() => window.playground.step(90));
  const frames = (k) => page.evaluate((k) => new Promise((resolve) => { let n = 0; const off = window.playground.onFrame(() => { if (++n >= k) { off(); resolve(); } }); }), k);
  await frames(10);
  const paused = await page.evaluate(() => document.querySelector('#meter').stopwatch.seconds());
  assert.ok(Math.abs(paused - 90 * dt) < 1e-9, `after p.step(90): ${paused} s, 90 dt = ${90 * dt}`);
  await page.waitForFunction((s) => document.querySelector('#watch-time').textContent === s, (90 * dt).toFixed(2) + ' s', { timeout: 5000 });
  // Running: whatever steps the frames take, the reading is their count x dt.
  const s0 = await page.evaluate(() => window.playground.stats().steps);
  await page.evaluate(() => window.playground.resume());
  await page.waitForFunction((s) => window.playground.stats().steps >= s + 45, s0, { timeout: 30000 });
  const run = await page.evaluate(() => { const p = window.playground; p.pause(); p.step(7); return { steps: p.stats().steps, s: document.querySelector('#meter').stopwatch.seconds() }; });
  assert.ok(Math.abs(run.s - (90 + run.steps - s0) * dt) < 1e-9, `${run.s} s for ${90 + run.steps - s0} steps`);
  await page.click('#watch-start');  // stopped: steps no longer count
  await page.evaluate(() => window.playground.step(20));
  assert.ok(Math.abs(await page.evaluate(() => document.querySelector('#meter').stopwatch.seconds()) - run.s) < 1e-12);
  await page.click('#watch-lap');
  assert.equal(await page.textContent('#watch-laps li'), 'Lap 1: ' + run.s.toFixed(2) + ' s');
  await page.click('#watch-reset');
  assert.equal(await page.evaluate(() => document.querySelector('#meter').stopwatch.seconds()), 0);
  assert.deepEqual(problems(console), []);
});

test('a setup\'s probes open with it and setupText() writes them back; the meter in Korean', async () => {
  const { page } = await openPage(browser, '?backend=cpu&setup=one-source&grid=96&lang=ko');
  const r = await page.evaluate(() => {
    const p = window.playground, text = JSON.parse(p.setupText());
    return { probes: p.probes().map((q) => [q.x, q.z]), written: text.probes, gallery: JSON.parse(p.setups().find((g) => g.name === 'one-source').text).probes };
  });
  assert.ok(r.gallery && r.gallery.length > 0);
  assert.deepEqual(r.probes, r.gallery);
  assert.deepEqual(r.written, r.gallery);
  // The share link carries them to a fresh page.
  const link = await page.evaluate(() => window.playground.shareLink());
  const fresh = await openPage(browser, '?' + new URL(link).searchParams.toString());
  assert.deepEqual(await fresh.page.evaluate(() => window.playground.probes().map((q) => [q.x, q.z])), r.gallery);
  await page.click('#group-waveLab summary');
  const words = await page.evaluate(() => [...document.querySelectorAll('#meter h3, #meter button, #meter label')].map((e) => e.textContent || e.getAttribute('aria-label')));
  for (const w of ['파고계', '탐침 추가', 'CSV로 저장', '표로 보기', '초시계 (시뮬레이션 시간)', '시작', '초기화', '구간']) assert.ok(words.includes(w), w + ' in ' + words.join(' | '));
  assert.ok(!words.some((w) => /\b(Probe|Save|Show|Start|Stop|Lap)\b/.test(w)), words.join(' | '));
});

// The view's pink pixels (a probe's pin: its head has the top view's probe colour, shaded:
// about (200, 122, 167) lit, nothing else in the pool is red over green and blue), their count
// and their centre in the canvas.
async function pinkPixels(page) {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const png = PNG.sync.read(await page.locator('#view').screenshot());
  let count = 0, sx = 0, sy = 0;
  for (let y = 0; y < png.height; ++y)
    for (let x = 0; x < png.width; ++x) {
      const i = 4 * (y * png.width + x), r = png.data[i], g = png.data[i + 1], b = png.data[i + 2];
      if (r > 150 && r - g > 50 && b - g > 30 && r > b) { ++count; sx += x; sy += y; }
    }
  return { count, x: sx / count, y: sy / count, width: png.width };
}

test('a probe stands in the 3D view as a pink pin where it measures, and goes with it', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&' + QUERY, { viewport: { width: 800, height: 600 } });
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.reset();
    p.clearProbes();
    p.setCamera({ yaw: 0, pitch: 60, distance: 30 });
    p.step(1);
  });
  const none = await pinkPixels(page);
  await page.evaluate(() => window.playground.probe({ x: -6, z: 0 }));
  const west = await pinkPixels(page);
  await page.evaluate(() => { const p = window.playground; p.clearProbes(); p.probe({ x: 6, z: 0 }); });
  const east = await pinkPixels(page);
  await page.evaluate(() => window.playground.clearProbes());
  const gone = await pinkPixels(page);
  globalThis.console.log(`[measured] pink pixels: none ${none.count}, west ${west.count} at x ${west.x.toFixed(0)}, east ${east.count} at x ${east.x.toFixed(0)}, removed ${gone.count}`);
  assert.equal(none.count, 0, 'nothing pink before a probe');
  assert.ok(west.count > 8 && east.count > 8, `a pin is drawn (${west.count}, ${east.count} pixels)`);
  // 12 m apart on a 20 m pool seen across its width: the pins stand far apart on screen.
  assert.ok(Math.abs(east.x - west.x) > 0.2 * west.width, `the pin is where its probe is (x ${west.x} and ${east.x})`);
  assert.equal(gone.count, 0, 'the pin goes with its probe');
  assert.deepEqual(problems(console), []);
});
