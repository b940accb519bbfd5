// One version number (issue 21 item 3): CMake's project version is the source; package.json
// and its lockfile state it, the build writes it into Sumyeon.version, and the embed player's
// ready event carries it. (water-sim --version is checked by tests/cli_test.sh.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { launch, openPage, openUrl, serve, repo } from './page_helpers.mjs';

const cmake = readFileSync(path.join(repo, 'CMakeLists.txt'), 'utf8').match(/project\(Sumyeon VERSION (\d+\.\d+\.\d+)/);
const version = cmake && cmake[1];

let browser, server, other;
before(async () => { browser = await launch(); server = await serve(); other = await serve(); });
after(async () => { await browser.close(); await server.close(); await other.close(); });

test('package.json and its lockfile give the CMake project version', () => {
  assert.match(version || '', /^\d+\.\d+\.\d+$/, 'CMakeLists.txt: project(Sumyeon VERSION x.y.z)');
  const pkg = JSON.parse(readFileSync(path.join(repo, 'package.json'), 'utf8'));
  const lock = JSON.parse(readFileSync(path.join(repo, 'package-lock.json'), 'utf8'));
  assert.deepEqual([pkg.version, lock.version, lock.packages[''].version], [version, version, version]);
});

test('Sumyeon.version and the embed ready event give the same version', async () => {
  const { page } = await openPage(browser, '?grid=64&backend=cpu');
  await page.waitForFunction(() => window.playground);
  assert.equal(await page.evaluate(() => window.Sumyeon.version), version);
  const embed = other.url('/embed.html?grid=64&sponge=8&backend=cpu&allowOrigins=' + encodeURIComponent(server.origin));
  const host = await openUrl(browser, server.url('/fixtures/iframe_host.html?embed=' + encodeURIComponent(embed)));
  await host.page.waitForFunction(() => window.received.some((m) => m.data && m.data.event === 'ready'), null, { timeout: 60000 });
  const ready = await host.page.evaluate(() => window.received.find((m) => m.data.event === 'ready').data);
  assert.equal(ready.detail.version, version, JSON.stringify(ready));
});
