// sumyeon-auto.js, the auto-mount script: its globals (SumyeonAuto, element.sumyeon,
// window.__sumyeonNoStyle) are declared with the rest of the API in sumyeon.d.ts.
/// <reference path="./sumyeon.d.ts" />
export {};
