// What happens in the water, in words, for a screen reader (issue 24 item 7): a polite live
// region (role=status) beside the playground's canvas that says, in the page's language
// (web/panel_text.js), "Shell landed 6.2 m from the cannon; crater 0.4 m deep.", "The fish
// leaps.", "The fish dives back in.", "The waves reach the far wall.", at most one sentence
// every MIN_GAP_MS (2 s): a sentence that comes sooner waits its turn (at most QUEUE_MAX wait;
// the oldest waiting is dropped). Read through the playground's API only (stats, bodies,
// lineAsync), after drawn frames.
// window.SumyeonNarrator.attach(playground, {lang, container}) -> {element, said, detach()}:
//   element the live region (visually hidden, in `container` or after the canvas), said the
//   sentences said so far [{text, at}], detach() removes it and stops listening.
(function (global) {
  'use strict';

  const MIN_GAP_MS = 2000;       // one sentence every two seconds at most
  const QUEUE_MAX = 4;
  const CRATER_STEPS = 30;       // the crater's depth: the lowest water near the impact over these steps
  const CRATER_RADIUS = 0.4;     // metres around the impact
  const WALL_STEPS = 1800;       // a shot's waves are watched for the far wall this long (steps)
  // metres: the far wall's water no longer level along the wall (a wave front; the whole
  // water's rise when a body displaces it is level and does not count)
  const WALL_RISE = 0.003;

  // Visually hidden, still read: set through the CSSOM, so a strict style-src allows it.
  function hide(element) {
    Object.assign(element.style, { position: 'absolute', width: '1px', height: '1px', margin: '-1px', padding: '0',
      border: '0', overflow: 'hidden', clipPath: 'inset(50%)', whiteSpace: 'nowrap' });
  }

  // The region itself: beside the canvas (or in `container`), in the page's language.
  function makeRegion(canvas, t, container) {
    const region = canvas.ownerDocument.createElement('div');
    region.className = 'sumyeon-live';
    region.setAttribute('role', 'status');
    region.setAttribute('aria-live', 'polite');
    region.setAttribute('aria-atomic', 'true');
    region.setAttribute('aria-label', t.liveRegion);
    region.lang = t.lang;
    hide(region);
    if (container) container.appendChild(region); else canvas.insertAdjacentElement('afterend', region);
    return region;
  }

  // say(text): now, or once MIN_GAP_MS have passed since the last sentence.
  function makeSpeaker(region) {
    const said = [], queue = [];
    let lastAt = -Infinity, timer = null;
    function flush() {
      timer = null;
      if (!queue.length) return;
      const now = global.performance.now();
      if (now - lastAt < MIN_GAP_MS) { timer = setTimeout(flush, MIN_GAP_MS - (now - lastAt)); return; }
      const text = queue.shift();
      lastAt = now;
      region.textContent = text;
      said.push({ text, at: now });
      if (queue.length) timer = setTimeout(flush, MIN_GAP_MS);
    }
    function say(text) {
      queue.push(text);
      while (queue.length > QUEUE_MAX) queue.shift();
      if (!timer) flush();
    }
    return { say, said, stop: () => { if (timer) clearTimeout(timer); } };
  }

  // Watches the playground after each drawn frame: new fish, first touches of the water
  // (stats().impacts), the craters of shells and the waves on their way to the far wall.
  function watcher(playground, t, say) {
    const one = (v) => (Math.round(v * 10) / 10).toFixed(1);
    let impacts = playground.stats().impacts;
    let fishSeen = new Set(playground.bodies().filter((b) => b.kind === 'fish').map((b) => b.id));
    const craters = [];  // {x, z, step, distance, lowest, reading}: shells' craters being measured
    const state = { wall: null };  // {until, base, reading}: a shot's waves on their way to the far wall

    function lowestNear(c) {
      c.reading = true;
      playground.lineAsync({ x0: c.x - CRATER_RADIUS, z0: c.z, x1: c.x + CRATER_RADIUS, z1: c.z, samples: 9 })
        .then((ys) => { for (const y of ys) if (Number.isFinite(y)) c.lowest = Math.min(c.lowest, y); })
        .catch(() => {}).then(() => { c.reading = false; });
    }
    function farWall(w) {
      const p = playground.get(), cell = p.size / p.grid;
      const margin = (p.boundary === 'absorb' ? p.sponge + 2 : 2) * cell;
      const z = p.size / 2 - margin;
      w.reading = true;
      playground.lineAsync({ x0: -p.size / 2 + margin, z0: z, x1: p.size / 2 - margin, z1: z, samples: 33 })
        .then((ys) => {
          let lo = Infinity, hi = -Infinity;
          for (const y of ys) if (Number.isFinite(y)) { lo = Math.min(lo, y); hi = Math.max(hi, y); }
          const peak = hi > lo ? hi - lo : 0;
          if (w.base === null) w.base = peak;
          else if (state.wall === w && peak > Math.max(WALL_RISE, 3 * w.base)) { state.wall = null; say(t.liveFarWall); }
        }).catch(() => {}).then(() => { w.reading = false; });
    }
    // A first touch: what touched (the nearest body), where, from the cannon.
    function impact(p, s, bodies) {
      const at = s.lastImpact, start = p.shotLine().start;
      let nearest = null, best = Infinity;
      for (const b of bodies) {
        const d = Math.hypot(b.x - at.x, b.z - at.z);
        if (d < best) { best = d; nearest = b; }
      }
      const distance = Math.hypot(at.x - start[0], at.z - start[2]);
      const kind = nearest ? nearest.kind : 'shell';
      if (kind === 'fish') { say(t.liveFishDives); return; }
      if (kind === 'shell') craters.push({ x: at.x, z: at.z, step: at.step, distance, lowest: 0, reading: false });
      else say(t.liveLanded(one(distance)));
      state.wall = { until: s.steps + WALL_STEPS, base: null, reading: false };
    }
    return function onFrame(p) {
      const s = p.stats(), bodies = p.bodies();
      for (const b of bodies) if (b.kind === 'fish' && !fishSeen.has(b.id)) { fishSeen.add(b.id); say(t.liveFishLeaps); }
      fishSeen = new Set([...fishSeen].filter((id) => bodies.some((b) => b.id === id)));
      if (s.impacts > impacts && s.lastImpact) { impacts = s.impacts; impact(p, s, bodies); }
      for (const c of craters.slice()) {
        if (c.reading) continue;
        if (s.steps - c.step < CRATER_STEPS) { lowestNear(c); continue; }
        say(t.liveShell(one(c.distance), one(Math.max(0, -c.lowest))));
        craters.splice(craters.indexOf(c), 1);
      }
      const w = state.wall;
      if (w && !w.reading) { if (s.steps > w.until) state.wall = null; else farWall(w); }
    };
  }

  function attach(playground, options) {
    const o = options || {};
    const t = global.SumyeonPanelText.for(o.lang);
    const region = makeRegion(playground.canvas, t, o.container);
    const speaker = makeSpeaker(region);
    const off = playground.onFrame(watcher(playground, t, speaker.say));
    return {
      element: region, said: speaker.said,
      detach() { off(); speaker.stop(); region.remove(); },
    };
  }

  global.SumyeonNarrator = { attach, MIN_GAP_MS };
})(typeof window !== 'undefined' ? window : globalThis);
