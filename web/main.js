// The playground's own page (index.html): the view, the full panel and the readouts. A
// separate file, not an inline script, so the page runs under a strict Content-Security-
// Policy. Page options in the query (web/page_options.js, as embed.html's): lang=en|ko,
// theme=projector, preset=cannon|fish (the core's presets), autoplay=1|0 (0: a play button),
// readouts=none|line|full (default full; in fullscreen the line unless given).
(async function () {
  'use strict';
  const page = SumyeonPageOptions.fromQuery(location.search, { panel: false });
  const lang = page.lang;
  document.documentElement.lang = lang;
  SumyeonPanel.pageWords(document, lang);  // the title and the page's own labels, in its language
  if (page.theme === 'projector') document.body.classList.add('theme-projector');
  const messages = document.getElementById('messages');
  const say = (text, error) => SumyeonPanel.showMessage(messages, text, error, lang);
  for (const text of page.messages) say(text, false);
  try {
    if (!page.autoplay) {
      // Until the panel brings its own, the page's heading for a screen reader (visually hidden).
      const heading = SumyeonPageOptions.hiddenHeading(document.querySelector('.layout'), SumyeonPanelText.for(lang).title);
      window.playgroundWaiting = true;
      await SumyeonPageOptions.playButton(document.querySelector('.stage'), lang, { id: 'play' });
      window.playgroundWaiting = false;
      heading.remove();
    }
    // keys: 'page': Space, F and P act from anywhere on this page but a text field.
    const playground = await Sumyeon.create(document.getElementById('view'), { query: location.search, keys: 'page' });
    window.playground = playground;
    for (const text of playground.messages) say(text, false);
    window.narrator = SumyeonNarrator.attach(playground, { lang });  // what happens, for a screen reader
    const presetError = SumyeonPageOptions.applyPreset(playground, page);
    if (presetError) say(presetError, false);
    window.panel = SumyeonPanel.attach(playground, document.getElementById('panel'), document.getElementById('readouts'),
      { lang, embedUrl: new URL('embed.html', location.href).href,
        readouts: page.given('readouts') ? page.readouts : undefined });
    // Your own object: drop a mesh file on the view; it falls into the water where the shot lands.
    const view = document.getElementById('view');
    view.addEventListener('dragover', (event) => { event.preventDefault(); });
    view.addEventListener('drop', (event) => {
      event.preventDefault();
      const file = event.dataTransfer && event.dataTransfer.files[0];
      if (!file) return;
      playground.loadMesh(file).then((info) => {
        const at = playground.shotLine().landing || { x: 0, z: 0 };
        playground.add({ kind: 'mesh', x: at.x, z: at.z, height: 1.5 });
        for (const w of info.warnings) say(file.name + ': ' + w, false);
      }, (err) => say(String(err.message || err), true));
    });
  } catch (error) {
    say(String(error.message || error), true);
    window.playgroundError = String(error.message || error);
  }
})();
