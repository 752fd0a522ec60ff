// The one static file server: the course page (scripts/run), the browser tests (tests/web) and the
// benchmark (bench/run.mjs, bench/profile.mjs).
//
//   node web/serve.mjs [--port N] [--host ADDRESS] [--root DIR]
//
// Serves DIR (default build/web/site) on 127.0.0.1 (loopback only, unless --host says otherwise),
// port 8000 by default (0 picks a free one), and prints the page's URL. GET and HEAD only; nothing
// outside the served folders; no directory listings; code and text gzip-compressed where the browser
// accepts it.
import {createReadStream, promises as fs} from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {gzipSync} from 'node:zlib';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json',
  '.vert': 'text/plain; charset=utf-8', '.frag': 'text/plain; charset=utf-8', '.wgsl': 'text/plain; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8', '.md': 'text/plain; charset=utf-8',
  '.png': 'image/png', '.hdr': 'image/vnd.radiance', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.svg': 'image/svg+xml',
};

const COMPRESSED = /^(text\/|application\/(wasm|json)|image\/svg)/;
// Each text file gzip-compressed once (level 9, as the byte budget counts it), until it changes.
const gzipped = new Map();
async function compressed(file, stat) {
  const kept = gzipped.get(file);
  if (kept && kept.mtimeMs === stat.mtimeMs && kept.size === stat.size) return kept.body;
  const body = gzipSync(await fs.readFile(file), {level: 9});
  gzipped.set(file, {mtimeMs: stat.mtimeMs, size: stat.size, body});
  return body;
}

// Starts serving `mounts`, {'/': site, '/test-data/': folder, ...}: URL prefixes (each beginning and
// ending with '/') to folders; the longest prefix that matches a request wins. Options:
//   host         '127.0.0.1' (loopback only) unless given
//   port         0 (any free one) unless given
//   cacheControl the Cache-Control of every file: 'no-cache' (the browser asks again each time, so
//                a rebuilt page is seen at once); the benchmark gives 'no-store' (nothing kept)
//   lifetimeMs   when given, the server closes itself that long after it started, even if the
//                caller never does (servers for tests and benchmarks): a forgotten one keeps node
//                running that long at most
// Resolves to {url, origin, served, close}: url ends in '/' (http://127.0.0.1:PORT/), origin does
// not; served counts {requests, failed (answered other than 200), bytes (of files sent)}; close()
// drops the open connections and resolves once the server is closed.
export function serve(mounts, {host = '127.0.0.1', port = 0, cacheControl = 'no-cache', lifetimeMs} = {}) {
  const folders = Object.entries(mounts).map(([prefix, dir]) => {
    if (!prefix.startsWith('/') || !prefix.endsWith('/')) throw new Error(`serve: mount "${prefix}" must begin and end with /`);
    return [prefix, path.resolve(dir)];
  }).sort((a, b) => b[0].length - a[0].length);
  const served = {requests: 0, failed: 0, bytes: 0};
  const server = http.createServer(async (request, response) => {
    ++served.requests;
    const reply = (status, text) => {
      ++served.failed;
      response.writeHead(status, {'Content-Type': 'text/plain; charset=utf-8'});
      response.end(request.method === 'HEAD' ? undefined : `${status} ${text}\n`);
    };
    if (request.method !== 'GET' && request.method !== 'HEAD') return reply(405, 'Method Not Allowed');
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    } catch {
      return reply(400, 'Bad Request');
    }
    if (pathname.endsWith('/')) pathname += 'index.html';
    const mount = folders.find(([prefix]) => pathname.startsWith(prefix));
    if (!mount) return reply(404, 'Not Found');
    const [prefix, dir] = mount;
    const file = path.join(dir, pathname.slice(prefix.length));
    if (file !== dir && !file.startsWith(dir + path.sep)) return reply(403, 'Forbidden');
    let stat;
    try {
      stat = await fs.stat(file);
    } catch {
      return reply(404, 'Not Found');
    }
    if (!stat.isFile()) return reply(404, 'Not Found');
    const type = TYPES[path.extname(file).toLowerCase()] || 'application/octet-stream';
    // Code and text go gzip-compressed where the browser takes it, as a static host sends them
    // (what a student's network carries); images as they are.
    const gzip = COMPRESSED.test(type) && /\bgzip\b/.test(request.headers['accept-encoding'] || '');
    let body = null;
    if (gzip) {
      try {
        body = await compressed(file, stat);
      } catch {
        return reply(404, 'Not Found');
      }
    }
    response.writeHead(200, {
      'Content-Type': type,
      'Content-Length': body ? body.length : stat.size,
      'Cache-Control': cacheControl,
      ...(body ? {'Content-Encoding': 'gzip', 'Vary': 'Accept-Encoding'} : {}),
    });
    if (request.method === 'HEAD') return response.end();
    served.bytes += body ? body.length : stat.size;
    if (body) return response.end(body);
    createReadStream(file).on('error', () => response.destroy()).pipe(response);
  });
  let timer;
  const close = () => new Promise((done) => {
    clearTimeout(timer);
    server.close(() => done());
    server.closeAllConnections();
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      if (lifetimeMs !== undefined) {
        timer = setTimeout(close, lifetimeMs);
        timer.unref();
      }
      const address = server.address();
      const shown = address.family === 'IPv6' ? `[${address.address}]` : address.address;
      const origin = `http://${shown}:${address.port}`;
      resolve({url: `${origin}/`, origin, served, close});
    });
  });
}

function usage(message) {
  if (message) console.error(`serve.mjs: ${message}`);
  console.error('Usage: node web/serve.mjs [--port N] [--host ADDRESS] [--root DIR]');
  process.exit(2);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === path.resolve(process.argv[1])) {
  const options = {root: path.join(path.dirname(fileURLToPath(import.meta.url)), '..', 'build', 'web', 'site'),
                   host: '127.0.0.1', port: 8000};
  const args = process.argv.slice(2);
  for (let i = 0; i < args.length; ++i) {
    const [name, inline] = args[i].split(/=(.*)/s);
    const value = inline ?? args[++i];
    if (name === '--help' || name === '-h') usage();
    if (value === undefined) usage(`${name}: missing value`);
    if (name === '--port') {
      options.port = Number(value);
      if (!Number.isInteger(options.port) || options.port < 0 || options.port > 65535)
        usage(`--port: expected a port number from 0 to 65535, got "${value}"`);
    } else if (name === '--host') options.host = value;
    else if (name === '--root') options.root = value;
    else usage(`${name}: unknown option`);
  }
  try {
    await fs.access(path.join(options.root, 'index.html'));
  } catch {
    usage(`${options.root}/index.html is missing: build the page first (cmake --preset web && cmake --build --preset web)`);
  }
  serve({'/': options.root}, {host: options.host, port: options.port}).then(({url}) => {
    console.log(`envmap: the course page is at ${url}  (Ctrl+C stops the server)`);
  }, (error) => {
    const hint = error.code === 'EADDRINUSE' ? ' (the port is taken: choose another with --port N, or 0 for any)' : '';
    console.error(`serve.mjs: cannot listen on ${options.host}:${options.port}: ${error.message}${hint}`);
    process.exit(1);
  });
}
