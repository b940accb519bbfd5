// Issue 22: the wave lab in the page. A gallery setup by URL (the URL's own parameters win),
// a bad setup refused with its field named and nothing changed, the share link carrying the
// lab's items to a fresh page, and a wall that lets nothing through in the WASM core too.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(async () => { await closeLeftovers(); });
after(async () => { await browser.close(); });

test('?setup=double-slit opens the gallery setup, the URL\'s grid winning over its own', async () => {
  const { page, console } = await openPage(browser, '?setup=double-slit&grid=128&backend=cpu&caustics=off');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.step(200);
    const h = p.heights(), n = p.get().grid, row = (z) => Math.round((z + 10) / 20 * (n - 1));
    let beyond = 0;  // past the barrier (z = -6): the waves that came through the slits
    for (let r = row(-5); r <= row(4); r++) for (let c = 0; c < n; c++) beyond = Math.max(beyond, Math.abs(h[r * n + c]));
    return { lab: p.lab(), grid: n, dp: p.get().dp, setups: p.setups().length, names: p.setups().map((g) => g.name), beyond,
      messages: p.messages.slice() };
  });
  assert.equal(r.grid, 128);
  assert.equal(r.dp, 1);
  assert.deepEqual(r.lab.map((it) => it.kind), ['lineSource', 'slits']);
  assert.equal(r.lab[1].n, 2);
  assert.ok(r.setups >= 20, `${r.setups} setups`);
  for (const name of ['one-source', 'two-sources', 'single-slit', 'double-slit', 'triple-slit', 'wall-reflection',
    'standing-waves', 'refraction', 'total-internal-reflection', 'lens', 'prism', 'ramp', 'doppler', 'beats',
    'pulse-in-box', 'cannon', 'fish']) assert.ok(r.names.includes(name), name);
  assert.ok(r.beyond > 1e-3, `waves past the slits: ${r.beyond}`);
  assert.deepEqual(r.messages, []);
  assert.deepEqual(problems(console), []);
});

test('a bad setup names its field and changes nothing; a wall lets nothing through', async () => {
  const { page } = await openPage(browser, '?backend=cpu&grid=96&size=12&dp=1&caustics=off');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    const id = p.wall({ x0: -6, z0: 0, x1: 6, z1: 0 });
    p.source({ x: 0, z: -3, f: 2, a: 0.05 });
    const before = { lab: JSON.stringify(p.lab()), get: JSON.stringify(p.get()) };
    const errors = [];
    for (const bad of ['nope', '{"do": [{"action": "wall", "x0": 1}]}', '{"params": {"dp": 3}}', '{"do": [', { probes: [[0, 99]] }]) {
      try { p.setup(bad); errors.push('accepted'); } catch (e) { errors.push(e.name + ': ' + e.message); }
    }
    const after = { lab: JSON.stringify(p.lab()), get: JSON.stringify(p.get()) };
    p.step(150);
    const h = p.heights(), n = 96;
    let near = 0, far = 0;
    for (let row = 0; row < n; row++) for (let c = 0; c < n; c++) {
      const z = -6 + row * 12 / (n - 1);
      if (z < -0.5) near = Math.max(near, Math.abs(h[row * n + c]));
      if (z > 0.3) far = Math.max(far, Math.abs(h[row * n + c]));
    }
    return { id, errors, same: before.lab === after.lab && before.get === after.get, near, far };
  });
  assert.equal(r.id, 0);
  assert.match(r.errors[0], /^RangeError: setup: 'nope' is not a setup of the gallery \(one-source, /);
  assert.equal(r.errors[1], 'RangeError: setup: do[0] (wall): z0: missing (wall takes x0,z0,x1,z1,t)');
  assert.match(r.errors[2], /^RangeError: setup: params\.dp: /);
  assert.match(r.errors[3], /^RangeError: setup: not JSON: /);
  assert.match(r.errors[4], /^RangeError: setup: probes\[0\]: 99 is off the water \[-10, 10\] m/);  // the setup's own size: 20 m, its default
  assert.ok(r.same, 'a refused setup changes nothing');
  assert.ok(r.near > 1e-3, `the source's side moves: ${r.near}`);
  assert.equal(r.far, 0, 'nothing gets past the wall');
});

test('the share link carries the lab to a fresh page, and setupText() reads back as the same scene', async () => {
  const first = await openPage(browser, '?backend=cpu&grid=96&size=12&dp=1&caustics=off');
  const made = await first.page.evaluate(() => {
    const p = window.playground;
    p.slits({ x0: -6, z0: 1, x1: 6, z1: 1, n: 3, w: 0.4, d: 1.5 });
    p.medium({ shape: 'lens', x: 2, z: 3, r: 1.5, w: 1, s: 0.6 });
    p.source({ x: -1, z: -3, f: 1.5, wave: 'packet', vx: 0.5 });
    return { link: p.shareLink('https://example.org/sumyeon/index.html'), lab: p.lab(), text: p.setupText() };
  });
  const query = new URL(made.link).search;
  assert.match(query, /[?&]lab=/);
  const second = await openPage(browser, query);
  const lab = await second.page.evaluate(() => window.playground.lab());
  assert.deepEqual(lab, made.lab);
  const third = await openPage(browser, '?backend=cpu&caustics=off');
  const again = await third.page.evaluate((text) => { const p = window.playground; p.setup(text); return { lab: p.lab(), grid: p.get().grid, size: p.get().size }; }, made.text);
  assert.deepEqual(again.lab, made.lab);
  assert.equal(again.grid, 96);
  assert.equal(again.size, 12);
});

test('the panel\'s Wave lab group opens a gallery setup by its title, in Korean too, and clears it', async () => {
  for (const lang of ['en', 'ko']) {
    const { page, console } = await openPage(browser, `?backend=cpu&grid=96&caustics=off&lang=${lang}`);
    await page.click('#group-waveLab summary');
    const titles = await page.$$eval('#lab-setup option', (os) => os.map((o) => o.textContent));
    await page.selectOption('#lab-setup', 'lens');
    const about = await page.textContent('#lab-about');
    await page.click('#lab-open');
    const opened = await page.evaluate(() => ({ lab: window.playground.lab().map((i) => i.kind + (i.shape ? ':' + i.shape : '')), dp: window.playground.get().dp }));
    await page.click('#lab-clear');
    const cleared = await page.evaluate(() => window.playground.lab().length);
    const gallery = await page.evaluate(() => window.playground.setups());
    const lens = gallery.find((g) => g.name === 'lens');
    assert.equal(titles.length, gallery.length);
    assert.ok(titles.includes(lang === 'ko' ? lens.titleKo : lens.title), titles.join(', '));
    assert.equal(about, lang === 'ko' ? lens.aboutKo : lens.about);
    assert.deepEqual(opened.lab, ['lineSource', 'medium:lens']);
    assert.equal(opened.dp, 1);
    assert.equal(cleared, 0);
    assert.deepEqual(problems(console), []);
  }
});
