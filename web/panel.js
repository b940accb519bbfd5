// The control panel and the readouts, generated from the core's parameter table and driven
// only through the public API (web/sumyeon.js): sliders with number fields and units, the
// actions, the paper's presets, the choices, and a cross-section of the water.
(function (global) {
  'use strict';

  const LABELS = {
    elevation: 'Launch angle', azimuth: 'Steering angle', force: 'Force', radius: 'Shell size',
    af: 'AF', dp: 'Dp', kernel: 'Filter', boundary: 'Border', grid: 'Grid size', backend: 'Backend',
    size: 'Water size', dt: 'Time step', sponge: 'Sponge width', afMode: 'AF mode',
    afCoeff: 'AF coefficient', density: 'Shell density', fishSpeed: 'Fish speed',
    fishAngle: 'Fish angle', stepsPerFrame: 'Steps per frame', afForm: 'Equation (3) form',
    afRef: 'AF zero momentum', softness: 'Imprint edge', volume: 'Water volume', material: 'Shell material',
    isoSpeed: 'iso speed c', iwaveGain: 'iWave gain', allowUnstable: 'Allow unstable filter',
  };
  const STEPS = {
    elevation: 0.5, azimuth: 0.5, force: 5, radius: 0.01, af: 0.01, dp: 0.001, size: 1,
    dt: 0.0001, sponge: 1, afCoeff: 0.001, isoSpeed: 0.01, iwaveGain: 0.01, afRef: 10, softness: 0.1, density: 10, fishSpeed: 0.1, fishAngle: 1, stepsPerFrame: 1,
  };
  const GRID_CHOICES = [64, 128, 256, 512, 1024];
  const PRESETS = [
    { label: 'Paper: cannon (AF 0, Dp 0.95)', values: { af: 0, dp: 0.95, afMode: 'fixed' } },
    { label: 'Paper: fish (AF -0.3, Dp 0.90)', values: { af: -0.3, dp: 0.9, afMode: 'fixed' } },
  ];

  function el(tag, attrs, children) {
    const node = document.createElement(tag);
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

  // One parameter: a slider, a number field and its unit, or a choice list; and its message.
  function control(playground, spec, refreshAll) {
    const id = 'p-' + spec.name;
    const error = el('div', { class: 'error', role: 'alert', id: id + '-error' });
    error.hidden = true;
    const apply = (value, field) => {
      try {
        playground.set({ [spec.name]: value });
        error.hidden = true;
        if (field) field.removeAttribute('aria-invalid');
        refreshAll();
      } catch (e) {
        error.textContent = e.message;
        error.hidden = false;
        if (field) field.setAttribute('aria-invalid', 'true');
      }
    };
    const label = el('label', { for: id, text: LABELS[spec.name] || spec.name, title: spec.help });
    const wrap = el('div', { class: 'control', 'data-param': spec.name }, [label]);
    if (spec.choices || spec.name === 'grid') {
      const choices = spec.choices || GRID_CHOICES.map(String);
      const select = el('select', { id, 'aria-describedby': id + '-error', onchange: () => apply(select.value, select) },
        choices.map((c) => el('option', { value: c, text: spec.name === 'grid' ? c + ' x ' + c : c })));
      wrap.appendChild(select);
      wrap.refresh = (v) => {
        // A grid set through the API or the URL may be none of the offered sizes: offer it too.
        if (![...select.options].some((o) => o.value === String(v))) {
          select.appendChild(el('option', { value: String(v), text: spec.name === 'grid' ? v + ' x ' + v : String(v) }));
        }
        if (document.activeElement !== select) select.value = String(v);
      };
    } else {
      const step = STEPS[spec.name] || (spec.max - spec.min) / 200;
      const range = el('input', { type: 'range', min: spec.min, max: spec.max, step, id: id + '-range',
        'aria-label': (LABELS[spec.name] || spec.name) + ' slider', oninput: () => apply(Number(range.value), field) });
      const field = el('input', { type: 'text', inputmode: 'decimal', id, class: 'number',
        'aria-describedby': id + '-error', onchange: () => apply(field.value.trim(), field) });
      const unit = el('span', { class: 'unit', text: spec.unit || '' });
      wrap.appendChild(el('div', { class: 'row' }, [range, field, unit]));
      wrap.refresh = (v) => {
        range.value = v;
        if (document.activeElement !== field && field.getAttribute('aria-invalid') !== 'true') field.value = format(v);
      };
    }
    wrap.appendChild(error);
    return wrap;
  }

  function button(text, onclick, attrs) {
    return el('button', Object.assign({ type: 'button', text, onclick }, attrs || {}));
  }

  function checkbox(id, text, checked, onchange) {
    const input = el('input', { type: 'checkbox', id });
    input.checked = checked;
    input.addEventListener('change', () => onchange(input.checked));
    return el('div', { class: 'check' }, [input, el('label', { for: id, text })]);
  }

  function group(title, children, collapsed) {
    if (collapsed) return el('details', { class: 'group' }, [el('summary', { text: title }), ...children]);
    return el('fieldset', { class: 'group' }, [el('legend', { text: title }), ...children]);
  }

  // The panel's groups, in the order a person works: aim and fire, the water, the simulation.
  function buildGroups(playground, make, refreshAll, names, register) {
    const lab = global.SumyeonDispersion && global.SumyeonDispersion.panelGroup;  // web/dispersion.js
    const shown = ['elevation', 'azimuth', 'force', 'radius', 'material', 'af', 'afMode', 'afForm', 'dp',
      'kernel', 'boundary', 'grid', 'backend'].concat(lab ? global.SumyeonDispersion.labParams : []);
    const pause = button('Pause', () => {
      if (playground.stats().paused) playground.resume(); else playground.pause();
    }, { id: 'pause', 'aria-pressed': 'false' });
    const section = el('canvas', { class: 'section', id: 'section', width: 300, height: 120,
      role: 'img', 'aria-label': 'Height of the water along the line of the shot' });
    const groups = [
      group('Cannon', [make('elevation'), make('azimuth'), make('force'), make('radius'), make('material'),
        el('div', { class: 'buttons' }, [
          button('Fire (Space)', () => playground.fire(), { id: 'fire', class: 'primary' }),
          button('Fish jump', () => playground.jumpFish(), { id: 'fish' })])]),
      group('Water', [make('af'), make('afMode'), make('afForm'), make('dp'), el('div', { class: 'buttons' },
        PRESETS.map((p, i) => button(p.label, () => { playground.set(p.values); refreshAll(); }, { id: 'preset-' + i })))]),
      group('Simulation', [make('kernel'), make('boundary'), make('grid'), make('backend'),
        el('div', { class: 'buttons' }, [pause, button('Step', () => playground.step(1), { id: 'step' }),
          button('Reset', () => playground.reset(), { id: 'reset' })]),
        checkbox('spheres', 'Bounding spheres', false, (on) => playground.view({ spheres: on })),
        checkbox('trajectory', 'Predicted trajectory', true, (on) => playground.view({ trajectory: on }))]),
      group('Cross-section along the shot', [section]),
      group('More parameters', names.filter((k) => !shown.includes(k)).map(make), true),
      ...(lab ? [lab(playground, make, register, refreshAll)] : []),
    ];
    return { groups, pause, section };
  }

  function attach(playground, panel, readouts) {
    const specs = new Map(playground.specs().map((s) => [s.name, s]));
    const controls = [];
    const refreshAll = () => {
      const values = playground.get();
      for (const c of controls) c.refresh(values[c.dataset.param]);
    };
    const make = (name) => { const c = control(playground, specs.get(name), refreshAll); controls.push(c); return c; };
    const register = (c) => { controls.push(c); return c; };
    const { groups, pause, section } = buildGroups(playground, make, refreshAll, [...specs.keys()], register);
    panel.append(el('h1', { text: 'Sumyeon' }), el('p', { class: 'lede', text: 'Water surface by ' +
      'height-field convolution and bounding spheres. Drag to turn, wheel or pinch to zoom, click the water to drop a sphere.' }),
      ...groups);
    const syncPause = () => {
      const paused = playground.stats().paused;
      pause.textContent = paused ? 'Resume' : 'Pause';
      pause.setAttribute('aria-pressed', String(paused));
    };
    document.addEventListener('keydown', (e) => {
      const typing = /^(INPUT|SELECT|TEXTAREA|BUTTON|SUMMARY)$/.test(e.target.tagName);
      if (e.code === 'Space' && !typing) { e.preventDefault(); playground.fire(); }
    });
    playground.onChange(() => { refreshAll(); syncPause(); });
    refreshAll();
    startReadouts(playground, readouts, section);
  }

  function startReadouts(playground, readouts, section) {
    let stopped = false;
    const tick = () => {
      if (stopped) return;
      let s;
      try { s = playground.stats(); } catch (e) { stopped = true; return; }
      readouts.textContent = [
        format(s.fps.toFixed(0)) + ' fps · frame ' + s.frameMs.toFixed(1) + ' ms',
        'sim ' + s.simMs.toFixed(2) + ' ms (' + s.stepMs.toFixed(3) + ' ms/step) · draw ' + s.drawMs.toFixed(1) + ' ms',
        s.backend + ' · ' + s.grid + '² · step ' + s.steps + (s.paused ? ' · paused' : ''),
        s.reason, s.renderer].concat(s.stopped ? [s.stopped] : []).join('\n');
      if (global.SumyeonSection) global.SumyeonSection.draw(section, playground);
      setTimeout(tick, 200);
    };
    tick();
  }

  function showMessage(container, text, isError) {
    const close = el('button', { type: 'button', class: 'close', 'aria-label': 'Dismiss', text: '×' });
    const note = el('div', { class: isError ? 'message error' : 'message', role: 'alert' },
      [el('span', { text }), close]);
    close.addEventListener('click', () => note.remove());
    container.appendChild(note);
  }

  global.SumyeonPanel = { attach, showMessage };
})(window);
