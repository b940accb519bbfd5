// The iframe player (embed.html): one playground filling the frame, a panel or none, the
// page options below, and the postMessage protocol (version 1) through which the host page
// drives it. Query options, besides every parameter of the table:
//   preset=cannon|fish   the paper's values, then one shot or one leap
//   panel=none|compact|full (default none)   autoplay=1|0 (0: a still with a play button)
//   lang=en|ko   theme=projector   cam=yaw,pitch,distance
//   readouts=none|line|full (default line; none with panel=none)
//   allowOrigins=https://a.example,https://b.example   origins whose messages are obeyed: each
//     entry an origin (http or https, host, port; no path, not even '/'; its case does not
//     matter); an entry that is not one ('*', 'null', a path, a trailing slash) is refused
//     with a message naming it (on the page, in the console and as an error event)
// Protocol: a request {type: 'sumyeon:<call>', id, args: [...]} for call in CALLS (the
// playground's own calls and the core's actions) gets the
// reply {type: 'sumyeon:result', protocol: 1, id, ok, value | error}, sent to the requesting
// window and origin only; events {type: 'sumyeon:event', protocol: 1, event, detail} (ready,
// impact, error) go to the parent, to each allowed origin. Messages from other origins, and
// anything that is not a request of this protocol, are ignored.
(function () {
  'use strict';
  const PROTOCOL = 1;
  // The playground's own calls; every action of the core's table (fire, jumpFish, drop, dent,
  // add, loadMesh, step, line: playground.actions(), core/action_table.h) is a call too.
  const OWN_CALLS = ['set', 'get', 'filter', 'pause', 'resume', 'reset', 'stats',
    'camera', 'setCamera', 'resetView', 'shareLink', 'energy', 'probes', 'probeSeries', 'probeCSV'];
  let CALLS = OWN_CALLS;
  const query = new URLSearchParams(location.search);
  // lang, theme, panel, autoplay and preset: read as every entry page reads them (page_options.js).
  // readouts=none|line|full: the line by default (no renderer, no timings for a class); with
  // panel=none none unless given.
  const page = SumyeonPageOptions.fromQuery(location.search, { panel: 'none', readouts: 'line' });
  const lang = page.lang;
  const panelMode = page.panel;
  // allowOrigins: each entry parsed as an origin, lower-cased ('HTTPS://A.Example' is
  // https://a.example; an explicit default port is dropped); the refused ones said below.
  const refusedOrigins = [];
  function originOf(entry) {
    if (entry === '*') return { why: "'*' would let every page drive the player; list the origins" };
    if (entry.toLowerCase() === 'null') return { why: "'null' is every sandboxed or file:// page, not one origin" };
    const m = /^([a-z][a-z0-9+.-]*):\/\/([^/?#@]+)$/i.exec(entry);
    let url = null;
    try { url = new URL(entry); } catch (e) { /* below */ }
    if (!url) return { why: 'not an origin (scheme://host[:port])' };
    if (url.protocol !== 'http:' && url.protocol !== 'https:') return { why: 'not an http or https origin' };
    if (!m) return { why: 'not an origin: give scheme://host[:port], with no path, query or trailing slash' };
    return { origin: url.origin };
  }
  const allowed = [];
  for (const entry of (query.get('allowOrigins') || '').split(',').map((s) => s.trim()).filter(Boolean)) {
    const r = originOf(entry);
    if (r.origin) { if (!allowed.includes(r.origin)) allowed.push(r.origin); } else refusedOrigins.push("allowOrigins: '" + (entry.length > 80 ? entry.slice(0, 80) + '...' : entry) + "' is refused: " + r.why);
  }
  document.documentElement.lang = lang;
  if (page.theme === 'projector') document.body.classList.add('theme-projector');
  const root = document.getElementById('embed');
  if (panelMode === 'none') root.classList.add('no-panel');
  // The page's heading for a screen reader, visually hidden, until the panel brings its own.
  const heading = panelMode === 'none' || !page.autoplay ? SumyeonPageOptions.hiddenHeading(root, SumyeonPanelText.for(lang).title) : null;
  const messages = document.getElementById('messages');
  const say = (text, error) => SumyeonPanel.showMessage(messages, text, error, lang);
  window.playgroundRefusedOrigins = refusedOrigins;

  // The host page's origin, where the browser tells it (events go there only if allowed).
  // 'null' for a file:// or sandboxed parent (every such page alike).
  function parentOrigin() {
    let origin = null;
    if (location.ancestorOrigins && location.ancestorOrigins.length) origin = location.ancestorOrigins[0];
    else { try { origin = new URL(document.referrer).origin; } catch (e) { return null; } }
    return origin === 'null' || /^file:/i.test(origin) ? 'null' : origin;
  }
  // `anyParent`: the refusal of an allowOrigins entry, which only repeats what the parent
  // wrote in the frame's address, goes to the parent's origin even when it is not listed
  // (never to '*': a parent whose origin is 'null' cannot be told it).
  function post(message, anyParent) {
    if (window.parent === window) return;
    const origin = parentOrigin();
    if (!origin || origin === 'null' || !(anyParent || allowed.includes(origin))) return;
    try { window.parent.postMessage(Object.assign({ protocol: PROTOCOL }, message), origin); } catch (e) { /* not an origin */ }
  }

  // What is wrong with a request of a known call, or '': it is {type, id, args} (and, if
  // given, protocol: 1), a plain object with no other key, id a string or a finite number,
  // args an array. Quotes at most 80 characters of what was sent.
  const REQUEST_KEYS = ['type', 'id', 'args', 'protocol'];
  const shown = (v) => { const t = String(v); return t.length > 80 ? t.slice(0, 80) + '... (' + t.length + ' characters in all)' : t; };
  function requestProblem(m, call, validId) {
    const proto = Object.getPrototypeOf(m);
    if (Object.prototype.toString.call(m) !== '[object Object]' || (proto !== null && Object.getPrototypeOf(proto) !== null)) {
      return call + ': a request is a plain object {type, id, args}';
    }
    const extra = Object.keys(m).filter((k) => !REQUEST_KEYS.includes(k));
    if (extra.length) return call + ": '" + shown(extra[0]) + "' is not a key of a request; a request is {type, id, args}";
    if (!validId) return call + ': id: ' + what(m.id) + ' is not a string or a finite number';
    if ('protocol' in m && m.protocol !== PROTOCOL) return call + ': protocol: ' + what(m.protocol) + ' is not ' + PROTOCOL + ', the protocol this player speaks';
    if (!Array.isArray(m.args)) return call + ': args: ' + what(m.args) + ' is not an array of arguments ([] for none)';
    return '';
  }
  // A value as a message names it: 'missing', 'null', 'an object', 'a Map', "a string ('x')", "a number ('NaN')".
  function what(v) {
    if (v === undefined) return 'missing';
    if (v === null) return 'null';
    if (typeof v === 'object') {
      const tag = Object.prototype.toString.call(v).slice(8, -1);
      return tag === 'Object' ? 'an object' : (/^[AEIOU]/.test(tag) ? 'an ' : 'a ') + tag;
    }
    return 'a ' + typeof v + " ('" + shown(v) + "')";
  }

  async function start() {
    const options = { query: location.search };
    const playground = await Sumyeon.create(document.getElementById('view'), options);
    window.playground = playground;
    CALLS = OWN_CALLS.concat(playground.actions().map((a) => a.name));
    for (const text of playground.messages) say(text, false);
    window.narrator = SumyeonNarrator.attach(playground, { lang });  // what happens, for a screen reader
    const presetError = SumyeonPageOptions.applyPreset(playground, page);
    if (presetError) say(presetError, false);
    const readoutsOption = page.given('readouts') ? page.readouts : undefined;
    if (panelMode !== 'none') {
      if (heading) heading.remove();
      SumyeonPanel.attach(playground, document.getElementById('panel'), document.getElementById('readouts'),
        { lang, mode: panelMode, embedUrl: location.href.split('?')[0], readouts: readoutsOption || page.readouts });
    } else if (readoutsOption) {
      SumyeonPanel.attachReadouts(playground, document.getElementById('readouts'), { lang, readouts: readoutsOption, given: true });
    }
    let impacts = 0;
    playground.onFrame((p) => {
      const s = p.stats();
      if (s.impacts > impacts) { impacts = s.impacts; post({ type: 'sumyeon:event', event: 'impact', detail: s.lastImpact }); }
    });
    window.addEventListener('message', (event) => {
      if (!allowed.includes(event.origin)) return;
      const m = event.data;
      if (!m || typeof m !== 'object' || typeof m.type !== 'string' || !m.type.startsWith('sumyeon:')) return;
      const call = m.type.slice('sumyeon:'.length);
      if (!CALLS.includes(call)) return;  // version 1: a call this player does not know is ignored
      const answer = (reply) => {
        try { event.source.postMessage(JSON.parse(JSON.stringify(reply)), event.origin); } catch (e) { /* the host is gone */ }
      };
      const validId = typeof m.id === 'string' || (typeof m.id === 'number' && Number.isFinite(m.id));
      const fail = (error) => answer({ type: 'sumyeon:result', protocol: PROTOCOL, id: validId ? m.id : null, ok: false,
        error: String(error.message || error) });
      const wrong = requestProblem(m, call, validId);
      if (wrong) { fail(wrong); return; }
      const args = m.args;
      // A value as JSON carries it: a typed array (line) as a list; a promise (loadMesh) once it settles.
      const done = (value) => answer({ type: 'sumyeon:result', protocol: PROTOCOL, id: m.id, ok: true,
        value: value === undefined ? null : ArrayBuffer.isView(value) ? Array.from(value) : value });
      let value;
      try { value = playground[call](...args); } catch (error) { fail(error); return; }
      if (value && typeof value.then === 'function') value.then(done, fail); else done(value);
    });
    post({ type: 'sumyeon:event', event: 'ready', detail: { version: Sumyeon.version, grid: playground.stats().grid } });
    return playground;
  }

  function fail(error) {
    const text = String(error.message || error);
    say(text, true);
    window.playgroundError = text;
    post({ type: 'sumyeon:event', event: 'error', detail: { message: text } });
  }

  // A refused allowOrigins entry: said on the page and in the console, and to the parent as an
  // error event where its origin is one of the entries kept.
  for (const text of refusedOrigins) {
    say(text, true);
    console.warn('Sumyeon embed: ' + text);
    post({ type: 'sumyeon:event', event: 'error', detail: { message: text } }, true);
  }
  // A host opened from file:// (or sandboxed) has the origin 'null', shared by every such
  // page: it cannot be told apart, so it cannot be allowed to drive the player. Said aloud.
  if (window.parent !== window && parentOrigin() === 'null' && (query.get('allowOrigins') || '').trim()) {
    const text = "allowOrigins: the host page has no origin of its own (a file:// or sandboxed page is 'null', " +
      'as is every other such page), so it cannot drive the player; serve the host page over http or https';
    say(text, true);
    console.warn('Sumyeon embed: ' + text);
  }

  for (const text of page.messages) say(text, false);
  if (page.autoplay) { start().catch(fail); return; }
  // Click to start: nothing runs (no core, no WebGL context) until the button is pressed.
  window.playgroundWaiting = true;
  SumyeonPageOptions.playButton(document.querySelector('.stage'), lang, { id: 'play' })
    .then(() => { window.playgroundWaiting = false; return start(); }).catch(fail);
})();
