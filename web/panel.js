// The control panel and the readouts, generated from the core's parameter table and driven
// only through the public API (web/sumyeon.js): sliders with number fields and units, the
// actions, the paper's presets, the choices, a cross-section of the water, and sharing
// (link, embed code, PNG, a recorded clip, fullscreen). In English or Korean (`lang`).
//
// `SumyeonPanel.attach(playground, panelElement, readoutsElement, options)` returns a handle
// whose destroy() removes everything it added; ids are unique per panel, so two panels
// share a page. options: {lang: 'en'|'ko', mode: 'full'|'compact', embedUrl}.
(function (global) {
  'use strict';

  const TEXT = {
    en: {
      elevation: 'Launch angle', azimuth: 'Steering angle', force: 'Force', radius: 'Shell size',
      af: 'AF', dp: 'Dp', kernel: 'Filter', boundary: 'Border', grid: 'Grid size', backend: 'Backend',
      size: 'Water size', dt: 'Time step', sponge: 'Sponge width', afMode: 'AF mode',
      afCoeff: 'AF coefficient', density: 'Shell density', fishSpeed: 'Fish speed',
      fishAngle: 'Fish angle', stepsPerFrame: 'Steps per frame', afForm: 'Equation (3) form',
      afRef: 'AF zero momentum', softness: 'Imprint edge', volume: 'Water volume', material: 'Shell material',
      isoSpeed: 'iso speed c', iwaveGain: 'iWave gain', allowUnstable: 'Allow unstable filter',
      resolution: 'Resolution (0 = adaptive)', caustics: 'Caustics on the floor', underwater: 'Underwater view',
      snapshot: 'Context-loss snapshot',
      look: 'Light and view',
      cannon: 'Cannon', water: 'Water', simulation: 'Simulation', section: 'Cross-section along the shot',
      more: 'More parameters', share: 'Share', fire: 'Fire (Space)', fish: 'Fish jump', pause: 'Pause',
      resume: 'Resume', step: 'Step', reset: 'Reset', spheres: 'Bounding spheres', trajectory: 'Predicted trajectory',
      presetCannon: 'Paper: cannon (AF 0, Dp 0.95)', presetFish: 'Paper: fish (AF -0.3, Dp 0.90)',
      copyLink: 'Copy link', copyEmbed: 'Copy embed code', savePng: 'Save PNG', record: 'Record clip',
      stop: 'Stop', fullscreen: 'Fullscreen', copied: 'Copied', recording: 'Recording', title: 'Sumyeon',
      lede: 'Water surface by height-field convolution and bounding spheres. Drag to turn, wheel or ' +
        'pinch to zoom, click the water to drop a sphere; with the view focused, Space fires, F makes the fish jump.',
      sectionLabel: 'Height of the water along the line of the shot', dismiss: 'Dismiss',
      objects: 'Floating objects', kind: 'Kind', place: 'Place', loadMesh: 'Load a mesh (OBJ, STL, glTF)',
      placed: 'Placed', meshLoaded: 'Loaded',
    },
    ko: {
      elevation: '발사각', azimuth: '조준 방위각', force: '힘', radius: '포탄 크기',
      af: 'AF', dp: 'Dp', kernel: '필터', boundary: '경계', grid: '격자 크기', backend: '백엔드',
      size: '수면 크기', dt: '시간 간격', sponge: '흡수층 폭', afMode: 'AF 방식',
      afCoeff: 'AF 계수', density: '포탄 밀도', fishSpeed: '물고기 속도',
      fishAngle: '물고기 도약각', stepsPerFrame: '프레임당 스텝', afForm: '식 (3)의 형태',
      afRef: 'AF 0 운동량', softness: '자국 가장자리', volume: '수량 보존', material: '포탄 재질',
      isoSpeed: 'iso 속도 c', iwaveGain: 'iWave 이득', allowUnstable: '불안정한 필터 허용',
      resolution: '해상도 (0 = 자동)', caustics: '바닥의 빛무늬 (커스틱)', underwater: '수중 시점',
      snapshot: '컨텍스트 손실 대비 스냅샷',
      look: '빛과 시점',
      cannon: '대포', water: '수면', simulation: '시뮬레이션', section: '발사 방향 단면',
      more: '추가 매개변수', share: '공유', fire: '발사 (Space)', fish: '물고기 점프', pause: '일시정지',
      resume: '계속', step: '한 스텝', reset: '초기화', spheres: '경계 구', trajectory: '예상 궤적',
      presetCannon: '논문: 대포 (AF 0, Dp 0.95)', presetFish: '논문: 물고기 (AF -0.3, Dp 0.90)',
      copyLink: '링크 복사', copyEmbed: '임베드 코드 복사', savePng: 'PNG 저장', record: '영상 녹화',
      stop: '정지', fullscreen: '전체 화면', copied: '복사됨', recording: '녹화 중', title: '수면 (Sumyeon)',
      lede: '높이장 선형 합성곱과 경계 구로 그린 수면. 드래그로 회전, 휠이나 핀치로 확대, 물을 클릭하면 ' +
        '구가 떨어집니다. 화면에 초점이 있을 때 Space는 발사, F는 물고기 점프.',
      sectionLabel: '발사 방향을 따라 본 수면의 높이', dismiss: '닫기',
      objects: '떠 있는 물체', kind: '종류', place: '놓기', loadMesh: '메시 불러오기 (OBJ, STL, glTF)',
      placed: '놓음', meshLoaded: '불러옴',
    },
  };
  const STEPS = {
    elevation: 0.5, azimuth: 0.5, force: 5, radius: 0.01, af: 0.01, dp: 0.001, size: 1,
    dt: 0.0001, sponge: 1, afCoeff: 0.001, afRef: 10, softness: 0.1, density: 10, fishSpeed: 0.1,
    isoSpeed: 0.01, iwaveGain: 0.01, resolution: 0.05,
    fishAngle: 1, stepsPerFrame: 1,
  };
  const GRID_CHOICES = [64, 128, 256, 512, 1024];
  const PRESET_LABELS = { cannon: 'presetCannon', fish: 'presetFish' };  // values: the core's

  function textFor(lang) { return TEXT[lang] || TEXT.en; }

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
      this.lang = options.lang === 'ko' ? 'ko' : 'en';
      this.mode = options.mode === 'compact' ? 'compact' : 'full';
      this.embedUrl = options.embedUrl;
      global.__sumyeonPanels = (global.__sumyeonPanels || 0) + 1;
      // NOTE: the first panel on a page keeps plain ids (pages and tests address them); the
      // others get a prefix, so two panels never clash.
      this.prefix = global.__sumyeonPanels === 1 ? '' : 's' + global.__sumyeonPanels + '-';
      this.controls = [];
      this.added = [];
      this.specs = new Map(playground.specs().map((s) => [s.name, s]));
      this.build();
      this.offChange = playground.onChange(() => { this.refreshAll(); this.syncPause(); });
      this.refreshAll();
      this.startReadouts(readouts);
    }

    id(name) { return this.prefix + name; }
    e(tag, attrs, children) { return el(this.doc, tag, attrs, children); }

    refreshAll() {
      const values = this.playground.get();
      for (const c of this.controls) c.refresh(values[c.dataset.param]);
    }

    // One parameter: a slider, a number field and its unit, or a choice list; and its message.
    control(name) {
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
          error.textContent = err.message;
          error.hidden = false;
          if (field) field.setAttribute('aria-invalid', 'true');
        }
      };
      const labelText = t[spec.name] || spec.name;
      const label = this.e('label', { for: id, text: labelText, title: spec.help });
      const wrap = this.e('div', { class: 'control', 'data-param': spec.name }, [label]);
      if (spec.choices || spec.name === 'grid') {
        const choices = spec.choices || GRID_CHOICES.map(String);
        const text = (c) => (spec.name === 'grid' ? c + ' x ' + c : String(c));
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
          'aria-label': labelText + ' slider', oninput: () => apply(Number(range.value), field) });
        const field = this.e('input', { type: 'text', inputmode: 'decimal', id, class: 'number',
          'aria-describedby': id + '-error', onchange: () => apply(field.value.trim(), field) });
        const unit = this.e('span', { class: 'unit', text: spec.unit || '' });
        wrap.appendChild(this.e('div', { class: 'row' }, [range, field, unit]));
        wrap.refresh = (v) => {
          range.value = v;
          if (this.doc.activeElement !== field && field.getAttribute('aria-invalid') !== 'true') field.value = format(v);
        };
      }
      wrap.appendChild(error);
      this.controls.push(wrap);
      return wrap;
    }

    button(key, onclick, attrs) {
      return this.e('button', Object.assign({ type: 'button', text: this.t[key] || key, onclick }, attrs || {}));
    }
    checkbox(key, checked, onchange) {
      const input = this.e('input', { type: 'checkbox', id: this.id(key) });
      input.checked = checked;
      input.addEventListener('change', () => onchange(input.checked));
      return this.e('div', { class: 'check' }, [input, this.e('label', { for: this.id(key), text: this.t[key] })]);
    }
    group(key, children, collapsed) {
      const title = this.t[key];
      if (collapsed) return this.e('details', { class: 'group' }, [this.e('summary', { text: title }), ...children]);
      return this.e('fieldset', { class: 'group' }, [this.e('legend', { text: title }), ...children]);
    }

    // The panel's groups, in the order a person works: aim and fire, the water, the simulation.
    build() {
      const p = this.playground, t = this.t, make = (name) => this.control(name);
      const lab = global.SumyeonDispersion && global.SumyeonDispersion.panelGroup;  // web/dispersion.js
      const shown = ['elevation', 'azimuth', 'force', 'radius', 'material', 'af', 'afMode', 'afForm', 'dp',
        'kernel', 'boundary', 'grid', 'backend', 'caustics', 'underwater'].concat(lab ? global.SumyeonDispersion.labParams : []);
      const register = (c) => { this.controls.push(c); return c; };
      this.pauseButton = this.button('pause', () => { if (p.stats().paused) p.resume(); else p.pause(); },
        { id: this.id('pause'), 'aria-pressed': 'false' });
      this.section = this.e('canvas', { class: 'section', id: this.id('section'), width: 300, height: 120,
        role: 'img', 'aria-label': t.sectionLabel });
      const actions = this.e('div', { class: 'buttons' }, [
        this.button('fire', () => p.fire(), { id: this.id('fire'), class: 'primary' }),
        this.button('fish', () => p.jumpFish(), { id: this.id('fish') })]);
      const presets = this.e('div', { class: 'buttons' }, p.presets().map((preset, i) =>
        this.button(PRESET_LABELS[preset.name] || preset.name, () => { p.set(preset.values); this.refreshAll(); },
          { id: this.id('preset-' + i) })));
      const groups = this.mode === 'compact'
        ? [this.group('cannon', [make('elevation'), make('azimuth'), make('force'), actions]),
          this.group('water', [make('af'), make('dp'), presets]), this.shareGroup()]
        : [this.group('cannon', [make('elevation'), make('azimuth'), make('force'), make('radius'), make('material'), actions]),
          this.group('water', [make('af'), make('afMode'), make('afForm'), make('dp'), presets]),
          this.group('simulation', [make('kernel'), make('boundary'), make('grid'), make('backend'),
            this.e('div', { class: 'buttons' }, [this.pauseButton, this.button('step', () => p.step(1), { id: this.id('step') }),
              this.button('reset', () => p.reset(), { id: this.id('reset') })]),
            this.checkbox('spheres', false, (on) => p.view({ spheres: on })),
            this.checkbox('trajectory', true, (on) => p.view({ trajectory: on }))]),
          this.objectsGroup(),
          this.group('look', [make('caustics'), make('underwater')]),
          this.group('section', [this.section]),
          this.shareGroup(),
          this.group('more', [...this.specs.keys()].filter((k) => !shown.includes(k)).map(make), true),
          ...(lab ? [lab(p, make, register, () => this.refreshAll(), (x) => this.id(x))] : [])];
      const nodes = [this.e('h1', { text: t.title }), this.e('p', { class: 'lede', text: t.lede }), ...groups];
      this.panel.append(...nodes);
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
        this.e('div', { class: 'buttons' }, [this.button('place', place, { id: this.id('place') })])];
      if (typeof p.loadMesh === 'function') {
        const file = this.e('input', { type: 'file', id: this.id('mesh-file'), accept: '.obj,.stl,.gltf,.glb' });
        file.addEventListener('change', () => {
          const f = file.files && file.files[0];
          if (!f) return;
          p.loadMesh(f).then((info) => {
            say(t.meshLoaded + ': ' + f.name + ' (' + info.spheres + ' spheres, coverage ' + info.coverage.toFixed(2) + ')');
            select.value = 'mesh';
          }, (err) => say(err.message));
        });
        children.push(this.e('label', { for: this.id('mesh-file'), text: t.loadMesh }), file);
      }
      children.push(status);
      return this.group('objects', children);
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
      return this.group('share', [this.e('div', { class: 'buttons' }, buttons), link, status]);
    }

    syncPause() {
      const paused = this.playground.stats().paused;
      this.pauseButton.textContent = paused ? this.t.resume : this.t.pause;
      this.pauseButton.setAttribute('aria-pressed', String(paused));
    }

    startReadouts(readouts) {
      const p = this.playground;
      const tick = () => {
        if (this.stopped) return;
        let s;
        try { s = p.stats(); } catch (err) { this.stopped = true; return; }
        if (readouts) {
          readouts.textContent = [
            format(s.fps.toFixed(0)) + ' fps · frame ' + s.frameMs.toFixed(1) + ' ms',
            'sim ' + s.simMs.toFixed(2) + ' ms (' + s.stepMs.toFixed(3) + ' ms/step) · draw ' + s.drawMs.toFixed(1) + ' ms' +
              ' · resolution ' + Math.round(s.resolution * 100) + '%' + (s.meshCells ? ' · mesh ' + s.meshCells + '²' : ''),
            s.backend + ' · ' + s.grid + '² · step ' + s.steps + (s.paused ? ' · paused' : ''),
            s.contextNote || s.reason, s.renderer].concat(s.stopped ? [s.stopped] : []).join('\n');
        }
        if (global.SumyeonSection && this.mode === 'full' && s.context === 'running') global.SumyeonSection.draw(this.section, p);
        this.timer = setTimeout(tick, 200);
      };
      tick();
    }

    destroy() {
      this.stopped = true;
      clearTimeout(this.timer);
      if (this.stopRecording) this.stopRecording();
      this.offChange();
      for (const node of this.added) node.remove();
      this.added = [];
      this.controls = [];
    }
  }

  function attach(playground, panel, readouts, options) {
    return new Panel(playground, panel, readouts, options || {});
  }

  function showMessage(container, text, isError, lang) {
    const doc = container.ownerDocument;
    const close = el(doc, 'button', { type: 'button', class: 'close', 'aria-label': textFor(lang).dismiss, text: '×' });
    const note = el(doc, 'div', { class: isError ? 'message error' : 'message', role: 'alert' },
      [el(doc, 'span', { text }), close]);
    close.addEventListener('click', () => note.remove());
    container.appendChild(note);
    return note;
  }

  global.SumyeonPanel = { attach, showMessage, text: TEXT };
})(window);
