// Appended to sumyeon-wasm.js inside the module's factory (--post-js): this instance's
// canvas answers the selector "!canvas" in emscripten's html5 and WebGL calls, so the core
// never looks its canvas up in the document (two playgrounds, two copies of the scripts or a
// canvas in shadow DOM each reach their own).
specialHTMLTargets['!canvas'] = Module['canvas'];
// A JavaScript value as text for the core's messages (web_values.cpp), never throwing: a
// value whose toString throws, a symbol or an array of such must not unwind through the
// core's frames.
Module['sumyeonText'] = function (v) {
  try {
    if (typeof v === 'symbol') return v.toString();
    if (Array.isArray(v)) return '[' + v.map(function (x) { return typeof x === 'symbol' ? x.toString() : String(x); }).join(', ') + ']';
    return String(v);
  } catch (e) {
    return '(a value that cannot be shown)';
  }
};
