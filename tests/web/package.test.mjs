// The npm package and the course-site zip (issue 24 item 6), as a lecturer's project would use
// them: `npm pack` of the folder the web build writes (build/package), the tarball installed
// into a fresh folder, a consumer example compiled by tsc against its declarations, a page
// bundled from it by esbuild and run in headless Chromium (the water runs; auto-mount too),
// the declarations checked against the live API's names, one version everywhere, and the zip.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openUrl, problems, repo, serveFolder, webDir, closeLeftovers } from './page_helpers.mjs';

const version = readFileSync(path.join(repo, 'CMakeLists.txt'), 'utf8').match(/project\(Sumyeon VERSION (\d+\.\d+\.\d+)/)[1];
const pkgDir = path.join(webDir, '..', 'package');   // build/package beside build/web
const distDir = path.join(webDir, '..', 'dist');
const fixtures = path.join(repo, 'tests/web/fixtures/package_consumer');
const bin = (name) => path.join(repo, 'node_modules/.bin', name);
// What a page needs (web/package/make_package.cmake), the declarations, and the notes.
const RUNTIME = ['sumyeon-wasm.js', 'sumyeon.js', 'sumyeon.mjs', 'sumyeon-auto.js', 'section_plot.js', 'dispersion.js',
  'panel.js', 'page_options.js', 'embed.html', 'embed.js', 'style.css', 'sumyeon.css', 'poster.jpg', 'favicon.svg', 'sumyeon-offline.html'];
const PACKAGE_FILES = [...RUNTIME, 'sumyeon.d.ts', 'sumyeon.d.mts', 'sumyeon-auto.d.ts', 'CHANGELOG.md',
  'THIRD-PARTY-LICENSES.txt', 'README.md', 'package.json'];

function run(command, args, cwd) {
  const r = spawnSync(command, args, { cwd, encoding: 'utf8', env: Object.assign({}, process.env, { npm_config_update_notifier: 'false' }) });
  assert.equal(r.status, 0, command + ' ' + args.join(' ') + ' failed:\n' + r.stdout + r.stderr);
  return r.stdout;
}

let work, consumer, packed, browser;
before(async () => {
  assert.ok(existsSync(path.join(pkgDir, 'package.json')), pkgDir + ' is missing: bash scripts/build.sh web writes it');
  work = mkdtempSync(path.join(os.tmpdir(), 'sumyeon-consumer-'));
  packed = JSON.parse(run('npm', ['pack', pkgDir, '--pack-destination', work, '--json'], work))[0];
  // A fresh project that installs the tarball (a local .tgz with no dependencies: offline).
  consumer = path.join(work, 'consumer');
  mkdirSync(consumer);
  writeFileSync(path.join(consumer, 'package.json'), JSON.stringify({ name: 'course-page', private: true }));
  run('npm', ['install', '--offline', '--no-audit', '--no-fund', path.join(work, packed.filename)], consumer);
  cpSync(fixtures, consumer, { recursive: true });
  browser = await launch();
});
after(async () => {
  if (browser) await browser.close();
  if (work) rmSync(work, { recursive: true, force: true });
});

test('npm pack gives sumyeon-<version>.tgz holding what a page needs, and nothing else', (t) => {
  assert.equal(packed.filename, `sumyeon-${version}.tgz`);
  assert.equal(packed.version, version);
  assert.deepEqual(packed.files.map((f) => f.path).sort(), [...PACKAGE_FILES].sort());
  t.diagnostic(`${packed.filename}: ${packed.size} bytes packed, ${packed.unpackedSize} unpacked, ${packed.entryCount} files`);
  const installed = path.join(consumer, 'node_modules/sumyeon');
  assert.deepEqual(readdirSync(installed).sort(), [...PACKAGE_FILES].sort());
});

test('package.json: one version, exports and types that exist, files; the changelog names the version', () => {
  const pkg = JSON.parse(readFileSync(path.join(pkgDir, 'package.json'), 'utf8'));
  assert.equal(pkg.name, 'sumyeon');
  assert.equal(pkg.version, version);
  assert.equal(pkg.private, undefined);
  assert.equal(pkg.types, './sumyeon.d.mts');
  for (const [key, target] of Object.entries(pkg.exports)) {
    if (key === './*') continue;
    for (const file of typeof target === 'string' ? [target] : Object.values(target)) {
      assert.ok(existsSync(path.join(pkgDir, file)), `exports['${key}']: ${file} is not in the package`);
    }
  }
  for (const file of pkg.files) assert.ok(existsSync(path.join(pkgDir, file)), 'files: ' + file);
  // The newest numbered heading of the changelog is the version (an Unreleased one may stand above it).
  const changelog = readFileSync(path.join(repo, 'web/CHANGELOG.md'), 'utf8');
  assert.equal((changelog.match(/^## (\d+\.\d+\.\d+)/m) || [])[1], version, 'web/CHANGELOG.md: the newest ## x.y.z heading');
  assert.match(changelog, /^## What a version may change/m);
  // The classic script states the same version (the build writes it in).
  assert.match(readFileSync(path.join(pkgDir, 'sumyeon.js'), 'utf8'), new RegExp(`const VERSION = '${version.replace(/\./g, '\\.')}'`));
});

// The version is written in one place (CMakeLists.txt) and stated where npm needs it
// (package.json, its lockfile) and as history (web/CHANGELOG.md); every other file takes it
// from the build or says <version>.
test('no other file of the repository writes the version out', () => {
  const allowed = new Set(['CMakeLists.txt', 'package.json', 'package-lock.json', 'web/CHANGELOG.md']);
  const skip = new Set(['.git', 'node_modules', 'build', 'shared']);
  const pattern = new RegExp(`(?<![\\d.])${version.replace(/\./g, '\\.')}(?![\\d.])`);
  const found = [];
  const walk = (dir) => {
    for (const entry of readdirSync(path.join(repo, dir), { withFileTypes: true })) {
      const rel = dir ? dir + '/' + entry.name : entry.name;
      if (entry.isDirectory()) { if (!skip.has(entry.name)) walk(rel); continue; }
      if (!/\.(md|js|mjs|ts|cpp|h|glsl|html|css|json|txt|in|cmake|sh|py)$|^CMakeLists\.txt$/.test(entry.name) || allowed.has(rel)) continue;
      if (pattern.test(readFileSync(path.join(repo, rel), 'utf8'))) found.push(rel);
    }
  };
  walk('');
  assert.deepEqual(found, [], `these files write ${version} out; let the build put it in (@SUMYEON_VERSION@) or write <version>`);
});

test('build/dist/sumyeon-web-<version>.zip holds the pages, the offline file, the licences and a how-to', (t) => {
  const zip = path.join(distDir, `sumyeon-web-${version}.zip`);
  assert.ok(existsSync(zip), zip + ' is missing');
  const read = `import json, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
print(json.dumps({'sizes': {i.filename: i.file_size for i in z.infolist()}, 'howto': z.read(sys.argv[2]).decode()}))`;
  const { sizes, howto } = JSON.parse(execFileSync('python3', ['-c', read, zip, `sumyeon-web-${version}/HOW-TO.txt`], { encoding: 'utf8' }));
  const names = Object.keys(sizes).map((n) => n.replace(`sumyeon-web-${version}/`, ''));
  for (const file of [...RUNTIME, 'index.html', 'lecture.html', 'lecture.js', 'lecture_waves.js', 'main.js', 'HOW-TO.txt', 'THIRD-PARTY-LICENSES.txt', 'CHANGELOG.md']) {
    assert.ok(names.includes(file), 'the zip lacks ' + file);
  }
  // Each file as the build made it, and the how-to of this version without a placeholder left.
  for (const file of RUNTIME) assert.equal(sizes[`sumyeon-web-${version}/${file}`], statSync(path.join(webDir, file)).size, file);
  assert.match(howto, new RegExp(`Sumyeon ${version.replace(/\./g, '\\.')}`));
  assert.doesNotMatch(howto, /@[A-Z_]+@/);
  assert.doesNotMatch(howto, /style=/, 'the snippet has no inline style (a strict CSP refuses it)');
  const licences = readFileSync(path.join(pkgDir, 'THIRD-PARTY-LICENSES.txt'), 'utf8');
  for (const part of ['libglm-dev', 'libtinyobjloader-dev', 'libtinygltf-dev', 'nlohmann-json3-dev', 'libstb-dev', 'emscripten']) {
    assert.match(licences, new RegExp(`==== ${part} `), 'the licences lack ' + part);
  }
  t.diagnostic(`${path.basename(zip)}: ${statSync(zip).size} bytes, ${names.length} files`);
});

test('the zip, unpacked, opens its playground from disk and its player runs', async () => {
  const zip = path.join(distDir, `sumyeon-web-${version}.zip`);
  const folder = path.join(work, 'course-site');
  execFileSync('python3', ['-c', 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])', zip, folder]);
  const site = path.join(folder, `sumyeon-web-${version}`);
  const { page, console: messages } = await openUrl(browser, pathToFileURL(path.join(site, 'index.html')).href + '?grid=64&backend=cpu&sponge=8');
  await page.waitForFunction(() => window.playground && window.playground.stats().steps > 20, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.Sumyeon.version), version);
  assert.deepEqual(problems(messages), []);
  await page.context().close();
  const served = await serveFolder(site, { csp: true });
  try {
    const player = await openUrl(browser, served.url + 'embed.html?grid=64&backend=cpu&sponge=8');
    await player.page.waitForFunction(() => window.playground && window.playground.stats().steps > 20, null, { timeout: 60000 });
    assert.deepEqual(problems(player.console), []);
    await player.page.context().close();
  } finally { served.close(); }
});

test('tsc compiles a consumer example against the installed declarations (strict, its own errors expected)', () => {
  const r = spawnSync(bin('tsc'), ['-p', path.join(consumer, 'tsconfig.json')], { encoding: 'utf8' });
  assert.equal(r.status, 0, 'tsc:\n' + r.stdout + r.stderr);
});

// The names a block of the declarations gives: `interface X {` .. its closing brace at that indent.
function block(text, opening) {
  const start = text.indexOf(opening);
  assert.ok(start >= 0, 'the declarations lack ' + opening);
  const indent = opening.match(/^ */)[0];
  return text.slice(start, text.indexOf('\n' + indent + '}', start));
}
const quoted = (text) => [...text.matchAll(/'([^']+)'/g)].map((m) => m[1]);

test('the declarations name every public method, property, parameter, action and protocol call of the live API', async () => {
  const page = await bundledPage();
  await page.waitForFunction(() => window.consumer || window.consumerError, null, { timeout: 60000 });
  const live = await page.evaluate(() => window.consumer);
  assert.ok(live, await page.evaluate(() => window.consumerError));
  const dts = readFileSync(path.join(consumer, 'node_modules/sumyeon/sumyeon.d.ts'), 'utf8');
  const playground = block(dts, '  interface Playground {');
  const members = (re) => [...playground.matchAll(re)].map((m) => m[1]).sort();
  assert.deepEqual(members(/^ {4}(\w+)(?:<[^(]*>)?\(/gm), live.methods, 'Playground methods');
  assert.deepEqual(members(/^ {4}readonly (\w+)\??:/gm), live.properties, 'Playground properties');
  const params = block(dts, '  interface Params {').replace(/\/\*\*.*?\*\//g, '');
  assert.deepEqual([...params.matchAll(/(\w+): /g)].map((m) => m[1]).sort(), live.params, 'Params: the core\'s table');
  assert.deepEqual(quoted(dts.match(/type ActionName =([^;]+);/)[1]).sort(), live.actions, 'ActionName: the action table');
  // The protocol's calls: the player's own (embed.js OWN_CALLS) and the actions.
  const embed = readFileSync(path.join(consumer, 'node_modules/sumyeon/embed.js'), 'utf8');
  const own = quoted(embed.match(/const OWN_CALLS = \[([\s\S]*?)\];/)[1]).sort();
  assert.deepEqual(quoted(dts.match(/type Call =([\s\S]*?)\| ActionName;/)[1]).sort(), own, 'Embed.Call: embed.js OWN_CALLS');
  const events = [...new Set([...embed.matchAll(/event: '(\w+)'/g)].map((m) => m[1]))].sort();
  const details = block(dts, '    interface EventDetails {').replace(/\/\*\*.*?\*\//g, '');
  assert.deepEqual([...details.matchAll(/^ {6}(\w+): /gm)].map((m) => m[1]).sort(), events, 'Embed.EventDetails: the events embed.js sends');
  const globals = (name) => [...block(dts, `declare namespace ${name} {`).matchAll(/^ {2}(?:function|const) (\w+)/gm)].map((m) => m[1]).sort();
  for (const [name, keys] of Object.entries(live.globals)) assert.deepEqual(globals(name), keys, 'window.' + name);
  // What each call returns has the fields its interface declares (a floater's Body: all of them).
  for (const [name, keys] of Object.entries(live.shapes)) {
    let text = block(dts, `  interface ${name} `).replace(/\/\*\*.*?\*\//g, '');
    if (name === 'ParamValues') text += block(dts, '  interface Params {').replace(/\/\*\*.*?\*\//g, '');
    // Its own members only: the braces of inline types ({x: number; z: number}) emptied first.
    let body = text.slice(text.indexOf('{') + 1);
    while (/\{[^{}]*\}/.test(body)) body = body.replace(/\{[^{}]*\}/g, '()');
    const declared = [...body.matchAll(/(?:^|;) *(?:readonly )?(\w+)\??: /gm)].map((m) => m[1]).sort();
    assert.deepEqual(declared, keys, `interface ${name}: the keys of what the API returns`);
  }
  const mts = readFileSync(path.join(consumer, 'node_modules/sumyeon/sumyeon.d.mts'), 'utf8');
  assert.deepEqual([...mts.matchAll(/^export function (\w+)/gm)].map((m) => m[1]).sort(), live.moduleExports, 'sumyeon.mjs exports');
  await page.context().close();
});

// The consumer's page: app.js bundled by esbuild from the installed package into public/,
// the package's scripts and styles copied beside it (the module loads them from there).
let publicDir = null;
function buildPublic() {
  if (publicDir) return publicDir;
  publicDir = path.join(consumer, 'public');
  mkdirSync(publicDir);
  run(bin('esbuild'), ['app.js', '--bundle', '--format=esm', '--log-level=warning', '--outfile=public/app.js'], consumer);
  const installed = path.join(consumer, 'node_modules/sumyeon');
  for (const file of readdirSync(installed)) if (/\.(js|css|svg|html)$/.test(file)) cpSync(path.join(installed, file), path.join(publicDir, file));
  for (const file of ['index.html', 'auto.html', 'app.css']) cpSync(path.join(consumer, file), path.join(publicDir, file));
  return publicDir;
}
let server = null;
async function bundledPage(file = 'index.html') {
  if (!server) server = await serveFolder(buildPublic(), { csp: true });  // the policy web/README.md recommends
  const opened = await openUrl(browser, server.url + file);
  opened.page.consoleMessages = opened.console;
  return opened.page;
}
after(() => { if (server) server.close(); });

// Whether the water runs (window.playground): the loop steps it by itself, and a dent's ring
// spreads to 16 cells from the square's edge, where the water was still.
async function waterRuns(page) {
  const first = await page.evaluate(() => window.playground.stats().steps);
  await page.waitForFunction((s) => window.playground.stats().steps >= s + 20, first, { timeout: 60000 });
  return page.evaluate(async () => {
    const p = window.playground, n = p.get().grid;
    p.reset();  // still water, no bodies
    p.dent({ x: 0, z: 0, depth: 0.3, radius: 1 });
    const at = () => {
      const h = p.heights();
      return { rms: Math.sqrt(h.reduce((s, v) => s + v * v, 0) / h.length), edge: Math.abs(h[Math.floor(n / 2) * n + 16]) };
    };
    const before = at(), steps = p.stats().steps;
    await new Promise((resolve) => { const off = p.onFrame(() => { if (p.stats().steps >= steps + 40) { off(); resolve(); } }); });
    return { before, after: at(), size: [p.canvas.clientWidth, p.canvas.clientHeight] };
  });
}

test('a page bundled by esbuild from the installed package runs the water', async (t) => {
  const page = await bundledPage();
  await page.waitForFunction(() => window.consumer || window.consumerError, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.consumerError), undefined);
  const live = await page.evaluate(() => window.consumer);
  assert.equal(live.version, version);
  assert.equal(live.sameCreate, true);
  const r = await waterRuns(page);
  assert.ok(r.before.rms > 0.005, 'the dent is in the water: ' + JSON.stringify(r));
  assert.ok(r.after.edge > 1e-4 && r.before.edge === 0, 'the ring reached 16 cells from the edge: ' + JSON.stringify(r));
  assert.deepEqual(r.size, [320, 200], 'the canvas keeps the size its page gives it');
  t.diagnostic('the water: ' + JSON.stringify(r));
  assert.deepEqual(problems(page.consoleMessages), []);
  await page.context().close();
});

test('auto-mount from the installed package runs the water', async () => {
  const page = await bundledPage('auto.html');
  await page.waitForFunction(() => { const e = document.querySelector('[data-sumyeon]'); return e.sumyeon && typeof e.sumyeon.stats === 'function'; },
    null, { timeout: 60000 });
  await page.evaluate(() => { window.playground = document.querySelector('[data-sumyeon]').sumyeon; });
  const r = await waterRuns(page);
  assert.ok(r.before.rms > 0.005 && r.after.edge > 1e-4, JSON.stringify(r));
  // The auto-mount script's global, as declared.
  const declared = [...block(readFileSync(path.join(consumer, 'node_modules/sumyeon/sumyeon.d.ts'), 'utf8'), 'declare namespace SumyeonAuto {')
    .matchAll(/^ {2}function (\w+)/gm)].map((m) => m[1]).sort();
  assert.deepEqual(declared, await page.evaluate(() => Object.keys(window.SumyeonAuto).sort()), 'window.SumyeonAuto');
  assert.deepEqual(problems(page.consoleMessages), []);
  await page.context().close();
});

test.afterEach(closeLeftovers);
