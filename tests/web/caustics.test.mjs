// Issue 11 item 2: the caustics on the pool floor and the underwater view, read from the
// pixels of the view. The floor seen from straight above through flat water is lit evenly
// (caustics on looks like caustics off); after a dent the waves focus the sunlight into bright
// and dark spots (the on - off difference varies far more); under the water the view is
// blue-green; both options toggle at run time and refuse bad values with the standard message.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

const VIEWPORT = { viewport: { width: 480, height: 360 } };

// Two animation frames: whatever was set is drawn.
const drawn = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// The view's pixels (its middle half in each direction: only floor seen through the water
// from above) as {r, g, b, y} arrays, y the luminance.
async function centrePixels(page) {
  await drawn(page);
  const shot = await page.locator('#view').screenshot();
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const x0 = Math.floor(c.width / 4), y0 = Math.floor(c.height / 4), w = Math.floor(c.width / 2), h = Math.floor(c.height / 2);
    const d = ctx.getImageData(x0, y0, w, h).data;
    const r = [], g = [], b = [], y = [];
    for (let i = 0; i < d.length; i += 4) {
      r.push(d[i]); g.push(d[i + 1]); b.push(d[i + 2]);
      y.push(0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2]);
    }
    return { r, g, b, y };
  }, shot.toString('base64'));
}

const mean = (a) => a.reduce((s, v) => s + v, 0) / a.length;
const std = (a) => { const m = mean(a); return Math.sqrt(mean(a.map((v) => (v - m) ** 2))); };

// The caustics' own share of the picture: the luminance with them on less the same frame
// without them (the refraction of the view, the tiles and the grout cancel).
async function causticContrast(page) {
  await page.evaluate(() => window.playground.set({ caustics: 'off' }));
  const off = await centrePixels(page);
  await page.evaluate(() => window.playground.set({ caustics: 'on' }));
  const on = await centrePixels(page);
  const diff = on.y.map((v, i) => v - off.y[i]);
  return { std: std(diff), meanAbs: mean(diff.map(Math.abs)), bright: diff.filter((v) => v > 8).length / diff.length,
    dark: diff.filter((v) => v < -4).length / diff.length };
}

async function floorUnderCamera(page) {
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.reset();
    p.view({ trajectory: false });
    p.setCamera({ yaw: 180, pitch: 85, distance: 14 });  // straight down on its target
  });
}

for (const [name, query, init] of [
  ['cpu backend', '?backend=cpu&grid=64&sponge=8&resolution=1', null],
  ['gpu backend', '?backend=gpu&grid=64&sponge=8&resolution=1', null],
  // No renderable float: the water runs on the CPU and the caustics go into RGBA8.
  ['no float render targets (RGBA8 caustics)', '?grid=64&sponge=8&resolution=1', ['EXT_color_buffer_float', 'EXT_color_buffer_half_float']],
]) {
  test(`caustics, ${name}: even on flat water, bright and dark spots after a dent`, async () => {
    const options = Object.assign({}, VIEWPORT, init ? { init: [hideExtensions, init] } : {});
    const { page, console } = await openPage(browser, query, options);
    assert.equal(await page.evaluate(() => window.playground.get().caustics), 'on', 'caustics are on by default');
    await floorUnderCamera(page);
    const flat = await causticContrast(page);
    // NOTE: under the camera's target (issue 20's default view frames the shot's landing
    // point, not the middle of the pool), 0.8 m deep: since that view a dent of 0.3 m focuses
    // too little here (on - off spread 3.1 with the sun of issue 11, 3.0 with issue 20's,
    // against the 4 asked; 0.8 m: 6.6, bright spots on 4.4% of the pixels).
    await page.evaluate(() => { const p = window.playground, t = p.camera().target; p.dent({ x: t[0], z: t[2], depth: 0.8, radius: 1 }); p.step(15); });
    const waves = await causticContrast(page);
    assert.ok(flat.meanAbs < 1.5 && flat.std < 1.5, `flat water: caustics on looks like off (${JSON.stringify(flat)})`);
    assert.ok(waves.std > 4 * Math.max(flat.std, 1), `after the dent the floor's brightness varies: std ${waves.std.toFixed(2)} against ${flat.std.toFixed(2)} flat`);
    assert.ok(waves.bright > 0.02, `bright spots: ${(100 * waves.bright).toFixed(1)}% of the pixels over +8`);
    assert.ok(waves.dark > 0.02, `dark spots: ${(100 * waves.dark).toFixed(1)}% of the pixels under -4`);
    assert.deepEqual(problems(console), []);
    await page.context().close();
  });
}

// Runs in the page before its scripts (as in fallbacks.test.mjs).
function hideExtensions(names) {
  const proto = WebGL2RenderingContext.prototype;
  const getExtension = proto.getExtension, getSupported = proto.getSupportedExtensions;
  proto.getExtension = function (name) { return names.includes(name) ? null : getExtension.call(this, name); };
  proto.getSupportedExtensions = function () { return (getSupported.call(this) || []).filter((n) => !names.includes(n)); };
}

test('underwater: the camera dips below the surface only with the option on, and the view turns blue-green', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8&resolution=1', VIEWPORT);
  await page.evaluate(() => { const p = window.playground; p.pause(); p.view({ trajectory: false }); });
  const above = await centrePixels(page);
  // Looking up from under the water at a shallow angle: the surface (Snell's window and the
  // mirrored pool beyond it), the walls and the floor, all through the water.
  const cam = await page.evaluate(() => { const p = window.playground; p.setCamera({ yaw: 180, pitch: -20, distance: 6 }); return p.camera(); });
  assert.ok(cam.pitch < -19, `the pitch goes below the horizon (${cam.pitch})`);
  const eyeY = await page.evaluate(() => window.playground.camera().eye[1]);
  assert.ok(eyeY < 0, `the eye is under the water (y ${eyeY.toFixed(2)} m)`);
  const under = await centrePixels(page);
  const tint = (p) => (mean(p.g) + mean(p.b)) / 2 - mean(p.r);
  assert.ok(tint(under) > 40, `under water green-blue exceeds red by ${tint(under).toFixed(1)} of 255`);
  assert.ok(tint(under) > tint(above) + 10, `bluer-greener than the view from above (${tint(under).toFixed(1)} vs ${tint(above).toFixed(1)})`);
  assert.ok(mean(under.b) > mean(under.r) + 30 && mean(under.g) > mean(under.r) + 30, 'both blue and green over red');
  // Caustics toggle under the water too, without errors.
  await page.evaluate(() => window.playground.set({ caustics: 'off' }));
  await centrePixels(page);
  await page.evaluate(() => window.playground.set({ caustics: 'on' }));
  // Off: the view from above only; the camera climbs back to 5 degrees.
  await page.evaluate(() => window.playground.set({ underwater: 'off' }));
  const back = await page.evaluate(() => window.playground.camera());
  assert.ok(Math.abs(back.pitch - 5) < 0.01, `underwater off clamps the pitch to 5 degrees (${back.pitch})`);
  await page.evaluate(() => window.playground.setCamera({ pitch: -30 }));
  assert.ok(Math.abs((await page.evaluate(() => window.playground.camera())).pitch - 5) < 0.01, 'and keeps it there');
  const restored = await centrePixels(page);
  assert.ok(tint(restored) < tint(under) - 10, `above the water again (${tint(restored).toFixed(1)})`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('underwater: the eye stays inside the pool however far it zooms out', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8', VIEWPORT);
  for (const [pitch, yaw] of [[-60, 0], [-10, 90], [-35, 225]]) {
    const r = await page.evaluate(([pitch, yaw]) => {
      const p = window.playground;
      p.setCamera({ yaw, pitch, distance: 80 });
      return { eye: p.camera().eye, half: p.get().size / 2 };
    }, [pitch, yaw]);
    assert.ok(Math.abs(r.eye[0]) < r.half && Math.abs(r.eye[2]) < r.half, `pitch ${pitch}, yaw ${yaw}: inside the walls ${JSON.stringify(r.eye)}`);
    assert.ok(r.eye[1] > -3 && r.eye[1] < 0, `pitch ${pitch}: above the floor (3 m deep), below the surface (${r.eye[1]})`);
  }
  await drawn(page);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('caustics and underwater: bad values name the parameter and its labels', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8&caustics=bright&underwater=2');
  const text = await page.textContent('#messages');
  assert.match(text, /caustics: 'bright' is not one of off\|on/);
  assert.match(text, /underwater: '2' is not one of off\|on/);
  const r = await page.evaluate(() => {
    const p = window.playground, errors = [];
    for (const v of [{ caustics: 'yes' }, { caustics: 1.5 }, { underwater: true }, { underwater: -1 }, { caustics: 0 }]) {
      try { p.set(v); errors.push(null); } catch (e) { errors.push(e.message); }
    }
    const kept = p.get();
    p.set({ caustics: 'off', underwater: 'off' });
    return { errors, kept, after: p.get() };
  });
  assert.match(r.errors[0], /^caustics: 'yes' is not one of off\|on$/);
  assert.match(r.errors[1], /^caustics: '1\.5' is not one of off\|on$/);
  assert.equal(r.errors[2], "underwater: a boolean ('true') is not one of the labels off|on");
  assert.match(r.errors[3], /^underwater: '-1' is not one of off\|on$/);
  assert.match(r.errors[4], /^caustics: '0' is not one of off\|on$/, 'a number is not a label');
  assert.equal(r.kept.caustics, 'on', 'a refused value leaves the default');
  assert.equal(r.kept.underwater, 'on');
  assert.equal(r.after.caustics, 'off');
  assert.equal(r.after.underwater, 'off');
  await drawn(page);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});
