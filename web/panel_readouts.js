  // ---- the panel, part 2: the readouts over the view and the page's own words (panel.js opens
  // this scope; web/CMakeLists.txt joins them into build/web/panel.js) ----
  // The readouts over the view, with or without a panel: `readouts` 'line' (step, simulated
  // time, fps; the height exaggeration when not x1; paused), 'full' (the line and a Details
  // toggle: the timings, the backend and why, the resolution, the renderer) or 'none'. The
  // element gets class readouts-<mode> (readouts-default too where the page did not choose:
  // in fullscreen those show the line only). Returns {destroy()}.
  function attachReadouts(p, readouts, options) {
    const o = options || {}, t = textFor(o.lang), mode = READOUTS.includes(o.readouts) ? o.readouts : 'full';
    const prefix = o.prefix || '', added = [], classes = ['readouts-' + mode].concat(o.given ? [] : ['readouts-default']);
    let line = null, more = null, timer = 0, stopped = false;
    if (readouts) {
      const doc = readouts.ownerDocument, e = (tag, attrs, children) => el(doc, tag, attrs, children);
      readouts.classList.add(...classes);
      if (mode !== 'none') {
        line = e('span', { class: 'readout-line' });
        added.push(line);
      }
      if (mode === 'full') {
        more = e('div', { class: 'readout-more', id: prefix + 'readout-more' });
        more.hidden = true;
        const toggle = e('button', { type: 'button', class: 'readout-toggle', id: prefix + 'readout-toggle',
          'aria-expanded': 'false', 'aria-controls': prefix + 'readout-more', text: t.details });
        toggle.addEventListener('click', () => {
          more.hidden = !more.hidden;
          toggle.textContent = more.hidden ? t.details : t.lessDetails;
          toggle.setAttribute('aria-expanded', String(!more.hidden));
          tick();
        });
        added.push(toggle, more);
      }
      readouts.append(...added);
    }
    const tick = () => {
      if (stopped) return;
      clearTimeout(timer);
      let s;
      try { s = p.stats(); } catch (err) { stopped = true; return; }
      if (line) {
        const seconds = s.steps * p.get().dt;
        const parts = [t.readStep + ' ' + s.steps, seconds.toFixed(1) + ' s', s.fps.toFixed(0) + ' ' + t.readFps];
        if (s.exaggeration && s.exaggeration !== 1) parts.push(t.readHeight + ' ×' + format(s.exaggeration));
        if (s.paused) parts.push(t.readPaused);
        line.textContent = parts.join(' · ');
        if (more) fillDetails(more, s, t);  // hidden or not: the page's text holds it (tests read it)
      }
      timer = setTimeout(tick, 200);
    };
    tick();
    return {
      destroy() {
        stopped = true;
        clearTimeout(timer);
        for (const node of added) node.remove();
        if (readouts) readouts.classList.remove(...classes);
      },
    };
  }

  // The Details text: the timings, the backend and why, the resolution, the renderer.
  function fillDetails(more, s, t) {
    const ms = (v, d) => v.toFixed(d) + ' ms';
    const rows = [
      t.readFrame + ' ' + ms(s.frameMs, 1) + ' · ' + t.readSim + ' ' + ms(s.simMs, 2) + ' (' + t.readPerStep + ' ' + ms(s.stepMs, 3) + ') · ' +
        t.readDraw + ' ' + ms(s.drawMs, 1),
      t.choice(s.backend) + ' · ' + t.readGrid + ' ' + s.grid + '² · ' + t.readResolution + ' ' + Math.round(s.resolution * 100) + '%' +
        (s.meshCells ? ' · ' + t.readMesh + ' ' + s.meshCells + '²' : ''),
      t.reason(s.contextNote || s.reason)];
    if (s.stopped) rows.push(s.stopped);
    more.replaceChildren(more.ownerDocument.createTextNode(rows.filter(Boolean).join('\n') + '\n' + t.readRenderer + ': '),
      el(more.ownerDocument, 'span', { translate: 'no', text: s.renderer || '' }));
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

  // A touch screen without a mouse (phones, tablets): the hint speaks of drags and pinches.
  function coarsePointer() {
    const media = (q) => !!(global.matchMedia && global.matchMedia(q).matches);
    return media('(pointer: coarse)') || ((global.navigator && navigator.maxTouchPoints > 0) && !media('(any-pointer: fine)'));
  }

  // The playground page's own words (index.html, embed.html): its title, the view's and the
  // panel's labels.
  function pageWords(doc, lang) {
    const t = textFor(lang), set = (sel, attr, text) => { const e = doc.querySelector(sel); if (e) e.setAttribute(attr, text); };
    doc.title = t.pageTitle;
    set('.stage', 'aria-label', t.stage);
    set('#panel', 'aria-label', t.controls);
    set('#view', 'aria-label', coarsePointer() ? t.viewTouch : t.viewMouse);
  }

  global.SumyeonPanel = { attach, attachReadouts, showMessage, lifetimeSeconds, pageWords, coarsePointer, READOUTS };
})(window);
