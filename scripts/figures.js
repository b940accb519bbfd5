// Regenerates the README's figures (web/figures/*.png) from water-sim runs: each a strip of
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
fs.rmSync(tmp, {recursive: true});
