#!/usr/bin/env node
// The benchmark: our course page against a hand-written WebGL2 page and a three.js page, in
// headless Chromium (SwiftShader), and the headless renderer natively (OSMesa and EGL llvmpipe).
//
//   node bench/run.mjs [--quick] [--runs N] [--frames N] [--no-build] [--wait-quiet MINUTES]
//   (npm run bench does the same)
//
// Builds what it measures into build/bench (native, web, the three.js bundle, scaled face sets),
// serves it on 127.0.0.1, measures, and writes bench/results.json, bench/RESULTS.md and
// bench/charts/*.png (with --quick: into build/bench/quick/ instead, for trying the harness out).
// Every comparison alternates the pages (A B C, then B C A, ...) and reports medians of the runs
// with their min and max. Not a test: the numbers depend on the machine and its load.
import {execFileSync, spawnSync} from 'node:child_process';
import {existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync, copyFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

import {codeBytes, describeBrowser, firstFrameCode, frameTimes, launchBrowser, loadPage} from './lib/browser.mjs';
import {serve} from '../web/serve.mjs';
import {sampleCpu} from './lib/cpu.mjs';
import {median, summary} from './lib/stats.mjs';
import {writeReport} from './lib/report.mjs';
import {summarizeCalls, wrapApis} from './lib/apis.mjs';
import {drawCharts} from './charts.mjs';
import {webgpuBench} from './webgpu.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const BUILD = path.join(ROOT, 'build', 'bench');
const HUMUS = path.resolve(ROOT, '..', 'shared', 'testdata', 'humus-cubemap');
const FACE_NAMES = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'];

// ---------------------------------------------------------------------------------------------
// Options
function parseOptions(argv) {
  const options = {quick: false, runs: 7, frames: 20, build: true, waitQuiet: 0};
  for (let i = 0; i < argv.length; ++i) {
    const arg = argv[i];
    const value = () => {
      const v = Number(argv[++i]);
      if (!Number.isFinite(v) || v < 0) usage(`${arg}: expected a number`);
      return v;
    };
    if (arg === '--quick') options.quick = true;
    else if (arg === '--runs') options.runs = Math.max(1, Math.round(value()));
    else if (arg === '--frames') options.frames = Math.max(1, Math.round(value()));
    else if (arg === '--no-build') options.build = false;
    else if (arg === '--wait-quiet') options.waitQuiet = value();
    else if (arg === '--help' || arg === '-h') usage();
    else usage(`${arg}: unknown option`);
  }
  if (options.quick) {
    if (!argv.includes('--runs')) options.runs = 2;
    if (!argv.includes('--frames')) options.frames = 4;
  }
  return options;
}

function usage(message) {
  if (message) console.error(`bench: ${message}`);
  console.error('Usage: node bench/run.mjs [--quick] [--runs N] [--frames N] [--no-build] [--wait-quiet MINUTES]');
  process.exit(message ? 2 : 0);
}

const log = (...args) => console.log(`[bench ${new Date().toISOString().slice(11, 19)}]`, ...args);

// ---------------------------------------------------------------------------------------------
// Building what is measured
function run(command, args, {env, cwd = ROOT} = {}) {
  const result = spawnSync(command, args, {cwd, env: {...process.env, ...env}, encoding: 'utf8'});
  if (result.status !== 0) {
    throw new Error(`${command} ${args.join(' ')} failed (${result.status ?? result.signal}):\n` +
                    `${(result.stdout || '').slice(-3000)}${(result.stderr || '').slice(-3000)}`);
  }
  return result.stdout;
}

async function build() {
  log('building the native renderer and envmap-bench (build/bench/native, -j2)');
  run('cmake', ['-S', ROOT, '-B', path.join(BUILD, 'native'), '-DCMAKE_BUILD_TYPE=Release', '-DBUILD_TESTING=OFF']);
  run('cmake', ['--build', path.join(BUILD, 'native'), '-j2', '--target', 'envmap-bench', 'envmap-render']);

  log('building the course page (build/bench/web, Emscripten, -j2)');
  const emscripten = {NODE_PATH: '/usr/share/nodejs'};
  run('cmake', ['-S', ROOT, '-B', path.join(BUILD, 'web'),
                '-DCMAKE_TOOLCHAIN_FILE=/usr/share/emscripten/cmake/Modules/Platform/Emscripten.cmake',
                '-DCMAKE_BUILD_TYPE=MinSizeRel'], {env: emscripten});
  run('cmake', ['--build', path.join(BUILD, 'web'), '-j2'], {env: emscripten});

  log('bundling the three.js peer (esbuild: tree-shaken, minified)');
  const esbuild = await import('esbuild');
  mkdirSync(path.join(BUILD, 'three'), {recursive: true});
  await esbuild.build({
    entryPoints: [path.join(ROOT, 'bench', 'peers', 'three', 'main.js')], bundle: true, minify: true,
    format: 'esm', target: 'es2020', outfile: path.join(BUILD, 'three', 'main.js'), logLevel: 'warning',
  });
}

function prepareThreePeer() {
  copyFileSync(path.join(ROOT, 'bench', 'peers', 'three', 'index.html'), path.join(BUILD, 'three', 'index.html'));
  if (!existsSync(path.join(BUILD, 'three', 'main.js'))) throw new Error('build/bench/three/main.js is missing: run without --no-build');
}

// Face sets of each size, scaled from the reference set (the 1024² JPEG set when present, else
// textures/sky), as JPEG quality 90 files posx.jpg ... negz.jpg in build/bench/faces/SIZE.
function makeFaceSets(sizes, source) {
  for (const size of sizes) {
    const folder = path.join(BUILD, 'faces', String(size));
    mkdirSync(folder, {recursive: true});
    for (const name of FACE_NAMES) {
      const out = path.join(folder, `${name}.jpg`);
      const from = path.join(source, `${name}.jpg`);
      if (existsSync(out) && statSync(out).mtimeMs >= statSync(from).mtimeMs) continue;
      run('convert', [from, '-resize', `${size}x${size}!`, '-quality', '90', out]);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The pages
const PAGES = {
  ours: {label: 'envmap (ours)', parts: [1, 2, 3, 4]},
  hand: {label: 'hand-written WebGL2', parts: [1, 2, 3]},
  three: {label: 'three.js', parts: [3]},
};
const PAGE_ORDER = ['ours', 'hand', 'three'];

function pageUrl(base, page, {cubemap, part = 3, subdivisions = 6}) {
  const common = `subdivisions=${subdivisions}&cubemap=${encodeURIComponent(cubemap)}`;
  // The course page takes only folders inside its own (a relative path), and its own sky is its
  // default (no cubemap=, as a student opens it: the page then fetches the faces at once); the peers
  // take any path on the site.
  if (page === 'ours') {
    const folder = cubemap.replace(/^\/+/, '');
    const given = folder === 'textures/sky' ? '' : `&cubemap=${encodeURIComponent(folder)}`;
    return `${base}/?part=${part}&animate=0&size=512x512&eye=0,0,3&subdivisions=${subdivisions}${given}`;
  }
  if (page === 'hand') return `${base}/peers/handwritten/?part=${part}&${common}&ext=jpg`;
  return `${base}/peers/three/?${common}&ext=jpg`;
}

// Round r visits the pages starting at a different one each time (A B C, B C A, C A B, ...).
const rotate = (list, r) => list.map((_, i) => list[(i + r) % list.length]);

// The milestones of one load, for the profile: marks plus when the code and the faces were in.
function milestones(loaded, facePrefix) {
  const codeEnd = Math.max(0, ...loaded.resources.filter((r) => /\.(js|wasm)$/.test(r.name)).map((r) => r.end));
  const faces = loaded.resources.filter((r) => r.name.startsWith(facePrefix) && /\.(jpe?g|png)$/.test(r.name));
  return {
    ...loaded.marks,
    'code downloaded': codeEnd,
    'first face requested': Math.min(...faces.map((r) => r.start)),
    'faces downloaded': Math.max(...faces.map((r) => r.end)),
    'ready (draw issued)': loaded.ready,
    'first frame (synced)': loaded.firstFrame,
  };
}

// A student's network (issue 25): CDP's Network.emulateNetworkConditions on every load.
const NETWORKS = [
  {name: '1.25 MB/s, 40 ms', throughput: 1250000, latency: 40},
  {name: '200 KB/s, 150 ms', throughput: 200000, latency: 150},
];

// ---------------------------------------------------------------------------------------------
// Browser measurements
async function browserBench(options, config, base) {
  const {runs, frames} = options;
  const browser = await launchBrowser();
  const results = {firstFrame: {}, frameTime: {}, profile: {}, subdivisions: {}, faceSize: {}, code: {}};
  try {
    results.browser = await describeBrowser(browser, pageUrl(base, 'hand', {cubemap: '/textures/sky'}));
    log(`Chromium ${results.browser.version}, ${results.browser.webgl}`);
    // Warm-up: one discarded load of each page (GPU process, SwiftShader, HTTP server).
    for (const page of PAGE_ORDER) await (await loadPage(browser, pageUrl(base, page, {cubemap: '/textures/sky'}))).close();

    for (const page of PAGE_ORDER) results.code[page] = await codeBytes(browser, pageUrl(base, page, {cubemap: '/textures/sky'}));
    log('code bytes (gzip):', PAGE_ORDER.map((p) => `${p} ${results.code[p].gzip}`).join(', '));
    const first = (results.firstFrameCode = await firstFrameCode(browser, pageUrl(base, 'ours', {cubemap: '/textures/sky'}),
                                                                  path.join(BUILD, 'web', 'site')));
    log(`ours before the first frame (gzip): code ${first.code} (target ${first.targets.code}), ` +
        `index.html ${first.html} (target ${first.targets.html})`);

    // First frame and frame time per part, for each texture set.
    for (const set of config.sets) {
      const ff = (results.firstFrame[set.name] = {});
      const ft = (results.frameTime[set.name] = {});
      const pr = (results.profile[set.name] = {});
      for (const page of PAGE_ORDER) ff[page] = [], ft[page] = {}, pr[page] = [];
      for (let r = 0; r < runs; ++r) {
        for (const page of rotate(PAGE_ORDER, r)) {
          const loaded = await loadPage(browser, pageUrl(base, page, {cubemap: set.url}));
          ff[page].push(loaded.firstFrame);
          pr[page].push(milestones(loaded, set.url));
          const times = await frameTimes(loaded.page, {parts: PAGES[page].parts, frames});
          for (const [part, list] of Object.entries(times)) (ft[page][part] ||= []).push(median(list));
          await loaded.close();
        }
        log(`${set.name} run ${r + 1}/${runs}: first frame`,
            PAGE_ORDER.map((p) => `${p} ${ff[p][r].toFixed(0)} ms`).join(', '), '| W07P3',
            PAGE_ORDER.map((p) => `${p} ${ft[p][3][r].toFixed(1)} ms`).join(', '));
      }
    }

    // The first frame again on each throttled network, both cube maps, against the same peers.
    results.networks = NETWORKS;
    results.network = {};
    for (const network of NETWORKS) {
      results.network[network.name] = {};
      for (const set of config.sets) {
        const ff = (results.network[network.name][set.name] = Object.fromEntries(PAGE_ORDER.map((p) => [p, []])));
        for (let r = 0; r < runs; ++r) {
          for (const page of rotate(PAGE_ORDER, r)) {
            const loaded = await loadPage(browser, pageUrl(base, page, {cubemap: set.url}), {network, timeoutMs: 180000});
            ff[page].push(loaded.firstFrame);
            await loaded.close();
          }
        }
        log(`${set.name}, ${network.name}: first frame`, PAGE_ORDER.map((p) => `${p} ${median(ff[p]).toFixed(0)} ms`).join(', '));
      }
    }

    // The profile: the same loads with the browser APIs wrapped and timed (separate runs, since the
    // wrappers cost a little time of their own), on the main set.
    const main = config.sets[config.sets.length - 1];
    results.apis = {set: main.name};
    for (const page of PAGE_ORDER) results.apis[page] = {sync: {}, asyncEnd: {}, count: {}, firstFrame: []};
    for (let r = 0; r < runs; ++r) {
      for (const page of rotate(PAGE_ORDER, r)) {
        const loaded = await loadPage(browser, pageUrl(base, page, {cubemap: main.url}), {initScripts: [wrapApis]});
        const calls = await loaded.page.evaluate(() => window.__calls);
        await loaded.close();
        const entry = results.apis[page];
        entry.firstFrame.push(loaded.firstFrame);
        const {sync, asyncEnd, count} = summarizeCalls(calls, loaded.firstFrame);
        for (const [k, v] of Object.entries(sync)) (entry.sync[k] ||= []).push(v);
        for (const [k, v] of Object.entries(asyncEnd)) (entry.asyncEnd[k] ||= []).push(v);
        Object.assign(entry.count, count);
      }
    }
    log('profile runs done');

    // Frame time against the subdivision level (W07P3, the main set).
    results.subdivisions = {set: main.name, levels: config.levels};
    for (const page of PAGE_ORDER) results.subdivisions[page] = Object.fromEntries(config.levels.map((l) => [l, []]));
    for (let r = 0; r < runs; ++r) {
      for (const page of rotate(PAGE_ORDER, r)) {
        const loaded = await loadPage(browser, pageUrl(base, page, {cubemap: main.url}));
        for (const level of config.levels) {
          const times = await frameTimes(loaded.page, {parts: [3], frames: config.scaleFrames, subdivisions: level});
          results.subdivisions[page][level].push(median(times[3]));
        }
        await loaded.close();
      }
      log(`subdivisions run ${r + 1}/${runs}:`, PAGE_ORDER.map((p) =>
        `${p} ${config.levels.map((l) => results.subdivisions[p][l][r].toFixed(0)).join('/')} ms`).join(', '));
    }

    // First frame and frame time against the face size.
    results.faceSize = {sizes: config.sizes, source: config.faceSource, first: {}, frame: {}};
    for (const page of PAGE_ORDER) {
      results.faceSize.first[page] = Object.fromEntries(config.sizes.map((s) => [s, []]));
      results.faceSize.frame[page] = Object.fromEntries(config.sizes.map((s) => [s, []]));
    }
    for (let r = 0; r < runs; ++r) {
      for (const size of config.sizes) {
        for (const page of rotate(PAGE_ORDER, r)) {
          const loaded = await loadPage(browser, pageUrl(base, page, {cubemap: `/data/faces/${size}`}));
          results.faceSize.first[page][size].push(loaded.firstFrame);
          const times = await frameTimes(loaded.page, {parts: [3], frames: config.scaleFrames});
          results.faceSize.frame[page][size].push(median(times[3]));
          await loaded.close();
        }
      }
      log(`face sizes run ${r + 1}/${runs}: first frame`, PAGE_ORDER.map((p) =>
        `${p} ${config.sizes.map((s) => results.faceSize.first[p][s][r].toFixed(0)).join('/')} ms`).join(', '));
    }
  } finally {
    await browser.close();
  }
  return results;
}

// ---------------------------------------------------------------------------------------------
// Native measurements
function nativeBench(options, config) {
  const bench = path.join(BUILD, 'native', 'bench', 'envmap-bench');
  const render = path.join(BUILD, 'native', 'bin', 'envmap-render');
  const backends = ['osmesa', 'egl'];
  const results = {backends, sizes: config.nativeSizes, parts: [1, 2, 3, 4], gl: {}, frames: {}, startup: {}, phases: {}};
  for (const b of backends) {
    results.frames[b] = {};
    for (const size of config.nativeSizes) {
      results.frames[b][size] = {};
      for (const part of results.parts) results.frames[b][size][part] = {finish: [], readback: []};
    }
  }
  const cubemap = config.sets[config.sets.length - 1].folder;
  for (let r = 0; r < options.runs; ++r) {
    for (const b of rotate(backends, r)) {
      const out = run(bench, ['--backend', b, '--cubemap', cubemap, '--sizes', config.nativeSizes.join(','),
                              '--frames', String(config.nativeFrames)]);
      const json = JSON.parse(out);
      results.gl[b] = json.gl;
      const phases = (results.phases[b] ||= {load: [], context: [], setup: []});
      phases.load.push(json.load_ms), phases.context.push(json.context_ms), phases.setup.push(json.setup_ms);
      for (const entry of json.results) {
        const slot = results.frames[b][entry.size][entry.part];
        slot.finish.push(median(entry.finish_ms));
        slot.readback.push(median(entry.readback_ms));
      }
    }
    log(`native run ${r + 1}/${options.runs}: W07P3 512²`,
        backends.map((b) => `${b} ${results.frames[b][512][3].finish[r].toFixed(1)} ms`).join(', '));
  }

  // Start-up to the first PNG: the wall time of one envmap-render process, for each texture set.
  const scratch = mkdtempSync(path.join(os.tmpdir(), 'envmap-bench-'));
  try {
    for (const set of config.sets) {
      results.startup[set.name] = Object.fromEntries(backends.map((b) => [b, []]));
      for (let r = 0; r < options.runs; ++r) {
        for (const b of rotate(backends, r)) {
          const png = path.join(scratch, `${set.name}-${b}-${r}.png`);
          const t0 = process.hrtime.bigint();
          run(render, ['--part', '3', '--size', '512x512', '--cubemap', set.folder, '--backend', b, '--output', png]);
          const ms = Number(process.hrtime.bigint() - t0) / 1e6;
          if (!existsSync(png) || statSync(png).size < 1000) throw new Error(`envmap-render wrote no picture (${png})`);
          results.startup[set.name][b].push(ms);
        }
      }
      log(`start-up to first PNG, ${set.name}:`, backends.map((b) => `${b} ${median(results.startup[set.name][b]).toFixed(0)} ms`).join(', '));
    }
  } finally {
    rmSync(scratch, {recursive: true, force: true});
  }
  return results;
}

// ---------------------------------------------------------------------------------------------
function machine() {
  const cpu = os.cpus();
  const text = (command, args) => {
    try {
      return execFileSync(command, args, {encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore']}).trim();
    } catch {
      return '?';
    }
  };
  const version = (file) => {
    try {
      return JSON.parse(readFileSync(path.join(ROOT, 'node_modules', file, 'package.json'), 'utf8')).version;
    } catch {
      return '?';
    }
  };
  return {
    cpu: `${cpu[0]?.model ?? '?'} (${cpu.length} logical cores)`,
    memory: `${(os.totalmem() / 2 ** 30).toFixed(0)} GiB`,
    system: `${text('uname', ['-sr'])}, ${text('sh', ['-c', '. /etc/os-release && echo "$PRETTY_NAME"'])}`,
    node: process.version,
    three: version('three'),
    esbuild: version('esbuild'),
    playwright: version('playwright-core'),
    emscripten: `Emscripten ${(text('sh', ['-c', 'NODE_PATH=/usr/share/nodejs emcc --version 2>/dev/null | head -1']).match(/\d+\.\d+\.\d+/) || ['?'])[0]}`,
    commit: text('git', ['-C', ROOT, 'rev-parse', '--short', 'HEAD']),
    dirty: text('git', ['-C', ROOT, 'status', '--porcelain', '--', 'src', 'web', 'shaders']) !== '',
  };
}

async function waitForQuiet(minutes) {
  const deadline = Date.now() + minutes * 60000;
  while (os.loadavg()[0] >= 2.5 && Date.now() < deadline) {
    log(`load average ${os.loadavg()[0].toFixed(2)} (waiting for < 2.5, until ${new Date(deadline).toISOString().slice(11, 16)})`);
    await new Promise((resolve) => setTimeout(resolve, 60000));
  }
  return os.loadavg()[0] < 2.5;
}

async function main() {
  const options = parseOptions(process.argv.slice(2));
  const outDir = options.quick ? path.join(BUILD, 'quick') : path.join(ROOT, 'bench');
  mkdirSync(path.join(outDir, 'charts'), {recursive: true});

  // Wait for a quiet machine first, then build (incremental: quick, and it measures the newest code).
  let quiet = true;
  if (options.waitQuiet > 0) quiet = await waitForQuiet(options.waitQuiet);
  const facts = machine();  // the commit and whether the tree is clean: as built, not as it ends
  if (options.build) await build();
  prepareThreePeer();

  const humus = existsSync(path.join(HUMUS, 'posx.jpg'));
  if (!humus) log(`${HUMUS}/posx.jpg is missing: this run leaves out the 1024² set (RESULTS.md says so)`);
  const sets = [{name: 'sky', label: 'textures/sky (512² JPEG, ours)', url: '/textures/sky', folder: path.join(ROOT, 'textures', 'sky')}];
  if (humus) sets.push({name: 'humus', label: 'testdata/humus-cubemap (1024² JPEG)', url: '/data/humus', folder: HUMUS});
  const config = {
    sets,
    levels: options.quick ? [3, 6] : [3, 4, 5, 6, 7, 8],
    sizes: options.quick ? [256, 1024] : [256, 512, 1024, 2048],
    faceSource: humus ? 'testdata/humus-cubemap' : 'textures/sky',
    scaleFrames: options.quick ? 3 : Math.max(5, Math.round(options.frames / 2)),
    nativeSizes: [512, 1024],
    nativeFrames: options.quick ? 3 : Math.max(5, Math.round(options.frames * 3 / 4)),
  };
  makeFaceSets(config.sizes, humus ? HUMUS : path.join(ROOT, 'textures', 'sky'));

  const loadBefore = os.loadavg();
  const started = new Date();
  const loadSamples = [loadBefore[0]];  // the 1-minute load average, every 30 s of the run
  const sampler = setInterval(() => loadSamples.push(os.loadavg()[0]), 30000);
  sampler.unref();
  const cpu = sampleCpu(30000);  // cores kept busy by the benchmark and by other work, every 30 s
  log(`load average ${loadBefore.map((l) => l.toFixed(2)).join(' ')}; ${options.runs} runs, ${options.frames} frames each`);

  const site = path.join(BUILD, 'web', 'site');
  if (!existsSync(path.join(site, 'index.html'))) throw new Error(`${site}: the course page is not built (run without --no-build)`);
  const mounts = {
    '/': site,
    '/peers/handwritten/': path.join(ROOT, 'bench', 'peers', 'handwritten'),
    '/peers/three/': path.join(BUILD, 'three'),
    '/data/faces/': path.join(BUILD, 'faces'),
  };
  if (humus) mounts['/data/humus/'] = HUMUS;
  // Nothing cached (every page load fetches everything again); closed after three hours at most.
  const server = await serve(mounts, {cacheControl: 'no-store', lifetimeMs: 3 * 60 * 60 * 1000});
  let browserResults;
  try {
    browserResults = await browserBench(options, config, server.origin);
  } finally {
    await server.close();
  }
  const {requests, failed, bytes} = server.served;
  log(`the server answered ${requests} requests (${failed} not with a file), ${(bytes / 2 ** 20).toFixed(1)} MiB of files`);
  const nativeResults = nativeBench(options, config);
  // The WebGPU twin beside WebGL2 and the hand-written page (bench/webgpu.mjs, its own report).
  log('WebGPU beside WebGL2 (bench/webgpu.mjs)');
  const webgpuResults = await webgpuBench({runs: options.runs, frames: options.frames, site: path.join(BUILD, 'web', 'site')});
  clearInterval(sampler);
  loadSamples.push(os.loadavg()[0]);
  const cpuUse = cpu.stop();

  const results = {
    meta: {
      date: started.toISOString(), finished: new Date().toISOString(), quick: options.quick, runs: options.runs,
      frames: options.frames, scaleFrames: config.scaleFrames, nativeFrames: config.nativeFrames,
      loadBefore, loadAfter: os.loadavg(), loadSamples, cpuUse, quiet, waitedMinutes: options.waitQuiet, ...facts,
    },
    pages: Object.fromEntries(PAGE_ORDER.map((p) => [p, PAGES[p]])),
    sets: sets.map(({name, label}) => ({name, label})),
    ...browserResults,
    native: nativeResults,
    webgpu: webgpuResults,
  };
  writeFileSync(path.join(outDir, 'results.json'), JSON.stringify(results, null, 1) + '\n');
  const charts = await drawCharts(results, path.join(outDir, 'charts'));
  const report = writeReport(results, charts);
  writeFileSync(path.join(outDir, 'RESULTS.md'), report.markdown);
  console.log('\n' + report.table + '\n');
  log(`wrote ${path.relative(ROOT, path.join(outDir, 'RESULTS.md'))}, results.json and ${charts.length} charts`);
}

main().catch((error) => {
  console.error(`bench: ${error.stack || error.message}`);
  process.exit(1);
});
