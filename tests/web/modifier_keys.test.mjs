// Issue 23: Ctrl, Alt and Meta with Space or F are the browser's, also with the view focused:
// no shell, no fish jump, the key not taken (defaultPrevented false); plain Space and F on the
// same focused view still fire and jump. On an embedded playground (embed.html, keys only for
// its view) and on index.html (keys from anywhere on the page).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, openUrl, serve, problems, closeLeftovers } from './page_helpers.mjs';

let browser, server;
before(async () => { browser = await launch(); server = await serve(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); await server.close(); });

const QUERY = '?backend=cpu&grid=64&sponge=8';
const COMBOS = ['Control+Space', 'Alt+Space', 'Meta+Space', 'Control+KeyF', 'Alt+KeyF', 'Meta+KeyF'];
const kinds = (page) => page.evaluate(() => window.playground.bodies().map((b) => b.kind));
const count = (list, kind) => list.filter((k) => k === kind).length;

async function checkModifiers(page, where) {
  await page.evaluate(() => {
    window.playground.pause();
    window.taken = [];  // window's bubbling listener runs last: did the playground take the key?
    addEventListener('keydown', (e) => { if ((e.code === 'Space' || e.code === 'KeyF') && (e.ctrlKey || e.altKey || e.metaKey)) window.taken.push([e.code, e.defaultPrevented]); });
  });
  await page.focus('#view');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'view', `${where}: the view has the focus`);
  const before = await kinds(page);
  for (const combo of COMBOS) await page.keyboard.press(combo);
  const now = await kinds(page);
  assert.equal(count(now, 'shell'), count(before, 'shell'), `${where}: no shell from Ctrl/Alt/Meta+Space`);
  assert.equal(count(now, 'fish'), count(before, 'fish'), `${where}: no fish jump from Ctrl/Alt/Meta+F`);
  const taken = await page.evaluate(() => window.taken);
  assert.equal(taken.length, COMBOS.length, `${where}: every combination reached the page: ${JSON.stringify(taken)}`);
  assert.deepEqual(taken.filter(([, prevented]) => prevented), [], `${where}: none taken from the browser`);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'view', `${where}: the view kept the focus`);
  // Plain Space and F on the same focused view act.
  await page.keyboard.press('Space');
  await page.keyboard.press('KeyF');
  const plain = await kinds(page);
  assert.equal(count(plain, 'shell'), count(before, 'shell') + 1, `${where}: plain Space fires`);
  assert.equal(count(plain, 'fish'), count(before, 'fish') + 1, `${where}: plain F makes the fish jump`);
}

test('embed.html: with the view focused, Ctrl/Alt/Meta + Space or F do nothing; Space and F act', async () => {
  const { page, console } = await openUrl(browser, server.url('/embed.html' + QUERY));
  await page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
  await checkModifiers(page, 'embed.html');
  assert.deepEqual(problems(console), []);
});

test('index.html: with the view focused, Ctrl/Alt/Meta + Space or F do nothing; Space and F act', async () => {
  const { page, console } = await openPage(browser, QUERY);
  await checkModifiers(page, 'index.html');
  assert.deepEqual(problems(console), []);
});
