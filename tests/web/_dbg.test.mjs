import { test } from 'node:test';
import { launch, openUrl, serve } from './page_helpers.mjs';
test('dbg', async () => {
  const browser = await launch(); const strict = await serve({ csp: true });
  const { page } = await openUrl(browser, strict.url('/fixtures/guest_host.html'));
  const log = await page.evaluate(async () => {
    await new Promise((resolve) => { const s = document.createElement('script'); s.src = '/sumyeon-wasm.js'; s.onload = resolve; document.head.append(s); });
    await new Promise((resolve) => { const s = document.createElement('script'); s.src = '/sumyeon.js'; s.onload = resolve; document.head.append(s); });
    const bare = document.createElement('canvas'); document.body.prepend(bare);
    const A = await Sumyeon.create(bare, { grid: 64, backend: 'cpu' });
    A._fakeFrameMs = 200; const log = [];
    A.onFrame(() => log.push([A.stats().resolution, bare.clientWidth, bare.clientHeight, bare.width, bare.height, bare.style.cssText].join(' ')));
    await new Promise((r) => setTimeout(r, 5000));
    return log;
  });
  console.log([...new Set(log)].join('\n'));
  await browser.close(); await strict.close();
});
