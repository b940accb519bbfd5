// The live cross-section: the height of the water along the shot's line, from the cannon
// across the square, so the crater, the column and the outgoing wave read as a curve.
(function (global) {
  'use strict';

  let scale = 0.05;  // metres shown above and below rest; follows the field, never below 5 cm

  // h at world (x, z) by bilinear interpolation of the row-major field.
  function sample(h, n, size, x, z) {
    const fx = (x / size + 0.5) * (n - 1), fz = (z / size + 0.5) * (n - 1);
    if (fx < 0 || fz < 0 || fx > n - 1 || fz > n - 1) return null;
    const i = Math.min(Math.floor(fx), n - 2), j = Math.min(Math.floor(fz), n - 2);
    const u = fx - i, v = fz - j;
    const at = (a, b) => h[b * n + a];
    return (at(i, j) * (1 - u) + at(i + 1, j) * u) * (1 - v) + (at(i, j + 1) * (1 - u) + at(i + 1, j + 1) * u) * v;
  }

  function draw(canvas, playground) {
    const p = playground.get(), line = playground.shotLine(), h = playground.heights();
    const n = p.grid, size = p.size, az = p.azimuth * Math.PI / 180;
    const dir = [Math.sin(az), Math.cos(az)], start = [line.start[0], line.start[2]];
    // The line runs from the cannon to where it leaves the square.
    const exit = (o, d) => (d > 1e-6 ? (size / 2 - o) / d : d < -1e-6 ? (-size / 2 - o) / d : Infinity);
    const reach = Math.max(1, Math.min(exit(start[0], dir[0]), exit(start[1], dir[1])));
    const samples = 240, points = [];
    let peak = 0;
    for (let k = 0; k <= samples; ++k) {
      const t = (k / samples) * reach, y = sample(h, n, size, start[0] + dir[0] * t, start[1] + dir[1] * t);
      if (y === null) continue;
      points.push([t, y]);
      peak = Math.max(peak, Math.abs(y));
    }
    scale = Math.max(0.05, 0.8 * scale + 0.2 * peak * 1.2);
    render(canvas, points, reach, line.landing ? Math.hypot(line.landing.x - start[0], line.landing.z - start[1]) : null);
  }

  function render(canvas, points, reach, landingT) {
    // The drawing buffer follows the element's size and devicePixelRatio, like the view.
    const dpr = window.devicePixelRatio || 1;
    const cw = Math.max(1, Math.round(canvas.clientWidth * dpr)), ch = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== cw || canvas.height !== ch) { canvas.width = cw; canvas.height = ch; }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const w = cw / dpr, hgt = ch / dpr, mid = hgt / 2;
    ctx.clearRect(0, 0, w, hgt);
    ctx.strokeStyle = 'rgba(255,255,255,0.25)';
    ctx.beginPath(); ctx.moveTo(0, mid); ctx.lineTo(w, mid); ctx.stroke();
    if (landingT !== null) {
      ctx.strokeStyle = 'rgba(255,160,60,0.8)';
      ctx.setLineDash([4, 4]);
      ctx.beginPath(); ctx.moveTo(landingT / reach * w, 0); ctx.lineTo(landingT / reach * w, hgt); ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.strokeStyle = '#7fd3ff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    points.forEach(([t, y], i) => {
      const px = t / reach * w, py = mid - (y / scale) * (hgt * 0.45);
      if (i) ctx.lineTo(px, py); else ctx.moveTo(px, py);
    });
    ctx.stroke();
    ctx.lineWidth = 1;
    ctx.fillStyle = 'rgba(255,255,255,0.7)';
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillText('±' + scale.toFixed(2) + ' m', 4, 12);
    const label = reach.toFixed(0) + ' m from the cannon →';
    ctx.fillText(label, w - ctx.measureText(label).width - 4, hgt - 4);
  }

  global.SumyeonSection = { draw };
})(window);
