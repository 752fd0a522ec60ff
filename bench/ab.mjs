#!/usr/bin/env node
// Our page against itself: two builds of the course page (two commits, or one change with and
// without a lever), loaded alternately in fresh contexts, with the hand-written page beside them as
// the yardstick. Prints the medians of the first complete frame and of W07P3's frame time, and the
// paired ratios B/A and each/hand-written.
//
//   node bench/ab.mjs --a DIR --b DIR [--runs N] [--frames N] [--cubemap /data/humus|/textures/sky]
//                     [--network BYTES_PER_S,LATENCY_MS]  (e.g. 1250000,40 or 200000,150)
//   (DIR: a built site, e.g. build/web/site; bench/ab.mjs --build REV DIR builds commit REV's page
//   into DIR first, from a scratch worktree)
//
// Not a test: like bench/run.mjs, it measures a shared, noisy machine, so only the ratios of runs
// made side by side mean much.
import {execFileSync} from 'node:child_process';
import {existsSync, mkdtempSync, rmSync, symlinkSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

import {frameTimes, launchBrowser, loadPage} from './lib/browser.mjs';
import {median, pairedRatio} from './lib/stats.mjs';
import {serve} from '../web/serve.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const HUMUS = path.resolve(ROOT, '..', 'shared', 'testdata', 'humus-cubemap');

function parse(argv) {
  const options = {runs: 7, frames: 20, cubemap: existsSync(HUMUS) ? '/data/humus' : '/textures/sky', build: []};
  for (let i = 0; i < argv.length; ++i) {
    const next = () => {
      if (i + 1 >= argv.length) throw new Error(`${argv[i]}: needs a value`);
      return argv[++i];
    };
    if (argv[i] === '--a') options.a = path.resolve(next());
    else if (argv[i] === '--b') options.b = path.resolve(next());
    else if (argv[i] === '--runs') options.runs = Number(next());
    else if (argv[i] === '--frames') options.frames = Number(next());
    else if (argv[i] === '--cubemap') options.cubemap = next();
    else if (argv[i] === '--build') options.build.push([next(), path.resolve(next())]);
    else if (argv[i] === '--network') {
      const [throughput, latency] = next().split(',').map(Number);
      options.network = {throughput, latency};
    }
    else throw new Error(`${argv[i]}: unknown option (see the comment at the top of bench/ab.mjs)`);
  }
  if (!options.build.length && (!options.a || !options.b)) throw new Error('--a DIR and --b DIR are both needed');
  return options;
}

// Builds commit `rev`'s course page into `out`, in a scratch worktree that is removed afterwards.
function build(rev, out) {
  const tree = mkdtempSync(path.join(os.tmpdir(), 'envmap-ab-'));
  const sh = (cmd, args, cwd = tree) => execFileSync(cmd, args, {cwd, stdio: ['ignore', 'ignore', 'inherit']});
  try {
    sh('git', ['-C', ROOT, 'worktree', 'add', '--detach', tree, rev], ROOT);
    symlinkSync(path.join(ROOT, 'node_modules'), path.join(tree, 'node_modules'));  // esbuild, as `npm ci` left it
    sh('cmake', ['--preset', 'web']);
    sh('cmake', ['--build', '--preset', 'web', '-j2']);
    rmSync(out, {recursive: true, force: true});
    sh('cp', ['-r', path.join(tree, 'build', 'web', 'site'), out]);
  } finally {
    execFileSync('git', ['-C', ROOT, 'worktree', 'remove', '--force', tree]);
  }
}

const options = parse(process.argv.slice(2));
for (const [rev, out] of options.build) build(rev, out);
if (!options.a || !options.b) process.exit(0);

const server = await serve({
  '/a/': options.a, '/b/': options.b, '/hand/': path.join(ROOT, 'bench', 'peers', 'handwritten'),
  '/a/data/humus/': HUMUS, '/b/data/humus/': HUMUS, '/data/humus/': HUMUS, '/textures/': path.join(options.a, 'textures'),
}, {cacheControl: 'no-store', lifetimeMs: 60 * 60 * 1000});
const cube = options.cubemap.replace(/^\/+/, '');
const URLS = {
  a: `${server.origin}/a/?part=3&animate=0&size=512x512&eye=0,0,3&cubemap=${cube}`,
  b: `${server.origin}/b/?part=3&animate=0&size=512x512&eye=0,0,3&cubemap=${cube}`,
  hand: `${server.origin}/hand/?part=3&cubemap=/${cube}&ext=jpg`,
};
const browser = await launchBrowser();
const first = {a: [], b: [], hand: []}, frame = {a: [], b: [], hand: []};
try {
  const pages = Object.keys(URLS);
  const load = (name) => loadPage(browser, URLS[name], {network: options.network, timeoutMs: 180000});
  for (const name of pages) await (await load(name)).close();  // warm-up
  for (let run = 0; run < options.runs; ++run) {
    for (const name of pages.map((_, i) => pages[(i + run) % pages.length])) {
      const loaded = await load(name);
      first[name].push(loaded.firstFrame);
      frame[name].push(median((await frameTimes(loaded.page, {parts: [3], frames: options.frames}))[3]));
      await loaded.close();
    }
  }
} finally {
  await browser.close();
  await server.close();
}
const row = (label, values) => {
  const med = (list) => median(list).toFixed(1).padStart(7);
  const ratio = (x, y) => pairedRatio(values[x], values[y]).median.toFixed(3);
  console.log(`${label.padEnd(22)} A ${med(values.a)}  B ${med(values.b)}  hand ${med(values.hand)}  ` +
              `B/A ${ratio('b', 'a')}  A/hand ${ratio('a', 'hand')}  B/hand ${ratio('b', 'hand')}`);
};
const network = options.network ? `, network ${options.network.throughput} B/s and ${options.network.latency} ms` : '';
console.log(`${options.cubemap}${network}, ${options.runs} alternating runs (medians in ms; ratios: medians of paired runs)`);
console.log(`A = ${options.a}\nB = ${options.b}`);
row('first complete frame', first);
row('W07P3 frame time', frame);
