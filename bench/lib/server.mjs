// The benchmark's static file server: loopback only, GET and HEAD, several folders mounted under
// URL prefixes, nothing cached by the browser (every page load fetches everything again). It
// counts what it serves, and closes itself after `lifetimeMs` even if the caller never does.
import {createReadStream, promises as fs} from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.css': 'text/css; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.wasm': 'application/wasm', '.json': 'application/json',
  '.vert': 'text/plain; charset=utf-8', '.frag': 'text/plain; charset=utf-8', '.txt': 'text/plain; charset=utf-8',
  '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg',
};

// mounts: {'/': dir, '/peers/three/': dir, ...}; the longest matching prefix wins.
export function startServer(mounts, {lifetimeMs = 3 * 60 * 60 * 1000} = {}) {
  const folders = Object.entries(mounts)
    .map(([prefix, dir]) => [prefix, path.resolve(dir)])
    .sort((a, b) => b[0].length - a[0].length);
  const server = http.createServer(async (request, response) => {
    const reply = (status) => {
      response.writeHead(status, {'Content-Type': 'text/plain'});
      response.end(request.method === 'HEAD' ? undefined : `${status}\n`);
    };
    if (request.method !== 'GET' && request.method !== 'HEAD') return reply(405);
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    } catch {
      return reply(400);
    }
    if (pathname.endsWith('/')) pathname += 'index.html';
    const mount = folders.find(([prefix]) => pathname.startsWith(prefix));
    if (!mount) return reply(404);
    const [prefix, dir] = mount;
    const file = path.join(dir, pathname.slice(prefix.length));
    if (file !== dir && !file.startsWith(dir + path.sep)) return reply(403);
    let stat;
    try {
      stat = await fs.stat(file);
    } catch {
      return reply(404);
    }
    if (!stat.isFile()) return reply(404);
    response.writeHead(200, {
      'Content-Type': TYPES[path.extname(file).toLowerCase()] || 'application/octet-stream',
      'Content-Length': stat.size,
      'Cache-Control': 'no-store',
    });
    if (request.method === 'HEAD') return response.end();
    createReadStream(file).pipe(response);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const timer = setTimeout(() => server.close(), lifetimeMs);
      timer.unref();
      const close = () => new Promise((done) => {
        clearTimeout(timer);
        server.closeAllConnections?.();
        server.close(() => done());
      });
      resolve({url: `http://127.0.0.1:${server.address().port}`, close});
    });
  });
}
