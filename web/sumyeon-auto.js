// Auto-mount: one script tag, `<script src=".../sumyeon-auto.js"></script>`, turns every
// `<div data-sumyeon ...>` of the page into a playground. Attributes: data-preset
// (cannon|fish), data-panel (none|compact|full, default none), data-lang (en|ko),
// data-theme (projector), data-autoplay (1|0), data-camera ("yaw,pitch,distance"),
// data-readouts (none|line|full, default line), data-width, data-height (the size) and any
// parameter of the table as data-<name> (data-grid="128", data-af-mode="physical"). The
// scripts it needs are loaded from beside it. window.SumyeonAuto.mount(element) mounts one
// added later; element.sumyeon is its playground (a Promise while it starts).
// NOTE: the build puts web/page_options.js (SumyeonPageOptions: the options read as every
// entry page reads them, the play button, the loader) in front of this file.
(function (global) {
  'use strict';
  const script = document.currentScript;
  const base = new URL('.', script ? script.src : location.href);
  const NEEDED = [['SumyeonWasm', 'sumyeon-wasm.js'], ['Sumyeon', 'sumyeon.js'],
    ['SumyeonSection', 'section_plot.js'], ['SumyeonPanel', 'panel.js']];
  const PageOptions = global.SumyeonPageOptions;
  let loading = null;

  function ready() {
    if (!loading) {
      loading = PageOptions.loadScripts(base, NEEDED);
      // The playground's stylesheet (sumyeon.css: every rule scoped to class "sumyeon", so
      // the host's own elements keep their look), unless the page links it (or its own
      // styles) with a data-sumyeon-style attribute, or set window.__sumyeonNoStyle = true.
      if (!document.querySelector('link[data-sumyeon-style]') && !global.__sumyeonNoStyle) {
        const link = document.createElement('link');
        link.rel = 'stylesheet';
        link.href = new URL('sumyeon.css', base).href;
        link.setAttribute('data-sumyeon-style', '');
        document.head.appendChild(link);
      }
    }
    return loading;
  }

  const PAGE_KEYS = ['sumyeon', 'preset', 'panel', 'lang', 'theme', 'autoplay', 'camera', 'readouts', 'width', 'height'];

  // The widget's stage (canvas, readouts, messages) and panel, labelled in its language. Each
  // panel is a landmark named apart from the page's other widgets ("Controls", "Controls 2",
  // ...: axe's landmark-unique); with no panel it is a plain, empty box.
  let widgets = 0;
  function buildStage(element, lang, panelMode) {
    const t = SumyeonPanelText.for(lang);
    element.lang = lang;
    const stage = document.createElement('div');
    stage.className = 'stage';
    const canvas = document.createElement('canvas');
    canvas.className = 'sumyeon-canvas';
    canvas.setAttribute('aria-label', SumyeonPanel.coarsePointer() ? t.viewTouch : t.viewMouse);  // as the pages' own view
    const readouts = document.createElement('div');
    readouts.className = 'readouts';
    const messages = document.createElement('div');
    messages.className = 'messages';
    stage.append(canvas, readouts, messages);
    const panel = document.createElement(panelMode === 'none' ? 'div' : 'aside');
    panel.className = 'panel';
    if (panelMode !== 'none') {
      widgets += 1;
      panel.setAttribute('aria-label', widgets === 1 ? t.controls : t.controls + ' ' + widgets);
    }
    element.append(stage, panel);
    return { stage, canvas, readouts, messages, panel };
  }

  // Sumyeon.create's options from the data- attributes: every parameter, and the camera.
  function optionsOf(d) {
    const options = {};
    for (const [key, value] of Object.entries(d)) if (!PAGE_KEYS.includes(key)) options[key] = value;
    if (d.camera) {
      const v = d.camera.split(',').map(Number);
      if (v.length === 3 && v.every(Number.isFinite)) options.camera = { yaw: v[0], pitch: v[1], distance: v[2] };
    }
    return options;
  }

  async function mount(element) {
    if (element.sumyeon) return element.sumyeon;
    const started = (async () => {
      await ready();
      const d = element.dataset;
      const page = PageOptions.fromDataset(d, { panel: 'none', readouts: 'line' });
      const lang = page.lang;
      const panelMode = page.panel;
      element.classList.add('sumyeon', 'sumyeon-auto', 'panel-' + panelMode);
      if (page.theme === 'projector') element.classList.add('theme-projector');
      const { stage, canvas, readouts, messages, panel } = buildStage(element, lang, panelMode);
      for (const text of page.messages) SumyeonPanel.showMessage(messages, text, false, lang);
      // data-width, data-height: the element's size (CSS pixels, or a CSS length), set through
      // the CSSOM, so a page under a strict style-src needs no style attribute.
      for (const side of ['width', 'height']) {
        const text = d[side];
        if (text === undefined) continue;
        if (/^\d+(\.\d+)?$/.test(text)) element.style[side] = text + 'px';
        else if (/^\d+(\.\d+)?(px|em|rem|vh|vw|%)$/.test(text)) element.style[side] = text;
        else SumyeonPanel.showMessage(messages, 'data-' + side + ": '" + text + "' is not a size (a number of CSS pixels, or px|em|rem|vh|vw|%); it is left out", false, lang);
      }
      const options = optionsOf(d);
      const begin = async () => {
        let playground;
        try {
          playground = await Sumyeon.create(canvas, options);
        } catch (error) {
          SumyeonPanel.showMessage(messages, String(error.message || error), true, lang);
          throw error;
        }
        // What happens, said for a screen reader (web/narrator.js), from the first shot on.
        if (global.SumyeonNarrator) element.sumyeonNarrator = SumyeonNarrator.attach(playground, { lang });
        // The preset's names and values are the core's (playground.presets()).
        const presetError = PageOptions.applyPreset(playground, page);
        if (presetError) SumyeonPanel.showMessage(messages, presetError, false, lang);
        const readoutsOption = page.given('readouts') ? page.readouts : undefined;
        if (panelMode !== 'none') SumyeonPanel.attach(playground, panel, readouts, { lang, mode: panelMode, readouts: readoutsOption || page.readouts });
        else if (readoutsOption) SumyeonPanel.attachReadouts(playground, readouts, { lang, readouts: readoutsOption, given: true });
        element.sumyeon = playground;
        return playground;
      };
      if (page.autoplay) return begin();
      return PageOptions.playButton(stage, lang).then(begin);
    })();
    element.sumyeon = started;
    return started;
  }

  function mountAll() {
    for (const element of document.querySelectorAll('[data-sumyeon]')) mount(element).catch(() => {});
  }
  global.SumyeonAuto = { mount, mountAll, ready };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', mountAll);
  else mountAll();
})(window);
