#!/usr/bin/env node
// What of envmap.wasm the page's first frame runs, and the list that splits it (web/split.mjs).
// Binaryen's wasm-split marks each function as it runs (--instrument); the page writes that
// profile at the moment data-state becomes "ready"; wasm-split --profile then keeps in its first
// module only the functions that ran. This prints both modules' sizes (gzip -9) for each view and
// for all of them together. With --write, the functions that ran in none of the views become
// web/later-functions.txt, the list the build moves into envmap-later.wasm. Not a test: a
// measurement, and the tool that keeps the list current (run it after changing the C++).
//
//   node bench/floor.mjs [--write]
//
// Reads build/web/envmap-named.wasm (cmake --preset web && cmake --build --preset web: the page's
// wasm before the split, with its functions' names), serves a copy of the page with it on
// 127.0.0.1 and loads it in headless Chromium (tests/web/browser.mjs), once per view.
import {execFileSync} from 'node:child_process';
import {cpSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {gzipSync} from 'node:zlib';

import {launch} from '../tests/web/browser.mjs';
import {readNames, renameModule} from '../web/names.mjs';
import {serve} from '../web/serve.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const BUILD = path.join(ROOT, 'build', 'web');
const LIST = path.join(ROOT, 'web', 'later-functions.txt');
// The views whose first frame must not wait for envmap-later.wasm: the default page, the
// benchmark's (bench/run.mjs), and the default page on WebGPU.
const VIEWS = {
  'the default page': {query: ''},
  "the bench's view": {query: '?part=3&animate=0&size=512x512&eye=0,0,3&subdivisions=6'},
  // The same with a folder (bench/run.mjs's 1024² set, profile.mjs always): the folder's probe.
  "the bench's view of a folder": {query: '?part=3&animate=0&size=512x512&eye=0,0,3&subdivisions=6&cubemap=textures/debug'},
  'the default page on WebGPU': {query: '?backend=webgpu', webgpu: true},
};

const run = (command, args) => execFileSync(command, args, {cwd: ROOT, encoding: 'utf8'});
const gzip = (file) => gzipSync(readFileSync(file), {level: 9}).length;
const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;

const wasm = path.join(BUILD, 'envmap-named.wasm');
if (!existsSync(wasm)) {
  console.error(`bench/floor.mjs: no ${path.relative(ROOT, wasm)}: cmake --preset web && cmake --build --preset web`);
  process.exit(1);
}
const scratch = mkdtempSync(path.join(os.tmpdir(), 'envmap-floor-'));
const site = path.join(scratch, 'site');
cpSync(path.join(BUILD, 'site'), site, {recursive: true});
run('wasm-split', ['--instrument', '--enable-mutable-globals', wasm, '-o', path.join(site, 'envmap.wasm')]);
// With the short names the site's scripts call it by (web/names.mjs).
writeFileSync(path.join(site, 'envmap.wasm'),
              renameModule(readFileSync(path.join(site, 'envmap.wasm')), readNames(path.join(BUILD, 'names.json'))));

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
const profiles = {};
try {
  for (const [name, {query, webgpu}] of Object.entries(VIEWS)) {
    const browser = await launch({webgpu});
    const page = await browser.newPage();
    await page.addInitScript(capture);
    await page.goto(server.url + query);
    await page.waitForFunction(() => window.__profile || document.body.dataset.state === 'error', null, {timeout: 90_000});
    const profile = await page.evaluate(() => window.__profile);
    if (!profile) throw new Error(`${name}: ${await page.locator('#alert').textContent()}`);
    profiles[name] = path.join(scratch, `${Object.keys(profiles).length}.profile`);
    writeFileSync(profiles[name], Buffer.from(profile));
    await browser.close();
  }
} finally {
  await server.close();
}
profiles.all = path.join(scratch, 'all.profile');
run('wasm-split', ['--merge-profiles', ...Object.values(profiles).slice(0, -1), '-o', profiles.all]);

const whole = path.join(scratch, 'whole.wasm');
run('wasm-opt', ['--strip-debug', '--enable-mutable-globals', wasm, '-o', whole]);
console.log(`envmap.wasm, every function: ${kb(gzip(whole))} gzip (${kb(readFileSync(whole).length)} raw)`);
console.log('| view | functions that ran before the first frame (gzip -9) | the rest |');
console.log('| --- | --- | --- |');
let later = [];
for (const [name, profile] of Object.entries(profiles)) {
  const first = path.join(scratch, 'first.wasm'), rest = path.join(scratch, 'rest.wasm');
  // -v: the functions kept and split out, comma-separated (commas inside a name are \2c).
  const log = run('wasm-split', ['-v', '--enable-mutable-globals', wasm, '--profile', profile, '-o1', first, '-o2', rest]);
  console.log(`| ${name} | ${kb(gzip(first))} (${kb(readFileSync(first).length)} raw) | ${kb(gzip(rest))} |`);
  later = (/^Splitting out functions: (.*)$/m.exec(log)?.[1] ?? '').split(', ').filter(Boolean);
}
rmSync(scratch, {recursive: true, force: true});
if (process.argv.includes('--write')) {
  writeFileSync(LIST, '# Functions that no first frame of the page runs (bench/floor.mjs --write, from the views of\n' +
                `# its VIEWS): web/split.mjs moves them into envmap-later.wasm. ${later.length} names.\n` +
                later.sort().join('\n') + '\n');
  console.log(`${path.relative(ROOT, LIST)}: ${later.length} functions`);
}
