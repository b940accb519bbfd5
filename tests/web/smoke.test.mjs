// Issue 2 item 8: the first page opens from file://, has WebGL2 (or says it has not), logs no
// console error, and a click on the water changes the field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, fieldStats } from './page_helpers.mjs';

test('page opens from file://, a click on the water disturbs the field, no console errors', async () => {
  const browser = await launch();
  try {
    const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
    const state = await page.evaluate(() => ({
      error: window.playgroundError || null,
      webgl2: !!document.createElement('canvas').getContext('webgl2'),
      fallback: !!document.querySelector('.sumyeon-message'),
      stats: window.playground && window.playground.stats(),
    }));
    assert.equal(state.error, null);
    assert.ok(state.webgl2 || state.fallback, 'WebGL2, or the page says it has none');
    assert.equal(state.stats.backend, 'cpu');
    assert.equal(state.stats.grid, 64);
    const before = await fieldStats(page);
    assert.equal(before.n, 64 * 64);
    assert.equal(before.rms, 0, 'the water starts at rest');

    const box = await page.locator('#view').boundingBox();
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await page.waitForFunction(() => window.playground.stats().steps > 150, null, { timeout: 30000 });
    const after = await fieldStats(page);
    assert.equal(after.bad, 0, 'no NaN or Inf in the field');
    assert.ok(after.rms > 1e-4, `the click's sphere disturbed the water (rms ${after.rms} m)`);
    assert.ok(after.min < -1e-3, `a dent at least 1 mm deep (min ${after.min} m)`);
    assert.deepEqual(problems(console), []);
  } finally {
    await browser.close();
  }
});
