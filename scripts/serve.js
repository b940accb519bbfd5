// A static file server for build/web on localhost (the page also opens from file://).
// usage: node scripts/serve.js [port] [--csp]
//   --csp sends the strict Content-Security-Policy the pages are built to run under
//   (default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self').
'use strict';
const http = require('http');
const fs = require('fs');
const path = require('path');

const root = path.resolve(__dirname, '..', 'build', 'web');
const args = process.argv.slice(2);
const port = Number(args.find((a) => /^\d+$/.test(a)) || process.env.PORT || 8000);
const csp = args.includes('--csp');
const STRICT_CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
const types = {'.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.wasm': 'application/wasm', '.png': 'image/png', '.json': 'application/json', '.svg': 'image/svg+xml'};

http.createServer((req, res) => {
  const url = decodeURIComponent(req.url.split('?')[0]);
  const file = path.join(root, url === '/' ? 'index.html' : url);
  if (!file.startsWith(root)) { res.writeHead(403); res.end(); return; }
  fs.readFile(file, (err, data) => {
    if (err) { res.writeHead(404); res.end('not found'); return; }
    const headers = {'Content-Type': types[path.extname(file)] || 'application/octet-stream'};
    if (csp) headers['Content-Security-Policy'] = STRICT_CSP;
    res.writeHead(200, headers);
    res.end(data);
  });
}).listen(port, '127.0.0.1', () => {
  console.log(`Sumyeon playground: http://127.0.0.1:${port}/  (or open build/web/index.html)` +
    (csp ? '  [strict Content-Security-Policy]' : ''));
});
