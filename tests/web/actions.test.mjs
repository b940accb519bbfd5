// Issue 21: actions as data. The core's action table (core/action_table.h), as the JS API
// gives it (p.actions()), walked row by row: every action is a method of the API and a call
// of the embed protocol; every argument refuses a value just past its range with the same
// message on both, the core's one format ("<name>: '<value>' is out of range <range>");
// the ranges are the ones known from outside the table (the square's side, the grid).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers, openPlayerHost } from './page_helpers.mjs';

let browser;
const contexts = new Set();
before(async () => { browser = await launch(); });
afterEach(async () => {
  await closeLeftovers();
  for (const c of [...contexts]) await c.close().catch(() => {});
  contexts.clear();
});
after(async () => { await browser.close(); });

// A value just past the argument's range (as tests/test_actions.cpp takes it).
const outside = (a) => a.max + Math.max(1, Math.abs(a.max));
// What the core says for it: the argument's name in messages, the value, the range.
const wanted = (a, v) => `${a.name}: '${v}' is out of range ${a.range}`;

test('the JS API offers every action of the table, each argument refused past its range in the core\'s words', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&size=12&sponge=4');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    const table = p.actions(), out = { table, missing: [], errors: [], bodies: 0, steps0: p.stats().steps };
    const outside = (a) => a.max + Math.max(1, Math.abs(a.max));
    for (const action of table) {
      if (typeof p[action.name] !== 'function') { out.missing.push(action.name); continue; }
      if (action.name === 'loadMesh' || action.name === 'line' || action.name === 'intensityLine') continue;  // their own forms below
      for (const a of action.args) {
        const v = outside(a);
        const arg = action.name === 'step' ? v : { [a.key]: v };
        try { p[action.name](arg); out.errors.push([action.name, a.key, v, 'accepted']); } catch (e) { out.errors.push([action.name, a.key, v, e.name + ': ' + e.message]); }
      }
    }
    out.bodies = p.stats().bodies;
    out.steps = p.stats().steps;
    try { p.line({ row: 64 }); } catch (e) { out.line = e.message; }
    try { p.fire({ colour: 1 }); } catch (e) { out.unknown = e.message; }
    try { p.dent({ depth: 5n }); } catch (e) { out.bigint = e.message; }
    try { p.drop({ radius: [0.3] }); } catch (e) { out.array = e.message; }
    try { p.step('5'); } catch (e) { out.stepText = e.message; }
    return out;
  });
  const byName = Object.fromEntries(r.table.map((a) => [a.name, a]));
  for (const name of ['fire', 'jumpFish', 'drop', 'dent', 'add', 'loadMesh', 'step', 'line']) assert.ok(byName[name], name);
  assert.deepEqual(r.missing, []);
  // Ranges from outside the table: the square of 12 m, the grid of 64 (spacing 12/63 m).
  const arg = (action, key) => byName[action].args.find((a) => a.key === key);
  assert.equal(arg('drop', 'x').range, '[-6, 6]');
  assert.equal(arg('dent', 'radius').min, 12 / 63);
  assert.equal(arg('line', 'row').range, '[0, 63]');
  assert.equal(arg('step', 'n').range, '[0, 100000]');
  assert.equal(arg('fire', 'elevation').range, '[0, 89]');
  for (const [action, key, v, message] of r.errors) {
    assert.ok(message.startsWith('RangeError: ' + wanted(arg(action, key), v)), `${action} ${key}: ${message}`);
  }
  assert.equal(r.bodies, 0, 'a refused action adds nothing');
  assert.equal(r.steps, r.steps0, 'a refused step runs nothing');
  assert.match(r.line, /^line: row '64' is out of range: an integer in \[0, 63\]/);
  assert.equal(r.unknown, "'colour' is not a known key; known: elevation, azimuth, force, radius, density");
  assert.equal(r.bigint, 'depth: a bigint (5n) is not a number; range [0, 10] m');
  assert.equal(r.array, "radius: an array ('[0.3]') is not a number; range [0.05, 1] m");
  assert.equal(r.stepText, "step: a string ('5') is not a number; range [0, 100000] (an integer)");
  assert.deepEqual(problems(console), []);
});

// The embed player at https://player.example inside a host page at https://a.example
// (Playwright answers every request from build/web), as tests/web/embed_origins.test.mjs.
async function openPlayer() { return openPlayerHost(browser, 'grid=64&size=12&sponge=4&backend=cpu', contexts); }

test('the embed protocol offers every action of the table with the API\'s ranges and messages', async () => {
  const page = await openPlayer();
  const player = page.frames().find((f) => f.url().startsWith('https://player.example/'));
  const table = await player.evaluate(() => window.playground.actions());
  const calls = [];
  let id = 0;
  for (const action of table) {
    // A call that must succeed (the protocol has it), then each argument past its range.
    const good = { fire: [], jumpFish: [], drop: [{ radius: 0.2 }], dent: [{ depth: 0.1 }], add: [{ kind: 'buoy', x: 1 }],
      step: [2], line: [{ row: 3 }], loadMesh: [new TextEncoder().encode('not a mesh').buffer],
      // The wave lab's rows (ids from 0 in the order placed: the wall is 0, the slits 1).
      wall: [{ x0: -3, z0: 0, x1: 3, z1: 0 }], slits: [{ x0: -5, z0: 2, x1: 5, z1: 2, n: 2, w: 0.5, d: 2 }],
      block: [{ x0: 1, z0: 1, x1: 2, z1: 2 }], disc: [{ x: -3, z: -3, r: 0.5 }],
      medium: [{ shape: 'disc', x: 3, z: -3, r: 1, s: 0.5 }], source: [{ x: 0, z: -4, f: 1 }],
      lineSource: [{ x0: -5, z0: -5, x1: 5, z1: -5, f: 1, wave: 'pulse' }], moveLab: [{ id: 0, dx: 0.5 }],
      removeLab: [1], clearLab: [],
      // The probes (ids from 0): one placed, removed, then none.
      probe: [{ x: 1, z: 2 }], removeProbe: [0], clearProbes: [],
      // The intensity (startIntensity comes first in the table): line's specs on the mean.
      startIntensity: [{}], intensityLine: [{ row: 3 }] }[action.name];
    assert.ok(good, 'a good call for ' + action.name);
    calls.push({ id: ++id, action: action.name, type: 'sumyeon:' + action.name, args: good, good: true });
    if (action.name === 'line' || action.name === 'loadMesh' || action.name === 'intensityLine') continue;
    for (const a of action.args) {
      const v = outside(a);
      calls.push({ id: ++id, action: action.name, arg: a, v, type: 'sumyeon:' + action.name, args: [action.name === 'step' ? v : { [a.key]: v }] });
    }
  }
  const received = await page.evaluate(async (calls) => {
    for (const c of calls) window.send({ type: c.type, id: c.id, args: c.args });
    const t = Date.now();
    while (Date.now() - t < 20000 && !calls.every((c) => window.received.some((m) => m && m.id === c.id))) await new Promise((r) => setTimeout(r, 30));
    return window.received.filter((m) => m && m.type === 'sumyeon:result');
  }, calls.map(({ id, type, args }) => ({ id, type, args })));
  for (const c of calls) {
    const reply = received.find((m) => m.id === c.id);
    assert.ok(reply, `sumyeon:${c.action} has no reply: not a call of the protocol`);
    if (c.action === 'loadMesh') { assert.equal(reply.ok, false); assert.match(reply.error, /mesh/i); continue; }
    if (c.good) { assert.equal(reply.ok, true, `${c.action}: ${reply.error}`); continue; }
    assert.equal(reply.ok, false, `${c.action} ${c.arg.key} ${c.v} accepted`);
    assert.ok(reply.error.startsWith(wanted(c.arg, c.v)), `${c.action} ${c.arg.key}: ${reply.error}`);
  }
  // line's samples come back as a list (a typed array would be an object in JSON).
  const line = received.find((m) => m.id === calls.find((c) => c.action === 'line').id);
  assert.ok(Array.isArray(line.value) && line.value.length === 64, JSON.stringify(line).slice(0, 200));
});
