#!/usr/bin/env node
// Where the milliseconds before the first frame go, page by page: every call of the browser APIs
// that load, decode, upload, compile and draw is wrapped (before any page script runs) and timed.
//
//   node bench/profile.mjs [--runs N] [--cubemap /data/humus|/textures/sky] [--page ours,hand,three,hand-text] [--timeline]
//                          [--network BYTES,LATENCY]
//   (hand-text: the hand-written page with the course page's text, a floor for ours; not in the default set)
//   (--timeline: also every call of the last run, in order, with the page's own marks)
//   node bench/profile.mjs --upload [--runs N] [--cubemap ...]
//   (six faces, already downloaded, decoded and uploaded in each of the ways of bench/probes/upload.html)
//   node bench/profile.mjs --worker [--runs N] [--cubemap ...] [--network BYTES,LATENCY]
//   (a first frame's work, bench/probes/first-frame.js, on the main thread or in a worker with an
//   OffscreenCanvas, while the page parses and lays out the course page's own text)
//
// Needs what bench/run.mjs built (build/bench). Prints, for each page, the median over the runs of
// the main-thread time spent in each kind of call and when each stage ended (ms after navigation).
// A diagnostic, not part of the report; bench/RESULTS.md's milestones come from bench/run.mjs.
import {cpSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

import {launchBrowser, loadPage} from './lib/browser.mjs';
import {serve} from '../web/serve.mjs';
import {median} from './lib/stats.mjs';
import {summarizeCalls, wrapApis} from './lib/apis.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const BUILD = path.join(ROOT, 'build', 'bench');
const HUMUS = path.resolve(ROOT, '..', 'shared', 'testdata', 'humus-cubemap');

function parse(argv) {
  const options = {runs: 5, cubemap: existsSync(HUMUS) ? '/data/humus' : '/textures/sky', pages: ['ours', 'hand', 'three'],
                   timeline: false, upload: false, worker: false, network: null};
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--runs') options.runs = Number(argv[++i]);
    else if (argv[i] === '--cubemap') options.cubemap = argv[++i];
    else if (argv[i] === '--page') options.pages = argv[++i].split(',');
    else if (argv[i] === '--timeline') options.timeline = true;
    else if (argv[i] === '--upload') options.upload = true;
    else if (argv[i] === '--worker') options.worker = true;
    else if (argv[i] === '--network') {
      const [throughput, latency] = argv[++i].split(',').map(Number);
      options.network = {throughput, latency};
    }
    else throw new Error(`${argv[i]}: unknown option`);
  }
  return options;
}

const URLS = {
  ours: (c) => `/?part=3&animate=0&size=512x512&eye=0,0,3&cubemap=${c.replace(/^\/+/, '')}`,
  hand: (c) => `/peers/handwritten/?part=3&cubemap=${c}&ext=jpg`,
  three: (c) => `/peers/three/?cubemap=${c}&ext=jpg`,
  // The hand-written page with the course page's text after its canvas: the same picture and the
  // same text to parse and lay out as our page, drawn the hand-written way (a floor for ours).
  'hand-text': (c) => `/hand-text/?part=3&cubemap=${c}&ext=jpg`,
};

const options = parse(process.argv.slice(2));
// --worker's page: the probe's head, then the course page's body as the site has it (its scripts
// and its canvas left out), so that both ways have the same HTML to parse and lay out.
const probePage = mkdtempSync(path.join(os.tmpdir(), 'envmap-probe-'));
const handText = mkdtempSync(path.join(os.tmpdir(), 'envmap-hand-text-'));
const courseSite = readFileSync(path.join(BUILD, 'web', 'site', 'index.html'), 'utf8');
const courseBody = courseSite.slice(courseSite.indexOf('<body'), courseSite.indexOf('</body>'))
  .replace(/^<body[^>]*>/, '').replace(/<script[\s\S]*?<\/script>/g, '').replace(/<canvas id="view"[^>]*><\/canvas>/, '');
if (options.pages.includes('hand-text')) {
  const peer = path.join(ROOT, 'bench', 'peers', 'handwritten');
  const html = readFileSync(path.join(peer, 'index.html'), 'utf8');
  writeFileSync(path.join(handText, 'index.html'),
                html.replace('</head>', '<link rel="stylesheet" href="/style.css">\n</head>')
                  .replace('</canvas>', `</canvas>\n${courseBody}`));
  cpSync(path.join(peer, 'main.js'), path.join(handText, 'main.js'));
}
if (options.worker) {
  const body = `<body>${courseBody}</body>`;
  writeFileSync(path.join(probePage, 'index.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>First frame, main thread or worker (bench/profile.mjs --worker)</title><link rel="stylesheet" href="/style.css">
<script>
'use strict';
const params = new URLSearchParams(location.search), folder = params.get('cubemap');
const canvas = document.createElement('canvas');
canvas.width = canvas.height = 512;
window.probe = new Promise((resolve, reject) => {
  const done = (times) => (times.error ? reject(new Error(times.error)) : resolve({...times, at: performance.now()}));
  if (params.get('thread') === 'worker') {
    const worker = new Worker('/probes/first-frame.js'), offscreen = canvas.transferControlToOffscreen();
    worker.onmessage = ({data}) => done(data);
    worker.postMessage({canvas: offscreen, folder}, [offscreen]);
  } else {
    const script = document.createElement('script');
    script.src = '/probes/first-frame.js';
    script.onload = () => firstFrame(canvas, folder).then(done, reject);
    document.head.append(script);
  }
});
document.addEventListener('DOMContentLoaded', () => document.querySelector('.stage')?.prepend(canvas));
</script></head>
${body}`);
}
const server = await serve({
  '/probe/': probePage, '/hand-text/': handText,
  '/': path.join(BUILD, 'web', 'site'), '/peers/handwritten/': path.join(ROOT, 'bench', 'peers', 'handwritten'),
  '/peers/three/': path.join(BUILD, 'three'), '/data/humus/': HUMUS, '/data/faces/': path.join(BUILD, 'faces'),
  '/probes/': path.join(ROOT, 'bench', 'probes'),
}, {cacheControl: 'no-store', lifetimeMs: 3 * 60 * 60 * 1000});
const browser = await launchBrowser();
const PIPELINES = ['bitmap-readback-array', 'bitmap-upload', 'bitmap-default-upload', 'bitmap-nocolour-upload',
                   'bitmap-unpremultiplied-upload', 'img-decode-upload',
                   'img-decode-readback-array', 'img-onload-upload'];
async function uploadProbe() {
  const url = (pipeline) => `${server.origin}/probes/upload.html?pipeline=${pipeline}&cubemap=${options.cubemap}`;
  for (const pipeline of PIPELINES) await (await loadPage(browser, url(pipeline))).close();  // warm-up
  const times = Object.fromEntries(PIPELINES.map((p) => [p, []]));
  for (let r = 0; r < options.runs; ++r) {
    for (const pipeline of PIPELINES.map((_, i) => PIPELINES[(i + r) % PIPELINES.length])) {
      const loaded = await loadPage(browser, url(pipeline));
      times[pipeline].push(await loaded.page.evaluate(() => window.probe.total));
      await loaded.close();
    }
  }
  console.log(`six faces of ${options.cubemap}, from blobs to a sampled cube map (ms, median [min-max] of ${options.runs} runs)`);
  for (const [pipeline, list] of Object.entries(times))
    console.log(`  ${pipeline.padEnd(28)} ${median(list).toFixed(0).padStart(6)} [${Math.min(...list).toFixed(0)}-${Math.max(...list).toFixed(0)}]`);
}
// The same first frame's work on the main thread and in a worker, alternating, from a fresh
// context each time; the time is when the main thread learns the frame is done.
async function workerProbe() {
  const load = async (thread) => {
    const context = await browser.newContext({viewport: {width: 1280, height: 900}});
    const page = await context.newPage();
    if (options.network) {
      const cdp = await context.newCDPSession(page);
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', {offline: false, latency: options.network.latency,
        downloadThroughput: options.network.throughput, uploadThroughput: options.network.throughput});
    }
    await page.goto(`${server.origin}/probe/?thread=${thread}&cubemap=${options.cubemap}`);
    const times = await page.evaluate(() => window.probe);
    // What the faces' requests show: the emulated network applies to a worker's fetches too.
    times.faceRequests = await page.evaluate(() => performance.getEntriesByType('resource').filter((r) => /\.jpg$/.test(r.name)).length);
    await context.close();
    return times;
  };
  const THREADS = ['main', 'worker'];
  for (const thread of THREADS) await load(thread);  // warm-up
  const runs = Object.fromEntries(THREADS.map((t) => [t, []]));
  for (let r = 0; r < options.runs; ++r)
    for (const thread of r % 2 ? [...THREADS].reverse() : THREADS) runs[thread].push(await load(thread));
  const m = (list, key) => median(list.map((x) => x[key])).toFixed(0).padStart(6);
  console.log(`first frame of ${options.cubemap}${options.network ? ` at ${options.network.throughput} B/s + ` +
              `${options.network.latency} ms` : ''}, ${options.runs} runs each, medians (ms)`);
  console.log('  thread    done  context  program  faces  draw   (done: after navigation, main thread; the rest: durations)');
  for (const [thread, list] of Object.entries(runs))
    console.log(`  ${thread.padEnd(7)} ${m(list, 'at')} ${m(list, 'context')}   ${m(list, 'program')} ${m(list, 'faces')} ${m(list, 'draw')}`);
  console.log(`  ratio worker / main (done): ${(median(runs.worker.map((x) => x.at)) / median(runs.main.map((x) => x.at))).toFixed(2)}`);
}

try {
  if (options.upload) await uploadProbe();
  else if (options.worker) await workerProbe();
  else await pageProfile();
} finally {
  await browser.close();
  await server.close();
  for (const dir of [probePage, handText]) rmSync(dir, {recursive: true, force: true});
}

async function pageProfile() {
  const wrapped = async (url) => {
    // loadPage's own instrumentation goes in first; the wrappers come next in the same context.
    return loadPage(browser, url, {initScripts: [wrapApis], network: options.network ?? undefined});
  };
  for (const page of options.pages) await (await wrapped(server.origin + URLS[page](options.cubemap))).close();  // warm-up
  const report = {};
  for (let r = 0; r < options.runs; ++r) {
    for (const page of options.pages.map((_, i) => options.pages[(i + r) % options.pages.length])) {
      const loaded = await wrapped(server.origin + URLS[page](options.cubemap));
      const calls = await loaded.page.evaluate(() => window.__calls);
      await loaded.close();
      if (options.timeline && r === options.runs - 1) {
        console.log(`\n${page}, run ${r + 1}: every call (start → end, ms after navigation)`);
        const rows = [...calls.map(([n, a, b]) => [a, `${a.toFixed(0).padStart(6)} → ${b.toFixed(0).padStart(6)}  ${n}`]),
                      ...Object.entries(loaded.marks).map(([n, t]) => [t, `${t.toFixed(0).padStart(6)}           mark ${n}`]),
                      ...loaded.resources.map((x) => [x.start, `${x.start.toFixed(0).padStart(6)} → ${x.end.toFixed(0).padStart(6)}  load ${x.name}`]),
                      [loaded.firstFrame, `${loaded.firstFrame.toFixed(0).padStart(6)}           first frame (synced)`]];
        for (const [, text] of rows.sort((x, y) => x[0] - y[0])) console.log(`  ${text}`);
      }
      const entry = (report[page] ||= {sync: {}, asyncEnd: {}, count: {}, firstFrame: [], ready: []});
      entry.firstFrame.push(loaded.firstFrame);
      entry.ready.push(loaded.ready);
      const {sync, asyncEnd, count} = summarizeCalls(calls, loaded.firstFrame);
      for (const [k, v] of Object.entries(sync)) (entry.sync[k] ||= []).push(v);
      for (const [k, v] of Object.entries(asyncEnd)) (entry.asyncEnd[k] ||= []).push(v);
      Object.assign(entry.count, count);
    }
  }
  console.log(`cube map ${options.cubemap}, ${options.runs} runs, medians (ms)`);
  for (const [page, entry] of Object.entries(report)) {
    console.log(`\n${page}: first frame ${median(entry.firstFrame).toFixed(0)} (draw issued at ${median(entry.ready).toFixed(0)})`);
    console.log('  main-thread time in synchronous calls before the first frame:');
    for (const [k, v] of Object.entries(entry.sync).sort((a, b) => median(b[1]) - median(a[1])))
      console.log(`    ${k.padEnd(24)} ${median(v).toFixed(1).padStart(8)}   (${entry.count[k]} calls)`);
    console.log('  last asynchronous call settled at:');
    for (const [k, v] of Object.entries(entry.asyncEnd))
      console.log(`    ${k.padEnd(24)} ${median(v).toFixed(0).padStart(8)}   (${entry.count[k]} calls)`);
  }
}
