// The wave lab's figure (web/figures/double-slit.png): the gallery's double slit run by
// water-sim (--setup double-slit --intensity, steps 400 to 900), its mean h^2 drawn on a
// log scale (3 decades below the largest 2 m past the barrier; the source's side saturates), with the bright lines of d sin(theta) = m lambda from the slits' midpoint
// dashed over it; lambda from kernel 8's dispersion at 3 Hz (cos w = 0.75 cos k + 0.25).
// Usage: node scripts/figure_lab.mjs [--page] (after the native build: build/native/water-sim;
// --page also makes web/figures/intensity-view.png from build/web).
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync, mkdtempSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import { repo } from '../tests/web/page_helpers.mjs';

const n = 256, size = 20, dt = 1 / 60, f = 3, d = 2.5, barrier = -6;
const tmp = mkdtempSync(path.join(os.tmpdir(), 'sumyeon-lab-'));
const raw = path.join(tmp, 'intensity.f32');
execFileSync(path.join(repo, 'build/native/water-sim'),
  ['--setup', 'double-slit', '--steps', '900', '--intensity', raw, '--intensity-from', '400']);
const buf = readFileSync(raw), I = new Float32Array(buf.buffer, buf.byteOffset, n * n);
const sp = size / (n - 1), w = 2 * Math.PI * f * dt, k = Math.acos((Math.cos(w) - 0.25) / 0.75);
const lambda = 2 * Math.PI / k * sp;  // metres

const scale = 3, W = n * scale, png = new PNG({ width: W, height: W });
let peak = 0;
for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) if (r * sp - size / 2 > barrier + 2) peak = Math.max(peak, I[r * n + c]);
const put = (x, y, rgb) => {
  if (x < 0 || y < 0 || x >= W || y >= W) return;
  const i = (y * W + x) * 4;
  png.data[i] = rgb[0]; png.data[i + 1] = rgb[1]; png.data[i + 2] = rgb[2]; png.data[i + 3] = 255;
};
// z grows down the image from the source (z = -10) to the far side; x left to right.
for (let y = 0; y < W; y++) for (let x = 0; x < W; x++) {
  const v = I[Math.floor(y / scale) * n + Math.floor(x / scale)];
  const u = Math.max(0, Math.min(1, 1 + Math.log10(Math.max(v / peak, 1e-4)) / 3));  // 3 decades
  const ch = (v) => Math.round(255 * Math.max(0, Math.min(1, v)));
  put(x, y, [ch(1.6 * u), ch(1.6 * u - 0.55), ch(0.25 + 0.6 * u * u)]);
}
const toPixel = (wx, wz) => [Math.round((wx + size / 2) / sp * scale), Math.round((wz + size / 2) / sp * scale)];
for (let m = -3; m <= 3; m++) {
  const s = m * lambda / d;
  if (Math.abs(s) >= 1) continue;
  const th = Math.asin(s);
  for (let t = 0.3; t < 16; t += 0.02) {
    if (Math.floor(t / 0.25) % 2) continue;  // dashed
    const [px, py] = toPixel(t * Math.sin(th), barrier + t * Math.cos(th));
    for (let q = -1; q <= 1; q++) put(px + q, py, [255, 255, 255]);
  }
}
const out = path.join(repo, 'web/figures/double-slit.png');
writeFileSync(out, PNG.sync.write(png));
console.log(`${out}: lambda ${lambda.toFixed(4)} m, d ${d} m, bright lines at sin(theta) = m ${(lambda / d).toFixed(4)}`);

// The page's own intensity view of the same run (web/figures/intensity-view.png): the player
// (embed.html, no panel) on the cpu backend, seen from above, p.startIntensity({from: 400}),
// 900 steps, p.view({intensity: true}): the water coloured by the core's mean, the core's
// d sin(theta) = m lambda lines dashed (magenta). With --page only; needs the web build.
if (process.argv.includes('--page')) {
  const { launch } = await import('../tests/web/page_helpers.mjs');
  const { pathToFileURL } = await import('node:url');
  const browser = await launch();
  const page = await browser.newPage({ viewport: { width: 720, height: 720 } });
  await page.goto(pathToFileURL(path.join(repo, 'build/web/embed.html')).href +
    '?setup=double-slit&backend=cpu&caustics=off&panel=none&readouts=none&trajectory=0');
  await page.waitForFunction(() => window.playground);
  const shot = await page.evaluate(async () => {
    const p = window.playground;
    p.pause();
    p.reset();
    p.setCamera({ yaw: 0, pitch: 89, distance: 25 });
    p.startIntensity({ from: 400 });
    await p.step(900);
    p.view({ intensity: true });
    const bytes = new Uint8Array(await (await p.savePNG()).arrayBuffer());
    let s = '';
    for (const b of bytes) s += String.fromCharCode(b);
    return { png: btoa(s), lines: p.intensity().lines.length };
  });
  await browser.close();
  const file = path.join(repo, 'web/figures/intensity-view.png');
  writeFileSync(file, Buffer.from(shot.png, 'base64'));
  console.log(`${file}: the page's intensity view, ${shot.lines} theory lines`);
}
