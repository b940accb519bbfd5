// Issue 24 item 3: a player that checks who may drive it and what it is asked. Over the
// iframe protocol (a host page and the player on one served origin, the host listed): a
// request that is not {type, id, args: [...]} (args not an array, missing, an unknown key, a bad
// id or protocol) gets ok: false naming what is wrong and changes nothing; `set` of a Date, a
// Map or an object with a '__proto__' key is refused; a 1 MB value comes back quoted by 80
// characters; shareLink takes http, https and file bases only. An allowOrigins list with only
// a refused entry tells the parent (an error event) and the page; a file:// host is told it
// cannot drive the player.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openUrl, problems, closeLeftovers, serve, webDir, artifacts } from './page_helpers.mjs';

let browser, server;
before(async () => { browser = await launch(); server = await serve(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); await server.close(); });

const HOST = (src) => `<!doctype html><meta charset="utf-8"><title>host</title>
<iframe id="player" src="${src}" width="480" height="300"></iframe>
<script>
  window.received = [];
  addEventListener('message', (e) => window.received.push({ origin: e.origin, data: e.data }));
  window.send = (m) => document.getElementById('player').contentWindow.postMessage(m, '*');
</script>`;

// The host page at the server's origin (routed), its player embed.html?{query}.
async function openHost(query) {
  const src = '/embed.html?grid=64&sponge=8&backend=cpu&autoplay=1' + query;
  const opened = await openUrl(browser, 'about:blank');
  await opened.page.route(server.url('/host.html'), (route) => route.fulfill({ contentType: 'text/html', body: HOST(src) }));
  await opened.page.goto(server.url('/host.html'));
  const player = async () => {
    for (let i = 0; i < 600; i++) {
      const f = opened.page.frames().find((x) => x.url().includes('/embed.html'));
      if (f && await f.evaluate(() => !!(window.playground || window.playgroundError)).catch(() => false)) return f;
      await new Promise((r) => setTimeout(r, 100));
    }
    throw new Error('the player did not start');
  };
  return Object.assign(opened, { player: await player() });
}

// Sends raw messages (made in the host page by `make`, so Dates and Maps travel as such) and
// waits for a reply to each id in `ids`.
async function ask(page, make, ids) {
  return page.evaluate(async ({ make, ids }) => {
    const start = window.received.length;
    for (const m of (0, eval)(make)()) window.send(m);
    const t = Date.now();
    const replies = () => window.received.slice(start).filter((m) => m.data && m.data.type === 'sumyeon:result');
    while (Date.now() - t < 15000 && replies().length < ids.length) await new Promise((r) => setTimeout(r, 30));
    return replies().map((m) => m.data);
  }, { make: make.toString(), ids });
}

test('a request not of the form {type, id, args: [...]} is refused naming what is wrong, and changes nothing', async () => {
  const h = await openHost('&allowOrigins=' + encodeURIComponent(server.origin));
  await h.page.waitForFunction(() => window.received.some((m) => m.data && m.data.event === 'ready'), null, { timeout: 30000 });
  const dp = await h.player.evaluate(() => window.playground.get().dp);
  const replies = await ask(h.page, () => [
    { type: 'sumyeon:set', id: 1, args: { dp: 0.123 } },                    // args an object
    { type: 'sumyeon:set', id: 2 },                                          // args missing
    { type: 'sumyeon:set', id: 3, args: 'dp=0.123' },                        // args a string
    { type: 'sumyeon:set', id: 4, args: [{ dp: 0.123 }], extra: true },      // a key the protocol has not
    { type: 'sumyeon:set', id: { n: 5 }, args: [{ dp: 0.123 }] },            // an id that is not a string or number
    { type: 'sumyeon:set', id: 6, protocol: 2, args: [{ dp: 0.123 }] },      // another protocol
    { type: 'sumyeon:set', id: 7, args: [new Date()] },                      // a Date
    { type: 'sumyeon:set', id: 8, args: [new Map([['dp', 0.123]])] },        // a Map
    { type: 'sumyeon:set', id: 9, args: [JSON.parse('{"__proto__": {"dp": 0.123}}')] },  // a __proto__ key
    { type: 'sumyeon:stats', id: 10, args: [], protocol: 1 },                // well formed: answered
  ], [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  const byId = new Map(replies.map((r) => [r.id, r]));
  const expect = {
    1: /^set: args: an object is not an array of arguments \(\[\] for none\)$/, 2: /^set: args: missing is not an array/,
    3: /^set: args: a string \('dp=0\.123'\) is not an array/, 4: /^set: 'extra' is not a key of a request; a request is \{type, id, args\}/,
    6: /^set: protocol: a number \('2'\) is not 1, the protocol this player speaks$/, 7: /^set: expected a plain object \{\.\.\.\}, got a Date/,
    8: /^set: expected a plain object \{\.\.\.\}, got a Map/, 9: /^set: '__proto__' is not a key it takes/,
  };
  for (const [id, pattern] of Object.entries(expect)) {
    const r = byId.get(Number(id));
    assert.ok(r, `request ${id} has a reply`);
    assert.equal(r.ok, false, `request ${id} is refused`);
    assert.match(r.error, pattern, `request ${id}`);
  }
  const badId = replies.find((r) => r.id === null);
  assert.ok(badId && badId.ok === false && /^set: id: an object is not a string or a finite number$/.test(badId.error), JSON.stringify(badId));
  assert.equal(byId.get(10).ok, true, 'a request with protocol: 1 is answered');
  assert.equal(await h.player.evaluate(() => window.playground.get().dp), dp, 'no refused set changed dp');
  // The same refusals through the API itself.
  const direct = await h.player.evaluate(() => ['Date', 'Map', 'proto', 'class'].map((k) => {
    const v = { Date: new Date(), Map: new Map([['dp', 0.1]]), proto: { __proto__: { dp: 0.1 } }, class: new (class P { constructor() { this.dp = 0.1; } })() }[k];
    try { window.playground.set(v); return 'no error'; } catch (e) { return e.message; }
  }));
  assert.deepEqual(direct, ['set: expected a plain object {...}, got a Date', 'set: expected a plain object {...}, got a Map',
    'set: expected a plain object {...}, got an object with a prototype of its own (not a plain {...})',
    'set: expected a plain object {...}, got an object with a prototype of its own (not a plain {...})']);
  assert.deepEqual(problems(h.console), []);
});

test('an error quotes at most 80 characters of its input (the core and the JS API); shareLink takes http, https and file bases', async () => {
  const h = await openHost('&allowOrigins=' + encodeURIComponent(server.origin));
  await h.page.waitForFunction(() => window.received.some((m) => m.data && m.data.event === 'ready'), null, { timeout: 30000 });
  const replies = await ask(h.page, () => {
    const big = 'x'.repeat(1000000);
    return [
      { type: 'sumyeon:set', id: 1, args: [{ dp: big }] },             // the core's value message
      { type: 'sumyeon:set', id: 2, args: [{ [big]: 1 }] },            // the core's unknown-key message
      { type: 'sumyeon:setCamera', id: 3, args: [{ [big]: 1 }] },      // the JS API's message
      { type: 'sumyeon:fire', id: 4, args: [{ force: big }] },         // an action's value (the action table)
      { type: 'sumyeon:shareLink', id: 5, args: ['javascript:alert(1)'] },
      { type: 'sumyeon:shareLink', id: 6, args: ['data:text/html,<b>x</b>'] },
      { type: 'sumyeon:shareLink', id: 7, args: ['https://course.example/water.html'] },
      { type: 'sumyeon:shareLink', id: 8, args: ['file:///home/lecturer/water.html'] },
      { type: 'sumyeon:shareLink', id: 9, args: ['http://course.example/w.html?week=3'] },
      { type: 'sumyeon:shareLink', id: 10, args: ['course/water.html'] },  // relative to the player: http, taken
    ];
  }, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  const byId = new Map(replies.map((r) => [r.id, r]));
  for (const id of [1, 2, 3, 4]) {
    const r = byId.get(id);
    assert.equal(r.ok, false, `${id}`);
    // (the core lists its parameters after an unknown key: about 400 characters of its own)
    assert.ok(r.error.length < 1000, `${id}: ${r.error.length} characters: ${r.error.slice(0, 300)}`);
    assert.ok(r.error.includes('x'.repeat(80)) && !r.error.includes('x'.repeat(81)), `${id} quotes 80 characters: ${r.error.slice(0, 200)}`);
    assert.match(r.error, /1000000 (bytes|characters) in all/, `${id} says how long the input was`);
  }
  assert.match(byId.get(1).error, /^dp: 'x{80}\.\.\. \(1000000 bytes in all\)' is not a decimal number; range \[0, 1\]$/);
  for (const id of [5, 6]) {
    assert.equal(byId.get(id).ok, false, `${id}`);
    assert.match(byId.get(id).error, /^shareLink: base '.*' is not an http, https or file address$/);
  }
  assert.ok(byId.get(7).ok && byId.get(7).value.startsWith('https://course.example/water.html?'), byId.get(7).value);
  assert.ok(byId.get(8).ok && byId.get(8).value.startsWith('file:///home/lecturer/water.html?'), byId.get(8).value);
  assert.ok(byId.get(9).ok && /^http:\/\/course\.example\/w\.html\?week=3&/.test(byId.get(9).value), byId.get(9).value);
  assert.ok(byId.get(10).ok && byId.get(10).value.startsWith(server.origin + '/'), 'a relative base is the player\'s address');
  // The JS API: a base that is no string, and the page's own address by default.
  const api = await h.player.evaluate(() => {
    const p = window.playground, out = [];
    for (const base of [42, { href: 'https://a.example/' }, 'javascript:void 0', 'blob:https://a.example/1']) {
      try { out.push(p.shareLink(base)); } catch (e) { out.push(e.name + ': ' + e.message); }
    }
    out.push(p.shareLink().startsWith(location.origin + '/embed.html?'));
    return out;
  });
  assert.deepEqual(api, [
    'TypeError: shareLink: base: expected an http, https or file address (a string), got 42 (a number)',
    'TypeError: shareLink: base: expected an http, https or file address (a string), got an object',
    "RangeError: shareLink: base 'javascript:void 0' is not an http, https or file address",
    "RangeError: shareLink: base 'blob:https://a.example/1' is not an http, https or file address", true]);
  assert.deepEqual(problems(h.console), []);
});

test('allowOrigins with only a refused entry (the host\'s origin with a trailing slash): the parent gets an error event and the page says so', async () => {
  const entry = server.origin + '/';
  const h = await openHost('&allowOrigins=' + encodeURIComponent(entry));
  await h.page.waitForFunction(() => window.received.some((m) => m.data && m.data.event === 'error'), null, { timeout: 30000 });
  const got = await h.page.evaluate(() => window.received.map((m) => ({ origin: m.origin, event: m.data.event, message: m.data.detail && m.data.detail.message })));
  assert.equal(got.length, 1, JSON.stringify(got));
  assert.equal(got[0].event, 'error');
  assert.equal(got[0].message, `allowOrigins: '${entry}' is refused: not an origin: give scheme://host[:port], with no path, query or trailing slash`);
  const shown = await h.player.evaluate(() => document.querySelector('#messages').textContent);
  assert.ok(shown.includes(`allowOrigins: '${entry}' is refused`), shown);
  // Still not obeyed: the host is not listed.
  const replies = await ask(h.page, () => [{ type: 'sumyeon:stats', id: 1, args: [] }], []);
  await new Promise((r) => setTimeout(r, 800));
  assert.deepEqual(replies, []);
  assert.deepEqual(await h.page.evaluate(() => window.received.filter((m) => m.data.type === 'sumyeon:result')), []);
});

test('a file:// host page cannot drive the player (its origin is null, like every such page): the player says so', async () => {
  const file = path.join(artifacts, 'player_checks_file_host.html');
  const embed = pathToFileURL(path.join(webDir, 'embed.html')).href + '?grid=64&sponge=8&backend=cpu&allowOrigins=' + encodeURIComponent('https://course.example');
  writeFileSync(file, HOST(embed));
  const { page, console } = await openUrl(browser, pathToFileURL(file).href);
  let player = null;
  for (let i = 0; i < 600 && !player; i++) {
    const f = page.frames().find((x) => x.url().includes('/embed.html'));
    if (f && await f.evaluate(() => !!(window.playground || window.playgroundError)).catch(() => false)) player = f;
    else await new Promise((r) => setTimeout(r, 100));
  }
  assert.ok(player, 'the player started');
  const shown = await player.evaluate(() => document.querySelector('#messages').textContent);
  assert.match(shown, /allowOrigins: the host page has no origin of its own \(a file:\/\/ or sandboxed page is 'null'/);
  await page.evaluate(() => window.send({ type: 'sumyeon:fire', id: 1, args: [] }));
  await new Promise((r) => setTimeout(r, 800));
  assert.equal(await player.evaluate(() => { window.playground.step(1); return window.playground.stats().bodies; }), 0, 'not obeyed');
  assert.deepEqual(await page.evaluate(() => window.received), []);
  const others = problems(console).filter((m) => !/host page has no origin of its own/.test(m.text));
  assert.deepEqual(others, []);
});
