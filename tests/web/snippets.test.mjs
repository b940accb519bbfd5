// Issue 24 item 2: the snippets pass the policy they recommend. Every snippet of web/README.md's
// "Embedding in a lecture page" is taken from the text as written and made a page: the API's
// canvas with its init file (the js block after it), the ES-module form, auto-mount, and the
// iframe player with the protocol's host script. Each is served with the host policy the
// README states (its frame-src line, the player on a second origin), and fails on any console
// message of the page or its frame (a refused inline style, a blocked frame) or a playground
// smaller than the snippet asks for, after the adaptive scale has stepped down.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import { readFileSync, readFile } from 'node:fs';
import path from 'node:path';
import { launch, openUrl, problems, closeLeftovers, repo, webDir, STRICT_CSP } from './page_helpers.mjs';

const readme = readFileSync(path.join(repo, 'web/README.md'), 'utf8');
const section = readme.slice(readme.indexOf('## Embedding in a lecture page'));
const embedding = section.slice(0, section.indexOf('\n## ', 5));
const blocks = [...embedding.matchAll(/```(\w+)\n([\s\S]*?)```/g)].map((m) => ({ lang: m[1], text: m[2] }));
// The host policy next to the snippet: the README's line with frame-src.
const policyLine = /`(default-src 'self'; frame-src https:\/\/cdn\.example;[^`]*)`/.exec(embedding);

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.svg': 'image/svg+xml', '.jpg': 'image/jpeg', '.png': 'image/png' };
// /sumyeon/* is build/web; `pages` are the test's own files (path -> text).
function server(policy, pages) {
  const s = http.createServer((req, res) => {
    const url = decodeURIComponent(req.url.split('?')[0]);
    const send = (type, body) => { res.writeHead(200, { 'Content-Type': type, 'Content-Security-Policy': policy() }); res.end(body); };
    if (pages.has(url)) { send(TYPES[path.extname(url)] || 'text/html', pages.get(url)); return; }
    if (url === '/favicon.ico') { res.writeHead(204); res.end(); return; }
    if (!url.startsWith('/sumyeon/')) { res.writeHead(404); res.end(); return; }
    const file = path.join(webDir, url.slice('/sumyeon/'.length));
    if (!file.startsWith(webDir)) { res.writeHead(403); res.end(); return; }
    readFile(file, (err, data) => { if (err) { res.writeHead(404); res.end(); } else send(TYPES[path.extname(file)] || 'application/octet-stream', data); });
  });
  return new Promise((resolve) => s.listen(0, '127.0.0.1', () => resolve({ origin: 'http://127.0.0.1:' + s.address().port, close: () => new Promise((r) => s.close(r)) })));
}

let browser, host, player;
const pages = new Map();
before(async () => {
  browser = await launch();
  player = await server(() => STRICT_CSP, new Map());
  host = await server(() => policyLine[1].replace('https://cdn.example', player.origin), pages);
});
afterEach(closeLeftovers);
after(async () => { await browser.close(); await host.close(); await player.close(); });

const local = (t) => t.replaceAll('https://cdn.example', player.origin).replaceAll('https://course.example', host.origin);
const page = (body) => '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A course page</title>' +
  '<link rel="stylesheet" href="/course.css"></head><body><main><h1>A course page</h1>\n' + body + '\n</main></body></html>';
// The host's own stylesheet, as the README asks for the frame.
pages.set('/course.css', /`(iframe\.sumyeon-frame \{[^`]*\})`/.exec(embedding)?.[1] || '');

// Waits until the adaptive scale has stepped below 1 (a software rasteriser's frames are slow),
// so a canvas that followed its buffer would have shrunk.
const scaledDown = (p, find) => p.waitForFunction(find, null, { timeout: 30000 }).then(() => true, () => false);

test('the README has the snippets and the host policy this test runs', () => {
  assert.ok(policyLine, "the README states the host policy with frame-src of the player's origin");
  assert.ok(pages.get('/course.css').includes('border: 0'), 'and the rule for the frame\'s class');
  assert.deepEqual(blocks.map((b) => b.lang), ['html', 'js', 'js', 'html', 'html', 'js'], 'the snippets this test knows');
  for (const b of blocks) assert.doesNotMatch(b.text, /style=/, 'no inline style in a snippet');
});

test('snippet 1: the API on a canvas with its init file; and the ES-module form', async () => {
  const [html, init, esm] = blocks;
  const script = /src="sumyeon\/(sumyeon-app-init\.js)"/.exec(html.text);
  assert.ok(script, 'the snippet loads its own init file');
  pages.set('/sumyeon/' + script[1], init.text);  // served with the build's files
  pages.set('/api.html', page(local(html.text)));
  const canvasTag = /<canvas[^>]*><\/canvas>/.exec(html.text)[0];
  const [w, h] = [/width="(\d+)"/, /height="(\d+)"/].map((r) => Number(r.exec(canvasTag)[1]));
  pages.set('/app.mjs', esm.text.replace("'./sumyeon/sumyeon.mjs'", "'/sumyeon/sumyeon.mjs'"));
  pages.set('/module.html', page(canvasTag + '\n<script type="module" src="/app.mjs"></script>'));
  for (const url of ['/api.html', '/module.html']) {
    const { page: p, console } = await openUrl(browser, host.origin + url);
    const find = () => { const i = [...Sumyeon.registry.instances][0]; return i && i.stats().resolution < 1 && i.stats().steps > 3; };
    const scaled = await scaledDown(p, find);
    const box = await p.evaluate(() => { const c = document.querySelector('canvas'); const r = c.getBoundingClientRect();
      return { w: r.width, h: r.height, buffer: c.width, scale: [...Sumyeon.registry.instances][0].stats().resolution }; });
    assert.ok(scaled, url + ': the adaptive scale stepped down (' + box.scale + ')');
    assert.ok(box.w >= w && box.h >= h, `${url}: the canvas is ${box.w}x${box.h}, the snippet asks for ${w}x${h}`);
    assert.ok(box.buffer < w, 'its drawing buffer is the scale: ' + box.buffer);
    assert.deepEqual(problems(console), [], url + ': no console message under the policy');
  }
});

test('snippet 2: auto-mount', async () => {
  const html = blocks[3].text;
  pages.set('/auto.html', page(local(html)));
  const asked = Number(/data-height="(\d+)"/.exec(html)[1]);
  const { page: p, console } = await openUrl(browser, host.origin + '/auto.html');
  const scaled = await scaledDown(p, () => { const e = document.querySelector('[data-sumyeon]');
    return e.sumyeon && typeof e.sumyeon.stats === 'function' && e.sumyeon.stats().resolution < 1; });
  const box = await p.evaluate(() => { const e = document.querySelector('[data-sumyeon]'); const c = e.querySelector('canvas');
    return { h: e.getBoundingClientRect().height, canvas: c.getBoundingClientRect().height, w: c.getBoundingClientRect().width }; });
  assert.ok(scaled, 'the adaptive scale stepped down');
  assert.ok(box.h >= asked && box.canvas >= asked, `the element is ${box.h} px high, its view ${box.canvas}; the snippet asks for ${asked}`);
  assert.ok(box.w > 300, 'the view is as wide as the column less the panel: ' + box.w);
  assert.deepEqual(problems(console), []);
});

test('snippet 3: the iframe player on a second origin, with the protocol\'s host script', async () => {
  const html = blocks[4].text, hostScript = blocks[5].text;
  assert.match(hostScript, /postMessage/);
  pages.set('/host.js', local(hostScript));
  pages.set('/frame.html', page(local(html) + '\n<script src="/host.js"></script>'));
  const [w, h] = [/width="(\d+)"/, /height="(\d+)"/].map((r) => Number(r.exec(html)[1]));
  const { page: p, console } = await openUrl(browser, host.origin + '/frame.html', { viewport: { width: 1000, height: 700 } });
  const frame = await (await p.waitForSelector('iframe')).contentFrame();
  await frame.waitForSelector('#play', { timeout: 30000 });
  await frame.click('#play');
  await frame.waitForFunction(() => window.playground && window.playground.stats().resolution < 1, null, { timeout: 30000 }).catch(() => {});
  const box = await p.evaluate(() => { const r = document.querySelector('iframe').getBoundingClientRect(); return { w: r.width, h: r.height }; });
  const inner = await frame.evaluate(() => ({ w: innerWidth, h: innerHeight, canvas: document.getElementById('view').getBoundingClientRect().height,
    started: !!window.playground }));
  assert.ok(inner.started, 'the player started');
  assert.deepEqual([box.w, box.h, inner.w, inner.h], [w, h, w, h], 'the frame is the size the snippet asks for, with no border');
  assert.equal(inner.canvas, h, 'the view fills the frame\'s height');
  // The host script's replies: set answers ok (null), fire the shell's id.
  const replies = async () => console.filter((m) => m.type === 'log' && /^[12] /.test(m.text)).map((m) => m.text.split(' ')[0]).sort();
  for (let i = 0; i < 100 && (await replies()).length < 2; i++) await p.waitForTimeout(100);
  assert.deepEqual(await replies(), ['1', '2'], 'the protocol snippet drove the player: ' + JSON.stringify(console.filter((m) => m.type === 'log')));
  assert.deepEqual(problems(console), [], 'no console message in the page or the frame');
});
