// The ES module entry, for bundlers and `<script type="module">`:
//   import { create } from './sumyeon.mjs';
//   const playground = await create(document.querySelector('#water'), { preset: ... });
// It loads the classic scripts (the WASM core and the API) from beside itself once, then
// hands over to window.Sumyeon. NOTE: browsers refuse module scripts from file://; there,
// use the classic scripts (web/README.md).
const base = new URL('.', import.meta.url);
let loading = null;

function load(file) {
  return new Promise((resolve, reject) => {
    const s = document.createElement('script');
    s.src = new URL(file, base).href;
    s.onload = resolve;
    s.onerror = () => reject(new Error('Sumyeon: could not load ' + s.src));
    document.head.appendChild(s);
  });
}

/** Resolves once window.Sumyeon (and window.SumyeonPanel) are loaded. */
export function ready() {
  if (!loading) {
    loading = (async () => {
      if (typeof window.SumyeonWasm !== 'function') await load('sumyeon-wasm.js');
      if (!window.Sumyeon) await load('sumyeon.js');
      if (!window.SumyeonSection) await load('section_plot.js');
      if (!window.SumyeonPanel) await load('panel.js');
      return window.Sumyeon;
    })();
  }
  return loading;
}

/** Sumyeon.create(target, options): see web/README.md. */
export async function create(target, options) {
  const Sumyeon = await ready();
  return Sumyeon.create(target, options);
}

/** SumyeonPanel.attach(playground, panel, readouts, options). */
export async function attachPanel(playground, panel, readouts, options) {
  await ready();
  return window.SumyeonPanel.attach(playground, panel, readouts, options);
}

export default { create, ready, attachPanel };
