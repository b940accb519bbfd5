// Regenerates the docs' figures (web/figures/*.png) from water-sim runs: each a strip of
// the field at several steps, cropped to the action and enlarged.
// usage: node scripts/figures.js [path/to/water-sim]   (default build/native/water-sim)
'use strict';
const {execFileSync} = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const zlib = require('zlib');

const sim = process.argv[2] || path.join(__dirname, '..', 'build', 'native', 'water-sim');
const outDir = path.join(__dirname, '..', 'web', 'figures');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'sumyeon-fig-'));

function readPng(file) {  // water-sim's own PNGs: 8-bit RGB, filter 0 on every row
  const d = fs.readFileSync(file);
  const w = d.readUInt32BE(16), h = d.readUInt32BE(20);
  const idat = [];
  for (let i = 8; i < d.length;) {
    const n = d.readUInt32BE(i), type = d.toString('ascii', i + 4, i + 8);
    if (type === 'IDAT') idat.push(d.subarray(i + 8, i + 8 + n));
    i += 12 + n;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const px = (x, y) => raw.subarray(y * (w * 3 + 1) + 1 + x * 3, y * (w * 3 + 1) + 4 + x * 3);
  return {w, h, px};
}

function crc32(buf) {
  let c = ~0;
  for (const b of buf) { c ^= b; for (let k = 0; k < 8; k++) c = (c >>> 1) ^ (0xEDB88320 & -(c & 1)); }
  return ~c >>> 0;
}

function writePng(file, w, h, rgb) {
  const chunk = (type, data) => {
    const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
    const out = Buffer.alloc(body.length + 8);
    out.writeUInt32BE(data.length, 0);
    body.copy(out, 4);
    out.writeUInt32BE(crc32(body), body.length + 4);
    return out;
  };
  const raw = Buffer.alloc(h * (w * 3 + 1));
  for (let y = 0; y < h; y++) rgb.copy(raw, y * (w * 3 + 1) + 1, y * w * 3, (y + 1) * w * 3);
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0); ihdr.writeUInt32BE(h, 4); ihdr[8] = 8; ihdr[9] = 2;
  fs.writeFileSync(file, Buffer.concat([Buffer.from([0x89, 80, 78, 71, 13, 10, 26, 10]),
    chunk('IHDR', ihdr), chunk('IDAT', zlib.deflateSync(raw, {level: 9})), chunk('IEND', Buffer.alloc(0))]));
}

// Crops each image to `crop` (a square in pixels around the centre), enlarges it `scale`
// times and lays them side by side with a white gap.
function strip(files, out, crop, scale) {
  const gap = 6, tile = crop.size * scale;
  const w = files.length * tile + (files.length - 1) * gap, h = tile;
  const rgb = Buffer.alloc(w * h * 3, 255);
  files.forEach((file, i) => {
    const img = readPng(file);
    for (let y = 0; y < tile; y++)
      for (let x = 0; x < tile; x++) {
        const p = img.px(crop.x + Math.floor(x / scale), crop.y + Math.floor(y / scale));
        p.copy(rgb, (y * w + i * (tile + gap) + x) * 3);
      }
  });
  writePng(out, w, h, rgb);
  console.log(`wrote ${path.relative(process.cwd(), out)} (${files.length} frames)`);
}

function run(name, args, steps) {
  const base = path.join(tmp, `${name}.png`);
  execFileSync(sim, [...args, '--png', base, ...steps.flatMap((k) => ['--png-step', String(k)])]);
  return steps.map((k) => path.join(tmp, `${name}-step${k}.png`));
}

fs.mkdirSync(outDir, {recursive: true});
// The paper's cannon preset (AF 0, Dp 0.95) on a 10 m square: the shell lands near the
// centre at step 55 -- crater (step 59), column (67), the wave moving on (images: +z, the shot, points up).
const cannonArgs = ['--scenario', 'cannon', '--size', '10', '--grid', '256', '--force', '500',
  '--steps', '110'];
strip(run('cannon', cannonArgs, [59, 67, 85, 110]), path.join(outDir, 'cannon.png'),
  {x: 64, y: 64, size: 128}, 2);
// The paper's fish preset (AF -0.3, Dp 0.90): the leap out of the water, then the dive.
const fishArgs = ['--scenario', 'fish', '--size', '10', '--grid', '256', '--steps', '80'];
strip(run('fish', fishArgs, [12, 40, 56, 80]), path.join(outDir, 'fish.png'),
  {x: 72, y: 36, size: 128}, 2);

// Figure 5: a sphere (r 0.5 m) falls vertically from 2 m; AF -0.3 (blue), 0 (black), +0.3
// (red). Left: the surface along x through the impact point at t+1, the step after the
// sphere went under (x from -2 to 2 m, heights from -1.2 to +0.6 m, grey: rest level).
// Right: the wave energy over 150 steps (Dp 0.95), each curve scaled to the largest.
function figure5(out) {
  const afs = [-0.3, 0, 0.3], colours = [[40, 90, 220], [20, 20, 20], [220, 50, 40]];
  const base = ['--drop-sphere', '0,0,0.5,2', '--size', '10', '--grid', '256', '--dp', '0.95'];
  const runs = afs.map((af, i) => {
    const csv = path.join(tmp, `fig5-${i}.csv`);
    execFileSync(sim, [...base, '--af', String(af), '--steps', '150', '--csv', csv]);
    const rows = fs.readFileSync(csv, 'utf8').trim().split('\n');
    const head = rows[0].split(',');
    const energy = [], touching = [];
    for (const row of rows.slice(1)) {
      const v = row.split(',');
      energy.push(Number(v[head.indexOf('energy')]));
      touching.push(Number(v[head.indexOf('b0_touching')]));
    }
    const release = touching.lastIndexOf(1) + 1;  // CSV row k is step k: t+1 is the row after
    const bin = path.join(tmp, `fig5-${i}.bin`);
    execFileSync(sim, [...base, '--af', String(af), '--steps', String(release), '--out', bin]);
    const f = new Float32Array(fs.readFileSync(bin).buffer.slice(0));
    const n = 256, row = 127;  // z = -0.02 m, the vertex row nearest the impact point
    return {energy, release, profile: Array.from({length: n}, (_, c) => f[row * n + c])};
  });
  const w = 900, h = 320, rgb = Buffer.alloc(w * h * 3, 255);
  const dot = (x, y, c) => {
    for (let dy = -1; dy <= 1; dy++)
      for (let dx = -1; dx <= 1; dx++) {
        const px = Math.round(x) + dx, py = Math.round(y) + dy;
        if (px >= 0 && px < w && py >= 0 && py < h) Buffer.from(c).copy(rgb, (py * w + px) * 3);
      }
  };
  const line = (x0, y0, x1, y1, c) => {
    const k = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0)));
    for (let i = 0; i <= k; i++) dot(x0 + (x1 - x0) * i / k, y0 + (y1 - y0) * i / k, c);
  };
  const grey = [190, 190, 190];
  // Left panel: x in [-2, 2] m over pixels 20..430, height [-1.2, 0.6] over 300..20.
  const px = (x) => 20 + (x + 2) / 4 * 410, py = (y) => 20 + (0.6 - y) / 1.8 * 280;
  line(px(-2), py(0), px(2), py(0), grey);
  line(px(0), py(-1.2), px(0), py(0.6), grey);
  // Right panel: steps 0..150 over 470..880, energy 0..max over 300..20.
  const emax = Math.max(...runs.flatMap((r) => r.energy));
  const ex = (k) => 470 + k / 150 * 410, ey = (e) => 300 - e / emax * 280;
  line(ex(0), ey(0), ex(150), ey(0), grey);
  line(ex(0), ey(0), ex(0), ey(emax), grey);
  runs.forEach((r, i) => {
    const spacing = 10 / 255;
    for (let c = 1; c < 256; c++) {
      const x0 = -5 + (c - 1) * spacing, x1 = -5 + c * spacing;
      if (x0 < -2 || x1 > 2) continue;
      line(px(x0), py(r.profile[c - 1]), px(x1), py(r.profile[c]), colours[i]);
    }
    for (let k = 1; k < r.energy.length; k++) line(ex(k - 1), ey(r.energy[k - 1]), ex(k), ey(r.energy[k]), colours[i]);
    console.log(`figure 5: AF ${afs[i]}: t+1 is step ${r.release}, depth at the impact point ` +
      `${r.profile[127].toFixed(3)} m, largest energy ${Math.max(...r.energy).toFixed(3)}`);
  });
  writePng(out, w, h, rgb);
  console.log(`wrote ${path.relative(process.cwd(), out)}`);
}
figure5(path.join(outDir, 'figure5.png'));

// Floaters riding a shell's wave (water-sim --scenario float on a 12 m square, grid 192): a
// buoy (red), a boat (white) and a duck (yellow) around where the default shot lands. Left:
// the field before the impact, as the ring reaches them, and after (each image scaled to its
// own largest height; floaters drawn at their CSV positions). Right: each floater's height
// (centre of mass, -0.15 to +0.15 m) over the run, the impact step marked in grey.
function floaters(out) {
  const n = 192, size = 12, steps = [60, 100, 160, 300], total = 420;
  const args = ['--scenario', 'float', '--size', String(size), '--grid', String(n), '--steps', String(total)];
  const csv = path.join(tmp, 'float.csv');
  execFileSync(sim, [...args, '--csv', csv]);
  const rows = fs.readFileSync(csv, 'utf8').trim().split('\n').map((r) => r.split(','));
  const head = rows[0], col = (name) => head.indexOf(name);
  const colours = [[215, 40, 30], [250, 250, 250], [250, 205, 30]];
  const impact = rows.findIndex((r, i) => i > 0 && r[col('b3_touching')] === '1');
  const files = run('float', args, steps);
  const crop = {x: 0, y: 0, size: n}, scale = 1.6, gap = 6, tile = Math.round(crop.size * scale);
  const graphW = 420, w = steps.length * (tile + gap) + graphW, h = tile;
  const rgb = Buffer.alloc(w * h * 3, 255);
  const put = (x, y, c) => {
    if (x >= 0 && x < w && y >= 0 && y < h) Buffer.from(c).copy(rgb, (Math.round(y) * w + Math.round(x)) * 3);
  };
  files.forEach((file, i) => {
    const img = readPng(file), left = i * (tile + gap);
    for (let y = 0; y < tile; y++)
      for (let x = 0; x < tile; x++) img.px(Math.min(n - 1, crop.x + Math.floor(x / scale)), Math.min(n - 1, crop.y + Math.floor(y / scale))).copy(rgb, (y * w + left + x) * 3);
    const row = rows[steps[i] + 1];
    for (let b = 0; b < 3; b++) {
      const px = ((Number(row[col(`b${b}_x`)]) + size / 2) / (size / (n - 1)) - crop.x) * scale + left;
      const py = (n - 1 - (Number(row[col(`b${b}_z`)]) + size / 2) / (size / (n - 1)) - crop.y) * scale;
      for (let dy = -6; dy <= 6; dy++)
        for (let dx = -6; dx <= 6; dx++) {
          const r = Math.hypot(dx, dy);
          if (r <= 6) put(px + dx, py + dy, r > 4.8 ? [0, 0, 0] : colours[b]);
        }
    }
  });
  const gx0 = steps.length * (tile + gap) + 10, gx = (k) => gx0 + k / total * (graphW - 20);
  const gy = (y) => h / 2 - y / 0.15 * (h / 2 - 10);
  for (let k = 0; k <= total; k++) put(gx(k), gy(0), [190, 190, 190]);
  for (let y = -0.15; y <= 0.15; y += 0.001) put(gx(impact), gy(y), [190, 190, 190]);
  for (let b = 0; b < 3; b++) {
    const c = b === 1 ? [60, 60, 60] : colours[b];
    for (let k = 1; k < total; k++) {
      const y0 = Number(rows[k][col(`b${b}_y`)]), y1 = Number(rows[k + 1][col(`b${b}_y`)]);
      for (let t = 0; t <= 4; t++) put(gx(k - 1 + t / 4), gy(y0 + (y1 - y0) * t / 4), c);
    }
    const first = rows[1], last = rows[total + 1];
    const moved = Math.hypot(Number(last[col(`b${b}_x`)]) - Number(first[col(`b${b}_x`)]),
      Number(last[col(`b${b}_z`)]) - Number(first[col(`b${b}_z`)]));
    console.log(`floaters: ${['buoy', 'boat', 'duck'][b]} moved ${moved.toFixed(3)} m, largest tilt ` +
      `${Math.max(...rows.slice(1).map((r) => Number(r[col(`b${b}_tilt`)]))).toFixed(1)} deg`);
  }
  writePng(out, w, h, rgb);
  console.log(`wrote ${path.relative(process.cwd(), out)} (impact at step ${impact})`);
}
floaters(path.join(outDir, 'floaters.png'));
fs.rmSync(tmp, {recursive: true});
