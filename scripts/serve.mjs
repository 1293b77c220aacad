// A static file server for the playground, bound to 127.0.0.1. No dependencies.
//   /            -> www/
//   /pkg/...     -> pkg/        (the generated wasm module)
//   /vendor/...  -> node_modules/ (third-party JS installed from npm, served locally)
// Used by scripts/serve.sh and by the end-to-end tests (startServer; startStatic serves one folder,
// e.g. a copy of dist/, as any static web server would).
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const mounts = [
  ['/pkg/', join(root, 'pkg')],
  ['/vendor/', join(root, 'node_modules')],
  ['/', join(root, 'www')],
];
const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.ts': 'text/plain; charset=utf-8', '.map': 'application/json',
};

async function resolveFile(urlPath, table = mounts) {
  for (const [prefix, dir] of table) {
    if (!urlPath.startsWith(prefix)) continue;
    const rel = normalize(decodeURIComponent(urlPath.slice(prefix.length)));
    const file = resolve(dir, rel);
    if (file !== dir && !file.startsWith(dir + sep)) return null;
    try {
      const st = await stat(file);
      return st.isDirectory() ? join(file, 'index.html') : file;
    } catch {
      return null;
    }
  }
  return null;
}

/** Serve the playground (the mounts above). */
export function startServer(port = 0, host = '127.0.0.1') {
  return serve(mounts, port, host);
}

/** Serve one folder as it is (e.g. a copy of dist/ inside a test site), nothing else. */
export function startStatic(dir, port = 0, host = '127.0.0.1') {
  return serve([['/', resolve(dir)]], port, host);
}

function serve(table, port, host) {
  const server = createServer(async (req, res) => {
    const path = new URL(req.url, 'http://x').pathname;
    const file = await resolveFile(path, table);
    if (!file) { res.writeHead(404).end('not found'); return; }
    // a folder without its trailing slash: redirect, so the page's relative URLs resolve
    if (file.endsWith(`${sep}index.html`) && !path.endsWith('/') && !path.endsWith('index.html')) {
      res.writeHead(301, { location: `${path}/` }).end();
      return;
    }
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-cache' });
      res.end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  return new Promise((ok) => server.listen(port, host, () => ok(server)));
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const port = Number(process.argv[2] ?? 8080);
  const server = await startServer(port);
  const { port: p } = server.address();
  console.log(`kinolab playground: http://127.0.0.1:${p}/`);
}
