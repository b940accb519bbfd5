// The empty WebGL2 page's frame: size the buffer to the window, clear it, ask for the next.
(function () {
  'use strict';
  const canvas = document.getElementById('c');
  const gl = canvas.getContext('webgl2');
  function frame() {
    const w = Math.round(canvas.clientWidth * devicePixelRatio), h = Math.round(canvas.clientHeight * devicePixelRatio);
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    gl.viewport(0, 0, w, h);
    gl.clearColor(0.1, 0.2, 0.3, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    requestAnimationFrame(frame);
  }
  window.blankReady = true;
  requestAnimationFrame(frame);
})();
