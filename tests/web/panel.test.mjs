// Issue 5 items 2 and 5: every panel control changes the value get() returns, shows its
// current value and is reachable by keyboard; a bad typed value is refused with a visible
// message naming the parameter and its range; the buttons act through the API.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems } from './page_helpers.mjs';

let browser, page, console;
before(async () => {
  browser = await launch();
  ({ page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8'));
  // Every closed group opens like a user opens it: a click on its summary.
  for (const summary of await page.$$('details.group > summary')) await summary.click();
});
after(async () => { await browser.close(); });

const get = (name) => page.evaluate((n) => window.playground.get()[n], name);

// A valid value other than the current one, from the spec's range.
function otherValue(spec, current) {
  if (spec.name === 'sponge') return current === 4 ? 6 : 4;  // must stay <= grid / 4
  let v = spec.min + 0.37 * (spec.max - spec.min);
  v = spec.integer ? Math.round(v) : Number(v.toPrecision(3));
  return v === current ? spec.min : v;
}

test('each number field and choice sets the value get() returns', async () => {
  const specs = await page.evaluate(() => window.playground.specs());
  const params = await page.$$eval('.control[data-param]', (els) => els.map((e) => e.dataset.param));
  assert.equal(new Set(params).size, specs.length, 'one control per parameter');
  for (const spec of specs) {
    const current = await get(spec.name);
    if (spec.choices || spec.name === 'grid') {
      const options = await page.$$eval(`#p-${spec.name} option`, (os) => os.map((o) => o.value));
      const pick = options.find((o) => o !== String(current));
      await page.selectOption(`#p-${spec.name}`, pick);
      const expected = spec.name === 'grid' || spec.name === 'kernel' ? Number(pick) : pick;
      assert.equal(await get(spec.name), expected, spec.name);
      if (spec.name === 'backend') await page.selectOption('#p-backend', 'cpu');
      if (spec.name === 'grid') await page.selectOption('#p-grid', '64');
      continue;
    }
    const value = otherValue(spec, current);
    await page.fill(`#p-${spec.name}`, String(value));
    await page.press(`#p-${spec.name}`, 'Enter');
    assert.equal(await get(spec.name), value, spec.name);
    assert.equal(await page.inputValue(`#p-${spec.name}`), String(value), `${spec.name} shows its value`);
  }
  assert.deepEqual(problems(console), []);
});

test('the sliders of the paper\'s parameters set their values', async () => {
  const cases = { elevation: 42.5, azimuth: -20, force: 1200, radius: 0.4, af: -0.3, dp: 0.9 };
  for (const [name, value] of Object.entries(cases)) {
    await page.fill(`#p-${name}-range`, String(value));
    assert.equal(await get(name), value, name);
    assert.equal(await page.inputValue(`#p-${name}`), String(value), `${name}: the number field follows`);
  }
});

test('a bad typed value is refused with a visible message naming the control and its range', async () => {
  const cases = [['dp', 'abc', /^Dp \(damping\) needs a number\.$/], ['dp', '1.5', /^Dp \(damping\) must be from 0 to 1\.$/],
    ['elevation', '-5', /^Launch angle must be from 0 to 89 °\.$/], ['force', '', /^Launch impulse needs a number\.$/],
    ['sponge', '300', /^Sponge width must be from 1 to 256 cells\.$/], ['sponge', '40', /^Sponge width: .*grid\/4/]];
  await page.selectOption('#p-boundary', 'absorb');  // the sponge must fit the grid only here
  await page.selectOption('#p-grid', '64');
  for (const [name, text, pattern] of cases) {
    const before = await get(name);
    await page.fill(`#p-${name}`, text);
    await page.press(`#p-${name}`, 'Enter');
    const error = page.locator(`#p-${name}-error`);
    assert.ok(await error.isVisible(), `${name}='${text}': a message is shown`);
    assert.match(await error.textContent(), pattern);
    assert.equal(await page.getAttribute(`#p-${name}`, 'aria-invalid'), 'true');
    assert.equal(await get(name), before, `${name} unchanged`);
    await page.fill(`#p-${name}`, String(before));
    await page.press(`#p-${name}`, 'Enter');
    assert.ok(!(await error.isVisible()), `${name}: the message goes once the value is good`);
  }
});

test('the buttons, the toggles and the Space key act through the API', async () => {
  const stats = () => page.evaluate(() => window.playground.stats());
  await page.click('#pause');
  assert.equal((await stats()).paused, true);
  assert.equal(await page.textContent('#pause'), 'Resume (P)');
  const s0 = (await stats()).steps;
  await page.click('#step');
  assert.equal((await stats()).steps, s0 + 1);
  await page.click('#fire');
  await page.click('#fish');
  assert.equal((await stats()).bodies, 2);
  // On the playground's own page the keys act with the focus anywhere but in a text field
  // (keys: 'page'; view_keys.test.mjs): Space on the page fires, and on the focused view.
  await page.locator('body').focus();
  await page.evaluate(() => document.activeElement.blur());
  await page.keyboard.press('Space');
  assert.equal((await stats()).bodies, 3, 'Space with the page focused fires');
  await page.waitForTimeout(300);  // a held Space fires at most four a second
  await page.focus('#view');
  await page.keyboard.press('Space');
  assert.equal((await stats()).bodies, 4, 'Space on the focused view fires');
  await page.check('#spheres');
  assert.equal((await page.evaluate(() => window.playground.view({}))).spheres, true);
  await page.uncheck('#trajectory');
  assert.equal((await page.evaluate(() => window.playground.view({}))).trajectory, false);
  await page.click('#reset');
  const s = await stats();
  assert.equal(s.steps, 0);
  assert.equal(s.bodies, 0);
  await page.click('#pause');
  assert.equal((await stats()).paused, false);
});

test('every control has a label and is reached with the Tab key', async () => {
  // Not those hidden for now (the top view's fields of the tools not chosen, its probe tool
  // without p.probe, its section's buttons before a section is drawn): no one reaches those.
  const controls = await page.$$eval('#panel input, #panel select, #panel button', (els) => els.filter((e) => !e.closest('[hidden]')).map((e) => {
    const label = e.id && document.querySelector(`label[for="${e.id}"]`);
    return { id: e.id, name: (label && label.textContent) || e.getAttribute('aria-label') || e.textContent };
  }));
  for (const c of controls) assert.ok(c.id && c.name && c.name.trim(), JSON.stringify(c));
  await page.evaluate(() => document.activeElement.blur());
  const reached = new Set();
  for (let i = 0; i < controls.length + 20; ++i) {  // + the view, the readouts' toggle, the groups' summaries
    await page.keyboard.press('Tab');
    reached.add(await page.evaluate(() => document.activeElement.id));
  }
  const missed = controls.filter((c) => !reached.has(c.id)).map((c) => c.id);
  assert.deepEqual(missed, []);
});
