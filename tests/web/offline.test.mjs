// The offline file (build/web/sumyeon-offline.html, web/inline_page.cmake): copied alone into
// an empty folder and opened from file:// with the network cut, it runs the playground and asks
// for nothing outside itself; under autoplay=0 its Play button stands on the poster (inside the
// file, a data URL), not on a bare stage.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openUrl, problems, closeLeftovers, webDir, backgroundLook } from './page_helpers.mjs';

let browser, folder, fileUrl;
before(async () => {
  browser = await launch();
  folder = mkdtempSync(path.join(os.tmpdir(), 'sumyeon-offline-'));
  copyFileSync(path.join(webDir, 'sumyeon-offline.html'), path.join(folder, 'sumyeon-offline.html'));
  fileUrl = pathToFileURL(path.join(folder, 'sumyeon-offline.html')).href;
});
afterEach(closeLeftovers);
after(async () => { await browser.close(); rmSync(folder, { recursive: true, force: true }); });

const SMALL = 'grid=64&sponge=8&backend=cpu';
// Opens the file with the network off; asked(): every request so far that is not the file or a data URL.
async function openAlone(query) {
  const opened = await openUrl(browser, fileUrl + '?' + query, { offline: true });
  return Object.assign(opened, { asked: () => opened.requests.filter((u) => !u.startsWith('data:') && !u.startsWith(fileUrl)) });
}

test('the offline file alone in a folder, network off: the water runs and nothing is fetched', async () => {
  const { page, console, asked } = await openAlone(SMALL);
  await page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.playgroundError || null), null);
  const from = await page.evaluate(() => window.playground.stats().steps);
  await page.waitForFunction((from) => window.playground.stats().steps > from + 5, from, { timeout: 20000 });
  assert.deepEqual(asked(), []);
  assert.deepEqual(problems(console), []);
});

test('the offline file with autoplay=0: the poster from inside the file under Play, gone once it plays', async () => {
  const { page, console, asked } = await openAlone(SMALL + '&autoplay=0');
  await page.waitForSelector('#play');
  const look = await backgroundLook(page);
  assert.match(String(look.url), /^data:image\/jpeg;base64,/, 'the poster is inside the file');
  assert.ok(look.w >= 320, 'a poster of ' + look.w + ' px');
  assert.ok(look.mean > 60, 'not a bare stage: mean ' + look.mean.toFixed(1) + ' of 255');
  await page.click('#play');
  await page.waitForFunction(() => window.playground, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('.stage')).backgroundImage), 'none');
  assert.deepEqual(asked(), []);
  assert.deepEqual(problems(console), []);
});
