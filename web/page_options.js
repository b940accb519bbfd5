// The entry pages' own options, read one way for every page: index.html (main.js),
// embed.html (embed.js), the auto-mount script (sumyeon-auto.js) and the ES module
// (sumyeon.mjs). window.SumyeonPageOptions:
//   fromQuery(search, defaults), fromDataset(dataset, defaults): the options {lang, theme,
//     panel, autoplay, reducedMotion, readouts, preset, messages, given(key)} from a URL query
//     (lang=, theme=, panel=, autoplay=, readouts=none|line|full, preset=) or an element's
//     data-* attributes (data-lang, ...); autoplay is false where the reader prefers reduced
//     motion. A bad value is
//     left out with a message naming the option and its valid values, in the core's words
//     ("URL: lang: 'fr' is not one of en|ko; en is used"); the page goes on with the default.
//   applyPreset(playground, options): sets one of the core's presets (playground.presets()),
//     the page's own values winning over the preset's, then fires (or jumps the fish); returns
//     null, or the message naming the preset option and the core's preset names.
//   playButton(stage, lang, attrs): a "Play" button over the view and its poster; resolves when pressed.
//   hiddenHeading(root, text): a visually hidden <h1> (for a page with no panel yet).
//   loadScripts(base, needed): loads each [globalName, file] not yet present, in order.
// NOTE: a classic script, not a module (browsers refuse module scripts from file://); the
// build puts it in front of sumyeon-auto.js and sumyeon.mjs (web/CMakeLists.txt), so those
// stay one file each.
(function (global) {
  'use strict';

  const CHOICES = { lang: ['en', 'ko'], theme: ['projector'], panel: ['none', 'compact', 'full'], autoplay: ['1', '0'],
    readouts: ['none', 'line', 'full'] };
  const WORDS = {
    en: { play: '▶ Play', playLabel: 'Start the water simulation' },
    ko: { play: '▶ 시작', playLabel: '물 시뮬레이션 시작' },
  };

  // The message for a refused value, as the core words the URL's parameters.
  function refused(label, value, choices, used) {
    return label + ": '" + value + "' is not one of " + choices.join('|') + '; ' + used;
  }

  // get(key): the text given for key, or null; label(key): the option as the page's author
  // wrote it ('URL: lang', 'data-lang'); given(key): whether a table parameter was given too.
  function read(get, label, given, defaults) {
    const d = Object.assign({ panel: 'none' }, defaults || {});  // panel: false, a page without the option
    const messages = [];
    const choice = (key, fallback, usedText) => {
      const text = get(key);
      if (text === null || text === undefined) return fallback;
      if (CHOICES[key].includes(text)) return text;
      messages.push(refused(label(key), text, CHOICES[key], usedText || fallback + ' is used'));
      return fallback;
    };
    const lang = choice('lang', 'en');
    const theme = choice('theme', null, 'the default theme is used');
    const panel = d.panel === false ? null : choice('panel', d.panel);
    // prefers-reduced-motion: reduce: nothing moves until the reader presses Play, whatever
    // autoplay says (the water, a preset's shot or leap; the camera never moves by itself).
    const reducedMotion = prefersReducedMotion();
    const autoplay = choice('autoplay', '1') !== '0' && !reducedMotion;
    const readouts = choice('readouts', d.readouts || 'full');
    const preset = get('preset');
    return { lang, theme, panel, autoplay, reducedMotion, readouts, preset: preset === null || preset === undefined || preset === '' ? null : preset,
      messages, given, label };
  }

  function prefersReducedMotion() {
    return typeof global.matchMedia === 'function' && global.matchMedia('(prefers-reduced-motion: reduce)').matches;
  }

  function fromQuery(search, defaults) {
    const query = new URLSearchParams(search || '');
    return read((key) => query.get(key), (key) => 'URL: ' + key, (key) => query.has(key), defaults);
  }

  // dataset: an element's data-* attributes; data-af-mode is afMode, as the table names it.
  function fromDataset(dataset, defaults) {
    const has = (key) => Object.prototype.hasOwnProperty.call(dataset, key);
    const dashed = (key) => 'data-' + key.replace(/[A-Z]/g, (c) => '-' + c.toLowerCase());
    return read((key) => (has(key) ? dataset[key] : null), dashed, has, defaults);
  }

  function applyPreset(playground, options) {
    if (!options.preset) return null;
    const presets = playground.presets();
    const found = presets.find((p) => p.name === options.preset);
    if (!found) {
      return refused(options.label('preset'), options.preset, presets.map((p) => p.name), 'no preset is applied');
    }
    // The page's own values win over the preset's.
    const values = {};
    for (const [key, value] of Object.entries(found.values)) if (!options.given(key)) values[key] = value;
    playground.set(values);
    if (found.name === 'fish') playground.jumpFish(); else playground.fire();
    return null;
  }

  function playButton(stage, lang, attrs) {
    const words = WORDS[lang] || WORDS.en;
    const doc = stage.ownerDocument;
    const play = doc.createElement('button');
    play.type = 'button';
    play.className = 'play-button';
    // NOTE: the name is the visible word (axe: label-content-name-mismatch); the triangle is
    // decoration, what it does is the tooltip.
    const mark = doc.createElement('span');
    mark.setAttribute('aria-hidden', 'true');
    mark.textContent = words.play.slice(0, 1);
    play.append(mark, doc.createTextNode(words.play.slice(1)));
    play.title = words.playLabel;
    for (const [key, value] of Object.entries(attrs || {})) play.setAttribute(key, value);
    // The poster (sumyeon.css, .sumyeon-waiting: a still of the scene) instead of a black stage.
    stage.classList.add('sumyeon-waiting');
    stage.appendChild(play);
    return new Promise((resolve) => {
      play.addEventListener('click', () => { play.remove(); stage.classList.remove('sumyeon-waiting'); resolve(); }, { once: true });
    });
  }

  // A visually hidden <h1> (sumyeon.css) at the start of `root`, for a page whose heading is not
  // shown yet (no panel, or the panel not built before Play).
  function hiddenHeading(root, text) {
    const heading = root.ownerDocument.createElement('h1');
    heading.className = 'sumyeon-visually-hidden';
    heading.textContent = text;
    root.prepend(heading);
    return heading;
  }

  function loadScript(url) {
    return new Promise((resolve, reject) => {
      const s = document.createElement('script');
      s.src = url;
      s.onload = resolve;
      s.onerror = () => reject(new Error('Sumyeon: could not load ' + s.src));
      document.head.appendChild(s);
    });
  }
  function loadScripts(base, needed) {
    return needed.reduce((chain, [name, file]) =>
      chain.then(() => (global[name] ? null : loadScript(new URL(file, base).href))), Promise.resolve());
  }

  global.SumyeonPageOptions = { fromQuery, fromDataset, applyPreset, playButton, hiddenHeading, loadScripts };
})(typeof window !== 'undefined' ? window : globalThis);
