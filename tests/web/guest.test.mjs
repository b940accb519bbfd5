// Issue 24 item 1: a good guest. Each widget (auto-mount with the full panel, the API with the
// panel and the filter lab's plot, the iframe player's snippet) mounted on a host page with its
// own light theme, fonts and form controls, and class names the playground uses too: no
// computed style of a host element changes. And the canvas keeps the size its page gives it
// under any scale of its drawing buffer (fixed, adaptive, devicePixelRatio 2, savePNG's).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openUrl, serve, problems, closeLeftovers } from './page_helpers.mjs';

let browser, strict;
before(async () => { browser = await launch(); strict = await serve({ csp: true }); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); await strict.close(); });

// NOTE: the resolved sizes that follow the content (the body grows by the widgets) are left
// out; every other computed property of every host element is compared.
const LAYOUT = ['width', 'height', 'block-size', 'inline-size', 'perspective-origin', 'transform-origin'];
function snapshot(page) {
  return page.evaluate((layout) => {
    const widgets = ['auto', 'api', 'frame-box'].map((id) => document.getElementById(id));
    const out = {};
    const elements = [document.documentElement, document.body, ...document.body.querySelectorAll('*')]
      .filter((e) => !widgets.some((w) => w.contains(e)) && e.tagName !== 'SCRIPT' && e.tagName !== 'LINK');
    elements.forEach((e, i) => {
      // NOTE: the computed values (computedStyleMap: 'auto' stays 'auto'), not the resolved ones
      // getComputedStyle gives for margins and sizes, which follow the layout of the moment
      // (an auto margin read as 150px, then 0px, with the body 900 px wide in 1200 all along).
      const cs = getComputedStyle(e), map = e.computedStyleMap(), props = {};
      for (const name of cs) {
        if (layout.includes(name)) continue;
        let value;
        try { value = String(map.get(name)); } catch (err) { value = cs.getPropertyValue(name); }
        props[name] = value;
      }
      out[i + ':' + e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') + (e.className ? '.' + e.className : '')] = props;
    });
    return out;
  }, LAYOUT);
}

test('auto-mount, the API with its panel and plot, and the player snippet change no computed style of the host', async () => {
  const { page, console } = await openUrl(browser, strict.url('/fixtures/guest_host.html'), { viewport: { width: 1200, height: 900 } });
  await page.focus('#name');  // a focused host control: its focus ring is the host's
  const before = await snapshot(page);
  assert.ok(Object.keys(before).length >= 15, 'the host has its elements');
  await page.evaluate((src) => window.mountAll(src), strict.url('/embed.html'));
  await page.waitForFunction(() => window.auto.stats().steps > 2 && window.api.stats().steps > 2, null, { timeout: 60000 });
  assert.ok(await page.evaluate(() => document.querySelector('#auto .panel h1') !== null), 'the auto-mounted panel is built');
  await page.focus('#name');
  const afterMount = await snapshot(page);
  const changed = [];
  for (const [el, props] of Object.entries(before)) {
    for (const [name, value] of Object.entries(props)) {
      if (afterMount[el][name] !== value) changed.push(el + ' ' + name + ': ' + value + ' -> ' + afterMount[el][name]);
    }
  }
  const widths = await page.evaluate(() => [document.documentElement.clientWidth, innerWidth, document.body.getBoundingClientRect().width]);
  assert.deepEqual(changed.slice(0, 20), [], 'no host element changes its computed style (' + changed.length + ' changed; html, window, body widths ' + widths + ')');
  assert.ok(await page.evaluate(() => !!document.querySelector('link[href$="sumyeon.css"]')), 'the playground\'s stylesheet is on the page');
  assert.equal(await page.evaluate(() => document.querySelectorAll('link[href$="sumyeon.css"]').length), 1, 'one copy');
  // The widgets do get their own look: the auto-mounted element is dark, its panel's font the playground's.
  const look = await page.evaluate(() => ({
    auto: getComputedStyle(document.getElementById('auto')).backgroundColor,
    font: getComputedStyle(document.querySelector('#auto .panel')).fontFamily,
    height: document.getElementById('auto').getBoundingClientRect().height,
    frame: getComputedStyle(document.querySelector('#frame-box iframe')).borderTopWidth,
  }));
  assert.equal(look.auto, 'rgb(13, 23, 32)');
  assert.match(look.font, /system-ui/);
  assert.equal(look.height, 300, 'data-height="300" gives the element its height');
  assert.equal(look.frame, '0px', 'the snippet\'s class takes the frame\'s border away (sumyeon.css)');
  assert.deepEqual(problems(console), [], 'no console error under the strict policy');
});

// The canvas's layout box and drawing buffer, after `frames` more frames.
async function sizes(page, name, frames = 3) {
  return page.evaluate(async ([n, k]) => {
    const p = window[n];
    for (let i = 0; i < k; i++) await new Promise((r) => { const off = p.onFrame(() => { off(); r(); }); });
    const c = p.canvas;
    return { cw: c.clientWidth, ch: c.clientHeight, w: c.width, h: c.height, scale: p.stats().resolution };
  }, [name, frames]);
}

for (const dpr of [1, 2]) {
  test(`a canvas sized only by width/height attributes keeps 640x400 at every scale (devicePixelRatio ${dpr})`, async () => {
    const { page, console } = await openUrl(browser, strict.url('/fixtures/guest_host.html'), { deviceScaleFactor: dpr });
    await page.evaluate(async () => {
      await new Promise((resolve) => { const s = document.createElement('script'); s.src = '/sumyeon-wasm.js'; s.onload = resolve; document.head.append(s); });
      await new Promise((resolve) => { const s = document.createElement('script'); s.src = '/sumyeon.js'; s.onload = resolve; document.head.append(s); });
      const fixed = document.createElement('canvas');
      fixed.width = 640; fixed.height = 400;
      const bare = document.createElement('canvas');  // no size at all: 300 x 150
      document.body.prepend(fixed, bare);
      window.F = await Sumyeon.create(fixed, { grid: 64, backend: 'cpu', resolution: 0.4 });
      window.A = await Sumyeon.create(bare, { grid: 64, backend: 'cpu' });
      window.A._fakeFrameMs = 200;  // the adaptive controller steps down to its floor
    });
    const f = await sizes(page, 'F', 4);
    assert.deepEqual([f.cw, f.ch], [640, 400], 'the fixed-scale canvas keeps its page size');
    assert.deepEqual([f.w, f.h], [Math.round(640 * dpr * 0.4), Math.round(400 * dpr * 0.4)], 'its buffer is the scale');
    await page.waitForFunction(() => window.A.stats().resolution <= 0.4 + 1e-9, null, { timeout: 30000 });
    const a = await sizes(page, 'A');
    assert.deepEqual([a.cw, a.ch], [300, 150], 'the adaptive canvas keeps the default 300 x 150');
    assert.deepEqual([a.w, a.h], [Math.round(300 * dpr * 0.4), Math.round(150 * dpr * 0.4)]);
    // savePNG: full resolution (CSS size x devicePixelRatio) and twice it, whatever the adaptive scale.
    const png = await page.evaluate(async () => {
      const dims = async (b) => { const i = await createImageBitmap(b); return [i.width, i.height]; };
      return { one: await dims(await window.A.savePNG()), two: await dims(await window.F.savePNG({ scale: 2 })) };
    });
    assert.deepEqual(png.one, [300 * dpr, 150 * dpr]);
    assert.deepEqual(png.two, [1280 * dpr, 800 * dpr]);
    const after = await sizes(page, 'F');
    assert.deepEqual([after.cw, after.ch, after.w], [640, 400, Math.round(640 * dpr * 0.4)], 'back to its scale, same page size');
    // destroy() gives the canvas its own (empty) style back.
    const style = await page.evaluate(() => { const c = window.F.canvas; window.F.destroy(); return c.getAttribute('style') || ''; });
    assert.doesNotMatch(style, /width|height/);
    assert.deepEqual(problems(console), []);
  });
}

test('savePNG refuses a bad scale naming it and its range', async () => {
  const { page } = await openUrl(browser, strict.url('/fixtures/guest_host.html'));
  const errors = await page.evaluate(async () => {
    await new Promise((resolve) => { const s = document.createElement('script'); s.src = '/sumyeon-wasm.js'; s.onload = resolve; document.head.append(s); });
    await new Promise((resolve) => { const s = document.createElement('script'); s.src = '/sumyeon.js'; s.onload = resolve; document.head.append(s); });
    const c = document.createElement('canvas');
    document.body.prepend(c);
    const p = await Sumyeon.create(c, { grid: 64, backend: 'cpu' });
    const out = [];
    for (const o of [{ scale: 5 }, { scale: 0.1 }, { scale: 'x' }, { scale: NaN }, { size: 2 }]) {
      try { await p.savePNG(o); out.push('taken'); } catch (e) { out.push(e.name + ': ' + e.message); }
    }
    return out;
  });
  assert.match(errors[0], /^RangeError: savePNG: scale '5' is out of range \[0\.25, 4\]/);
  assert.match(errors[1], /scale '0\.1' is out of range \[0\.25, 4\]/);
  assert.match(errors[2], /^RangeError: scale: .*is not a number/);
  assert.match(errors[3], /scale 'NaN' is out of range/);
  assert.match(errors[4], /savePNG: 'size' is not an option \(scale\)/);
});
