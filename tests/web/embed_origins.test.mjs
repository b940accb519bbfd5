// Issue 23: the iframe player's allowOrigins, pinned. The pages are served at made-up https
// origins (Playwright answers every request from build/web, so each host, sender and the
// player has its own real origin): an empty list obeys no one; an origin that a listed one is
// a prefix of, a look-alike host, another port or scheme, and a sandboxed page ('null') are
// all ignored; replies and events go to the requesting (or parent) origin exactly, never '*';
// an entry that is not an origin ('*', 'null', a path, a trailing slash) is refused aloud.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { launch, problems, closeLeftovers, webDir } from './page_helpers.mjs';

let browser;
// NOTE: the host contexts are made here (they route every request), so a failed assertion's
// leftovers are closed here too, or a player left running slows the tests after it.
const hostContexts = new Set();
before(async () => { browser = await launch(); });
afterEach(async () => {
  await closeLeftovers();
  for (const c of [...hostContexts]) await c.close().catch(() => {});
  hostContexts.clear();
});
after(async () => { await browser.close(); });

const HOST = 'https://a.example';
const PLAYER = 'https://player.example';
// Senders beside the player (frames of the host page) at origins that must not drive it.
const STRANGERS = {
  prefix: 'https://a.example.evil.com',  // the listed origin is a prefix of it
  lookalike: 'https://a.examp1e',
  subdomain: 'https://sub.a.example',
  port: 'https://a.example:8443',
};
// NOTE: an https page may not frame an http one (mixed content): the other scheme is a host
// page of its own, http://a.example, beside a player that lists https://a.example.

// A host page: the player (frame 0), then one sender frame per origin; `null` is a sandboxed one.
const hostPage = (embed, senders) => `<!doctype html><meta charset="utf-8"><title>host</title>
<iframe id="player" src="${embed}" width="480" height="300"></iframe>
${senders.map((s) => s === 'null' ? `<iframe sandbox="allow-scripts" src="${HOST}/sender.html"></iframe>`
    : `<iframe src="${s}/sender.html"></iframe>`).join('\n')}
<script>
  window.received = [];
  addEventListener('message', (e) => window.received.push({ origin: e.origin, data: e.data }));
  window.send = (m) => document.getElementById('player').contentWindow.postMessage(m, '*');
</script>`;
const SENDER = `<!doctype html><meta charset="utf-8"><title>sender</title><script>
  window.received = [];
  addEventListener('message', (e) => window.received.push({ origin: e.origin, data: e.data }));
  window.send = (m) => parent[0].postMessage(m, '*');
</script>`;

// In the player's frame: every postMessage it makes (a reply through event.source, an event
// through window.parent) is recorded with its targetOrigin before it is sent.
function recordPosts() {
  if (!location.pathname.endsWith('/embed.html')) return;
  window.posted = [];
  const wrap = (target, kind) => ({
    postMessage(message, targetOrigin) {
      window.posted.push({ kind, targetOrigin, type: message && message.type, event: message && message.event });
      return target.postMessage(message, targetOrigin);
    },
  });
  const source = Object.getOwnPropertyDescriptor(MessageEvent.prototype, 'source');
  Object.defineProperty(MessageEvent.prototype, 'source', {
    configurable: true, get() { const s = source.get.call(this); return s ? wrap(s, 'reply') : s; },
  });
  const parent = window.parent;
  Object.defineProperty(window, 'parent', { configurable: true, get: () => wrap(parent, 'parent') });
}

// Opens the host page at `host` with the player at PLAYER (query: the player's).
async function openHost(playerQuery, senders = [], host = HOST) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  hostContexts.add(context);
  const closeLater = () => { hostContexts.delete(context); return context.close().catch(() => {}); };
  const embed = PLAYER + '/embed.html?grid=64&sponge=8&backend=cpu' + playerQuery;
  await context.route('**/*', async (route) => {
    const url = new URL(route.request().url());
    if (url.pathname === '/host.html') return route.fulfill({ contentType: 'text/html', body: hostPage(embed, senders) });
    if (url.pathname === '/sender.html') return route.fulfill({ contentType: 'text/html', body: SENDER });
    const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml' };
    try {
      const body = await readFile(path.join(webDir, path.normalize(url.pathname)));
      return route.fulfill({ contentType: types[path.extname(url.pathname)] || 'application/octet-stream', body });
    } catch (e) { return route.fulfill({ status: 404, body: 'not found' }); }
  });
  await context.addInitScript(recordPosts);
  const page = await context.newPage();
  const console = [];
  page.on('console', (m) => console.push({ type: m.type(), text: m.text() }));
  page.on('pageerror', (e) => console.push({ type: 'error', text: 'pageerror: ' + e.message }));
  await page.goto(host + '/host.html');
  const frameAt = async (origin, sandboxed) => {
    for (let i = 0; i < 200; i++) {
      for (const f of page.frames()) {
        if (f === page.mainFrame() || !f.url().startsWith(origin + '/')) continue;
        const ok = await f.evaluate((sb) => !!window.received && (sb ? origin === 'null' : origin !== 'null'), sandboxed).catch(() => false);
        if (ok) return f;
      }
      await new Promise((r) => setTimeout(r, 50));
    }
    throw new Error('no frame at ' + origin);
  };
  const player = async () => {
    for (let i = 0; i < 600; i++) {
      const f = page.frames().find((x) => x.url().startsWith(PLAYER + '/embed.html'));
      if (f && await f.evaluate(() => !!(window.playground || window.playgroundError)).catch(() => false)) return f;
      await new Promise((r) => setTimeout(r, 100));
    }
    throw new Error('the player did not start');
  };
  return { page, context, console, closeLater, frameAt, player };
}

// Sends the calls from a frame (or the host page) and returns what came back within `ms`
// (sooner once every call has its reply).
// NOTE: a reply that should come is waited for up to 10 s (a loaded machine's player may be
// slow); one that should not is given 800 ms, in which an obeyed call has long replied.
async function ask(frame, calls, ms = 10000) {
  return frame.evaluate(async ({ calls, ms }) => {
    for (const [id, type, args] of calls) window.send({ type, id, args });
    const t = Date.now();
    while (Date.now() - t < ms) {
      if (calls.every(([id]) => window.received.some((m) => m.data && m.data.type === 'sumyeon:result' && m.data.id === id))) break;
      await new Promise((r) => setTimeout(r, 30));
    }
    return window.received;
  }, { calls, ms });
}
const bodies = (player) => player.evaluate(() => { window.playground.step(1); return window.playground.stats().bodies; });

test('allowOrigins lists one origin: a prefix-extended, look-alike, other-port or null sender is ignored; replies go to the asker exactly', async () => {
  const h = await openHost('&allowOrigins=' + encodeURIComponent(HOST), [...Object.values(STRANGERS), 'null']);
  const player = await h.player();
  await player.evaluate(() => window.playground.pause());
  await h.page.waitForFunction(() => window.received.some((m) => m.data && m.data.event === 'ready'), null, { timeout: 20000 });
  for (const [name, origin] of [...Object.entries(STRANGERS), ['null', 'null']]) {
    const sender = await h.frameAt(name === 'null' ? HOST : origin, name === 'null');
    const got = await ask(sender, [[1, 'sumyeon:fire', []], [2, 'sumyeon:stats', []], [3, 'sumyeon:set', [{ dp: 0.1 }]]], 800);
    assert.deepEqual(got, [], `${name} (${origin}): no reply, no event`);
    assert.equal(await bodies(player), 0, `${name} (${origin}): its fire was not obeyed`);
    assert.notEqual(await player.evaluate(() => window.playground.get().dp), 0.1, `${name}: its set was not obeyed`);
  }
  // The listed origin is obeyed, and every message the player sent went to it by name.
  const got = await ask(h.page, [[10, 'sumyeon:fire', []], [11, 'sumyeon:stats', []]]);
  const replies = got.filter((m) => m.data.type === 'sumyeon:result');
  assert.deepEqual(replies.map((m) => [m.origin, m.data.id, m.data.ok]), [[PLAYER, 10, true], [PLAYER, 11, true]]);
  assert.equal(replies[1].data.value.bodies, 1);
  const posted = await player.evaluate(() => window.posted);
  assert.ok(posted.some((p) => p.kind === 'reply') && posted.some((p) => p.kind === 'parent' && p.event === 'ready'), JSON.stringify(posted));
  assert.deepEqual(posted.filter((p) => p.targetOrigin !== HOST), [], 'every reply and event names the host origin, never *');
  assert.deepEqual(problems(h.console), []);
  await h.closeLater();
});

test('allowOrigins empty or left out obeys no one; a host of another scheme is not the listed origin', async () => {
  for (const [q, host] of [['', HOST], ['&allowOrigins=%20,%20', HOST], ['&allowOrigins=' + encodeURIComponent(HOST), 'http://a.example']]) {
    const h = await openHost(q, [], host);
    const player = await h.player();
    await player.evaluate(() => window.playground.pause());
    const got = await ask(h.page, [[1, 'sumyeon:fire', []], [2, 'sumyeon:stats', []]], 1000);
    assert.deepEqual(got, [], `'${q}' from ${host}: no reply, no ready event`);
    assert.equal(await bodies(player), 0, `'${q}': the fire was not obeyed`);
    assert.deepEqual(await player.evaluate(() => window.posted), [], `'${q}': nothing posted`);
    assert.deepEqual(problems(h.console), [], q);
    await h.closeLater();
  }
});

test("allowOrigins entries that are not an origin ('*', 'null', a path, a trailing slash) are refused aloud; upper case is the same origin", async () => {
  const bad = ['*', 'null', HOST + '/', HOST + '/course', 'ftp://a.example', 'a.example'];
  const list = [...bad, 'HTTPS://A.Example'].join(',');
  const h = await openHost('&allowOrigins=' + encodeURIComponent(list), ['null', 'https://b.example']);
  const player = await h.player();
  await player.evaluate(() => window.playground.pause());
  // Said on the player's page and in the console, naming each entry.
  const shown = await player.evaluate(() => [...document.querySelectorAll('#messages .message')].map((m) => m.textContent));
  for (const entry of bad) {
    assert.ok(shown.some((t) => t.includes(`allowOrigins: '${entry}' is refused`)), `the page names '${entry}': ${JSON.stringify(shown)}`);
    assert.ok(h.console.some((m) => m.type === 'warning' && m.text.includes(`'${entry}' is refused`)), `the console names '${entry}'`);
  }
  // The host (listed in upper case) is told each as an error event, and is obeyed.
  await h.page.waitForFunction((n) => window.received.filter((m) => m.data.event === 'error').length >= n, bad.length, { timeout: 20000 });
  const errors = await h.page.evaluate(() => window.received.filter((m) => m.data.event === 'error').map((m) => m.data.detail.message));
  assert.deepEqual(errors.map((t) => /allowOrigins: '(.*)' is refused/.exec(t)[1]), bad);
  // Neither a sandboxed sender ('null' listed) nor any other origin ('*' listed) drives it.
  for (const [origin, sandboxed] of [[HOST, true], ['https://b.example', false]]) {
    const sender = await h.frameAt(origin, sandboxed);
    assert.deepEqual(await ask(sender, [[1, 'sumyeon:fire', []], [2, 'sumyeon:stats', []]], 800), [], `${sandboxed ? 'null' : origin}: no reply`);
    assert.equal(await bodies(player), 0, `${sandboxed ? 'null' : origin}: not obeyed`);
  }
  const got = await ask(h.page, [[5, 'sumyeon:stats', []]]);
  const reply = got.find((m) => m.data.type === 'sumyeon:result');
  assert.ok(reply && reply.data.ok && reply.origin === PLAYER, 'HTTPS://A.Example is https://a.example: obeyed');
  assert.deepEqual(await player.evaluate(() => window.posted.filter((p) => p.targetOrigin !== 'https://a.example')), []);
  const others = problems(h.console).filter((m) => !(m.type === 'warning' && /allowOrigins: '.*' is refused/.test(m.text)));
  assert.deepEqual(others, []);
  await h.closeLater();
});
