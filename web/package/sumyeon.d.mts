// sumyeon.mjs, the ES module entry: it loads the classic scripts (the WASM core, the API,
// the panel) from beside itself once, then hands over to window.Sumyeon. Types of the
// playground and of the iframe player's protocol are in sumyeon.d.ts (namespace Sumyeon).
/// <reference path="./sumyeon.d.ts" />

export type Playground = Sumyeon.Playground;
export type CreateOptions = Sumyeon.CreateOptions;
export type Params = Sumyeon.Params;
export type ParamInput = Sumyeon.ParamInput;
export type Target = Sumyeon.Target;
export type PanelOptions = SumyeonPanel.Options;
export type Intensity = Sumyeon.Intensity;
export type Panel = SumyeonPanel.Panel;
/** the iframe player's postMessage protocol, version 1 */
export import Embed = Sumyeon.Embed;

/** Resolves once window.Sumyeon (and window.SumyeonPanel) are loaded. */
export function ready(): Promise<typeof Sumyeon>;
/** Sumyeon.create(target, options): web/README.md, JavaScript API. */
export function create(target: Target, options?: CreateOptions): Promise<Playground>;
/** SumyeonPanel.attach(playground, panel, readouts, options). */
export function attachPanel(playground: Playground, panel: HTMLElement, readouts: HTMLElement | null,
  options?: PanelOptions): Promise<Panel>;

declare const _default: { create: typeof create; ready: typeof ready; attachPanel: typeof attachPanel };
export default _default;
