#!/usr/bin/env node
// Issue 24, near things in the mirror: what the moon's dynamic cube map costs a frame. Part 3's
// mirror at 512x512 from (0, 0, 3), the sphere subdivided 6 times, the default sky, in one headless
// Chromium with SwiftShader (tests/web/browser.mjs's flags, WebGPU's included), each frame drawn on
// demand and waited for:
// - envmap on WebGL2: window.envmap.draw() and a 1x1 readPixels; without a moon (part 3's still
//   frame, the baseline), and with moon=1.6,0.6,1.2,0.4, a 256² dynamic map and K = 1..6 of its
//   faces drawn again each frame (dynamic-faces-per-frame=K, one page load each);
// - envmap on WebGPU: window.envmap.drawNow() (resolves once the queue is done), without a moon and
//   with K = 6;
// - three.js (bench/peers/three/moon.js): the same scene with a THREE.CubeCamera (256², updated every
//   frame, the mirror hidden), the mirror a MeshBasicMaterial (its reflection per vertex) or a
//   ShaderMaterial reflecting per fragment as ours does (mirror=exact), and without a moon (the
//   mirror reflects the sky's cube texture); window.bench.frame() draws and reads one pixel back.
// Each page is loaded afresh per run (its own context), waits for its first frame (and our page for
// its controls), draws a few frames untimed, then times --frames frames: a run's figure is their
// median. The pages take turns (A B C ..., B C ... A, ...); the figures are medians over the runs
// with min and max. Prints a table and a chart against K, writes bench/moon-results.json. Not a test.
//
//   node bench/moon.mjs [--runs N] [--frames N] [--shots DIR]   (needs the built page: build/web/site)
//
// --shots DIR: a picture of each kind of page (ours WebGL2 and WebGPU with K = 6, three.js) saved
// there as PNG, to check that the moon shows in the mirror.
import {mkdirSync, writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {chromium} from 'playwright-core';

import {CHROMIUM, FLAGS} from './lib/browser.mjs';
import {median, pairedRatio, summary} from './lib/stats.mjs';
import {WEBGPU_FLAGS} from '../tests/web/browser.mjs';
import {serve} from '../web/serve.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const argument = (name, fallback) => {
  const at = process.argv.indexOf(`--${name}`);
  return at > 0 ? process.argv[at + 1] : fallback;
};
const RUNS = Number(argument('runs', 7)), FRAMES = Number(argument('frames', 8)), WARMUP = 3;
const SHOTS = argument('shots', null);

const MOON = 'moon=1.6,0.6,1.2,0.4&dynamic-size=256';
const OURS = '?part=3&animate=0&size=512x512&eye=0,0,3&subdivisions=6';
const THREE = `peers/three/moon.html?dynamic-size=256`;
const PAGES = {
  still: {label: 'envmap, WebGL2, no moon (part 3)', url: OURS},
  ...Object.fromEntries([1, 2, 3, 4, 5, 6].map((k) => [`k${k}`, {label: `envmap, WebGL2, moon, K = ${k}`, k,
                                                                  url: `${OURS}&${MOON}&dynamic-faces-per-frame=${k}`}])),
  gpuStill: {label: 'envmap, WebGPU, no moon (part 3)', url: `${OURS}&backend=webgpu`, webgpu: true},
  gpuK6: {label: 'envmap, WebGPU, moon, K = 6', url: `${OURS}&${MOON}&dynamic-faces-per-frame=6&backend=webgpu`, webgpu: true},
  threeStill: {label: 'three.js, no moon (MeshBasicMaterial on the sky)', url: `${THREE}&moon=off`, three: true},
  three: {label: 'three.js, CubeCamera, MeshBasicMaterial mirror', url: THREE, three: true},
  threeExact: {label: 'three.js, CubeCamera, per-fragment ShaderMaterial mirror', url: `${THREE}&mirror=exact`, three: true},
};
const ORDER = Object.keys(PAGES);

// One load of a page: its frame times (ms) after the warm-up, and what it said on the console.
async function measure(browser, server, name, shot) {
  const {url, three} = PAGES[name];
  const context = await browser.newContext({viewport: {width: 1280, height: 900}, deviceScaleFactor: 1});
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  // Errors and warnings, less two harmless kinds: the peer's missing favicon.ico, and ANGLE's note
  // that a readPixels stalls (the sync this bench asks for).
  page.on('console', (message) => {
    const text = `${message.text()} (${message.location().url})`;
    if (!['error', 'warning'].includes(message.type()) || /favicon\.ico\)$|GPU stall due to ReadPixels/.test(text)) return;
    errors.push(`${message.type()}: ${text}`);
  });
  try {
    await page.goto(server.url + url);
    // Ours: the first frame, then its controls (loaded after it); the peer: its first frame.
    await page.waitForFunction(() => document.body.dataset.state === 'ready' && (window.bench || document.body.dataset.controls === 'ready') ||
                                     document.body.dataset.state === 'error', null, {timeout: 90000});
    if (await page.evaluate(() => document.body.dataset.state) === 'error')
      throw new Error(await page.evaluate(() => document.getElementById('alert')?.textContent || 'error'));
    const times = await page.evaluate(async ([frames, warmup, three]) => {
      let draw;
      if (three) {
        draw = () => window.bench.frame();
      } else if (window.envmap.device()) {
        draw = () => window.envmap.drawNow();  // WebGPU: resolves when the queue is done
      } else {
        const gl = document.querySelector('canvas').getContext('webgl2'), pixel = new Uint8Array(4);
        draw = () => {
          window.envmap.draw();
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        };
      }
      for (let i = 0; i < warmup; ++i) await draw();
      const times = [];
      for (let i = 0; i < frames; ++i) {
        const t0 = performance.now();
        await draw();
        times.push(performance.now() - t0);
      }
      return times;
    }, [FRAMES, WARMUP, !!three]);
    if (shot) {
      // Wide enough that the page's stage does not clip the 512-pixel canvas, then a frame drawn.
      await page.setViewportSize({width: 1800, height: 900});
      await page.evaluate(async (three) => (three ? window.bench.frame() : window.envmap.device() ? window.envmap.drawNow() : window.envmap.draw()), !!three);
      await page.locator('canvas#view').screenshot({path: shot});
    }
    return {times, errors};
  } finally {
    await context.close();
  }
}

// The WebGL renderer string (which SwiftShader), from the three.js page.
async function renderer(browser, server) {
  const page = await browser.newPage();
  await page.goto(server.url + `${THREE}&moon=off`);
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, {timeout: 90000});
  const name = await page.evaluate(() => {
    const gl = window.bench.gl, info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  await page.close();
  return name;
}

const server = await serve({'/': path.join(ROOT, 'build', 'web', 'site'), '/three/': path.join(ROOT, 'node_modules', 'three'),
                            '/peers/three/': path.join(ROOT, 'bench', 'peers', 'three')},
                           {cacheControl: 'no-store', lifetimeMs: 30 * 60_000});
const browser = await chromium.launch({executablePath: CHROMIUM, headless: true, args: [...FLAGS, ...WEBGPU_FLAGS]});
const runs = Object.fromEntries(ORDER.map((name) => [name, []]));  // a median per run
const failed = {}, said = {}, loads = [];
const started = Date.now();
let webgl = '';
try {
  webgl = await renderer(browser, server);
  if (SHOTS) mkdirSync(SHOTS, {recursive: true});
  for (let run = 0; run < RUNS; ++run) {
    for (const name of ORDER.map((_, i) => ORDER[(i + run) % ORDER.length])) {
      if (failed[name]) continue;
      const shot = SHOTS && run === 0 && ['still', 'k6', 'gpuK6', 'three', 'threeExact'].includes(name) ? path.join(SHOTS, `${name}.png`) : null;
      try {
        const {times, errors} = await measure(browser, server, name, shot);
        runs[name].push(median(times));
        for (const line of errors) (said[name] ??= new Set()).add(line);
      } catch (error) {
        failed[name] = error.message.split('\n')[0];
        console.log(`${name}: failed (${failed[name]}); carrying on without it`);
      }
    }
    loads.push(os.loadavg()[0]);
    console.log(`run ${run + 1}/${RUNS} (${((Date.now() - started) / 1000).toFixed(0)} s):`,
                ORDER.filter((name) => runs[name][run] !== undefined).map((name) => `${name} ${runs[name][run].toFixed(1)}`).join(', '));
  }
} finally {
  await browser.close();
  await server.close();
}

// The figures: per page {median, min, max, n} of its runs' medians; ratios of medians, and of the
// runs side by side (paired: round r of one page over round r of the other).
const stats = Object.fromEntries(ORDER.filter((name) => runs[name].length).map((name) => [name, summary(runs[name])]));
const ratio = (a, b) => (stats[a] && stats[b] ? {of: a, to: b, medians: stats[a].median / stats[b].median, paired: pairedRatio(runs[a], runs[b])} : null);
const RATIOS = {
  'WebGL2, moon K = 6 / no moon (issue 24: at most 2.5x)': ratio('k6', 'still'),
  'WebGL2, moon K = 1 / no moon': ratio('k1', 'still'),
  'WebGPU, moon K = 6 / no moon (issue 24: at most 2.5x)': ratio('gpuK6', 'gpuStill'),
  'WebGPU / WebGL2, moon K = 6': ratio('gpuK6', 'k6'),
  'ours (WebGL2, K = 6) / three.js, MeshBasicMaterial mirror (issue 24: at most 1.0x)': ratio('k6', 'three'),
  'ours (WebGL2, K = 6) / three.js, per-fragment mirror': ratio('k6', 'threeExact'),
  'ours (WebGL2, no moon) / three.js, no moon': ratio('still', 'threeStill'),
  'three.js, CubeCamera / no moon': ratio('three', 'threeStill'),
};

const ms = (s) => `${s.median.toFixed(1)} (${s.min.toFixed(1)}–${s.max.toFixed(1)})`;
const version = browser.version();
console.log(`\nIssue 24: frame time with the moon's dynamic cube map, 512x512, part 3, subdivisions 6, the default sky;`);
console.log(`headless Chromium ${version} (${webgl}); ${FRAMES} frames a load after ${WARMUP} untimed, medians of ${RUNS} alternating`);
console.log(`runs (min–max of the runs' medians); median 1-minute load ${median(loads).toFixed(2)} on ${os.cpus().length} cores.\n`);
console.log('| page | frame time, ms | against WebGL2 no moon | against three.js (CubeCamera, basic) |\n| --- | --- | --- | --- |');
for (const name of Object.keys(stats)) {
  const against = (to) => (stats[to] ? `${(stats[name].median / stats[to].median).toFixed(2)}×` : '–');
  console.log(`| ${PAGES[name].label} | ${ms(stats[name])} | ${against('still')} | ${against('three')} |`);
}
for (const [name, why] of Object.entries(failed)) console.log(`| ${PAGES[name].label} | failed: ${why} | | |`);
console.log('\nRatios (of the medians; of the runs side by side: median and min–max):');
for (const [label, r] of Object.entries(RATIOS))
  if (r) console.log(`- ${label}: ${r.medians.toFixed(2)}× (paired ${r.paired.median.toFixed(2)}×, ${r.paired.min.toFixed(2)}–${r.paired.max.toFixed(2)})`);

// The chart: a bar per K, 50 '#' for the slowest row shown, the baselines beside them.
const rows = [['no moon', 'still'], ...[1, 2, 3, 4, 5, 6].map((k) => [`K = ${k}`, `k${k}`]), ['three.js', 'three']].filter(([, name]) => stats[name]);
const widest = Math.max(...rows.map(([, name]) => stats[name].median));
console.log(`\nFrame time against K (WebGL2, faces of the 256² map drawn again each frame; '#' = ${(widest / 50).toFixed(2)} ms):`);
for (const [label, name] of rows)
  console.log(`${label.padEnd(9)} ${'#'.repeat(Math.round(50 * stats[name].median / widest)).padEnd(50)} ${stats[name].median.toFixed(1)} ms`);

for (const [name, lines] of Object.entries(said)) {
  console.log(`\n${name} said on the console:`);
  for (const line of lines) console.log(`  ${line}`);
}

writeFileSync(path.join(ROOT, 'bench', 'moon-results.json'), JSON.stringify({
  bench: 'bench/moon.mjs', command: `node bench/moon.mjs ${process.argv.slice(2).join(' ')}`.trim(), date: new Date().toISOString(),
  browser: `Chromium ${version}`, webgl, cores: os.cpus().length, load: median(loads), runs: RUNS, frames: FRAMES, warmup: WARMUP,
  pages: Object.fromEntries(ORDER.map((name) => [name, {label: PAGES[name].label, url: PAGES[name].url, k: PAGES[name].k ?? null,
                                                        ms: stats[name] ?? null, runs: runs[name], failed: failed[name] ?? null,
                                                        console: [...(said[name] ?? [])]}])),
  byK: [1, 2, 3, 4, 5, 6].filter((k) => stats[`k${k}`]).map((k) => ({k, ms: stats[`k${k}`]})),
  ratios: Object.fromEntries(Object.entries(RATIOS).filter(([, r]) => r)),
}, null, 2) + '\n');
process.exit(0);
