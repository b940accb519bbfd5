// The generated references in the docs: the parameter table (src/core/README.md) and
// water-sim's flags (src/tools/README.md), printed by `water-reference` from the core's tables
// and committed between `<!-- generated: NAME -->` and `<!-- end generated -->`.
//   node scripts/reference.mjs BIN           rewrites the committed text (scripts/reference.sh
//                                           builds BIN, build/native/water-reference, first)
//   node scripts/reference.mjs --check BIN   exits 1 with a diff when the committed text
//                                           differs (the CTest docs_reference)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const TARGETS = [
  { file: 'src/core/README.md', name: 'params' },
  { file: 'src/tools/README.md', name: 'flags' },
];

const args = process.argv.slice(2);
const check = args[0] === '--check';
const bin = args[check ? 1 : 0];
if (!bin) {
  console.error('usage: node scripts/reference.mjs [--check] path/to/water-reference');
  process.exit(2);
}

let failed = false;
for (const { file, name } of TARGETS) {
  const full = path.join(root, file);
  const text = fs.readFileSync(full, 'utf8');
  const open = `<!-- generated: ${name} -->`;
  const close = '<!-- end generated -->';
  const start = text.indexOf(open);
  const end = start < 0 ? -1 : text.indexOf(close, start);
  if (start < 0 || end < 0) {
    console.error(`${file}: no '${open}' ... '${close}' block`);
    failed = true;
    continue;
  }
  const generated = execFileSync(bin, [name], { encoding: 'utf8' });
  const wanted = text.slice(0, start) + open + '\n\n' + generated + '\n' + text.slice(end);
  if (wanted === text) continue;
  if (!check) {
    fs.writeFileSync(full, wanted);
    console.log(`${file}: '${name}' rewritten`);
    continue;
  }
  failed = true;
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'reference-'));
  const generatedFile = path.join(tmp, path.basename(file));
  fs.writeFileSync(generatedFile, wanted);
  let diff = '';
  try {
    execFileSync('diff', ['-u', full, generatedFile], { encoding: 'utf8' });
  } catch (e) {
    diff = e.stdout;
  }
  fs.rmSync(tmp, { recursive: true });
  console.error(`${file}: the '${name}' reference differs from what ${path.basename(bin)} prints ` +
    `(run bash scripts/reference.sh to rewrite it):\n${diff}`);
}
process.exit(failed ? 1 : 0);
