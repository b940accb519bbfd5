import { test } from 'node:test';
import { readFileSync } from 'node:fs';
import { launch, openUrl, serve, repo } from './page_helpers.mjs';
const axe = readFileSync(repo + '/node_modules/axe-core/axe.min.js', 'utf8');
test('dbg', async () => {
  const browser = await launch(); const s = await serve();
  for (const q of ['/index.html?backend=cpu&grid=64', '/index.html?backend=cpu&grid=64&lang=ko&theme=projector', '/embed.html?grid=64&sponge=8', '/embed.html?grid=64&sponge=8&panel=compact', '/embed.html?grid=64&sponge=8&panel=full', '/embed.html?autoplay=0', '/lecture.html']) {
    const { page, context } = await openUrl(browser, s.url(q));
    await page.waitForFunction(() => window.playground || window.playgroundWaiting || (window.lecture && window.lecture.readyMs), null, { timeout: 120000 }).catch(() => {});
    await page.waitForTimeout(1000);
    await page.addScriptTag({ content: axe });
    const v = await page.evaluate(async () => (await axe.run(document)).violations.map((x) => x.id + ' ' + x.impact + ' ' + x.nodes.length + ' ' + x.nodes.slice(0, 3).map((n) => n.target.join(' ') + ' :: ' + (n.failureSummary || '').slice(0, 160).replace(/\n/g, ' ')).join(' | ')));
    console.log(q, '\n  ' + v.join('\n  '));
    await context.close();
  }
  await browser.close(); await s.close();
});
