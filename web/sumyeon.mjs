// The ES module entry, for bundlers and `<script type="module">`:
//   import { create } from './sumyeon.mjs';
//   const playground = await create(document.querySelector('#water'), { preset: ... });
// It loads the classic scripts (the WASM core and the API) from beside itself once, then
// hands over to window.Sumyeon. NOTE: browsers refuse module scripts from file://; there,
// use the classic scripts (web/README.md).
// NOTE: the build puts web/page_options.js (window.SumyeonPageOptions, whose loader this
// uses, as sumyeon-auto.js does) in front of this file.
const base = new URL('.', import.meta.url);
const NEEDED = [['SumyeonWasm', 'sumyeon-wasm.js'], ['Sumyeon', 'sumyeon.js'],
  ['SumyeonSection', 'section_plot.js'], ['SumyeonPanel', 'panel.js']];
let loading = null;

/** Resolves once window.Sumyeon (and window.SumyeonPanel) are loaded. */
export function ready() {
  if (!loading) loading = window.SumyeonPageOptions.loadScripts(base, NEEDED).then(() => window.Sumyeon);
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
