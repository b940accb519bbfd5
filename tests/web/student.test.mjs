// Issue 24 item 5: for students. The readouts option on every embedding (the line by default in
// embeds: no renderer string, no timings), a poster under autoplay=0's Play button, no empty
// pill with panel=none, the view's toggles in the share link, lecture.html written for a
// student (the paper cited by its description, as README.md does), and axe-core with zero
// violations on every page, embed variant, theme and language.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { launch, openUrl, serve, problems, closeLeftovers, repo, backgroundLook } from './page_helpers.mjs';

const AXE = readFileSync(path.join(repo, 'node_modules/axe-core/axe.min.js'), 'utf8');
let browser, server;
before(async () => { browser = await launch(); server = await serve(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); await server.close(); });

const SMALL = 'grid=64&sponge=8&backend=cpu';
const started = (page) => page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
// The readouts' text once it has ticked, and what shows of them.
async function readouts(page) {
  await page.waitForFunction(() => { const r = document.getElementById('readouts'); return !r.querySelector('.readout-line') || /step/i.test(r.textContent); });
  return page.evaluate(() => {
    const r = document.getElementById('readouts'), box = r.getBoundingClientRect();
    return { text: r.textContent, shown: getComputedStyle(r).display !== 'none' && box.width > 0 && box.height > 0,
      toggle: !!document.getElementById('readout-toggle'), body: document.body.innerText };
  });
}

test('readouts=none|line|full: the line by default in the player, nothing with panel=none, Details only when asked', async () => {
  const cases = [
    ['panel=compact', { shown: true, toggle: false }],
    ['panel=full', { shown: true, toggle: false }],
    ['panel=compact&readouts=full', { shown: true, toggle: true }],
    ['panel=compact&readouts=none', { shown: false, toggle: false }],
    ['panel=none', { shown: false, toggle: false }],
    ['panel=none&readouts=line', { shown: true, toggle: false }],
  ];
  for (const [query, want] of cases) {
    const { page, console } = await openUrl(browser, server.url('/embed.html?' + SMALL + '&' + query));
    await started(page);
    const r = await readouts(page);
    assert.deepEqual({ shown: r.shown, toggle: r.toggle }, want, query);
    if (!want.toggle) assert.doesNotMatch(r.body, /SwiftShader|\bANGLE\b|[Rr]enderer:|\d ms\b/, query + ': no developer readout on the page');
    if (want.shown) assert.match(r.text, /^step \d+ · \d+\.\d s · \d+ fps/, query + ': the line');
    assert.deepEqual(problems(console), [], query);
    await page.context().close();
  }
  // index.html keeps its Details; a bad value is said and the default used.
  const { page } = await openUrl(browser, server.url('/index.html?' + SMALL + '&readouts=some'));
  await started(page);
  const r = await readouts(page);
  assert.equal(r.toggle, true);
  assert.match(r.body, /URL: readouts: 'some' is not one of none\|line\|full; full is used/);
});

test('auto-mount takes data-readouts; fullscreen shows the line only unless readouts=full was given', async () => {
  const { page } = await openUrl(browser, server.url('/index.html?' + SMALL));
  await started(page);
  await page.click('summary:has-text("Share")').catch(() => {});
  const canFull = await page.evaluate(() => document.fullscreenEnabled && !!document.getElementById('fullscreen'));
  assert.ok(canFull, 'the page offers fullscreen');
  {
    await page.click('#fullscreen');
    await page.waitForFunction(() => !!document.fullscreenElement, null, { timeout: 5000 });
    assert.equal(await page.locator('#readout-toggle').isVisible(), false, 'fullscreen: no Details toggle by default');
    assert.equal(await page.locator('.readout-line').isVisible(), true);
    await page.evaluate(() => document.exitFullscreen());
  }
  assert.equal(await page.locator('#readout-toggle').isVisible(), true, 'the window shows Details');
  const auto = await openUrl(browser, server.url('/fixtures/auto.html'));
  await auto.page.evaluate(() => {
    const d = document.createElement('div');
    Object.assign(d.dataset, { sumyeon: '', grid: '64', sponge: '8', backend: 'cpu', panel: 'compact', readouts: 'full', height: '300' });
    document.body.append(d);
    window.extra = d;
    return SumyeonAuto.mount(d);
  });
  assert.equal(await auto.page.evaluate(() => !!window.extra.querySelector('.readout-toggle')), true, 'data-readouts="full"');
  // Each widget speaks its own language to a screen reader, and its panel is a landmark of its own name.
  const spoken = await auto.page.evaluate(() => ({
    langs: ['w', 'k'].map((id) => document.getElementById(id).lang),
    view: document.querySelector('#k canvas').getAttribute('aria-label'),
    panels: [...document.querySelectorAll('[data-sumyeon] aside')].map((a) => a.getAttribute('aria-label')),
  }));
  assert.deepEqual(spoken.langs, ['en', 'ko']);
  assert.match(spoken.view, /[가-힣]/, 'the Korean widget names its view in Korean: ' + spoken.view);
  assert.equal(new Set(spoken.panels).size, spoken.panels.length, 'panels named apart: ' + spoken.panels.join(' | '));
  assert.equal(spoken.panels.length, 3);
});

test('autoplay=0: a poster under the Play button, its name the visible word', async () => {
  const { page, console } = await openUrl(browser, server.url('/embed.html?' + SMALL + '&autoplay=0'));
  await page.waitForSelector('#play');
  const look = Object.assign(await backgroundLook(page), await page.evaluate(() => {
    const play = document.getElementById('play');
    return { name: play.textContent.trim(), label: play.getAttribute('aria-label') };
  }));
  assert.match(look.url, /poster\.jpg$/);
  assert.ok(look.w >= 320, 'a poster of ' + look.w + ' px');
  assert.ok(look.mean > 60, 'not a black stage: mean ' + look.mean.toFixed(1) + ' of 255');
  assert.equal(look.label, null, 'no aria-label that differs from the visible word');
  assert.equal(look.name, '▶ Play');
  await page.click('#play');
  await started(page);
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('.stage')).backgroundImage), 'none', 'the poster goes with the button');
  assert.deepEqual(problems(console), []);
});

test('the share link keeps the view toggles, and pages read them back', async () => {
  const { page } = await openUrl(browser, server.url('/index.html?' + SMALL));
  await started(page);
  const link = await page.evaluate(() => { window.playground.view({ spheres: true, trajectory: false }); return window.playground.shareLink(); });
  const q = new URL(link).searchParams;
  assert.equal(q.get('spheres'), '1');
  assert.equal(q.get('trajectory'), '0');
  const plain = await page.evaluate(() => { window.playground.view({ spheres: false, trajectory: true }); return window.playground.shareLink(); });
  assert.equal(new URL(plain).searchParams.has('spheres') || new URL(plain).searchParams.has('trajectory'), false, 'defaults are left out');
  await page.context().close();
  const back = await openUrl(browser, link);
  await started(back.page);
  assert.deepEqual(await back.page.evaluate(() => { const v = window.playground.view({}); return [v.spheres, v.trajectory]; }), [true, false]);
  assert.equal(await back.page.isChecked('#spheres'), true, 'the panel shows it');
  const embed = await openUrl(browser, server.url('/embed.html?' + SMALL + '&spheres=1&trajectory=2'));
  await started(embed.page);
  assert.deepEqual(await embed.page.evaluate(() => { const v = window.playground.view({}); return [v.spheres, v.trajectory, window.playground.messages]; }),
    [true, true, ["URL: trajectory: '2' is not one of 1|0; the default is used"]]);
});

test('lecture.html speaks to a student and cites the paper as README.md does', async () => {
  const html = readFileSync(path.join(repo, 'web/lecture.html'), 'utf8');
  const text = html.replace(/<[^>]+>/g, ' ').replace(/\s+/g, ' ');
  assert.doesNotMatch(text, /README|extraction|survives|lost|repositor|issue \d|src\/|\.cpp/i, 'no repository internals');
  const readme = readFileSync(path.join(repo, 'README.md'), 'utf8').replace(/\s+/g, ' ');
  const described = /\*(a method for the realtime animation[^*]+)\*/.exec(readme)[1];
  assert.ok(text.includes(described), 'the paper by the description README.md gives it');
  assert.ok(text.includes('Korea Culture and Content Agency'));
  const js = readFileSync(path.join(repo, 'web/lecture.js'), 'utf8');
  assert.doesNotMatch(js.split('\n').filter((l) => !/^\s*\/\//.test(l)).join('\n'), /does not survive|README|lost in/i);
});

// Every page, embed variant, theme and language: axe-core's rules, zero violations.
const AXE_PAGES = [
  '/index.html?' + SMALL, '/index.html?' + SMALL + '&lang=ko', '/index.html?' + SMALL + '&theme=projector',
  '/index.html?' + SMALL + '&autoplay=0',
  '/embed.html?' + SMALL, '/embed.html?' + SMALL + '&panel=compact', '/embed.html?' + SMALL + '&panel=full',
  '/embed.html?' + SMALL + '&autoplay=0', '/embed.html?' + SMALL + '&autoplay=0&lang=ko&theme=projector&panel=compact',
  '/embed.html?' + SMALL + '&panel=compact&readouts=full&lang=ko', '/embed.html?' + SMALL + '&panel=none&readouts=line&theme=projector',
  '/lecture.html', '/fixtures/course.html',
];
test('axe-core: no violation on any page, embed variant, theme or language', async () => {
  const found = [];
  for (const url of AXE_PAGES) {
    // NOTE: lecture.html runs every figure's experiment as it loads: a long 'load' under load.
    const context = await browser.newContext({ viewport: { width: 1000, height: 640 } });
    const page = await context.newPage();
    await page.goto(server.url(url), { waitUntil: 'domcontentloaded', timeout: 180000 });
    // An auto-mounted widget is ready once it holds its playground (not the promise) or its Play button.
    await page.waitForFunction(() => window.playground || window.playgroundWaiting || (window.lecture && window.lecture.readyMs) ||
      [...document.querySelectorAll('[data-sumyeon]')].some(Boolean) && [...document.querySelectorAll('[data-sumyeon]')]
        .every((e) => (e.sumyeon && typeof e.sumyeon.then !== 'function') || e.querySelector('.play-button')), null, { timeout: 180000 });
    // The readouts have ticked (their text is part of the page).
    await page.waitForFunction(() => { const r = document.getElementById('readouts'); return !r || !r.querySelector('.readout-line') || /\d/.test(r.textContent); });
    await page.addScriptTag({ content: AXE });
    const violations = await page.evaluate(async () => (await window.axe.run(document)).violations
      .map((v) => v.id + ' (' + v.impact + '): ' + v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')));
    for (const v of violations) found.push(url + ': ' + v);
    await context.close();
  }
  assert.deepEqual(found, []);
});
