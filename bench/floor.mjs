#!/usr/bin/env node
// The floor under "25 KB of code before the first frame": how much of envmap.wasm runs before the
// page's first frame. Binaryen's wasm-split marks each function as it runs (--instrument); the
// page writes that profile at the moment data-state becomes "ready"; wasm-split --profile then keeps
// in its first module only the functions that ran, and this prints both modules' sizes (gzip -9)
// and the largest functions that ran. Not a test, and not part of the page: a measurement.
//
//   node bench/floor.mjs [--no-build]
//
// Builds the page with function names kept (build/floor, Emscripten, -j2), serves a copy of it on
// 127.0.0.1 and loads it in headless Chromium (tests/web/browser.mjs), once per view.
import {execFileSync} from 'node:child_process';
import {cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {gzipSync} from 'node:zlib';

import {launch} from '../tests/web/browser.mjs';
import {serve} from '../web/serve.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const BUILD = path.join(ROOT, 'build', 'floor');
const VIEWS = {
  'the default page': '',
  "the bench's view": '?part=3&animate=0&size=512x512&eye=0,0,3&subdivisions=6',
};

const run = (command, args, env = {}) => execFileSync(command, args, {cwd: ROOT, env: {...process.env, ...env}, encoding: 'utf8'});
const gzip = (file) => gzipSync(readFileSync(file), {level: 9}).length;
const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;

if (!process.argv.includes('--no-build')) {
  const emscripten = {NODE_PATH: '/usr/share/nodejs'};
  run('cmake', ['-S', ROOT, '-B', BUILD, '-DCMAKE_TOOLCHAIN_FILE=/usr/share/emscripten/cmake/Modules/Platform/Emscripten.cmake',
                '-DCMAKE_BUILD_TYPE=MinSizeRel', '-DCMAKE_EXE_LINKER_FLAGS=--profiling-funcs'], emscripten);
  run('cmake', ['--build', BUILD, '-j2', '--target', 'envmap_web'], emscripten);
}
const wasm = path.join(BUILD, 'site', 'envmap.wasm');
const scratch = mkdtempSync(path.join(os.tmpdir(), 'envmap-floor-'));
const site = path.join(scratch, 'site');
cpSync(path.join(BUILD, 'site'), site, {recursive: true});
run('wasm-split', ['--instrument', '--enable-mutable-globals', wasm, '-o', path.join(site, 'envmap.wasm')]);

// In the page before its scripts: keeps the instance, and writes the profile when "ready" is set.
function capture() {
  const instantiate = WebAssembly.instantiate;
  WebAssembly.instantiate = async (...args) => {
    const result = await instantiate.apply(WebAssembly, args);
    window.__instance ??= result.instance ?? result;
    return result;
  };
  const instantiateStreaming = WebAssembly.instantiateStreaming;
  WebAssembly.instantiateStreaming = async (...args) => {
    const result = await instantiateStreaming.apply(WebAssembly, args);
    window.__instance ??= result.instance;
    return result;
  };
  new MutationObserver((_, observer) => {
    if (document.body?.dataset.state !== 'ready' || window.__profile) return;
    const e = window.__instance.exports, at = e.malloc(1 << 16), length = e.__write_profile(at, 1 << 16);
    window.__profile = Array.from(new Uint8Array(e.memory.buffer, at, length));
    observer.disconnect();
  }).observe(document, {subtree: true, attributes: true, attributeFilter: ['data-state']});
}

const server = await serve({'/': site}, {lifetimeMs: 10 * 60_000});
const browser = await launch();
const profiles = {};
try {
  for (const [name, query] of Object.entries(VIEWS)) {
    const page = await browser.newPage();
    await page.addInitScript(capture);
    await page.goto(server.url + query);
    await page.waitForFunction(() => window.__profile || document.body.dataset.state === 'error', null, {timeout: 90_000});
    const profile = await page.evaluate(() => window.__profile);
    if (!profile) throw new Error(`${name}: ${await page.locator('#alert').textContent()}`);
    profiles[name] = path.join(scratch, `${Object.keys(profiles).length}.profile`);
    writeFileSync(profiles[name], Buffer.from(profile));
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
profiles.both = path.join(scratch, 'both.profile');
run('wasm-split', ['--merge-profiles', ...Object.values(profiles).slice(0, -1), '-o', profiles.both]);

const whole = path.join(scratch, 'whole.wasm');
run('wasm-opt', ['--strip-debug', '--enable-mutable-globals', wasm, '-o', whole]);
console.log(`envmap.wasm, every function: ${kb(gzip(whole))} gzip (${kb(readFileSync(whole).length)} raw)`);
console.log('| view | functions that ran before the first frame (gzip -9) | the rest |');
console.log('| --- | --- | --- |');
for (const [name, profile] of Object.entries(profiles)) {
  const first = path.join(scratch, 'first.wasm'), rest = path.join(scratch, 'rest.wasm');
  run('wasm-split', ['--enable-mutable-globals', wasm, '--profile', profile, '-o1', first, '-o2', rest]);
  console.log(`| ${name} | ${kb(gzip(first))} (${kb(readFileSync(first).length)} raw) | ${kb(gzip(rest))} |`);
}
rmSync(scratch, {recursive: true, force: true});
