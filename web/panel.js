// NOTE: the build puts panel_text.js (the panel's words) in front of this file in
// build/web/panel.js (web/CMakeLists.txt), so pages load one script.
// The control panel and the readouts, generated from the core's parameter table and driven
// only through the public API (build/web/sumyeon.js): sliders with number fields and units, the
// actions, the paper's presets, the choices, a cross-section of the water, and sharing
// (link, embed code, PNG, a recorded clip, fullscreen). In English or Korean (`lang`).
//
// `SumyeonPanel.attach(playground, panelElement, readoutsElement, options)` returns a handle
// whose destroy() removes everything it added; ids are unique per panel, so two panels
// share a page. options: {lang: 'en'|'ko', mode: 'full'|'compact', embedUrl,
// readouts: 'none'|'line'|'full' (default full), strip: false (no cross-section strip)}.
(function (global) {
  'use strict';

  const STEPS = {
    elevation: 0.5, azimuth: 0.5, force: 5, radius: 0.01, af: 0.01, dp: 0.001, size: 1,
    dt: 0.0001, sponge: 1, afCoeff: 0.001, afRef: 10, softness: 0.1, density: 10, fishSpeed: 0.1,
    isoSpeed: 0.01, iwaveGain: 0.01, resolution: 0.05,
    fishAngle: 1, stepsPerFrame: 1,
  };
  const READOUTS = ['none', 'line', 'full'];  // what the readouts show: nothing, the line, the line and Details
  const GRID_CHOICES = [64, 128, 256, 512, 1024];
  const PRESET_LABELS = { cannon: 'presetCannon', fish: 'presetFish' };  // values: the core's
  const EXAGGERATIONS = [1, 2, 3, 4, 5, 6, 8, 10];
  const STRIP_SCALES = [0.1, 0.25, 0.5, 1];  // metres shown above and below rest
  // The panel's groups beyond the first screen: which parameters each holds (the rest of the
  // core's table goes to "More parameters").
  const GROUPS = {
    shellGroup: ['material', 'density', 'afMode', 'afCoeff', 'afRef', 'afForm', 'softness', 'volume'],
    fishGroup: ['fishSpeed', 'fishAngle', 'fishSpheres'],
    simulation: ['kernel', 'boundary', 'grid', 'size', 'dt', 'sponge', 'stepsPerFrame', 'backend'],
    look: ['caustics', 'underwater', 'resolution'],
  };

  function textFor(lang) { return global.SumyeonPanelText.for(lang); }

  // Dp's wave lifetime: a wave's height falls by sqrt(Dp) a step (the roots of equation (2),
  // lambda^2 - Dp S lambda + Dp = 0, have |lambda|^2 = Dp), so to 1% in ln(0.01) / ln(sqrt Dp)
  // steps of dt. null: never (Dp 1); 0: at once (Dp 0).
  function lifetimeSeconds(dp, dt) {
    if (!(dp < 1)) return null;
    if (!(dp > 0)) return 0;
    return dt * Math.log(0.01) / (0.5 * Math.log(dp));
  }

  function el(doc, tag, attrs, children) {
    const node = doc.createElement(tag);
    for (const [key, value] of Object.entries(attrs || {})) {
      if (key === 'text') node.textContent = value;
      else if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
      else node.setAttribute(key, value);
    }
    for (const child of children || []) node.appendChild(child);
    return node;
  }

  function format(value) {
    return typeof value === 'number' ? String(Number(value.toPrecision(6))) : String(value);
  }

  // A file the browser saves (the PNG, the clip).
  function download(doc, blob, name) {
    const a = doc.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }

  async function copyText(text) {
    if (global.navigator && navigator.clipboard && navigator.clipboard.writeText) {
      try { await navigator.clipboard.writeText(text); return true; } catch (e) { /* below */ }
    }
    return false;
  }

  class Panel {
    constructor(playground, panel, readouts, options) {
      this.playground = playground;
      this.panel = panel;
      this.doc = panel.ownerDocument;
      this.t = textFor(options.lang);
      this.lang = this.t.lang;
      this.mode = options.mode === 'compact' ? 'compact' : 'full';
      this.embedUrl = options.embedUrl;
      this.readoutsMode = READOUTS.includes(options.readouts) ? options.readouts : 'full';
      this.readoutsGiven = options.readouts !== undefined;
      global.__sumyeonPanels = (global.__sumyeonPanels || 0) + 1;
      // NOTE: the first panel on a page keeps plain ids (pages and tests address them); the
      // others get a prefix, so two panels never clash.
      this.prefix = global.__sumyeonPanels === 1 ? '' : 's' + global.__sumyeonPanels + '-';
      this.controls = [];
      this.added = [];
      this.specs = new Map(playground.specs().map((s) => [s.name, s]));
      // The action buttons' words and calls: the core's action table (core/action_table.h).
      this.actions = new Map(playground.actions().map((a) => [a.name, a]));
      this.stage = readouts ? readouts.parentElement : null;
      this.strip = { on: this.mode === 'full' && options.strip !== false && !!this.stage, scale: 0.5 };
      this.build();
      this.buildStage(readouts);
      this.offChange = playground.onChange(() => { this.refreshAll(); this.syncPause(); });
      this.refreshAll();
      this.startReadouts(readouts);
    }

    id(name) { return this.prefix + name; }
    e(tag, attrs, children) { return el(this.doc, tag, attrs, children); }

    refreshAll() {
      const values = this.playground.get();
      for (const c of this.controls) c.refresh(values[c.dataset.param]);
      if (this.lifetimeLine) this.lifetimeLine.textContent = this.lifetimeText(values);
    }

    lifetimeText(values) {
      const s = lifetimeSeconds(values.dp, values.dt);
      if (s === null) return this.t.lifetimeNever;
      if (s === 0) return this.t.lifetimeNow;
      return this.t.lifetime(s < 10 ? s.toFixed(1) : s.toFixed(0));
    }

    // A refused value in the words of the panel: the control's label and its range.
    errorText(spec, value, err) {
      const t = this.t, label = t.label(spec);
      if (spec.choices || spec.name === 'grid') return t.refused(label, String(err.message || err));
      const n = typeof value === 'number' ? value : (String(value).trim() === '' ? NaN : Number(value));
      if (!Number.isFinite(n)) return t.notNumber(label);
      if (n < spec.min || n > spec.max) return t.range(label, format(spec.min), format(spec.max), t.unit(spec.unit));
      // In range but refused with the other values (the sponge against the grid): the core says why.
      return t.refused(label, String(err.message || err).replace(/^[^:]*: '[^']*' (is )?/, ''));
    }

    // One parameter: a slider, a number field and its unit, or a choice list; and its message.
    // `lines`: text shown under it (what AF and Dp do).
    control(name, lines) {
      const spec = this.specs.get(name), t = this.t, playground = this.playground;
      const id = this.id('p-' + spec.name);
      const error = this.e('div', { class: 'error', role: 'alert', id: id + '-error' });
      error.hidden = true;
      const apply = (value, field) => {
        try {
          playground.set({ [spec.name]: value });
          error.hidden = true;
          if (field) field.removeAttribute('aria-invalid');
          this.refreshAll();
        } catch (err) {
          error.textContent = this.errorText(spec, value, err);
          error.hidden = false;
          if (field) field.setAttribute('aria-invalid', 'true');
        }
      };
      const labelText = t.label(spec);
      const label = this.e('label', { for: id, text: labelText, title: t.help(spec) });
      const wrap = this.e('div', { class: 'control', 'data-param': spec.name }, [label]);
      if (spec.choices || spec.name === 'grid') {
        const choices = spec.choices || GRID_CHOICES.map(String);
        const text = (c) => (spec.name === 'grid' ? c + ' x ' + c : t.choice(c));
        const select = this.e('select', { id, 'aria-describedby': id + '-error', onchange: () => apply(select.value, select) },
          choices.map((c) => this.e('option', { value: c, text: text(c) })));
        wrap.appendChild(select);
        wrap.refresh = (v) => {
          // A grid set through the API or the URL may be none of the offered sizes: offer it too.
          if (![...select.options].some((o) => o.value === String(v))) select.appendChild(this.e('option', { value: String(v), text: text(v) }));
          if (this.doc.activeElement !== select) select.value = String(v);
        };
      } else {
        const step = STEPS[spec.name] || (spec.max - spec.min) / 200;
        const range = this.e('input', { type: 'range', min: spec.min, max: spec.max, step, id: id + '-range',
          'aria-label': labelText, oninput: () => apply(Number(range.value), field) });
        const field = this.e('input', { type: 'text', inputmode: 'decimal', id, class: 'number',
          'aria-describedby': id + '-error', onchange: () => apply(field.value.trim(), field) });
        const unit = this.e('span', { class: 'unit', text: t.unit(spec.unit) });
        wrap.appendChild(this.e('div', { class: 'row' }, [range, field, unit]));
        wrap.refresh = (v) => {
          range.value = v;
          if (this.doc.activeElement !== field && field.getAttribute('aria-invalid') !== 'true') field.value = format(v);
        };
      }
      for (const line of lines || []) wrap.appendChild(line);
      wrap.appendChild(error);
      this.controls.push(wrap);
      return wrap;
    }

    button(key, onclick, attrs) {
      return this.e('button', Object.assign({ type: 'button', text: this.words(key), onclick }, attrs || {}));
    }
    // An action's button: its words the table row's `button` (+ `suffix`: 'Short' on the
    // bar), a click the action with its defaults (or `run`).
    actionButton(name, attrs, run, suffix) {
      const row = this.actions.get(name);
      return this.button(row.button + (suffix || ''), run || (() => this.playground[name]()), attrs);
    }
    // A button's words; a touch screen without keys gets them without the key's name.
    words(key) {
      const text = this.t[key] || key;
      return coarsePointer() ? text.replace(/ \((Space|F|P)\)$/, '') : text;
    }
    checkbox(key, checked, onchange) {
      const input = this.e('input', { type: 'checkbox', id: this.id(key) });
      input.checked = checked;
      input.addEventListener('change', () => onchange(input.checked));
      return this.e('div', { class: 'check' }, [input, this.e('label', { for: this.id(key), text: this.t[key] })]);
    }
    // A small choice list that is not a parameter of the core (a view option).
    choiceList(key, values, current, text, onchange) {
      const id = this.id(key);
      const select = this.e('select', { id, onchange: () => onchange(Number(select.value)) },
        values.map((v) => this.e('option', { value: String(v), text: text(v) })));
      select.value = String(current);
      return this.e('div', { class: 'control' }, [this.e('label', { for: id, text: this.t[key] }), select]);
    }
    group(key, children, collapsed) {
      const title = this.t[key];
      if (collapsed) return this.e('details', { class: 'group', id: this.id('group-' + key) }, [this.e('summary', { text: title }), ...children]);
      return this.e('fieldset', { class: 'group' }, [this.e('legend', { text: title }), ...children]);
    }
    line(text, attrs) { return this.e('p', Object.assign({ class: 'explain', text }, attrs || {})); }
    // The wave lab (src/core/wave_lab.h): the gallery's setups by title in the page's language,
    // what each shows, clearing the lab, and a setup saved as a file or opened from one.
    waveLabGroup() {
      const p = this.playground, t = this.t, doc = this.panel.ownerDocument;
      if (typeof p.setups !== 'function') return this.e('div', {});
      const setups = p.setups(), id = this.id('lab-setup'), title = (g) => (this.lang === 'ko' ? g.titleKo : g.title) || g.name;
      const select = this.e('select', { id }, setups.map((g) => this.e('option', { value: g.name, text: title(g) })));
      const about = this.line('', { id: this.id('lab-about'), 'aria-live': 'polite' });
      const say = (text) => { about.textContent = text; };
      const showAbout = () => { const g = setups.find((s) => s.name === select.value); say(g ? (this.lang === 'ko' ? g.aboutKo : g.about) || g.about : ''); };
      select.addEventListener('change', showAbout);
      showAbout();
      const open = (what) => { try { p.setup(what); this.refreshAll(); showAbout(); } catch (err) { say(err.message); } };
      const fileId = this.id('lab-file'), file = this.e('input', { type: 'file', id: fileId, accept: '.json,application/json' });
      file.addEventListener('change', async () => { if (file.files[0]) open(await file.files[0].text()); file.value = ''; });
      const buttons = this.e('div', { class: 'buttons' }, [
        this.button('labOpen', () => open(select.value), { id: this.id('lab-open') }),
        this.button('labClear', () => { p.clearLab(); say(''); }, { id: this.id('lab-clear') }),
        this.button('labSave', () => download(doc, new Blob([p.setupText()], { type: 'application/json' }), 'sumyeon-setup.json'),
          { id: this.id('lab-save') })]);
      return this.group('waveLab', [this.e('div', { class: 'control' }, [this.e('label', { for: id, text: t.labSetup }), select]),
        about, buttons, this.e('div', { class: 'control' }, [this.e('label', { for: fileId, text: t.labFile }), file]),
        ...(global.SumyeonLabView ? [(this.labView = global.SumyeonLabView.attach(p, { t, id: (x) => this.id(x), doc })).element] : []),
        ...(global.SumyeonWaveMeter ? [global.SumyeonWaveMeter.part(this)] : []),  // web/wave_meter.js
        ...intensityControls(this)], true);
    }

    resetView() {
      const p = this.playground;
      if (typeof p.resetView === 'function') p.resetView();
    }

    // The first screen holds what a student needs: aim, fire, AF and Dp with what they do,
    // the paper's presets, Reset. Everything else sits in closed groups.
    build() {
      const p = this.playground, t = this.t, make = (name) => this.control(name);
      const lab = global.SumyeonDispersion && global.SumyeonDispersion.panelGroup;  // web/dispersion.js
      const fireFish = () => this.e('div', { class: 'buttons' }, [
        this.actionButton('fire', { id: this.id('fire'), class: 'primary' }),
        this.actionButton('jumpFish', { id: this.id('fish') })]);
      // The label's bracket goes to a second line: the two presets sit side by side.
      const presets = this.e('div', { class: 'buttons presets', role: 'group', 'aria-label': t.presets }, p.presets().map((preset, i) =>
        this.e('button', { type: 'button', id: this.id('preset-' + i), onclick: () => { p.set(preset.values); this.refreshAll(); },
          text: (t[PRESET_LABELS[preset.name]] || preset.name).replace(' (', '\n(') })));
      this.lifetimeLine = this.line('', { id: this.id('dp-lifetime'), 'aria-live': 'polite' });
      const af = this.control('af', [this.line(t.afLine, { id: this.id('af-line') })]);
      const dp = this.control('dp', [this.line(t.dpLine, { id: this.id('dp-line') }), this.lifetimeLine]);
      const hint = this.line(coarsePointer() ? t.hintTouch : t.hintMouse, { class: 'lede hint' });
      let groups;
      if (this.mode === 'compact') {
        groups = [this.group('cannon', [make('elevation'), make('azimuth'), make('force'), fireFish()]),
          this.group('water', [af, dp, presets]), this.shareGroup()];
      } else {
        this.pauseButton = this.button('pause', () => { if (p.stats().paused) p.resume(); else p.pause(); },
          { id: this.id('pause'), 'aria-pressed': 'false' });
        const placed = new Set(['elevation', 'azimuth', 'force', 'radius', 'af', 'dp'].concat(...Object.values(GROUPS),
          lab ? global.SumyeonDispersion.labParams : []));
        const register = (c) => { this.controls.push(c); return c; };
        groups = [
          this.group('cannon', [make('elevation'), make('azimuth'), make('force'), make('radius'), fireFish()]),
          this.group('water', [af, dp, presets]),
          this.e('div', { class: 'buttons first-row' }, [this.button('reset', () => p.reset(), { id: this.id('reset') }),
            this.button('resetView', () => this.resetView(), { id: this.id('reset-view') })]),
          this.group('shellGroup', GROUPS.shellGroup.map(make), true),
          this.group('fishGroup', GROUPS.fishGroup.map(make), true),
          this.group('simulation', [...GROUPS.simulation.map(make),
            this.e('div', { class: 'buttons' }, [this.pauseButton, this.actionButton('step', { id: this.id('step') })]),
            this.checkbox('spheres', p.view({}).spheres, (on) => p.view({ spheres: on })),
            this.checkbox('trajectory', p.view({}).trajectory, (on) => p.view({ trajectory: on }))], true),
          this.objectsGroup(),
          this.waveLabGroup(),
          this.group('look', [...GROUPS.look.map(make), ...this.lookControls()], true),
          this.shareGroup(),
          ...(lab ? [lab(p, make, register, () => this.refreshAll(), (x) => this.id(x), this.lang)] : []),
          this.group('more', [...this.specs.keys()].filter((k) => !placed.has(k)).map(make), true)];
      }
      const nodes = [this.e('h1', { text: t.title }), this.e('p', { class: 'lede', text: t.lede }), hint, ...groups];
      this.panel.append(...nodes);
      this.added.push(...nodes);
    }

    // The view options of "Light and view": the height exaggeration and the cross-section strip.
    lookControls() {
      const p = this.playground, t = this.t, controls = [];
      const view = p.view({});
      if ('exaggeration' in view) {
        controls.push(this.choiceList('exaggeration', EXAGGERATIONS, view.exaggeration, (v) => '×' + v,
          (v) => p.view({ exaggeration: v })));
      }
      if (this.strip.on) {
        controls.push(this.checkbox('strip', true, (on) => { this.strip.on = on; if (this.stripCanvas) this.stripCanvas.hidden = !on; }));
        controls.push(this.choiceList('stripScale', STRIP_SCALES, this.strip.scale, (v) => '±' + v + ' m',
          (v) => { this.strip.scale = v; }));
      }
      const S = global.SumyeonSection;  // the cross-section as a data table, on request (section_plot.js)
      if (S && S.tableToggle) controls.push(S.tableToggle(this.doc, p, t, { button: this.id('section-table-show'), holder: this.id('section-table') }));
      return controls;
    }

    // Over the view: the cross-section strip along the shot and, on phones and tablets, the
    // action bar (Fire, Fish jump, Reset, Reset view) that stays in reach of a thumb.
    buildStage() {
      if (!this.stage || this.mode !== 'full') return;
      const p = this.playground, t = this.t, nodes = [];
      if (this.strip.on) {
        this.stripCanvas = this.e('canvas', { class: 'strip', id: this.id('section-strip'), role: 'img', 'aria-label': t.stripLabel });
        nodes.push(this.stripCanvas);
      }
      nodes.push(this.e('div', { class: 'actionbar', role: 'toolbar', 'aria-label': t.cannon }, [
        this.actionButton('fire', { id: this.id('bar-fire'), class: 'primary' }, null, 'Short'),
        this.actionButton('jumpFish', { id: this.id('bar-fish') }, null, 'Short'),
        this.button('reset', () => p.reset(), { id: this.id('bar-reset') }),
        this.button('resetView', () => this.resetView(), { id: this.id('bar-reset-view') })]));
      this.stage.append(...nodes);
      this.added.push(...nodes);
    }

    // Floaters: a kind from the core's table, placed around where the shot lands so its wave
    // reaches them; "your own object" from a mesh file (when the build has the importer).
    objectsGroup() {
      const p = this.playground, t = this.t, lang = this.lang;
      const status = this.e('div', { class: 'share-status', id: this.id('objects-status'), 'aria-live': 'polite' });
      const say = (text) => { status.textContent = text; };
      const kinds = p.kinds().filter((k) => k.placeable);
      const select = this.e('select', { id: this.id('kind'), 'aria-label': t.kind },
        kinds.map((k) => this.e('option', { value: k.name, text: lang === 'ko' ? k.labelKo : k.label })));
      let placedCount = 0;
      const place = () => {
        const size = p.get().size, at = p.shotLine().landing || { x: 0, z: 0 };
        const angle = 2.4 * placedCount++, reach = Math.min(2.5, 0.2 * size), edge = 0.5 * size - 1.5;
        const clamp = (v) => Math.max(-edge, Math.min(edge, v));
        try {
          // Your own object is dropped in from 1.5 m; the others are set down at their draft.
          p.add(Object.assign({ kind: select.value, x: clamp(at.x + reach * Math.cos(angle)),
            z: clamp(at.z + reach * Math.sin(angle)), heading: (angle * 57.3) % 360 }, select.value === 'mesh' ? { height: 1.5 } : {}));
          say(t.placed + ': ' + select.options[select.selectedIndex].text);
        } catch (err) { say(err.message); }
      };
      const children = [this.e('label', { for: this.id('kind'), text: t.kind }), select,
        this.e('div', { class: 'buttons' }, [this.actionButton('add', { id: this.id('place') }, place)])];
      if (typeof p.loadMesh === 'function') {
        const file = this.e('input', { type: 'file', id: this.id('mesh-file'), accept: '.obj,.stl,.gltf,.glb' });
        file.addEventListener('change', () => {
          const f = file.files && file.files[0];
          if (!f) return;
          p.loadMesh(f).then((info) => {
            say(t.meshLoaded + ': ' + f.name + ' (' + t.meshInfo(info.spheres, info.coverage.toFixed(2)) + ')');
            select.value = 'mesh';
          }, (err) => say(err.message));
        });
        children.push(this.e('label', { for: this.id('mesh-file'), text: t.loadMesh }), file);
      }
      children.push(status);
      return this.group('objects', children, true);
    }

    // Link, embed code, PNG, clip, fullscreen.
    shareGroup() {
      const p = this.playground, t = this.t, doc = this.doc;
      const status = this.e('div', { class: 'share-status', id: this.id('share-status'), 'aria-live': 'polite' });
      const say = (text) => { status.textContent = text; };
      const link = this.e('input', { type: 'text', readonly: '', class: 'share-text', id: this.id('share-text'),
        'aria-label': t.copyLink });
      const offer = async (text) => {
        link.value = text;
        link.select();
        say((await copyText(text)) ? t.copied : '');
      };
      let recording = null, timer = null;
      const recordButton = this.button('record', () => {
        if (recording) { recording.stop(); return; }
        try { recording = p.record(); } catch (err) { say(err.message); return; }
        recordButton.textContent = t.stop;
        recordButton.setAttribute('aria-pressed', 'true');
        timer = setInterval(() => say(t.recording + ' ' + recording.elapsed().toFixed(1) + ' s'), 200);
        recording.done.then((blob) => {
          clearInterval(timer);
          recording = null;
          recordButton.textContent = t.record;
          recordButton.setAttribute('aria-pressed', 'false');
          say('WebM ' + (blob.size / 1024).toFixed(0) + ' kB');
          download(doc, blob, 'sumyeon.webm');
        });
      }, { id: this.id('record'), 'aria-pressed': 'false' });
      this.stopRecording = () => { if (recording) recording.stop(); clearInterval(timer); };
      const buttons = [
        this.button('copyLink', () => offer(p.shareLink()), { id: this.id('copy-link') }),
        this.button('copyEmbed', () => offer(p.embedSnippet(this.embedUrl)), { id: this.id('copy-embed') }),
        this.button('savePng', () => p.savePNG().then((b) => download(doc, b, 'sumyeon.png'), (err) => say(err.message)),
          { id: this.id('save-png') }),
        recordButton];
      const canvas = p.canvas;
      if (doc.fullscreenEnabled && canvas.requestFullscreen) {
        const target = canvas.closest('.stage, .sumyeon-embed') || canvas;
        buttons.push(this.button('fullscreen', () => target.requestFullscreen().catch((err) => say(err.message)),
          { id: this.id('fullscreen') }));
      }
      return this.group('share', [this.e('div', { class: 'buttons' }, buttons), link, status], true);
    }

    syncPause() {
      if (!this.pauseButton) return;
      const paused = this.playground.stats().paused;
      this.pauseButton.textContent = this.words(paused ? 'resume' : 'pause');
      this.pauseButton.setAttribute('aria-pressed', String(paused));
    }

    // The readouts: one line (step, simulated time, fps; the height exaggeration when not x1);
    // Details shows the timings, the backend and why, and the renderer (readouts: 'full').
    startReadouts(readouts) {
      const p = this.playground, t = this.t;
      this.readouts = attachReadouts(this.playground, readouts, { lang: this.lang, readouts: this.readoutsMode,
        given: this.readoutsGiven, prefix: this.prefix });
      if (this.stripCanvas && global.SumyeonSection) {
        let last = 0;
        this.offFrame = p.onFrame(() => {
          const now = global.performance.now();
          if (!this.strip.on || now - last < 50 || p.stats().context !== 'running') return;
          last = now;
          global.SumyeonSection.draw(this.stripCanvas, p, { scale: this.strip.scale, axis: t.stripAxis, landing: t.stripLanding });
        });
      }
    }

    destroy() {
      this.stopped = true;
      this.readouts.destroy();
      if (this.offFrame) this.offFrame();
      if (this.stopRecording) this.stopRecording();
      if (this.labView) this.labView.destroy();  // the wave lab's top view (lab_view.js)
      this.offChange();
      for (const node of this.added) node.remove();
      this.added = [];
      this.controls = [];
    }
  }

  // (the readouts and the page's words follow in panel_readouts.js, which closes this scope)
