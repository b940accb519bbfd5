// `npm run bench`: opens build/web/bench.html in headless Chromium (SwiftShader), waits for
// its figures and prints them; also writes build/test-artifacts/bench.json. Not a test.
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo, artifacts } from '../page_helpers.mjs';

const browser = await launch();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('console', (m) => { if (m.type() === 'error') process.stderr.write('console: ' + m.text() + '\n'); });
  await page.goto(pathToFileURL(path.join(repo, 'build/web/bench.html')).href);
  await page.waitForFunction(() => window.benchResult, null, { timeout: 300000 });
  const result = await page.evaluate(() => window.benchResult);
  process.stdout.write(await page.textContent('#out') + '\n');
  writeFileSync(path.join(artifacts, 'bench.json'), JSON.stringify(result, null, 2) + '\n');
  if (result.error) process.exitCode = 1;
} finally {
  await browser.close();
}
