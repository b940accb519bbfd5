// The playground's own page (index.html): the view, the full panel and the readouts. A
// separate file, not an inline script, so the page runs under a strict Content-Security-
// Policy. Page options in the query: lang=en|ko, theme=projector.
(async function () {
  'use strict';
  const query = new URLSearchParams(location.search);
  const lang = query.get('lang') === 'ko' ? 'ko' : 'en';
  document.documentElement.lang = lang;
  SumyeonPanel.pageWords(document, lang);  // the title and the page's own labels, in its language
  if (query.get('theme') === 'projector') document.body.classList.add('theme-projector');
  const messages = document.getElementById('messages');
  try {
    // keys: 'page': Space, F and P act from anywhere on this page but a text field.
    const playground = await Sumyeon.create(document.getElementById('view'), { query: location.search, keys: 'page' });
    window.playground = playground;
    for (const text of playground.messages) SumyeonPanel.showMessage(messages, text, false, lang);
    window.panel = SumyeonPanel.attach(playground, document.getElementById('panel'), document.getElementById('readouts'),
      { lang, embedUrl: new URL('embed.html', location.href).href });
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
        for (const w of info.warnings) SumyeonPanel.showMessage(messages, file.name + ': ' + w, false, lang);
      }, (err) => SumyeonPanel.showMessage(messages, String(err.message || err), true, lang));
    });
  } catch (error) {
    SumyeonPanel.showMessage(messages, String(error.message || error), true, lang);
    window.playgroundError = String(error.message || error);
  }
})();
