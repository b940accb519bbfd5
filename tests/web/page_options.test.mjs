// Issue 21 item 8: the entry pages read their own options one way (web/page_options.js).
// Each entry page, the playground (index.html), the iframe player (embed.html) and the
// auto-mount script (data-* attributes), from file:// and over http: lang=ko, preset= (the
// core's presets, the page's own values winning), the play button (autoplay=0), and a bad
// value refused with the same message, naming the option and its valid values, while the
// page runs on. Then two full panels on one page: every label's control, and every id a
// control points at, is in its own panel (the filter lab's included); and the panel's
// preset buttons set exactly the core's preset values.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openPage, openUrl, serve, problems, closeLeftovers, webDir } from './page_helpers.mjs';

let browser, server;
before(async () => { browser = await launch(); server = await serve(); });
after(async () => { await server.close(); await browser.close(); });
afterEach(closeLeftovers);

const file = (name) => pathToFileURL(path.join(webDir, name)).href;
// Each entry page: where it opens (the query appended) and the prefix its messages give an
// option ('URL: lang', 'data-lang').
const PAGES = [
  { name: 'index.html (file://)', url: (q) => file('index.html') + q, label: 'URL: ' },
  { name: 'index.html (http)', url: (q) => server.url('/index.html' + q), label: 'URL: ' },
  { name: 'embed.html (file://)', url: (q) => file('embed.html') + q, label: 'URL: ' },
  { name: 'embed.html (http)', url: (q) => server.url('/embed.html' + q), label: 'URL: ' },
  { name: 'sumyeon-auto.js (data-*)', url: (q) => server.url('/fixtures/auto_query.html' + q), label: 'data-', auto: true },
];
const BASE = '&backend=cpu&grid=64&sponge=8';

// The page's playground once it runs (window.playground, or the auto-mounted element's).
async function playground(page) {
  await page.waitForFunction(() => {
    const el = document.querySelector('[data-sumyeon]');
    const p = window.playground || (el && el.sumyeon);
    return (p && typeof p.stats === 'function') || window.playgroundError;
  }, null, { timeout: 60000 });
  return page.evaluateHandle(() => {
    const el = document.querySelector('[data-sumyeon]');
    return window.playground || el.sumyeon;
  });
}
const messagesOf = (page) => page.$$eval('.messages .message span', (els) => els.map((e) => e.textContent));

test('every entry page: lang=ko and autoplay=0 give a Korean play button; nothing runs until it is pressed', async () => {
  for (const entry of PAGES) {
    const { page, console } = await openUrl(browser, entry.url('?lang=ko&autoplay=0&panel=compact' + BASE));
    await page.waitForSelector('.play-button');
    await new Promise((r) => setTimeout(r, 300));
    const before = await page.evaluate(() => {
      const el = document.querySelector('[data-sumyeon]');
      const p = window.playground || (el && el.sumyeon);
      return { running: !!(p && typeof p.stats === 'function'), play: document.querySelector('.play-button').textContent,
        label: document.querySelector('.play-button').getAttribute('title') };
    });
    assert.deepEqual(before, { running: false, play: '▶ 시작', label: '물 시뮬레이션 시작' }, entry.name);
    await page.click('.play-button');
    const p = await playground(page);
    const after = await page.evaluate((pg) => ({ steps: (pg.resume(), pg.stats().steps), button: !!document.querySelector('.play-button'),
      fire: document.querySelector('.panel button.primary').textContent, korean: SumyeonPanelText.for('ko').fire }), p);
    assert.equal(after.button, false, entry.name + ': the play button is gone');
    assert.equal(after.fire, after.korean, entry.name + ': the panel speaks Korean');
    if (!entry.auto) assert.equal(await page.evaluate(() => document.documentElement.lang), 'ko', entry.name);
    await page.waitForFunction((pg) => pg.stats().steps > 2, p);
    assert.deepEqual(problems(console), [], entry.name);
    await page.context().close();
  }
});

test('every entry page: preset= sets the core\'s preset values (the page\'s own value wins) and fires or jumps', async () => {
  for (const entry of PAGES) {
    for (const name of ['cannon', 'fish']) {
      const { page, console } = await openUrl(browser, entry.url('?preset=' + name + '&dp=0.8' + BASE));
      const p = await playground(page);
      const r = await page.evaluate(([pg, n]) => ({ core: pg.presets().find((q) => q.name === n).values, got: pg.get(),
        kinds: pg.bodies().map((b) => b.kind) }), [p, name]);
      const expected = Object.assign({}, r.core, { dp: 0.8 });
      assert.ok(Object.keys(r.core).length >= 2, JSON.stringify(r.core));
      for (const [key, value] of Object.entries(expected)) assert.equal(r.got[key], value, `${entry.name} ${name}: ${key}`);
      assert.deepEqual(r.kinds, [name === 'fish' ? 'fish' : 'shell'], entry.name + ' ' + name);
      assert.deepEqual(await messagesOf(page), [], entry.name);
      assert.deepEqual(problems(console), [], entry.name);
      await page.context().close();
    }
  }
});

test('every entry page: a bad option is refused with the same message naming it and its values; the page runs on', async () => {
  const said = [];
  for (const entry of PAGES) {
    const { page, console } = await openUrl(browser, entry.url('?lang=fr&preset=boat&autoplay=maybe&theme=dark&panel=big' + BASE));
    const p = await playground(page);
    await page.evaluate((pg) => pg.resume(), p);
    await page.waitForFunction((pg) => pg.stats().steps > 2, p);
    const r = await page.evaluate((pg) => ({ lang: document.documentElement.lang, bodies: pg.bodies().length,
      af: pg.get().af, presets: pg.presets().map((q) => q.name).join('|'), theme: !!document.querySelector('.theme-projector') }), p);
    assert.equal(r.bodies, 0, entry.name + ': no preset was applied');
    assert.equal(r.theme, false);
    if (!entry.auto) assert.equal(r.lang, 'en');
    const messages = await messagesOf(page);
    const expected = [
      `${entry.label}lang: 'fr' is not one of en|ko; en is used`,
      `${entry.label}theme: 'dark' is not one of projector; the default theme is used`,
      `${entry.label}autoplay: 'maybe' is not one of 1|0; 1 is used`,
      `${entry.label}preset: 'boat' is not one of ${r.presets}; no preset is applied`];
    if (!entry.name.startsWith('index')) expected.push(`${entry.label}panel: 'big' is not one of none|compact|full; none is used`);
    assert.deepEqual([...messages].sort(), expected.sort(), entry.name);
    said.push(...messages.map((m) => m.slice(entry.label.length)));
    assert.deepEqual(problems(console), [], entry.name);
    await page.context().close();
  }
  // The preset names in the message are the core's, on every page.
  assert.ok(said.includes("preset: 'boat' is not one of cannon|fish; no preset is applied"), said.join('\n'));
});

test('two full panels on a page: each label, and each id a control names, points into its own panel', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  await page.evaluate(async () => {
    const host = document.createElement('div');
    host.id = 'second';
    host.innerHTML = '<section class="stage"><canvas style="width:300px;height:200px"></canvas><div class="readouts"></div></section><aside class="panel"></aside>';
    document.body.appendChild(host);
    const p2 = await Sumyeon.create(host.querySelector('canvas'), { backend: 'cpu', grid: 64, sponge: 8 });
    SumyeonPanel.attach(p2, host.querySelector('aside'), host.querySelector('.readouts'), { lang: 'en' });
  });
  const r = await page.evaluate(() => {
    const panels = [document.getElementById('panel'), document.querySelector('#second aside')];
    const bad = [], counts = [];
    panels.forEach((panel, i) => {
      const labels = panel.querySelectorAll('label[for]');
      counts.push({ labels: labels.length, lab: !!panel.querySelector('[id$="filter-lab"]'),
        wavelength: !!panel.querySelector('label[for$="lab-wavelength"]') });
      for (const label of labels) {
        const control = document.getElementById(label.htmlFor);
        if (!control || !panel.contains(control) || label.control !== control) bad.push(i + ': label for ' + label.htmlFor);
      }
      for (const attr of ['aria-describedby', 'aria-controls']) {
        for (const node of panel.querySelectorAll(`[${attr}]`)) {
          for (const id of node.getAttribute(attr).split(/\s+/)) {
            const target = document.getElementById(id);
            if (!target || !panel.contains(target)) bad.push(i + ': ' + attr + ' ' + id);
          }
        }
      }
    });
    const ids = [...document.querySelectorAll('[id]')].map((e) => e.id);
    return { bad, counts, duplicates: ids.filter((id, k) => ids.indexOf(id) !== k) };
  });
  for (const c of r.counts) assert.deepEqual(c, { labels: r.counts[0].labels, lab: true, wavelength: true });
  assert.ok(r.counts[0].labels > 20, JSON.stringify(r.counts));
  assert.deepEqual(r.bad, []);
  assert.deepEqual(r.duplicates, []);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('the panel\'s preset buttons set exactly the core\'s preset values, whatever was set before', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  const presets = await page.evaluate(() => window.playground.presets());
  assert.deepEqual(presets.map((q) => q.name), ['cannon', 'fish']);
  for (const [i, preset] of presets.entries()) {
    await page.evaluate(() => window.playground.set({ af: 0.7, dp: 0.5, afMode: 'physical', force: 321 }));
    const before = await page.evaluate(() => window.playground.get());
    await page.click('#preset-' + i);
    const after = await page.evaluate(() => window.playground.get());
    const changed = {};
    for (const key of Object.keys(after)) if (JSON.stringify(after[key]) !== JSON.stringify(before[key])) changed[key] = after[key];
    const expected = {};
    for (const [key, value] of Object.entries(preset.values)) if (before[key] !== value) expected[key] = value;
    assert.deepEqual(changed, expected, preset.name + ': the button changes the preset\'s values and nothing else');
    for (const [key, value] of Object.entries(preset.values)) assert.equal(after[key], value, preset.name + ' ' + key);
  }
  assert.deepEqual(problems(console), []);
  await page.context().close();
});
