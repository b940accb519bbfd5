// Issue 22 item 8: lecture.html's waves chapter. Each of its four figures (the gallery's
// double slit, refraction, lens and Doppler setups) runs its measurement as the page loads
// and ticks it; here every measured value is checked again against its closed form, worked
// out in this file from the setup's own JSON (p.setups()), not from lecture_waves.js.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openUrl, problems, closeLeftovers, webDir } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// The wavelength (m) of f Hz on kernel 8 at Dp 1: 2 cos(w) = 1.5 cos(k) + 0.5, w = 2 pi f dt,
// k in radians a cell (src/core/README.md, the wave lab: cos w = 0.75 cos k + 0.25).
function wavelength(f, params, dt) {
  const w = 2 * Math.PI * f * dt, k = Math.acos((2 * Math.cos(w) - 0.5) / 1.5);
  return (2 * Math.PI / k) * (params.size / (params.grid - 1));
}
const near = (value, expected, tol, what) =>
  assert.ok(Math.abs(value - expected) <= tol * Math.abs(expected), `${what}: ${value} against ${expected} (within ${100 * tol}%)`);

// NOTE: the page is opened with prefers-reduced-motion: reduce (embedding.test.mjs opens it
// without, and sees every figure animate): the figures still measure, then wait for Play.
test('lecture.html, the waves chapter: the double slit, refraction, the lens and Doppler each measure what theory says', async () => {
  const url = pathToFileURL(path.join(webDir, 'lecture.html')).href;
  const { page, console } = await openUrl(browser, url, { viewport: { width: 1000, height: 800 }, reducedMotion: 'reduce' });
  await page.waitForFunction(() => window.lecture && window.lecture.readyMs !== undefined, null, { timeout: 180000 });
  const got = await page.evaluate(() => {
    const out = {};
    for (const id of ['slits', 'refraction', 'lens', 'doppler']) {
      const f = window.lecture.figures.find((x) => x.id === id), p = f.playgrounds[0];
      out[id] = { error: f.error, numbers: f.numbers.map((n) => ({ label: n.label, value: n.value, ok: n.ok, text: n.text })),
        shown: [...document.querySelectorAll('#' + id + ' .numbers div')].map((d) => d.textContent) };
      out.dt = p.get().dt;
      out.gallery = Object.fromEntries(p.setups().map((g) => [g.name, JSON.parse(g.text)]));
    }
    return out;
  });
  // Reduced motion: once measured, no figure moves by itself; each offers Play.
  const resting = () => page.evaluate(() => window.lecture.figures.map((f) => ({ id: f.id,
    paused: f.playgrounds.every((p) => p.stats().paused), steps: f.playgrounds.map((p) => p.stats().steps),
    button: f.playgrounds.length ? document.querySelector('#' + f.id + ' .buttons button').textContent : 'Play' })));
  const before = await resting();
  await page.evaluate(() => new Promise((resolve) => { let n = 0; const tick = () => (++n < 10 ? requestAnimationFrame(tick) : resolve()); requestAnimationFrame(tick); }));
  const after = await resting();
  assert.ok(before.length >= 13, before.length + ' figures');
  for (const [i, f] of after.entries()) {
    assert.ok(f.paused, f.id + ' is paused under reduced motion');
    assert.equal(f.button, 'Play', f.id);
    assert.deepEqual(f.steps, before[i].steps, f.id + ' takes no steps by itself');
  }
  const setup = (name) => got.gallery[name];
  const act = (name, action) => setup(name).do.find((a) => a.action === action);
  const value = (id, label) => got[id].numbers.find((n) => n.label === label).value;
  for (const id of ['slits', 'refraction', 'lens', 'doppler']) {
    assert.equal(got[id].error, null, id);
    for (const n of got[id].numbers) assert.ok(n.ok, `${id}: ${n.text}`);
    assert.ok(got[id].shown.length > 0 && got[id].shown.every((t) => t.startsWith('✓ ')), `${id}: ${got[id].shown.join(' | ')}`);
    process.stdout.write(`# ${id}: ${got[id].numbers.map((n) => n.text).join('; ')}\n`);
  }

  // The double slit: the first quiet line at d sin(theta) = lambda / 2.
  const slits = act('double-slit', 'slits'), l1 = wavelength(act('double-slit', 'lineSource').f, setup('double-slit').params, got.dt);
  near(value('slits', 'minimum'), 0.5 * l1 / slits.d, 0.05, 'double slit, sin of the first minimum');

  // Refraction: in water of factor s the wavelength is s lambda, sin(theta2) / sin(theta1) = s.
  const medium = act('refraction', 'medium'), l2 = wavelength(act('refraction', 'lineSource').f, setup('refraction').params, got.dt);
  near(value('refraction', 'wavelength'), medium.s * l2, 0.03, 'refraction, wavelength in the medium');
  near(value('refraction', 'snell'), medium.s, 0.05, 'refraction, sin ratio');

  // The lens: the thick lens's back focal distance (faces of radius R, index 1/s); the
  // brightest point on the axis between half of it and it (a wide lens focuses short).
  const lens = act('lens', 'medium'), h = lens.w / 2, R = (lens.r ** 2 + h * h) / lens.w, n = 1 / lens.s;
  const f = 1 / ((n - 1) * (2 / R - ((n - 1) * lens.w) / (n * R * R))), bfd = f * (1 - ((n - 1) * lens.w) / (n * R));
  const focus = value('lens', 'focus');
  assert.ok(focus > 0.5 * bfd && focus < bfd, `lens: brightest at ${focus} m, back focal distance ${bfd} m`);
  assert.ok(value('lens', 'gain') > 2, `lens: the focus gains ${value('lens', 'gain')}`);

  // Doppler: f / (1 - v/c) ahead, f / (1 + v/c) behind, c the phase speed of the source's waves.
  const src = act('doppler', 'source'), c = wavelength(src.f, setup('doppler').params, got.dt) * src.f;
  near(value('doppler', 'ahead'), src.f / (1 - src.vx / c), 0.05, 'Doppler ahead');
  near(value('doppler', 'behind'), src.f / (1 + src.vx / c), 0.05, 'Doppler behind');

  // "Run the measurement" runs it again (the page goes on meanwhile) and ticks the same.
  await page.evaluate(() => document.getElementById('doppler').scrollIntoView({ block: 'center' }));
  // While it measures, no button of the figure can add steps of its own (Play, Step, Again).
  const during = await page.evaluate(() => {
    [...document.querySelectorAll('#doppler .buttons button')].find((b) => b.textContent === 'Run the measurement').click();
    return { measuring: document.querySelector('#doppler .numbers').textContent,
      buttons: [...document.querySelectorAll('#doppler .buttons button')].map((b) => [b.textContent, b.disabled]) };
  });
  assert.match(during.measuring, /Measuring/);
  assert.ok(during.buttons.length >= 4 && during.buttons.every(([, d]) => d), JSON.stringify(during.buttons));
  await page.waitForFunction(() => !document.querySelector('#doppler .buttons button:last-child').disabled &&
    document.querySelectorAll('#doppler .numbers div').length === 2, null, { timeout: 60000 });
  const again = await page.evaluate(() => window.lecture.figures.find((x) => x.id === 'doppler').numbers.map((x) => [x.ok, x.value]));
  assert.ok(again.every(([ok]) => ok), JSON.stringify(again));
  near(again[0][1], src.f / (1 - src.vx / c), 0.05, 'Doppler ahead, run again');
  await page.screenshot({ path: path.join(process.env.SHOT_DIR || '/tmp', 'lecture_waves.png') });
  assert.deepEqual(problems(console), []);
});
