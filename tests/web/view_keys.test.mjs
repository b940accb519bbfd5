// Issue 20: on the playground's own page Space fires, F makes the fish jump and P pauses
// wherever the focus is, except in a text field (the key types there), on a button (Space
// presses it, and nothing fires besides) and with Ctrl, Alt or Meta (the browser's); the view
// starts framing where the shot lands, resetView() gives that view back, and one drag from
// above stops at the surface (embedded playgrounds keep their rule: embedding.test.mjs).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers, pageUrl } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

const QUERY = '?backend=cpu&grid=64&sponge=8';
const bodies = (page) => page.evaluate(() => window.playground.bodies().map((b) => b.kind));
const count = (kinds, kind) => kinds.filter((k) => k === kind).length;
// The page's focus on nothing in particular (document.body), as after a click on its text.
const blur = (page) => page.evaluate(() => { if (document.activeElement) document.activeElement.blur(); return document.activeElement.tagName; });

test('index.html: Space, F and P act with the focus anywhere on the page but a text field or a button', async () => {
  const { page, console } = await openPage(browser, QUERY, { viewport: { width: 1366, height: 768 } });
  await page.evaluate(() => window.playground.pause());
  assert.equal(await blur(page), 'BODY');
  const before = await bodies(page);
  await page.keyboard.press('Space');
  let now = await bodies(page);
  assert.equal(count(now, 'shell'), count(before, 'shell') + 1, 'Space with the focus on the page fires');
  await page.keyboard.press('KeyF');
  now = await bodies(page);
  assert.equal(count(now, 'fish'), count(before, 'fish') + 1, 'F with the focus on the page makes the fish jump');
  // A held F: the key's repeats (keydown with repeat set) make no more fish; a new press does.
  await page.keyboard.down('KeyF');
  for (let i = 0; i < 3; i++) await page.keyboard.down('KeyF');  // repeat: true, as a held key sends
  await page.keyboard.up('KeyF');
  now = await bodies(page);
  assert.equal(count(now, 'fish'), count(before, 'fish') + 2, 'a held F makes one fish jump, its repeats none');
  await page.keyboard.press('KeyP');
  assert.equal(await page.evaluate(() => window.playground.stats().paused), false, 'P resumes');
  await page.keyboard.press('KeyP');
  assert.equal(await page.evaluate(() => window.playground.stats().paused), true, 'P pauses');
  assert.equal(await page.evaluate(() => document.activeElement.tagName), 'BODY', 'the keys left the focus where it was');

  // A text field takes the key: a space typed in a number field fires nothing, F and P type.
  const field = page.locator('#p-elevation');
  await field.focus();
  assert.equal(await page.evaluate(() => document.activeElement.tagName), 'INPUT');
  const shells = count(await bodies(page), 'shell'), fish = count(await bodies(page), 'fish');
  await page.keyboard.press('Space');
  await page.keyboard.press('KeyF');
  await page.keyboard.press('KeyP');
  now = await bodies(page);
  assert.equal(count(now, 'shell'), shells, 'a space typed in a text field fires nothing');
  assert.equal(count(now, 'fish'), fish, 'F typed in a text field makes no fish jump');
  assert.equal(await page.evaluate(() => window.playground.stats().paused), true, 'P typed in a text field does not resume');
  await page.keyboard.press('Escape');
  // A select, a textarea and a contenteditable likewise (letters pick an option or type).
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.id = 'fields';
    box.innerHTML = '<select id="sel"><option>a</option><option>f</option></select><textarea id="ta"></textarea>' +
      '<div id="ce" contenteditable="true"><span id="ce-inner">x</span></div>';
    document.getElementById('panel').prepend(box);
  });
  for (const id of ['#sel', '#ta', '#ce-inner']) {
    if (id === '#ce-inner') await page.click(id); else await page.focus(id);
    await page.keyboard.press('KeyF');
    await page.keyboard.press('Space');
    await page.keyboard.press('KeyP');
    now = await bodies(page);
    assert.equal(count(now, 'fish'), fish, `F in ${id} makes no fish jump`);
    assert.equal(count(now, 'shell'), shells, `Space in ${id} fires nothing`);
  }
  assert.match(await page.inputValue('#ta'), /^f p$/i, 'the textarea got the keys');
  assert.equal(await page.evaluate(() => window.playground.stats().paused), true, 'P typed in a field does not resume');
  await page.evaluate(() => document.getElementById('fields').remove());

  // On a button Space presses that button, once, and fires nothing besides; F still acts.
  const fishButton = page.locator('#panel button').filter({ hasText: /^Fish jump/ }).first();
  await fishButton.focus();
  await page.keyboard.press('Space');
  now = await bodies(page);
  assert.equal(count(now, 'fish'), fish + 1, 'Space on the Fish jump button presses it');
  assert.equal(count(now, 'shell'), shells, 'and does not also fire');
  await page.keyboard.press('KeyF');
  assert.equal(count(await bodies(page), 'fish'), fish + 2, 'F with a button focused makes the fish jump');

  // Ctrl, Alt and Meta combinations are the browser's.
  await blur(page);
  for (const combo of ['Control+Space', 'Alt+Space', 'Alt+KeyF', 'Meta+KeyF']) await page.keyboard.press(combo);
  now = await bodies(page);
  assert.equal(count(now, 'shell'), shells, 'no shell from a modifier combination');
  assert.equal(count(now, 'fish'), fish + 2, 'no fish from a modifier combination');
  // The focused view still takes them (one listener: one shell a press).
  await page.focus('#view');
  await page.keyboard.press('Space');
  assert.equal(count(await bodies(page), 'shell'), shells + 1, 'Space on the focused view fires once');
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('keys: only view or page; the view hint speaks of pinching on a touch screen', async () => {
  const { page, console } = await openPage(browser, QUERY);
  const refused = await page.evaluate(async () => {
    const c = document.createElement('canvas');
    document.body.appendChild(c);
    try { await Sumyeon.create(c, { keys: 'window' }); return 'created'; } catch (e) { return e.name + ': ' + e.message; } finally { c.remove(); }
  });
  assert.equal(refused, "RangeError: keys: 'window' (a string) is not 'view' or 'page'");
  const mouse = await page.getAttribute('#view', 'aria-label');
  assert.match(mouse, /^Water surface; drag to turn, wheel.* to zoom, click/, 'with a mouse the hint speaks of the wheel and clicks');
  assert.deepEqual(problems(console), []);
  await page.context().close();
  // A touch screen (pointer: coarse).
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
  const touch = await context.newPage();
  await touch.goto(pageUrl + QUERY);
  await touch.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
  assert.equal(await touch.evaluate(() => matchMedia('(pointer: coarse)').matches), true);
  const label = await touch.getAttribute('#view', 'aria-label');
  assert.match(label, /^Water surface; drag to turn, pinch to zoom, tap/);
  assert.doesNotMatch(label, /wheel|click/);
  await context.close();
});

// A mouse drag on the view from its middle by (dx, dy) pixels, in steps.
async function dragView(page, dx, dy) {
  const box = await page.locator('#view').boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + (dx * i) / 10, y + (dy * i) / 10);
  await page.mouse.up();
}

test('the default view frames the landing; resetView() gives it back after drags and zooms', async () => {
  const { page, console } = await openPage(browser, QUERY, { viewport: { width: 1366, height: 768 } });
  const start = await page.evaluate(() => window.playground.camera());
  const landing = await page.evaluate(() => window.playground.shotLine().landing);
  // The eye some 10 m from the landing point, not 18 m from the middle.
  const dist = Math.hypot(start.eye[0] - landing.x, start.eye[1], start.eye[2] - landing.z);
  assert.ok(dist > 6 && dist < 13, `the eye ${dist.toFixed(2)} m from where the shot lands`);
  await dragView(page, 300, -150);
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 400);
  await page.evaluate(() => window.playground.setCamera({ pitch: 70 }));
  const moved = await page.evaluate(() => window.playground.camera());
  assert.ok(Math.abs(moved.yaw - start.yaw) > 10 && Math.abs(moved.distance - start.distance) > 1, JSON.stringify(moved));
  await page.evaluate(() => { window.viewChanges = 0; window.playground.onChange(() => window.viewChanges++); });
  await page.evaluate(() => window.playground.resetView());
  const changes = await page.evaluate(() => window.viewChanges);
  const back = await page.evaluate(() => window.playground.camera());
  for (const k of ['yaw', 'pitch', 'distance']) assert.ok(Math.abs(back[k] - start[k]) < 1e-4, `${k}: ${back[k]} against ${start[k]}`);
  for (const k of ['eye', 'target']) for (let i = 0; i < 3; i++) assert.ok(Math.abs(back[k][i] - start[k][i]) < 1e-4, `${k}[${i}]`);
  assert.equal(changes, 1, 'resetView() tells onChange listeners');
  // camera() goes back into setCamera() as it is (its eye and target are read-only).
  await page.evaluate(() => { const p = window.playground; const c = p.camera(); p.setCamera({ yaw: 10 }); p.setCamera(c); });
  assert.ok(Math.abs((await page.evaluate(() => window.playground.camera())).yaw - start.yaw) < 1e-3);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('a drag from above stops at the surface; a second one goes under; the distance comes back', async () => {
  const { page, console } = await openPage(browser, QUERY, { viewport: { width: 1000, height: 640 } });
  assert.equal(await page.evaluate(() => window.playground.get().underwater), 'on');
  const start = await page.evaluate(() => window.playground.camera());
  await dragView(page, 0, -600);  // far up: the eye goes down past the horizon
  const stopped = await page.evaluate(() => window.playground.camera());
  assert.ok(Math.abs(stopped.pitch - 5) < 1e-3, `one drag stops at 5 degrees (${stopped.pitch})`);
  assert.ok(stopped.eye[1] > 0, 'above the water');
  await dragView(page, 0, -300);
  const under = await page.evaluate(() => window.playground.camera());
  assert.ok(under.pitch < -20 && under.eye[1] < 0, `a second drag goes under (${under.pitch}, eye y ${under.eye[1]})`);
  assert.ok(under.distance < start.distance - 1, 'the pool holds the eye closer');
  await dragView(page, 0, 500);
  const up = await page.evaluate(() => window.playground.camera());
  assert.ok(up.pitch > 5, `back above (${up.pitch})`);
  assert.ok(Math.abs(up.distance - start.distance) < 1e-4, `the distance comes back: ${up.distance} against ${start.distance}`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});
