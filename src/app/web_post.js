// Appended to sumyeon-wasm.js inside the module's factory (--post-js): this instance's
// canvas answers the selector "!canvas" in emscripten's html5 and WebGL calls, so the core
// never looks its canvas up in the document (two playgrounds, two copies of the scripts or a
// canvas in shadow DOM each reach their own).
specialHTMLTargets['!canvas'] = Module['canvas'];
