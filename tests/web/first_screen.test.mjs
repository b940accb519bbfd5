// Issue 20, items 4, 5 and 8: the first screen a student meets. At most 14 controls before a
// group is opened, and they are the ones the paper's experiments need, all on screen at
// 1366 x 768; AF and Dp say what they do, Dp its wave lifetime now; one line of readouts
// with the rest behind a toggle; nothing cut off at 1366 px or on a 390 px phone; on the
// phone an action bar that stays on screen and a hint for touch; the panel's errors name the
// control's label and its range in one sentence, in English and in Korean.
import { test, after, before, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser.close(); });
afterEach(closeLeftovers);

const DESKTOP = { viewport: { width: 1366, height: 768 } };
const PHONE = { viewport: { width: 390, height: 844 } };
const QUERY = '?backend=cpu&grid=64';

// The panel's controls a person sees without opening a group: a parameter (its slider and
// number field, or its choice list) counts once, every other visible button, field or list once.
async function visibleControls(page) {
  return page.evaluate(() => {
    const shown = (e) => e.getClientRects().length > 0 && !e.closest('details:not([open]) > :not(summary)');
    const names = [];
    for (const c of document.querySelectorAll('#panel .control[data-param]')) if (shown(c)) names.push('param:' + c.dataset.param);
    for (const e of document.querySelectorAll('#panel button, #panel input, #panel select')) {
      if (e.closest('.control[data-param]') || !shown(e)) continue;
      names.push((e.tagName === 'BUTTON' ? 'button:' : 'field:') + (e.id || e.textContent));
    }
    return names;
  });
}

// Elements whose box leaves the viewport or its scrolling parent sideways (cut off).
async function cutOff(page, selector) {
  return page.evaluate((sel) => {
    const width = document.documentElement.clientWidth, bad = [];
    for (const e of document.querySelectorAll(sel)) {
      if (!e.getClientRects().length || e.closest('details:not([open]) > :not(summary)')) continue;
      const r = e.getBoundingClientRect();
      if (r.width === 0) continue;
      if (r.right > width + 0.5 || r.left < -0.5 || e.scrollWidth > e.clientWidth + 1) {
        bad.push((e.id || e.className || e.tagName) + ' ' + JSON.stringify(e.textContent.slice(0, 40)) + ' right ' + r.right.toFixed(0));
      }
    }
    return bad;
  }, selector);
}

test('the first screen: at most 14 controls, the paper\'s ones, all on screen at 1366 x 768', async () => {
  const { page, console } = await openPage(browser, QUERY, DESKTOP);
  await page.waitForFunction(() => window.panel);
  const controls = await visibleControls(page);
  assert.ok(controls.length <= 14, `${controls.length} visible controls: ${controls.join(', ')}`);
  const wanted = ['param:elevation', 'param:azimuth', 'param:force', 'param:radius', 'button:fire', 'button:fish',
    'param:af', 'param:dp', 'button:preset-0', 'button:preset-1', 'button:reset', 'button:reset-view'];
  for (const w of wanted) assert.ok(controls.includes(w), `${w} is on the first screen (${controls.join(', ')})`);
  // Each of them inside the window without scrolling.
  for (const id of ['p-elevation', 'p-azimuth', 'p-force', 'p-radius', 'fire', 'fish', 'p-af', 'p-dp', 'preset-0', 'preset-1',
    'reset', 'reset-view']) {
    const box = await page.locator('#' + id).boundingBox();
    assert.ok(box && box.y >= 0 && box.y + box.height <= 768, `#${id} is on screen at 1366 x 768 (${JSON.stringify(box)})`);
  }
  // The rest waits in closed groups.
  for (const hidden of ['p-afForm', 'p-afMode', 'p-material', 'p-kernel', 'p-caustics', 'kind', 'copy-link', 'p-w00', 'p-snapshot']) {
    assert.equal(await page.locator('#' + hidden).isVisible(), false, `#${hidden} waits in a closed group`);
  }
  // The words a physics student expects.
  assert.equal(await page.textContent('label[for="p-force"]'), 'Launch impulse');
  assert.equal(await page.textContent('[data-param="force"] .unit'), 'N·s');
  assert.deepEqual(await cutOff(page, '#panel *, #readouts, #readouts *'), []);
  assert.deepEqual(problems(console), []);
});

test('AF and Dp say what they do; Dp gives the wave lifetime it sets now', async () => {
  const { page } = await openPage(browser, QUERY, DESKTOP);
  await page.waitForFunction(() => window.panel);
  assert.match(await page.textContent('#af-line'), /wave grows.*dies sooner.*−1 to 1/);
  assert.match(await page.textContent('#dp-line'), /0 to 1/);
  // A wave's height falls by sqrt(Dp) a step (|lambda|^2 = Dp for equation (2)'s roots): 1% is
  // left after 2 ln(0.01) / ln(Dp) steps of 1/60 s.
  const cases = [[0.95, '3.0'], [0.99, '15'], [0.9, '1.5'], [0.5, '0.2']];
  for (const [dp, seconds] of cases) {
    const expected = 2 * Math.log(0.01) / Math.log(dp) / 60;
    assert.equal(expected < 10 ? expected.toFixed(1) : expected.toFixed(0), seconds, 'the closed form');
    await page.fill('#p-dp', String(dp));
    await page.press('#p-dp', 'Enter');
    assert.equal(await page.textContent('#dp-lifetime'), `Now 1% is left after ${seconds} s.`);
  }
  await page.fill('#p-dp', '1');
  await page.press('#p-dp', 'Enter');
  assert.match(await page.textContent('#dp-lifetime'), /never die/);
  // The stated lifetime holds in the water: after a drop in a reflecting pool at Dp 0.9, the
  // waves' root-mean-square height (averaged over 20 steps: no spreading loses it there) is
  // down to 1% after 1.5 s.
  await page.evaluate(() => {
    const p = window.playground;
    p.pause(); p.set({ dp: 0.9, boundary: 'reflect' }); p.reset();
    p.drop({ x: 0, z: 0, radius: 0.5, height: 0 });
  });
  const rms = () => page.evaluate(() => {
    let sum = 0, count = 0;
    for (let k = 0; k < 20; ++k) {
      window.playground.step(1);
      for (const v of window.playground.heights()) { sum += v * v; count++; }
    }
    return Math.sqrt(sum / count);
  });
  await page.evaluate(() => window.playground.step(30));  // the sphere has gone under
  const start = await rms();
  await page.evaluate(() => window.playground.step(90 - 20));  // 1.5 s after the first window
  const later = await rms();
  const ratio = later / start;
  assert.ok(ratio > 0.006 && ratio < 0.015, `1% left after the stated lifetime (measured ${(ratio * 100).toFixed(2)}%)`);
});

test('readouts: one line by default, the rest behind Details', async () => {
  const { page } = await openPage(browser, QUERY, DESKTOP);
  await page.waitForFunction(() => window.playground.stats().steps > 2 && /fps/.test(document.querySelector('.readout-line').textContent));
  assert.match(await page.textContent('.readout-line'), /^step \d+ · \d+\.\d s · \d+ fps/);
  assert.equal(await page.locator('#readout-more').isVisible(), false);
  const lines = await page.evaluate(() => {
    const r = document.getElementById('readouts').getBoundingClientRect();
    return Math.round(r.height / 18);
  });
  assert.equal(lines, 1, 'one line');
  await page.click('#readout-toggle');
  assert.equal(await page.locator('#readout-more').isVisible(), true);
  assert.match(await page.textContent('#readout-more'), /frame .* ms[\s\S]*CPU · grid 64²[\s\S]*renderer: /);
  assert.equal(await page.getAttribute('#readout-toggle', 'aria-expanded'), 'true');
  assert.deepEqual(await cutOff(page, '#readouts, #readouts *'), []);
  await page.click('#readout-toggle');
  assert.equal(await page.locator('#readout-more').isVisible(), false);
});

test('a phone: the action bar stays on screen while the panel scrolls, the hint speaks of touch', async () => {
  const { page } = await openPage(browser, QUERY, { viewport: PHONE.viewport, hasTouch: true, isMobile: true });
  await page.waitForFunction(() => window.panel);
  const inView = (sel) => page.evaluate((s) => {
    const r = document.querySelector(s).getBoundingClientRect();
    return r.top >= 0 && r.bottom <= window.innerHeight && r.left >= 0 && r.right <= window.innerWidth;
  }, sel);
  for (const id of ['bar-fire', 'bar-fish', 'bar-reset', 'bar-reset-view']) assert.ok(await inView('#' + id), `#${id} on screen`);
  await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
  await page.waitForFunction(() => window.scrollY > 100);
  assert.ok(await inView('#bar-fire'), 'Fire stays in reach with the panel scrolled');
  assert.ok(await inView('#view'), 'and so does the view');
  const before = await page.evaluate(() => window.playground.stats().bodies);
  await page.tap('#bar-fire');
  assert.equal(await page.evaluate(() => window.playground.stats().bodies), before + 1, 'the bar\'s Fire fires');
  const hint = await page.textContent('#panel .hint');
  assert.match(hint, /pinch/);
  assert.doesNotMatch(hint, /wheel|Space/);
  // No key names on a screen without keys: the panel's buttons read "Fire", "Fish jump", "Pause".
  const words = await page.evaluate(() => ['#fire', '#fish', '#pause'].map((s) => document.querySelector(s).textContent));
  assert.deepEqual(words, ['Fire', 'Fish jump', 'Pause'], JSON.stringify(words));
  assert.deepEqual(await cutOff(page, '#panel *, #readouts, #readouts *, .actionbar *'), []);
});

test('a refused value: the control\'s label and range in one sentence, the red border beside the focus ring', async () => {
  for (const [lang, cases] of [
    ['en', [['radius', '2', 'Shell size must be from 0.05 to 1 m.'], ['dp', 'x', 'Dp (damping) needs a number.'],
      ['elevation', '-5', 'Launch angle must be from 0 to 89 °.'], ['force', '5', 'Launch impulse must be from 10 to 5000 N·s.']]],
    ['ko', [['radius', '2', '포탄 크기: 0.05에서 1 m 사이의 값이어야 합니다.'], ['dp', 'x', 'Dp (감쇠): 숫자를 넣어 주세요.']]]]) {
    const { page, context } = await (async () => {
      const o = await openPage(browser, QUERY + '&lang=' + lang, DESKTOP);
      return o;
    })();
    await page.waitForFunction(() => window.panel);
    for (const [name, text, message] of cases) {
      const before = await page.evaluate((n) => window.playground.get()[n], name);
      await page.fill('#p-' + name, text);
      await page.press('#p-' + name, 'Enter');
      assert.equal(await page.textContent(`#p-${name}-error`), message);
      assert.equal(await page.evaluate((n) => window.playground.get()[n], name), before, `${name} unchanged`);
      // The field keeps the focus: its ring sits outside the error border, which stays red.
      await page.focus('#p-' + name);
      const look = await page.evaluate((n) => {
        const s = getComputedStyle(document.getElementById('p-' + n));
        return { border: s.borderTopWidth, colour: s.borderTopColor, offset: parseFloat(s.outlineOffset), ring: s.outlineStyle };
      }, name);
      assert.equal(look.border, '2px');
      assert.match(look.colour, /rgb\(255, 138, 128\)/);
      assert.ok(look.ring === 'none' || look.offset >= 2, JSON.stringify(look));
      await page.fill('#p-' + name, String(before));
      await page.press('#p-' + name, 'Enter');
    }
    await context.close();
  }
});
