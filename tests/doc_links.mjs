// The docs' links (CTest doc_links): every Markdown link and image in the repository's *.md
// files must resolve inside the repository: a relative path to a file or folder that exists,
// and its #anchor (or a bare #anchor) a heading of the target Markdown file by GitHub's slug
// rules (lower case; punctuation but '-' and '_' dropped; each space a '-'; a repeated heading
// gets -1, -2, ...). Links with a scheme (https:, mailto:) and absolute paths are refused:
// nothing in the repository points outside it. Code spans and fenced blocks are skipped.
//   node tests/doc_links.mjs [ROOT]     (ROOT: the repository, default this file's parent's)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(process.argv[2] || path.join(path.dirname(fileURLToPath(import.meta.url)), '..'));
const SKIP = new Set(['.git', 'node_modules', 'build', 'shared']);

function markdownFiles(dir, out = []) {
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    if (SKIP.has(entry.name) && dir === root) continue;
    if (entry.name === 'node_modules' || entry.name === '.git') continue;
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) markdownFiles(full, out);
    else if (entry.isFile() && entry.name.endsWith('.md')) out.push(full);
  }
  return out;
}

// The lines outside fenced code blocks, each with its number, code spans blanked.
function proseLines(text) {
  const lines = [];
  let fence = null;
  text.split('\n').forEach((line, i) => {
    const m = line.match(/^\s*(```+|~~~+)/);
    if (m) {
      if (!fence) fence = m[1];
      else if (m[1].startsWith(fence[0]) && m[1].length >= fence.length) fence = null;
      return;
    }
    if (!fence) lines.push({ n: i + 1, line: line.replace(/(`+)[\s\S]*?\1/g, (s) => ' '.repeat(s.length)) });
  });
  return lines;
}

// GitHub's heading ids: the heading's text as rendered (code, links and emphasis reduced to
// their text), lower-cased, punctuation but '-' and '_' removed, spaces to '-'.
function slug(heading) {
  const text = heading
    .replace(/!?\[([^\]]*)\]\([^)]*\)/g, '$1')
    .replace(/`([^`]*)`/g, '$1')
    .replace(/<[^>]+>/g, '')
    .replace(/(\*\*|__|\*|(?<![\p{L}\p{N}])_|_(?![\p{L}\p{N}]))/gu, '');
  return text.trim().toLowerCase().replace(/[^\p{L}\p{M}\p{N}\p{Pc} -]/gu, '').replace(/ /g, '-');
}

const anchorCache = new Map();
function anchors(file) {
  if (anchorCache.has(file)) return anchorCache.get(file);
  const seen = new Map();
  const ids = new Set();
  let fence = null;
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    const f = line.match(/^\s*(```+|~~~+)/);
    if (f) {
      if (!fence) fence = f[1];
      else if (f[1].startsWith(fence[0]) && f[1].length >= fence.length) fence = null;
      continue;
    }
    if (fence) continue;
    const h = line.match(/^#{1,6}\s+(.*?)\s*#*\s*$/);
    if (h) {
      const base = slug(h[1]);
      const count = seen.get(base) || 0;
      seen.set(base, count + 1);
      ids.add(count ? `${base}-${count}` : base);
    }
    for (const a of line.matchAll(/<a\s+(?:id|name)="([^"]+)"/g)) ids.add(a[1]);
  }
  anchorCache.set(file, ids);
  return ids;
}

const problems = [];
let links = 0;
for (const file of markdownFiles(root)) {
  const rel = path.relative(root, file);
  for (const { n, line } of proseLines(fs.readFileSync(file, 'utf8'))) {
    for (const m of line.matchAll(/!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]*)>?(?:\s+"[^"]*")?\s*\)/g)) {
      const target = m[1];
      links++;
      const where = `${rel}:${n}: '${target}'`;
      if (/^[a-z][a-z0-9+.-]*:/i.test(target)) { problems.push(`${where} points outside the repository`); continue; }
      if (target.startsWith('/')) { problems.push(`${where} is an absolute path`); continue; }
      const hash = target.indexOf('#');
      const pathPart = decodeURIComponent(hash < 0 ? target : target.slice(0, hash));
      const anchor = hash < 0 ? null : decodeURIComponent(target.slice(hash + 1));
      const dest = pathPart ? path.resolve(path.dirname(file), pathPart) : file;
      if (path.relative(root, dest).startsWith('..')) { problems.push(`${where} leaves the repository`); continue; }
      if (!fs.existsSync(dest)) { problems.push(`${where}: no such file`); continue; }
      if (anchor !== null && dest.endsWith('.md') && !anchors(dest).has(anchor))
        problems.push(`${where}: no heading '#${anchor}' in ${path.relative(root, dest)}`);
    }
  }
}
if (problems.length) {
  console.error(problems.join('\n'));
  console.error(`${problems.length} of ${links} links do not resolve`);
  process.exit(1);
}
console.log(`${links} links resolve`);
