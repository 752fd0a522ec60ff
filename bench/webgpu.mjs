#!/usr/bin/env node
// The WebGPU twin beside WebGL2: first complete frame and frame time of the course page drawn by
// WebGPU (backend=webgpu), by WebGL2 (the default), of the hand-written WebGL2 page, and of a
// hand-written WebGPU page (bench/peers/webgpu: the same draw done plainly, the WebGPU twin's
// floor), in one headless Chromium with SwiftShader's WebGPU adapter (tests/web/browser.mjs's flags).
//
//   node bench/webgpu.mjs [--runs N] [--frames N]      (bench/run.mjs runs it too)
//
// Needs the built page (build/web/site). Prints a table and writes bench/WEBGPU.md. The pages are
// visited in turn (A B C, B C A, ...); figures are medians with min and max. Not a test.
// - first frame: navigation start to data-state "ready", then the GPU's work finished (WebGL2:
//   a 1x1 readPixels; WebGPU: queue.onSubmittedWorkDone()).
// - CPU to the first frame: the whole machine's CPU time (every process and thread: the page's, the
//   GPU process's, SwiftShader's) from navigation until the first frame is done, from /proc/stat.
//   On a machine whose cores are all busy meanwhile, it is what a first frame costs.
// - frame time: W07P3 drawn on demand, waited for the same way (window.envmap.drawNow() on our
//   page, window.bench.drawNow() on the WebGPU peer, window.bench.draw() + readPixels on the
//   WebGL2 one).
import {writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {chromium} from 'playwright-core';

import {CHROMIUM, FLAGS} from './lib/browser.mjs';
import {WEBGPU_FLAGS} from '../tests/web/browser.mjs';
import {serve} from '../web/serve.mjs';
import {machineBusyMs} from './lib/cpu.mjs';
import {median} from './lib/stats.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const PAGES = {
  webgpu: {label: 'envmap, WebGPU', query: '?part=3&animate=0&size=512x512&eye=0,0,3&backend=webgpu'},
  webgl2: {label: 'envmap, WebGL2', query: '?part=3&animate=0&size=512x512&eye=0,0,3'},
  hand: {label: 'hand-written WebGL2', query: 'peers/handwritten/?part=3&subdivisions=6&cubemap=%2Ftextures%2Fsky&ext=jpg'},
  handWebgpu: {label: 'hand-written WebGPU', query: 'peers/webgpu/?subdivisions=6&cubemap=%2Ftextures%2Fsky&ext=jpg'},
};
const ORDER = Object.keys(PAGES);

// In every page before its scripts: the time the first complete frame is done on the GPU.
function instrument() {
  const B = (window.__bench = {});
  const observer = new MutationObserver(async () => {
    const state = document.body?.dataset.state;
    if (state === 'error') B.error = document.getElementById('alert')?.textContent || 'error';
    if (state !== 'ready' || B.ready !== undefined) return;
    B.ready = performance.now();
    observer.disconnect();
    const device = window.envmap?.device?.() ?? window.bench?.device;
    if (device) await device.queue.onSubmittedWorkDone();
    else document.querySelector('canvas').getContext('webgl2').readPixels(0, 0, 1, 1, 0x1908, 0x1401, new Uint8Array(4));
    B.firstFrame = performance.now();
  });
  observer.observe(document, {subtree: true, attributes: true, attributeFilter: ['data-state']});
}

async function load(browser, url, frames) {
  const context = await browser.newContext({viewport: {width: 1280, height: 900}});
  await context.addInitScript(instrument);
  const page = await context.newPage();
  const busy = machineBusyMs();
  await page.goto(url, {waitUntil: 'commit'});
  await page.waitForFunction(() => window.__bench?.firstFrame !== undefined || window.__bench?.error, null, {timeout: 90000});
  const cpu = machineBusyMs() - busy;
  const result = await page.evaluate(async (frames) => {
    if (window.__bench.error) return {error: window.__bench.error};
    const draw = window.envmap?.drawNow ?? window.bench?.drawNow ?? (async () => {
      window.bench.draw();
      window.bench.gl.readPixels(0, 0, 1, 1, 0x1908, 0x1401, new Uint8Array(4));
    });
    for (let i = 0; i < 3; ++i) await draw();
    const times = [];
    for (let i = 0; i < frames; ++i) {
      const t0 = performance.now();
      await draw();
      times.push(performance.now() - t0);
    }
    return {firstFrame: window.__bench.firstFrame, times};
  }, frames);
  result.cpu = cpu;
  await context.close();
  if (result.error) throw new Error(`${url}: ${result.error}`);
  return result;
}

export async function webgpuBench({runs = 7, frames = 20, site = path.join(ROOT, 'build', 'web', 'site')} = {}) {
  const server = await serve({'/': site, '/peers/handwritten/': path.join(ROOT, 'bench', 'peers', 'handwritten'),
                              '/peers/webgpu/': path.join(ROOT, 'bench', 'peers', 'webgpu')},
                             {cacheControl: 'no-store', lifetimeMs: 60 * 60_000});
  const browser = await chromium.launch({executablePath: CHROMIUM, headless: true, args: [...FLAGS, ...WEBGPU_FLAGS]});
  const lists = () => Object.fromEntries(ORDER.map((p) => [p, []]));
  const first = lists(), frame = lists(), cpu = lists();
  const loads = [];
  try {
    for (const page of ORDER) await load(browser, server.url + PAGES[page].query, 2);  // warm-up
    for (let r = 0; r < runs; ++r) {
      for (const page of ORDER.map((_, i) => ORDER[(i + r) % ORDER.length])) {
        const {firstFrame, times, cpu: busy} = await load(browser, server.url + PAGES[page].query, frames);
        first[page].push(firstFrame);
        cpu[page].push(busy);
        frame[page].push(median(times));
      }
      loads.push(os.loadavg()[0]);
      console.log(`webgpu bench run ${r + 1}/${runs}:`, ORDER.map((p) => `${p} ${first[p][r].toFixed(0)} ms / ${frame[p][r].toFixed(1)} ms`).join(', '));
    }
  } finally {
    await browser.close();
    await server.close();
  }
  // Each target of issue 22 against its floor: met, or below the floor (SwiftShader's WebGPU cannot
  // meet it), or missed above the floor.
  // - Frame time: the floor is the hand-written WebGPU page's, against our WebGL2 page.
  // - First frame: the hand-written pages draw the same first frame with no page around it, so the
  //   WebGPU one beside our WebGL2 page says little (ours has 24 KB of HTML to lay out and show).
  //   What they do measure is the CPU that WebGPU's first frame costs beyond WebGL2's, the same draw
  //   done plainly (device, WGSL, pipelines, upload, present): on a machine whose cores are busy to
  //   the first frame, our WebGPU page needs at least our WebGL2 page's CPU plus that much, and so
  //   at least 1 + extra / (our WebGL2 page's CPU) of its time.
  const extra = median(cpu.handWebgpu) - median(cpu.hand), oursExtra = median(cpu.webgpu) - median(cpu.webgl2);
  const floors = {'frame time': median(frame.handWebgpu) / median(frame.webgl2), 'first complete frame': 1 + extra / median(cpu.webgl2)};
  const how = {'frame time': 'the hand-written WebGPU page is', 'first complete frame': 'our WebGL2 page plus the CPU WebGPU costs beyond WebGL2 is'};
  const targets = [['frame time', frame, 1.0], ['first complete frame', first, 1.1]].map(([name, of, target]) => {
    const ours = median(of.webgpu) / median(of.webgl2), floor = floors[name];
    const against = `${how[name]} ${floor.toFixed(2)}×, ours ${(ours / floor).toFixed(2)}× that`;
    const verdict = ours <= target ? 'met' : floor > target ? `missed, below the floor: ${against}` : `missed: ${against}`;
    return `- WebGPU's ${name} at most ${target.toFixed(1)}× WebGL2's: ${ours.toFixed(2)}×, ${verdict}.`;
  });
  const row = (list) => `${median(list).toFixed(1)} (${Math.min(...list).toFixed(1)}–${Math.max(...list).toFixed(1)})`;
  const ratio = (of, page, peer) => `${(median(of[page]) / median(of[peer])).toFixed(2)}×`;
  const lines = [
    '# WebGPU beside WebGL2 (bench/webgpu.mjs)', '',
    `Headless Chromium, SwiftShader (WebGL2 through ANGLE, WebGPU through Vulkan), 512x512, W07P3, the default sky;`,
    `medians of ${runs} alternating runs (min–max); median 1-minute load during the run ${median(loads).toFixed(2)} on ${os.cpus().length} cores.`, '',
    '| page | first complete frame, ms | CPU to the first frame, ms | frame time (draw, GPU done), ms | first frame vs hand-written WebGL2 | frame time vs hand-written WebGL2 | first frame vs hand-written WebGPU | frame time vs hand-written WebGPU |',
    '| --- | --- | --- | --- | --- | --- | --- | --- |',
    ...ORDER.map((p) => `| ${PAGES[p].label} | ${row(first[p])} | ${row(cpu[p])} | ${row(frame[p])} | ${ratio(first, p, 'hand')} | ` +
                        `${ratio(frame, p, 'hand')} | ${ratio(first, p, 'handWebgpu')} | ${ratio(frame, p, 'handWebgpu')} |`),
    '',
    // Issue 22's targets (WebGPU's frame time at most 1.0x WebGL2's, its first frame at most 1.1x),
    // and the floor: the same draw done plainly in WebGPU.
    `WebGPU against WebGL2 (the course page's twins): first frame ${ratio(first, 'webgpu', 'webgl2')}, frame time ` +
    `${ratio(frame, 'webgpu', 'webgl2')}. The hand-written WebGPU page against the same WebGL2 page: ` +
    `${ratio(first, 'handWebgpu', 'webgl2')} and ${ratio(frame, 'handWebgpu', 'webgl2')}.`,
    '',
    `CPU to the first frame (the whole machine's, ${os.cpus().length} cores): WebGPU costs ${extra.toFixed(0)} ms more than ` +
    `WebGL2 in the hand-written pages, ${oursExtra.toFixed(0)} ms more in ours. In time: the hand-written WebGPU page's first ` +
    `frame comes ${(median(first.handWebgpu) - median(first.hand)).toFixed(0)} ms after the hand-written WebGL2 page's, ours ` +
    `${(median(first.webgpu) - median(first.webgl2)).toFixed(0)} ms after our WebGL2 page's; our WebGL2 page plus the ` +
    `former is ${((median(first.webgl2) + median(first.handWebgpu) - median(first.hand)) / median(first.webgl2)).toFixed(2)}× its time.`,
    '',
    ...targets,
    '',
  ];
  writeFileSync(path.join(ROOT, 'bench', 'WEBGPU.md'), lines.join('\n'));
  console.log(lines.join('\n'));
  return {first, frame, cpu, load: median(loads)};
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const arg = (name, fallback) => {
    const at = process.argv.indexOf(name);
    return at < 0 ? fallback : Number(process.argv[at + 1]);
  };
  await webgpuBench({runs: arg('--runs', 7), frames: arg('--frames', 20)});
}
