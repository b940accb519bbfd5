// Issue 24 item 7: a scene a screen reader can follow. The playground page's polite live
// region (web/narrator.js) says what happens in the page's language: where a shell landed
// (checked against the core's impact and the documented cannon position, z = -size/2) and how
// deep its crater went (against the test's own reading of heights()), the fish's leap and dive,
// and the waves reaching the far wall (no sooner than a 3x3 filter can carry them: one cell a
// step); never more than one sentence in two seconds. The cross-section comes as a data table
// on request, its heights those of line() along the shot. With prefers-reduced-motion
// (Playwright's reducedMotion emulation) nothing starts until Play is pressed, and the camera
// does not move by itself.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, openUrl, pageUrl, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// Records every sentence the live region says, with the time and the water's step.
function recordSaid() {
  window.heard = [];
  new MutationObserver(() => {
    const region = document.querySelector('.sumyeon-live');
    if (!region || !window.playground) return;
    const text = region.textContent;
    const last = window.heard[window.heard.length - 1];
    if (text && (!last || last.text !== text || last.nodes !== region.childNodes[0])) {
      window.heard.push({ text, at: performance.now(), step: window.playground.stats().steps, nodes: region.childNodes[0] });
    }
  }).observe(document, { subtree: true, childList: true, characterData: true });
}
const heard = (page) => page.evaluate(() => window.heard.map(({ text, at, step }) => ({ text, at, step })));

// Steps the paused water a drawn frame at a time (the narrator reads after frames): one step
// a frame in the 30 steps after an impact, keeping the lowest water within 0.4 m of it (the
// test's own reading of heights()), `fast` steps a frame otherwise; until `until` (a function's
// source, of the stats) holds or `max` frames.
async function stepFrames(page, until, max, fast = 3) {
  return page.evaluate(async ({ until, max, fast }) => {
    const p = window.playground, { grid, size } = p.get(), cell = size / grid, done = (0, eval)(until);
    for (let k = 0; k < max && !done(p.stats()); k++) {
      const s0 = p.stats();
      const near = s0.lastImpact && s0.steps - s0.lastImpact.step < 30;
      p.step(near || s0.impacts === 0 ? 1 : fast);
      const s = p.stats();
      // The far wall's row just inside the sponge, between the side walls' sponges: how far
      // from level its water is, each step.
      const inset = p.get().sponge + 2, farRow = grid - 1 - inset;
      const field = p.heights();
      let lo = Infinity, hi = -Infinity;
      for (let c = inset; c < grid - inset; c++) { const y = field[farRow * grid + c]; lo = Math.min(lo, y); hi = Math.max(hi, y); }
      (window.farSpread || (window.farSpread = [])).push([s.steps, hi - lo]);
      if (s.lastImpact && s.steps - s.lastImpact.step < 30) {
        const h = p.heights();
        for (let r = 0; r < grid; r++) {
          for (let c = 0; c < grid; c++) {
            const x = (c + 0.5) * cell - size / 2, z = (r + 0.5) * cell - size / 2;
            if (Math.hypot(x - s.lastImpact.x, z - s.lastImpact.z) <= 0.4) window.lowest = Math.min(window.lowest ?? 0, h[r * grid + c]);
          }
        }
      }
      await new Promise((r) => requestAnimationFrame(() => r()));
    }
  }, { until: until.toString(), max, fast });
}

test('the live region says where the shell landed, how deep the crater is, the fish, and the waves at the far wall', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8', { init: recordSaid });
  const region = await page.evaluate(() => {
    const r = document.querySelector('.sumyeon-live'), box = r.getBoundingClientRect();
    return { role: r.getAttribute('role'), live: r.getAttribute('aria-live'), atomic: r.getAttribute('aria-atomic'),
      lang: r.lang, w: box.width, h: box.height, text: r.textContent };
  });
  assert.deepEqual(region, { role: 'status', live: 'polite', atomic: 'true', lang: 'en', w: 1, h: 1, text: '' });
  await page.evaluate(() => { window.playground.pause(); window.playground.fire(); });
  // NOTE: in flight one step a frame too: the shell's first touch is then seen the frame it happens.
  await stepFrames(page, (s) => s.impacts > 0 && s.steps - s.lastImpact.step >= 40, 1000);
  await page.waitForFunction(() => window.heard.some((h) => /^Shell landed/.test(h.text)), null, { timeout: 20000 });
  const facts = await page.evaluate(() => ({ impact: window.playground.stats().lastImpact, size: window.playground.get().size,
    grid: window.playground.get().grid, sponge: window.playground.get().sponge, lowest: window.lowest }));
  const shell = (await heard(page)).find((h) => /^Shell landed/.test(h.text));
  const m = /^Shell landed (\d+\.\d) m from the cannon; crater (\d+\.\d) m deep\.$/.exec(shell.text);
  assert.ok(m, shell.text);
  const fromCannon = Math.hypot(facts.impact.x, facts.impact.z + facts.size / 2);
  assert.ok(Math.abs(Number(m[1]) - fromCannon) <= 0.35, `said ${m[1]} m; the impact is ${fromCannon.toFixed(2)} m from the cannon's wall point`);
  assert.ok(Number(m[2]) > 0 && Math.abs(Number(m[2]) + facts.lowest) <= 0.1, `said ${m[2]} m deep; the water went down to ${facts.lowest.toFixed(3)} m`);
  // The waves reach the far wall: not before the test's own reading of that row (heights())
  // sees its water leave level by 3 mm, and within the two seconds a sentence may wait.
  await page.evaluate(() => { window.stopAt = () => window.heard.some((h) => /far wall/.test(h.text)); });
  await stepFrames(page, () => window.stopAt(), 400);
  await page.waitForFunction(() => window.heard.some((h) => /far wall/.test(h.text)), null, { timeout: 20000 });
  const wall = (await heard(page)).find((h) => /far wall/.test(h.text));
  assert.equal(wall.text, 'The waves reach the far wall.');
  const spread = await page.evaluate(() => window.farSpread);
  const arrived = spread.find(([step, d]) => step > facts.impact.step && d > 0.003);
  assert.ok(arrived, 'the test saw the waves reach the far row');
  assert.ok(wall.step >= arrived[0], `said at step ${wall.step}; the far row moved at step ${arrived[0]}`);
  assert.ok(wall.step <= arrived[0] + 30, `said at step ${wall.step}, ${wall.step - arrived[0]} steps after the far row moved`);
  assert.ok(spread.filter(([step]) => step > facts.impact.step && step < arrived[0]).every(([, d]) => d <= 0.003));
  // The fish leaps, then dives back in.
  await page.evaluate(() => { window.playground.resume(); window.playground.jumpFish(); });
  await page.waitForFunction(() => window.heard.some((h) => h.text === 'The fish dives back in.'), null, { timeout: 60000 });
  const texts = (await heard(page)).map((h) => h.text);
  assert.ok(texts.indexOf('The fish leaps.') >= 0 && texts.indexOf('The fish leaps.') < texts.indexOf('The fish dives back in.'), JSON.stringify(texts));
  assert.deepEqual(problems(console), []);
});

test('at most one sentence every two seconds, however much happens; Korean on a Korean page', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8&lang=ko', { init: recordSaid });
  assert.equal(await page.evaluate(() => document.querySelector('.sumyeon-live').lang), 'ko');
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.fire({ elevation: 40 }); p.fire({ elevation: 50, azimuth: 10 }); p.fire({ elevation: 60, azimuth: -10 });
    p.drop({ x: 2, z: 2 }); p.jumpFish();
  });
  await page.evaluate(() => { window.stopAt = () => window.heard.length >= 4 && window.heard.some((h) => /^포탄/.test(h.text)); });
  await stepFrames(page, () => window.stopAt(), 3000, 2);
  await page.waitForFunction(() => window.stopAt(), null, { timeout: 30000 });
  const said = await heard(page);
  for (let i = 1; i < said.length; i++) {
    assert.ok(said[i].at - said[i - 1].at >= 1990, `sentences ${i - 1} and ${i} came ${(said[i].at - said[i - 1].at).toFixed(0)} ms apart: ${JSON.stringify(said)}`);
  }
  const all = said.map((h) => h.text).join(' | ');
  assert.match(all, /포탄이 대포에서 \d+\.\d m 떨어진 곳에 떨어졌습니다\. 구덩이 깊이 \d+\.\d m\./);
  assert.match(all, /물고기가 뛰어오릅니다\./);
  assert.doesNotMatch(all, /[A-Za-z]{3,}/, 'no English words on the Korean page');
  assert.deepEqual(problems(console), []);
});

test('the cross-section as a data table on request: a caption, column headers, the heights of line() along the shot', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  await page.evaluate(() => { const p = window.playground; p.pause(); p.dent({ x: 0, z: 0, depth: 0.3, radius: 1 }); p.step(10); });
  await page.click('#group-look > summary');
  await page.click('#section-table-show');
  await page.waitForSelector('#section-table table');
  const got = await page.evaluate(() => {
    const t = document.querySelector('#section-table table');
    return { caption: t.caption.textContent, head: [...t.tHead.rows[0].cells].map((c) => [c.tagName, c.scope, c.textContent]),
      rows: [...t.tBodies[0].rows].map((r) => [r.cells[0].tagName, r.cells[0].scope, r.cells[0].textContent, r.cells[1].textContent]) };
  });
  assert.equal(got.caption, 'Height of the water along the line of the shot');
  assert.deepEqual(got.head, [['TH', 'col', 'Distance from the cannon (m)'], ['TH', 'col', 'Height (cm)']]);
  // The test's own line: from the cannon along the steering angle, every 0.5 m.
  const expected = await page.evaluate((n) => {
    const p = window.playground, v = p.get(), start = p.shotLine().start, az = v.azimuth * Math.PI / 180;
    const d = (n - 1) * 0.5;
    const ys = p.line({ x0: start[0], z0: start[2], x1: start[0] + Math.sin(az) * d, z1: start[2] + Math.cos(az) * d, samples: n });
    return Array.from(ys, (y) => (y * 100).toFixed(1));
  }, got.rows.length);
  assert.ok(got.rows.length >= 20, `${got.rows.length} rows`);
  got.rows.forEach(([tag, scope, distance, height], k) => {
    assert.equal(tag, 'TH'); assert.equal(scope, 'row');
    assert.equal(parseFloat(distance), k * 0.5, `row ${k}`);
    assert.equal(height, expected[k], `row ${k} at ${distance}`);
  });
  assert.ok(got.rows.some((r) => r[3] !== '0.0' && r[3] !== '-0.0'), 'the dent shows in the table');
  assert.deepEqual(await page.evaluate(() => [document.querySelector('#section-table-show').getAttribute('aria-expanded'),
    document.querySelector('#section-table-show').textContent]), ['true', 'Hide the table']);
  await page.click('#section-table-show');
  assert.equal(await page.locator('#section-table table').count(), 0, 'hidden again');
  assert.equal(await page.getAttribute('#section-table-show', 'aria-expanded'), 'false');
  assert.deepEqual(problems(console), []);
});

test('prefers-reduced-motion: no autoplay (index, embed), and after Play the camera does not move by itself', async () => {
  for (const url of [pageUrl + '?backend=cpu&grid=64&sponge=8&preset=cannon', pageUrl.replace(/index\.html$/, 'embed.html') + '?backend=cpu&grid=64&sponge=8&autoplay=1&preset=fish']) {
    const { page, console } = await openUrl(browser, url, { reducedMotion: 'reduce' });
    await page.waitForSelector('#play');
    assert.equal(await page.evaluate(() => [window.playgroundWaiting, !!window.playground].join()), 'true,false', `${url}: waits for Play`);
    await page.click('#play');
    await page.waitForFunction(() => window.playground, null, { timeout: 60000 });
    const cams = await page.evaluate(async () => {
      const p = window.playground, out = [p.camera()];
      const start = p.stats().steps;
      while (p.stats().steps < start + 30) await new Promise((r) => requestAnimationFrame(() => r()));
      out.push(p.camera());
      return out.map((c) => [c.yaw, c.pitch, c.distance].map((v) => v.toFixed(6)).join());
    });
    assert.equal(cams[1], cams[0], `${url}: the camera stayed where it was while the water ran`);
    assert.deepEqual(problems(console), []);
  }
  // Without the preference the page starts by itself (the default autoplay).
  const { page } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  assert.equal(await page.locator('#play').count(), 0);
});
