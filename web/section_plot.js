// The live cross-section: the height of the water along the shot's line, from the cannon
// across the square, so the crater, the column and the outgoing wave read as a curve.
(function (global) {
  'use strict';

  let scale = 0.05;  // metres shown above and below rest; follows the field, never below 5 cm

  // NOTE: issue 11: the plot reads only its line (playground.lineAsync: a strided read on the
  // cpu backend, a 1 x N gather pass read back through a fence on the GPU), never the field.
  const pending = new WeakMap();  // canvas -> a read under way: one at a time
  function draw(canvas, playground) {
    if (pending.get(canvas)) return;
    const p = playground.get(), line = playground.shotLine();
    const size = p.size, az = p.azimuth * Math.PI / 180;
    const dir = [Math.sin(az), Math.cos(az)], start = [line.start[0], line.start[2]];
    // The line runs from the cannon to where it leaves the square.
    const exit = (o, d) => (d > 1e-6 ? (size / 2 - o) / d : d < -1e-6 ? (-size / 2 - o) / d : Infinity);
    const reach = Math.max(1, Math.min(exit(start[0], dir[0]), exit(start[1], dir[1])));
    const samples = 241;
    const landingT = line.landing ? Math.hypot(line.landing.x - start[0], line.landing.z - start[1]) : null;
    pending.set(canvas, true);
    playground.lineAsync({ x0: start[0], z0: start[1], x1: start[0] + dir[0] * reach, z1: start[1] + dir[1] * reach, samples })
      .then((ys) => {
        pending.delete(canvas);
        const points = [];
        let peak = 0;
        for (let k = 0; k < samples; ++k) {
          const y = ys[k];
          if (!Number.isFinite(y)) continue;
          points.push([(k / (samples - 1)) * reach, y]);
          peak = Math.max(peak, Math.abs(y));
        }
        scale = Math.max(0.05, 0.8 * scale + 0.2 * peak * 1.2);
        render(canvas, points, reach, landingT);
      }, () => { pending.delete(canvas); });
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
