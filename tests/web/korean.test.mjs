// Issue 20, item 8: with lang=ko every string of the page is Korean: the panel (every group
// opened), its choices, units, tooltips and aria labels, the readouts (details shown), the
// filter lab, the strip's label and a refused value's message. A string fails when English
// words are left in it once proper names and symbols are taken out. Hangul renders: the
// setup script installs a CJK font (fonts-noto-cjk), checked here by the width a syllable takes.
import { test, after, before } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser.close(); });

// Proper names, symbols and units that stay as they are in Korean text.
const KEPT = ['Sumyeon', 'Space', 'WebGL2', 'WebGL', 'WebM', 'PNG', 'OBJ', 'STL', 'glTF', 'GPU', 'CPU', 'iWave', 'iso',
  'offset', 'push', 'body', 'share', 'backend', 'AF', 'Dp', 'ln', 'kg', 'N·s', 'm/s', 'kg·m/s', 'kg/m³', 'fps', 'ms',
  'Hz', 'sin', 'asin',  // units and the formulas' functions (the wave lab's setups)
  'CSV', 'mm',  // the wave meter's file and height unit
  'Shift', 'Enter', 'Escape'];  // keys by the names on their caps (the top view's keyboard)

// The English left in a string: runs of two or more Latin letters that are not kept names.
function english(text) {
  let rest = ' ' + text + ' ';
  for (const word of KEPT) rest = rest.split(word).join(' ');
  rest = rest.replace(/\b(C|h|t|x|z|r|S|N|J|v0|m|s|P|F)\b/g, ' ');
  const left = rest.match(/[A-Za-z]{2,}/g);
  return left ? left.join(' ') : '';
}

test('english(): the check finds English and leaves Korean, names and symbols', () => {
  assert.equal(english('발사각'), '');
  assert.equal(english('포탄 크기: 0.05에서 1 m 사이의 값이어야 합니다.'), '');
  assert.equal(english('Dp (감쇠): AF 0, GPU, Space'), '');
  assert.equal(english('Shell size'), 'Shell size');
  assert.equal(english('단면 strip'), 'strip');
});

test('lang=ko: every string of the page, the panel, readouts, choices, units, tooltips and errors is Korean', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&lang=ko', { viewport: { width: 1366, height: 768 } });
  await page.waitForFunction(() => window.panel && window.playground.stats().steps > 2);
  // Open every group and the readouts' details; make an error appear.
  await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  await page.click('#readout-toggle');
  await page.fill('#p-radius', '7');
  await page.press('#p-radius', 'Enter');
  await page.fill('#lab-wavelength', '100');
  await page.press('#lab-wavelength', 'Enter');
  await page.waitForTimeout(300);  // the readouts' tick
  const strings = await page.evaluate(() => {
    const out = [];
    const skip = (node) => !!(node.closest && node.closest('[translate="no"], script, style'));
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (skip(n.parentElement) || !n.textContent.trim()) continue;
      if (n.parentElement.closest('[hidden]') && !n.parentElement.closest('.error')) continue;
      out.push(['text', n.textContent.trim()]);
    }
    for (const e of document.querySelectorAll('[title], [aria-label], [placeholder]')) {
      if (skip(e)) continue;
      for (const a of ['title', 'aria-label', 'placeholder']) if (e.getAttribute(a)) out.push([a, e.getAttribute(a)]);
    }
    out.push(['title', document.title]);
    return out;
  });
  assert.ok(strings.length > 150, `the walk saw the whole page (${strings.length} strings)`);
  const bad = strings.filter(([, s]) => english(s)).map(([kind, s]) => kind + ': ' + s);
  assert.deepEqual(bad, []);
  // The error read in that walk is the panel's, in Korean.
  assert.equal(await page.textContent('#p-radius-error'), '포탄 크기: 0.05에서 1 m 사이의 값이어야 합니다.');
  // Hangul renders with a font that has it: a syllable is about as wide as it is tall, where
  // a missing glyph's box would be as wide as a Latin letter.
  const width = await page.evaluate(() => {
    const c = document.createElement('canvas').getContext('2d');
    c.font = '20px sans-serif';
    return { hangul: c.measureText('수면수면').width / 4, latin: c.measureText('nnnn').width / 4 };
  });
  assert.ok(width.hangul > 1.4 * width.latin, JSON.stringify(width));
  assert.deepEqual(problems(console), []);
});
