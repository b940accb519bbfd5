// Shared by the browser tests: headless Chromium (Debian's, through playwright-core) on
// SwiftShader, the page opened from file://, console messages collected, and small helpers
// that read the water through the public API.
import { chromium } from 'playwright-core';
import { mkdirSync, readFile, writeFileSync } from 'node:fs';
import { readFile as readFileAsync } from 'node:fs/promises';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
// SUMYEON_WEB: another web build to test (default build/web).
export const webDir = process.env.SUMYEON_WEB ? path.resolve(process.env.SUMYEON_WEB) : path.join(repo, 'build/web');
export const pageUrl = pathToFileURL(path.join(webDir, 'index.html')).href;
export const artifacts = path.join(repo, 'build/test-artifacts');
mkdirSync(artifacts, { recursive: true });

const chromiumArgs = [
  '--no-sandbox', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args: chromiumArgs,
  });
}

// NOTE: a failed assertion skips a test's own close(); closeLeftovers() (afterEach) stops
// its page, or its animation loop would slow every test after it.
const openContexts = new Set();
export async function closeLeftovers() {
  for (const context of [...openContexts]) await context.close();
}

// Opens the playground (query: e.g. '?backend=cpu&grid=64'); resolves once window.playground
// exists or the page reported why it could not start. `console` collects every message.
export async function openPage(browser, query = '', options = {}) {
  const opened = await openUrl(browser, pageUrl + query, options);
  await opened.page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 60000 });
  return opened;
}

// Console messages that count against the page: every error, and every warning except
// Chromium's own performance note when a readback (heights(), the context-loss snapshot)
// waits for the GPU, which it prints once per page and which is not the project's.
export function problems(console) {
  const browserNote = (m) => m.type === 'warning' && /^\[\.WebGL-[0-9a-fx]+\]GL Driver Message \(OpenGL, Performance, GL_CLOSE_PATH_NV, High\): GPU stall due to ReadPixels/.test(m.text);
  return console.filter((m) => (m.type === 'error' || m.type === 'warning') && !browserNote(m));
}

// The field's statistics, computed in the page from heights().
export async function fieldStats(page) {
  return page.evaluate(() => {
    const h = window.playground.heights();
    let min = Infinity, max = -Infinity, sum2 = 0, bad = 0;
    for (const v of h) { if (!Number.isFinite(v)) bad++; min = Math.min(min, v); max = Math.max(max, v); sum2 += v * v; }
    return { n: h.length, min, max, rms: Math.sqrt(sum2 / h.length), bad };
  });
}

// A static server of `root` on 127.0.0.1 (a free port), for pages kept outside build/web
// (the bench's peers). options.csp: send STRICT_CSP with every response. Resolves {url, close()}.
export function serveFolder(root, options = {}) {
  const server = http.createServer((req, res) => {
    const file = path.join(root, path.normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    readFile(file.endsWith(path.sep) ? path.join(file, 'index.html') : file, (err, body) => {
      if (err) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, Object.assign({ 'content-type': TYPES[path.extname(file)] || 'application/octet-stream' },
        options.csp ? { 'Content-Security-Policy': STRICT_CSP } : {}));
      res.end(body);
    });
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () =>
    resolve({ url: `http://127.0.0.1:${server.address().port}/`, close: () => server.close() })));
}

// The strict Content-Security-Policy the pages are built to run under.
export const STRICT_CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.svg': 'image/svg+xml', '.png': 'image/png', '.jpg': 'image/jpeg' };

// A static server on 127.0.0.1 (a free port): / is build/web, /fixtures/ is tests/web/fixtures.
// options.csp: send STRICT_CSP (true) or that policy (a string) with every response. Resolves {url, origin, close()}.
export function serve(options = {}) {
  const roots = { '/fixtures/': path.join(repo, 'tests/web/fixtures'), '/': webDir };
  const server = http.createServer((req, res) => {
    const url = decodeURIComponent(req.url.split('?')[0]);
    const prefix = url.startsWith('/fixtures/') ? '/fixtures/' : '/';
    const root = roots[prefix];
    const file = path.join(root, url.slice(prefix.length) || 'index.html');
    if (!file.startsWith(root)) { res.writeHead(403); res.end(); return; }
    readFile(file, (err, data) => {
      if (err) { res.writeHead(404); res.end('not found'); return; }
      const headers = { 'Content-Type': TYPES[path.extname(file)] || 'application/octet-stream' };
      if (options.csp) headers['Content-Security-Policy'] = options.csp === true ? STRICT_CSP : options.csp;
      res.writeHead(200, headers);
      res.end(data);
    });
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => {
    const origin = 'http://127.0.0.1:' + server.address().port;
    resolve({ origin, url: (p) => origin + p, close: () => new Promise((r) => server.close(r)) });
  }));
}

// Opens a URL in a new context (options: viewport, hasTouch, isMobile, deviceScaleFactor,
// reducedMotion, offline, init); `console` collects every message and page error, `requests`
// every URL the page asks for. init: a function run before the page's scripts, or
// [function, argument].
export async function openUrl(browser, url, options = {}) {
  const context = await browser.newContext(Object.assign({ viewport: options.viewport || { width: 1000, height: 640 } },
    ...['hasTouch', 'isMobile', 'deviceScaleFactor', 'reducedMotion', 'offline'].filter((k) => k in options).map((k) => ({ [k]: options[k] }))));
  openContexts.add(context);
  context.on('close', () => openContexts.delete(context));
  const page = await context.newPage();
  const console = [];
  page.on('console', (m) => console.push({ type: m.type(), text: m.text() }));
  page.on('pageerror', (e) => console.push({ type: 'error', text: 'pageerror: ' + e.message }));
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  if (options.init) {
    const [fn, arg] = Array.isArray(options.init) ? options.init : [options.init, undefined];
    await page.addInitScript(fn, arg);
  }
  await page.goto(url);
  return { page, context, console, requests };
}

// The embed player at https://player.example (its URL options `query`) inside a host page at
// https://a.example that keeps every message in window.received and posts with window.send
// (Playwright answers every request from build/web); resolves with the host page once the
// player said ready. The context goes into `contexts` (the caller closes it).
export async function openPlayerHost(browser, query, contexts) {
  const context = await browser.newContext({ viewport: { width: 900, height: 600 } });
  contexts.add(context);
  const embed = 'https://player.example/embed.html?' + query + '&allowOrigins=' + encodeURIComponent('https://a.example');
  const host = `<!doctype html><meta charset="utf-8"><title>host</title>
<iframe id="player" src="${embed}" width="480" height="300"></iframe>
<script>
  window.received = [];
  addEventListener('message', (e) => window.received.push(e.data));
  window.send = (m) => document.getElementById('player').contentWindow.postMessage(m, '*');
</script>`;
  await context.route('**/*', async (route) => {
    const url = new URL(route.request().url());
    if (url.pathname === '/host.html') return route.fulfill({ contentType: 'text/html', body: host });
    const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml' };
    try {
      return route.fulfill({ contentType: types[path.extname(url.pathname)] || 'application/octet-stream',
        body: await readFileAsync(path.join(webDir, path.normalize(url.pathname))) });
    } catch (e) { return route.fulfill({ status: 404, body: 'not found' }); }
  });
  const page = await context.newPage();
  await page.goto('https://a.example/host.html');
  await page.waitForFunction(() => window.received.some((m) => m && m.event === 'ready'), null, { timeout: 60000 });
  return page;
}

// Keeps the view's next frame in the page as window.__shots[name] (ImageData, from
// savePNG()); with `file`, also writes the PNG to build/test-artifacts.
export async function keepFrame(page, name, file) {
  const png = await page.evaluate(async ([name, bytesToo]) => {
    const blob = await window.playground.savePNG();
    const bitmap = await createImageBitmap(blob);
    const c = document.createElement('canvas');
    c.width = bitmap.width;
    c.height = bitmap.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    (window.__shots = window.__shots || {})[name] = ctx.getImageData(0, 0, c.width, c.height);
    if (!bytesToo) return '';
    let s = '';
    for (const b of new Uint8Array(await blob.arrayBuffer())) s += String.fromCharCode(b);
    return btoa(s);
  }, [name, Boolean(file)]);
  if (file) {
    mkdirSync(artifacts, { recursive: true });
    writeFileSync(path.join(artifacts, file), Buffer.from(png, 'base64'));
  }
}

// The image behind `selector` (its CSS background, as the poster under autoplay=0's Play
// button): its URL, natural width and mean grey (0..255) drawn at 64 x 64.
export async function backgroundLook(page, selector = '.stage') {
  return page.evaluate(async (selector) => {
    const bg = getComputedStyle(document.querySelector(selector)).backgroundImage;
    const found = /url\("?([^")]+)"?\)/.exec(bg);
    if (!found) return { url: null, w: 0, mean: 0 };
    const img = new Image();
    img.src = found[1];
    await img.decode();
    const c = document.createElement('canvas');
    c.width = 64; c.height = 64;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0, 64, 64);
    const d = g.getImageData(0, 0, 64, 64).data;
    let sum = 0;
    for (let i = 0; i < d.length; i += 4) sum += (d[i] + d[i + 1] + d[i + 2]) / 3;
    return { url: found[1], w: img.naturalWidth, mean: sum / (64 * 64) };
  }, selector);
}
