#!/usr/bin/env node
// Part 6's set-up of a new HDR environment, against three.js: from six decoded faces (half floats,
// made by bench/lib/sky-faces.js, the same bytes for every page) to a lit frame synced by a
// read-back, with every shader compiled beforehand (each page sets up one environment untimed
// first). In one headless Chromium with SwiftShader (tests/web/browser.mjs's flags):
// - envmap on WebGL2: the page's faces replaced (window.envmap.useFaces), then a frame of part 6
//   drawn and read back (1x1): the upload, the GGX prefilter, the faces read back and projected
//   into spherical harmonics by the core, the frame;
// - envmap on WebGPU: the same, waited for with window.envmap.drawNow();
// - three.js (bench/peers/three/lighting.js): PMREMGenerator.fromCubemap, the faces drawn into a
//   cube render target and LightProbeGenerator.fromCubeRenderTarget, a frame, a 1x1 readPixels.
// The pages take turns (A B C, B C A, ...); figures are medians with min and max.
// Then part 6's frame time against part 3's at the same roughness (0.5) and tone map (ACES), on
// the default sky at 512x512, on WebGL2 and on WebGPU: one page switches between the parts (RUNS
// times each way), and times FRAMES frames of each, drawn and waited for (a 1x1 readPixels on
// WebGL2, window.envmap.drawNow() on WebGPU); the ratio is the median of each switch's pair.
// Last, the spherical harmonics of six SH_FACE² 8-bit faces (made in the page) projected by the
// page's wasm: on WebGPU, where the page hands the core the faces' pixels, the core's call alone
// (web/webgpu.js's "envmap-radiance" measure), once per new environment. Not a test.
//
//   node bench/lighting.mjs [--runs N] [--face N] [--frames N]      (needs the built page: build/web/site)
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {chromium} from 'playwright-core';

import {CHROMIUM, FLAGS} from './lib/browser.mjs';
import {median} from './lib/stats.mjs';
import {WEBGPU_FLAGS} from '../tests/web/browser.mjs';
import {serve} from '../web/serve.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const option = (name, fallback) => {
  const at = process.argv.indexOf(`--${name}`);
  return at > 0 ? Number(process.argv[at + 1]) : fallback;
};
const RUNS = option('runs', 7), FACE = option('face', 256), FRAMES = option('frames', 12), SH_FACE = option('sh-face', 1024);

const OURS = `?part=6&animate=0&size=512x512&eye=0,0,3&roughness=0.5&cubemap=textures/sunsky.hdr`;
const PAGES = {
  webgl2: {label: 'envmap, WebGL2', url: OURS},
  webgpu: {label: 'envmap, WebGPU', url: `${OURS}&backend=webgpu`},
  three: {label: 'three.js (PMREMGenerator + LightProbeGenerator)', url: `peers/three/lighting.html?face=${FACE}`},
};
const ORDER = Object.keys(PAGES);

// One set-up in the page, in ms: the faces are made first (not timed), then handed over.
function setUp(page, sun) {
  return page.evaluate(async ([sun, size]) => {
    const {skyFaces} = await import('/bench-lib/sky-faces.js');
    const faces = skyFaces(size, sun);
    if (window.bench) {
      const t0 = performance.now();
      await window.bench.setUp(faces);
      return performance.now() - t0;
    }
    const E = window.envmap, gl = document.querySelector('canvas').getContext('webgl2');
    const named = faces.map((pixels, i) => ({url: `sky-${sun}/${['posx', 'negx', 'posy', 'negy', 'posz', 'negz'][i]}.hdr`,
                                             width: size, height: size, hdr: true, pixels}));
    const t0 = performance.now();
    if (!(await E.useFaces(named))) throw new Error('the faces were not taken');
    if (gl) {
      E.draw();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    } else {
      await E.drawNow();
    }
    return performance.now() - t0;
  }, [sun, FACE]);
}

// A page of the site (`url` after its address), ready and, on ours, with its controls in; or the
// page's own error, thrown.
async function visit(browser, server, url) {
  const page = await browser.newPage({viewport: {width: 1280, height: 900}});
  await page.goto(server.url + url);
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && (window.bench || document.body.dataset.controls === 'ready') ||
                                   document.body.dataset.state === 'error', null, {timeout: 90000});
  if (await page.evaluate(() => document.body.dataset.state) === 'error')
    throw new Error(`${url}: ${await page.evaluate(() => document.getElementById('alert')?.textContent)}`);
  return page;
}

async function open(browser, server, name) {
  const page = await visit(browser, server, PAGES[name].url);
  await setUp(page, 0.3);  // every shader compiled, every target made once
  return page;
}

const server = await serve({'/': path.join(ROOT, 'build', 'web', 'site'), '/three/': path.join(ROOT, 'node_modules', 'three'),
                            '/bench-lib/': path.join(ROOT, 'bench', 'lib'), '/peers/three/': path.join(ROOT, 'bench', 'peers', 'three')},
                           {cacheControl: 'no-store', lifetimeMs: 30 * 60_000});
const browser = await chromium.launch({executablePath: CHROMIUM, headless: true, args: [...FLAGS, ...WEBGPU_FLAGS]});
const times = Object.fromEntries(ORDER.map((name) => [name, []]));
const frames = {};
let projected = [];
try {
  const pages = {};
  for (const name of ORDER) pages[name] = await open(browser, server, name);
  for (let run = 0; run < RUNS; ++run) {
    const sun = 1 + run;  // a new environment each run
    for (const name of ORDER.map((_, i) => ORDER[(i + run) % ORDER.length])) times[name].push(await setUp(pages[name], sun));
    console.log(`run ${run + 1}/${RUNS}:`, ORDER.map((name) => `${name} ${times[name][run].toFixed(0)} ms`).join(', '));
  }
  for (const backend of ['webgl2', 'webgpu']) frames[backend] = await frameTimes(browser, server, backend);
  projected = await projection(browser, server, SH_FACE);
} finally {
  await browser.close();
  server.close();
}

// Part 6's frame time and part 3's, in one page of each backend: {6: [ms per switch], 3: [...]}.
async function frameTimes(browser, server, backend) {
  const page = await visit(browser, server, `?part=3&animate=0&size=512x512&eye=0,0,3&roughness=0.5&tonemap=aces&backend=${backend}`);
  const times = await page.evaluate(async ([runs, frames]) => {
    const E = window.envmap, gl = document.querySelector('canvas').getContext('webgl2'), pixel = new Uint8Array(4);
    const draw = gl ? async () => (E.draw(), gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel)) : () => E.drawNow();
    const median = (list) => [...list].sort((a, b) => a - b)[list.length >> 1];
    const out = {3: [], 6: []};
    for (let run = 0; run <= runs; ++run)
      for (const part of [6, 3]) {
        await E.setPart(part);
        for (let i = 0; i < 3; ++i) await draw();  // the part's programs made and drawn once
        const each = [];
        for (let i = 0; i < frames; ++i) {
          const t0 = performance.now();
          await draw();
          each.push(performance.now() - t0);
        }
        if (run) out[part].push(median(each));  // the first switch warms up
      }
    return out;
  }, [RUNS, FRAMES]);
  await page.close();
  return times;
}

// The page's wasm projecting six size² 8-bit faces into spherical harmonics, RUNS times (ms each).
async function projection(browser, server, size) {
  const page = await visit(browser, server, '?part=3&animate=0&size=256x256&backend=webgpu');
  const times = await page.evaluate(async ([runs, size]) => {
    const E = window.envmap, out = [];
    await E.setPart(6);
    for (let run = 0; run <= runs; ++run) {
      const faces = Array.from({length: 6}, (_, face) => {
        const pixels = new Uint8Array(4 * size * size);
        for (let i = 0; i < pixels.length; ++i) pixels[i] = (i * 7 + face * 31 + run * 13) & 255;
        return {url: `noise-${run}/${face}.png`, width: size, height: size, hdr: false, pixels};
      });
      if (!(await E.useFaces(faces))) throw new Error('the faces were not taken');
      performance.clearMeasures('envmap-radiance');
      await E.drawNow();
      const [measure] = performance.getEntriesByName('envmap-radiance');
      if (!measure) throw new Error('no envmap-radiance measure: the frame did not project the faces');
      if (run) out.push(measure.duration);  // the first warms up
    }
    return out;
  }, [RUNS, size]);
  await page.close();
  return times;
}

const row = (list, digits = 0) => `${median(list).toFixed(digits)} (${Math.min(...list).toFixed(digits)}–${Math.max(...list).toFixed(digits)})`;
console.log(`\nPart 6's set-up of a new HDR environment, six ${FACE}² half-float faces to a lit 512x512 frame read back;`);
console.log(`headless Chromium, SwiftShader; medians of ${RUNS} alternating runs (min–max):\n`);
console.log('| page | set-up, ms | against three.js |\n| --- | --- | --- |');
for (const name of ORDER)
  console.log(`| ${PAGES[name].label} | ${row(times[name])} | ${(median(times[name]) / median(times.three)).toFixed(2)}× |`);

console.log(`\nPart 6's frame time against part 3's, roughness 0.5, ACES, the default sky, 512x512; medians of ${RUNS}`);
console.log(`switches between the parts, ${FRAMES} frames each (min–max); target: at most 1.1×:\n`);
console.log('| backend | part 3, ms | part 6, ms | part 6 against part 3 (paired) |\n| --- | --- | --- | --- |');
for (const [backend, {3: three, 6: six}] of Object.entries(frames))
  console.log(`| ${backend === 'webgl2' ? 'WebGL2' : 'WebGPU'} | ${row(three, 1)} | ${row(six, 1)} | ` +
              `${median(six.map((t, i) => t / three[i])).toFixed(2)}× |`);
console.log(`\nThe spherical harmonics of six ${SH_FACE}² 8-bit faces, projected by the page's wasm (each texel decoded from sRGB and`);
console.log(`weighed by its solid angle; natively: envmap-bench's lighting.sh_six_1024_ms): ${row(projected)} ms, medians of ${RUNS}.`);
process.exit(0);
