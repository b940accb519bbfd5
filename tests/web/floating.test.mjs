// Issue 10 in the browser: floating bodies through the public API (p.add, p.bodies, p.kinds)
// and the panel, on both backends. On the GPU backend (SwiftShader here) the floaters' water
// samples come from a gather pass read back asynchronously: the frame loop never waits, and
// a WebGL fence only turns between tasks, so they come at least a frame late (the wave test
// runs at most 2 steps a frame, so that SwiftShader's slow frames do not make them older).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser.close(); });
afterEach(closeLeftovers);

// NOTE: Chromium prints a "performance warning: READ-usage buffer was written, then fenced, but
// written again before being read back" for each reuse of the gather's pack buffers, although
// each is read (getBufferSubData) after its fence is seen signalled, a frame later (src/core/README.md,
// "Floating bodies"); it is advice, not an error, and is the only message let through.
const PACK_ADVICE = 'READ-usage buffer was written, then fenced';
function errorsOf(console) { return problems(console).filter((m) => !m.text.includes(PACK_ADVICE)); }

function thrown(page, fn) {
  return page.evaluate(`(() => { try { (${fn})(window.playground); return null; }
    catch (e) { return { name: e.name, message: e.message }; } })()`);
}

test('p.add() places each floating kind at its draft; bad options name the key and change nothing', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&size=12');
  await page.evaluate(() => window.playground.pause());
  const kinds = await page.evaluate(() => window.playground.kinds());
  assert.deepEqual(kinds.filter((k) => k.placeable).map((k) => k.name), ['buoy', 'boat', 'duck', 'mesh']);
  assert.deepEqual(kinds.filter((k) => !k.placeable).map((k) => k.name), ['shell', 'fish', 'sphere']);
  const ids = await page.evaluate(() => ['buoy', 'boat', 'duck'].map((kind, i) =>
    window.playground.add({ kind, x: -3 + 3 * i, z: 1, heading: 30 })));
  assert.deepEqual(ids, [0, 1, 2]);
  const bodies = await page.evaluate(() => window.playground.bodies());
  assert.deepEqual(bodies.map((b) => b.kind), ['buoy', 'boat', 'duck']);
  for (const b of bodies) {
    assert.equal(b.motion, 'float');
    assert.ok(Math.abs(b.heading - 30) < 1e-3, `${b.kind} heading ${b.heading}`);
    assert.ok(b.tilt < 1e-3 && b.attitude.length === 4);
  }
  // The buoy rests half under water: its 0.3 m ball's centre 6 cm above its centre of mass.
  assert.ok(Math.abs(bodies[0].y + 0.06) < 1e-4, `buoy y ${bodies[0].y}`);
  const cases = [
    ['p => p.add({ kind: "submarine" })', "kind: 'submarine' is not a kind that floats; valid kinds: buoy|boat|duck|mesh"],
    ['p => p.add({ kind: "fish" })', "kind: 'fish' is not a kind that floats"],
    ['p => p.add({ kind: 3 })', "kind: a number ('3') is not a string"],
    ['p => p.add({ x: 100 })', 'x:'],
    ['p => p.add({ vy: 1e9 })', 'vy:'],
    ['p => p.add({ heading: "north" })', 'heading:'],
    ['p => p.add({ colour: 1 })', "'colour' is not a known key"],
    ['p => p.add({ kind: "mesh" })', 'load a mesh file first'],
    ['p => p.add(7)', 'add: expected an object'],
  ];
  for (const [fn, text] of cases) {
    const e = await thrown(page, fn);
    assert.ok(e && e.message.includes(text), `${fn}: ${e && e.message}`);
  }
  assert.equal(await page.evaluate(() => window.playground.bodies().length), 3);
  assert.deepEqual(problems(console), []);
});

for (const backend of ['cpu', 'gpu']) {
  test(`a shell's wave pushes a floater away on the ${backend} backend, and nothing stalls`, async () => {
    const { page, console } = await openPage(browser, `?backend=${backend}&grid=160&size=12&stepsPerFrame=1`);
    const result = await page.evaluate(async () => {
      const p = window.playground;
      p.pause();
      const id = p.add({ kind: 'buoy', x: 2, z: 0.5 });
      p.step(180);
      const before = p.bodies().find((b) => b.id === id);
      p.drop({ x: 0, z: 0.5, radius: 0.4, height: 2 });
      p.resume();
      // Frames of the page's own loop, a step each (real time at 60 Hz): on the GPU the samples
      // come back through a fence, on SwiftShader about 7 frames late. (At 2 steps a frame they
      // were often older than the 8 steps that push with the full slope, and the push varied
      // from 0.04 to 0.3 m between runs.)
      const frames = [], lags = [];
      let last = performance.now();
      await new Promise((done) => {
        const tick = () => {
          const now = performance.now();
          frames.push(now - last);
          lags.push(p.stats().floaterLag);
          last = now;
          if (p.stats().steps >= 180 + 300) done(); else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      });
      const after = p.bodies().find((b) => b.id === id);
      return { backend: p.stats().backend, dx: after.x - before.x, y: after.y, level: after.waterLevel,
        frames: frames.length, lagMax: Math.max(...lags.slice(10)),
        lagMean: lags.slice(10).reduce((a, b) => a + b, 0) / (lags.length - 10) };
    });
    assert.equal(result.backend, backend);
    assert.ok(result.dx > 0.05, `pushed away: ${JSON.stringify(result)}`);
    // The samples keep coming: 1 step old on the cpu (the water the last step left), a few
    // frames on the gpu, never stuck (the lag counts up while the page is paused).
    if (backend === 'cpu') assert.equal(result.lagMax, 1, JSON.stringify(result));
    else assert.ok(result.lagMean > 1 && result.lagMax < 60, `samples come back: ${JSON.stringify(result)}`);
    assert.ok(Number.isFinite(result.y) && Math.abs(result.y) < 0.5);
    assert.deepEqual(errorsOf(console), []);
  });
}

test('the panel places the chosen kind and shows what it did', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
  await page.click('#group-objects > summary');
  await page.selectOption('#kind', 'duck');
  await page.click('#place');
  await page.selectOption('#kind', 'boat');
  await page.click('#place');
  const kinds = await page.evaluate(() => window.playground.bodies().map((b) => b.kind));
  assert.deepEqual(kinds.filter((k) => k !== 'shell'), ['duck', 'boat']);
  assert.match(await page.textContent('#objects-status'), /Placed: Boat/);
  assert.deepEqual(problems(console), []);
});

// A closed unit box as OBJ text (outward faces), 1 x 0.5 x 0.4 before scaling.
const BOX_OBJ = ['v -0.5 -0.25 -0.2', 'v 0.5 -0.25 -0.2', 'v 0.5 0.25 -0.2', 'v -0.5 0.25 -0.2',
  'v -0.5 -0.25 0.2', 'v 0.5 -0.25 0.2', 'v 0.5 0.25 0.2', 'v -0.5 0.25 0.2',
  'f 1 4 3 2', 'f 5 6 7 8', 'f 1 2 6 5', 'f 2 3 7 6', 'f 3 4 8 7', 'f 4 1 5 8'].join('\n');

test('your own object: loadMesh() from bytes, the panel and a drop on the view; bad files change nothing', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
  const info = await page.evaluate(async (text) => {
    const p = window.playground;
    p.pause();
    const info = await p.loadMesh(new TextEncoder().encode(text), { name: 'box.obj', size: 2, density: 400, spheres: 6 });
    p.add({ kind: 'mesh', x: 1, z: 1, height: 1 });
    return info;
  }, BOX_OBJ);
  // Scaled to 2 m: 2 x 1 x 0.8 = 1.6 m^3, 640 kg at 400 kg/m^3.
  assert.equal(info.format, 'obj');
  assert.equal(info.closed, true);
  assert.ok(Math.abs(info.volume - 1.6) < 1e-3, `volume ${info.volume}`);
  assert.ok(Math.abs(info.mass - 640) < 1, `mass ${info.mass}`);
  assert.equal(info.spheres, 6);
  assert.ok(info.coverage > 0.4 && info.coverage <= 1 && info.excess >= 0 && info.excess < 0.05, JSON.stringify(info));
  let bodies = await page.evaluate(() => window.playground.bodies());
  assert.deepEqual(bodies.map((b) => [b.kind, b.spheres]), [['mesh', 6]]);
  // It falls in and floats (400 kg/m^3): after 6 s its centre of mass is near the surface.
  const y = await page.evaluate(() => { window.playground.step(360); return window.playground.bodies()[0].y; });
  assert.ok(Math.abs(y) < 0.4, `floating at ${y}`);
  const bad = await page.evaluate(async () => {
    const p = window.playground, out = [];
    for (const [data, opts] of [[new TextEncoder().encode('not a mesh'), { name: 'x.obj' }],
      [new Uint8Array(10), { name: 'x.stl' }], [new TextEncoder().encode('v 0 0 0'), { name: 'a.obj', size: 500 }],
      [new Uint8Array(4), { name: 'a.obj', spheres: 100 }], [42, {}]]) {
      try { await p.loadMesh(data, opts); out.push('no error'); } catch (e) { out.push(e.name + ': ' + e.message); }
    }
    return out;
  });
  assert.match(bad[0], /RangeError: .*x\.obj/);
  assert.match(bad[1], /RangeError: .*stl/i);
  assert.match(bad[2], /meshSize: '500' is out of range \[0\.01, 100\]/);
  assert.match(bad[3], /sphereCount: '100' is out of range \[1, 64\]/);
  assert.match(bad[4], /TypeError: loadMesh: expected a File/);
  bodies = await page.evaluate(() => window.playground.bodies());
  assert.equal(bodies.length, 1);
  // The panel's file input, then Place: the object is dropped in.
  await page.click('#group-objects > summary');
  await page.setInputFiles('#mesh-file', { name: 'crate.obj', mimeType: 'text/plain', buffer: Buffer.from(BOX_OBJ) });
  await page.waitForFunction(() => /Loaded: crate\.obj/.test(document.querySelector('#objects-status').textContent));
  assert.equal(await page.inputValue('#kind'), 'mesh');
  await page.click('#place');
  // A drop on the view loads and throws it in where the shot lands.
  await page.evaluate((text) => {
    const data = new DataTransfer();
    data.items.add(new File([text], 'dropped.obj'));
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, BOX_OBJ);
  await page.waitForFunction(() => window.playground.bodies().length === 3);
  bodies = await page.evaluate(() => window.playground.bodies());
  assert.deepEqual(bodies.map((b) => b.kind), ['mesh', 'mesh', 'mesh']);
  assert.deepEqual(errorsOf(console), []);
});

test('fishSpheres switches the fish between the paper\'s spheres and sets fitted to its mesh, shown in the spheres view', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
  const counts = await page.evaluate(async () => {
    const p = window.playground, out = [];
    p.view({ spheres: true });
    for (const set of ['paper', 'fit3', 'fit8', 'fit16']) {
      p.reset();
      p.set({ fishSpheres: set });
      p.jumpFish();
      out.push(p.bodies().find((b) => b.kind === 'fish').spheres);
      await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
    }
    return out;
  });
  assert.deepEqual(counts, [3, 3, 8, 16]);
  const e = await page.evaluate(() => { try { window.playground.set({ fishSpheres: 'fit5' }); return null; } catch (e) { return e.message; } });
  assert.match(e, /fishSpheres: 'fit5' is not one of paper\|fit3\|fit8\|fit16/);
  assert.deepEqual(errorsOf(console), []);
});
