// bench/RESULTS.md from the results of one run (bench/results.json).
import {fmt, median, pairedRatio, spread, summary} from './stats.mjs';

// Issue 25's: the first frame against the hand-written page per cube map (the 1024² set 1.0×, the
// sky 1.2×), against three.js, and on the two throttled networks.
const TARGETS = {
  firstHand: {sky: 1.2, humus: 1.0}, firstThree: 0.8, networkHand: 1.0, frameHand: 1.05, codeThree: 0.25,
};

const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;
const table = (head, rows) =>
  [`| ${head.join(' | ')} |`, `| ${head.map(() => '---').join(' | ')} |`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
const ratioText = (s) => `${fmt(s.median, 2)}× [${fmt(s.min, 2)}–${fmt(s.max, 2)}]`;
const within = (value, target) => (value <= target ? '**met**' : `**missed** (${fmt(value / target, 2)}× the target)`);
const verdict = (s, target) => within(s.median, target);

function targetRows(results) {
  const rows = [];
  const P = results.pages;
  for (const set of results.sets) {
    const ff = results.firstFrame[set.name];
    const hand = pairedRatio(ff.ours, ff.hand);
    const three = pairedRatio(ff.ours, ff.three);
    const target = TARGETS.firstHand[set.name] ?? 1.0;
    rows.push([`first frame, ${set.name}`, `≤ ${target.toFixed(1)}× ${P.hand.label}`,
               `${spread(summary(ff.ours))} ms`, `${spread(summary(ff.hand))} ms`, ratioText(hand), verdict(hand, target)]);
    rows.push([`first frame, ${set.name}`, `≤ ${TARGETS.firstThree}× ${P.three.label}`,
               `${spread(summary(ff.ours))} ms`, `${spread(summary(ff.three))} ms`, ratioText(three), verdict(three, TARGETS.firstThree)]);
  }
  for (const network of results.networks ?? []) {  // absent from runs before they were measured
    for (const set of results.sets) {
      const ff = results.network[network.name][set.name];
      const hand = pairedRatio(ff.ours, ff.hand);
      rows.push([`first frame, ${set.name}, ${network.name}`, `≤ ${TARGETS.networkHand.toFixed(1)}× ${P.hand.label}`,
                 `${spread(summary(ff.ours))} ms`, `${spread(summary(ff.hand))} ms`, ratioText(hand),
                 verdict(hand, TARGETS.networkHand)]);
    }
  }
  for (const set of results.sets) {
    const ft = results.frameTime[set.name];
    const hand = pairedRatio(ft.ours[3], ft.hand[3]);
    rows.push([`frame time W07P3, ${set.name}`, `≤ ${TARGETS.frameHand}× ${P.hand.label}`,
               `${spread(summary(ft.ours[3]), 1)} ms`, `${spread(summary(ft.hand[3]), 1)} ms`, ratioText(hand),
               verdict(hand, TARGETS.frameHand)]);
  }
  const c = results.code;
  const bundle = c.three.files.find((f) => f.path.endsWith('.js')) || c.three;
  const code = c.ours.gzip / bundle.gzip;
  rows.push(['page code, gzip', `≤ 1/4 of ${P.three.label}'s bundle`, kb(c.ours.gzip), kb(bundle.gzip), `${fmt(code, 2)}×`,
             within(code, TARGETS.codeThree)]);
  const f = results.firstFrameCode;  // absent from runs before it was measured
  if (f) {
    rows.push(['code before the first frame, gzip', `≤ ${kb(f.targets.code)}`, kb(f.code), '', '', within(f.code, f.targets.code)]);
    rows.push(['HTML document, gzip', `≤ ${kb(f.targets.html)}`, kb(f.html), '', '', within(f.html, f.targets.html)]);
  }
  return rows;
}

function firstFrameTable(results) {
  const pages = Object.keys(results.pages);
  return table(['cube map', ...pages.map((p) => `${results.pages[p].label} (ms)`)],
               results.sets.map((set) => [set.label, ...pages.map((p) => spread(summary(results.firstFrame[set.name][p])))]));
}

// The first frame on the throttled networks (absent from runs before they were measured).
function networkTable(results) {
  if (!results.networks) return '';
  const pages = Object.keys(results.pages);
  const rows = results.networks.flatMap((network) => results.sets.map((set) => [
    network.name, set.label, ...pages.map((p) => spread(summary(results.network[network.name][set.name][p]))),
    ratioText(pairedRatio(results.network[network.name][set.name].ours, results.network[network.name][set.name].hand)),
  ]));
  return `
### On a student's network

The same first frame with the network throttled (CDP's \`Network.emulateNetworkConditions\`,
download and upload at the throughput, every request paying the latency), served gzip-compressed as
a static host serves code and text. Here bytes and round trips count as much as the CPU.

${table(['network', 'cube map', ...pages.map((p) => `${results.pages[p].label} (ms)`), 'ours / hand-written'], rows)}
`;
}

function profileTable(results, setName) {
  const pages = Object.keys(results.pages);
  const names = [];
  for (const p of pages) for (const run of results.profile[setName][p]) for (const k of Object.keys(run)) if (!names.includes(k)) names.push(k);
  const value = (p, name) => {
    const values = results.profile[setName][p].map((run) => run[name]).filter((v) => Number.isFinite(v));
    return values.length ? fmt(median(values)) : '';
  };
  const ORDER = ['code downloaded', 'envmap-wasm-ready', 'envmap-layout', 'first face requested', 'envmap-context',
                 'envmap-shaders', 'faces downloaded', 'peer-textures', 'envmap-cube-map', 'envmap-first-frame',
                 'peer-first-frame', 'ready (draw issued)', 'first frame (synced)'];
  const rank = (name) => (ORDER.includes(name) ? ORDER.indexOf(name) : ORDER.length);
  names.sort((x, y) => rank(x) - rank(y));
  const rows = names.map((name) => [name, ...pages.map((p) => value(p, name))]);
  return table(['milestone (ms after navigation, median)', ...pages.map((p) => results.pages[p].label)], rows);
}

// Main-thread time in each kind of browser call before the first frame, and when the last
// asynchronous call of a kind settled.
function apiTable(results) {
  const pages = Object.keys(results.pages);
  const a = results.apis;
  const names = [];
  for (const p of pages) for (const k of Object.keys(a[p].sync)) if (!names.includes(k)) names.push(k);
  const total = (p, k) => (a[p].sync[k] ? median(a[p].sync[k]) : 0);
  names.sort((x, y) => Math.max(...pages.map((p) => total(p, y))) - Math.max(...pages.map((p) => total(p, x))));
  const shown = names.filter((k) => Math.max(...pages.map((p) => total(p, k))) >= 1);
  const cell = (p, k) => (a[p].sync[k] ? `${fmt(median(a[p].sync[k]))} (${a[p].count[k]}×)` : '');
  const rows = shown.map((k) => [k, ...pages.map((p) => cell(p, k))]);
  const asyncNames = [...new Set(pages.flatMap((p) => Object.keys(a[p].asyncEnd)))];
  for (const k of asyncNames)
    rows.push([`${k}: last one settled at`, ...pages.map((p) => (a[p].asyncEnd[k] ? `${fmt(median(a[p].asyncEnd[k]))} (${a[p].count[k]}×)` : ''))]);
  rows.push(['first frame of these runs', ...pages.map((p) => fmt(median(a[p].firstFrame)))]);
  return table(['call (ms on the main thread, median; calls)', ...pages.map((p) => results.pages[p].label)], rows);
}

function frameTimeTable(results) {
  const pages = Object.keys(results.pages);
  const rows = [];
  for (const set of results.sets) {
    for (const part of [1, 2, 3, 4]) {
      const ft = results.frameTime[set.name];
      if (!pages.some((p) => ft[p][part])) continue;
      rows.push([`W07P${part}`, set.name, ...pages.map((p) => (ft[p][part] ? spread(summary(ft[p][part]), 1) : '—'))]);
    }
  }
  return table(['part', 'cube map', ...pages.map((p) => `${results.pages[p].label} (ms)`)], rows);
}

function codeTable(results) {
  const pages = Object.keys(results.pages);
  const rows = pages.map((p) => {
    const c = results.code[p];
    const files = c.files.map((f) => `${f.path.split('/').pop() || 'index.html'} ${kb(f.gzip)}`).join(', ');
    return [results.pages[p].label, kb(c.raw), kb(c.gzip), files];
  });
  return table(['page', 'raw', 'gzip -9', 'files (gzip)'], rows);
}

// Ours, before the first frame: what had finished loading when the page set data-state="ready".
function firstFrameCodeTable(results) {
  const f = results.firstFrameCode;
  if (!f) return '';
  const files = f.files.map((file) => `${file.path.slice(1)} ${kb(file.gzip)}`).join(', ');
  const raw = f.files.reduce((total, file) => total + file.raw, 0);
  return `\n\nBefore the first frame: what ${results.pages.ours.label} had finished loading when it set
\`data-state="ready"\` (its benchmark view; textures and the HTML document aside, each file of the
built site as \`gzip -9\`; \`tests/web/budget.test.mjs\` holds it to a ceiling), and the HTML document:

${table(['', 'raw', 'gzip -9', 'target', 'files (gzip)'], [
    ['code before the first frame', kb(raw), kb(f.code), `≤ ${kb(f.targets.code)}: ${within(f.code, f.targets.code)}`, files],
    ['HTML document (index.html)', '', kb(f.html), `≤ ${kb(f.targets.html)}: ${within(f.html, f.targets.html)}`, ''],
  ])}`;
}

function nativeTables(results) {
  const n = results.native;
  const rows = [];
  for (const b of n.backends) {
    for (const size of n.sizes) {
      const cells = n.parts.map((part) => {
        const s = summary(n.frames[b][size][part].finish);
        return `${fmt(s.median, 1)} ms · ${fmt(1000 / s.median, 0)} fps [${fmt(s.min, 1)}–${fmt(s.max, 1)}]`;
      });
      rows.push([b, `${size}²`, ...cells]);
    }
  }
  const frames = table(['backend', 'size', ...n.parts.map((p) => `W07P${p} draw + glFinish`)], rows);
  const readRows = [];
  for (const b of n.backends)
    for (const size of n.sizes)
      readRows.push([b, `${size}²`, ...n.parts.map((part) => `${spread(summary(n.frames[b][size][part].readback), 1)} ms`)]);
  const readback = table(['backend', 'size', ...n.parts.map((p) => `W07P${p} draw + read_pixels`)], readRows);
  const startRows = Object.entries(n.startup).map(([set, byBackend]) =>
    [set, ...n.backends.map((b) => `${spread(summary(byBackend[b]))} ms`)]);
  const phases = n.phases ? '\nInside `envmap-bench` (the same steps as `envmap-render`, timed with the clock of the process; the\n' +
    'rest of the wall time is process start, the draw, the read-back and writing the PNG):\n\n' + table(['backend', 'read + decode the faces and normal map (stb_image)', 'make the context', 'compile + upload the textures'],
    n.backends.map((b) => [b, ...['load', 'context', 'setup'].map((k) => `${spread(summary(n.phases[b][k]))} ms`)])) : '';
  const startup = table(['cube map', ...n.backends.map((b) => `${b}: envmap-render --part 3 --size 512x512`)], startRows);
  return {frames, readback, startup, phases};
}

function scalingTables(results) {
  const pages = Object.keys(results.pages);
  const s = results.subdivisions;
  const subdivisions = table(['level (triangles)', ...pages.map((p) => `${results.pages[p].label} (ms)`)],
    s.levels.map((l) => [`${l} (${(4 * 4 ** l).toLocaleString('en')})`, ...pages.map((p) => spread(summary(s[p][l]), 1))]));
  const f = results.faceSize;
  const frame = table(['face size', ...pages.map((p) => `${results.pages[p].label} (ms)`)],
    f.sizes.map((size) => [`${size}²`, ...pages.map((p) => spread(summary(f.frame[p][size]), 1))]));
  const first = table(['face size', ...pages.map((p) => `${results.pages[p].label} (ms)`)],
    f.sizes.map((size) => [`${size}²`, ...pages.map((p) => spread(summary(f.first[p][size])))]));
  return {subdivisions, frame, first};
}

export function writeReport(results, charts) {
  const m = results.meta;
  const mesa = [...new Set(Object.values(results.native.gl))].join('; ');
  const load = (l) => l.map((x) => x.toFixed(2)).join(', ');
  const chart = (name) => {
    const c = charts.find((x) => x.name === name);
    return c ? `![${c.title}](charts/${c.file})` : '';
  };
  const main = results.sets[results.sets.length - 1];
  const targets = table(['measure', 'target', 'ours', 'peer', 'ratio, median [min–max] of paired runs', ''], targetRows(results));
  const native = nativeTables(results);
  const scaling = scalingTables(results);
  const busiest = Math.max(m.loadBefore[0], ...(m.loadSamples || []));
  // Quiet: work other than the benchmark's kept under a tenth of a core busy (median of the 30-s
  // intervals), and never half a core. The load average cannot say: it counts the benchmark, whose
  // browser alone keeps it near 4 on 2 cores. Reports from before the CPU split use the load.
  const others = m.cpuUse?.others?.length ? m.cpuUse.others : null;
  const quiet = others ? median(others) < 0.1 && Math.max(...others) < 0.5 : m.quiet && busiest < 2.5;
  const cores = (list) => `${fmt(median(list), 2)} (${fmt(Math.min(...list), 2)}–${fmt(Math.max(...list), 2)})`;
  const busy = others
    ? `work other than the benchmark's kept ${cores(others)} cores busy (median, min–max of the 30-s intervals)`
    : `load average ${load(m.loadBefore)} at the start${m.waitedMinutes ? ` (after waiting up to ${m.waitedMinutes} minutes for it to fall below 2.5${m.quiet ? '' : ', which it never did'})` : ''}, up to ${fmt(busiest, 1)} during the run`;
  const noisy = quiet ? '' : `\n**The machine was not quiet**: ${busy}. Other work shared the 2 cores, so absolute times ` +
    'are inflated and spread; the ratios, measured side by side with the pages alternating, are what to read.\n';
  const cpuRow = others
    ? `\n| CPU use, every 30 s of the run | the benchmark ${cores(m.cpuUse.ours)} cores, other work ${cores(others)} (median, min–max): ${quiet ? 'quiet' : 'not quiet'} (quiet: other work under 0.1 core in the median interval and under 0.5 in every one) |`
    : '';
  const markdown = `# Benchmarks

Written by \`node bench/run.mjs\`${m.quick ? ' --quick' : ''} (\`npm run bench\`) on ${m.date.slice(0, 16).replace('T', ' ')} UTC
(finished ${m.finished.slice(11, 16)}). Not a test: the machine is shared and noisy. Every comparison
alternates the pages (A B C, then B C A, ...), each run in a fresh browser context with an empty
cache; the figures are medians of ${m.runs} runs with [min–max] beside them; ratios are medians of
the per-run ratios of runs made side by side.
${noisy}
## Machine

| | |
| --- | --- |
| CPU | ${m.cpu}, ${m.memory} |
| system | ${m.system} |
| load average (1, 5, 15 min; the benchmark's own work counts) | ${load(m.loadBefore)} at the start, ${load(m.loadAfter)} at the end${m.loadSamples ? `; the 1-minute figure every 30 s of the run: median ${fmt(median(m.loadSamples), 1)}, from ${fmt(Math.min(...m.loadSamples), 1)} to ${fmt(Math.max(...m.loadSamples), 1)}` : ''} |${cpuRow}
| browser | Chromium ${results.browser.version}, headless, WebGL2 on ${results.browser.webgl} |
| native GL | ${mesa} |
| tools | Node ${m.node}, three ${m.three}, esbuild ${m.esbuild} (three.js bundle), playwright-core ${m.playwright}, ${m.emscripten} |
| source | commit ${m.commit}${m.dirty ? ' plus uncommitted changes in src/, web/ or shaders/' : ''} |

## Targets

${targets}

## First frame

Time from navigation start to the first complete frame: each page sets \`data-state="ready"\`
right after drawing it, and a 1x1 \`readPixels\` then waits until the GPU has finished it. 512x512
canvas, camera at (0, 0, 3) looking at the origin, fovy 45°, W07P3 (mirror sphere + background).

${firstFrameTable(results)}
${results.sets.some((set) => set.name === 'humus') ? '' : '\n**The 1024² set was missing** (../shared/testdata/humus-cubemap): this run measured the sky alone.\n'}
${chart('first-frame')}
${networkTable(results)}

### Where the time goes (${main.label})

What these figures mean, step by step, with traces and the fixes they suggest: [PROFILE.md](PROFILE.md).

${profileTable(results, main.name)}

The same loads again (${m.runs} runs, alternating) with the browser's loading, decoding, upload,
compile and draw calls wrapped and timed (bench/lib/apis.mjs). A WebGL call's time is what it holds
the main thread: \`readPixels\` waits for all the GPU work queued before it (uploads, the first
draw, SwiftShader compiling its pipeline), \`texImage2D\` of an image element decodes it there.

${results.apis ? apiTable(results) : ''}

## Frame time

Draw + 1x1 \`readPixels\` (which waits for the frame), on demand, in one task: ${m.frames} frames a
run after 3 warm-up frames; the run's median. Sphere at subdivision level 6 (16,384 triangles;
three.js: a 128x64 \`SphereGeometry\`, 16,128 triangles).

${frameTimeTable(results)}

${chart('frame-time')}

## Code transferred

Everything the page receives except the textures, raw and as \`gzip -9\` would send it.

${codeTable(results)}${firstFrameCodeTable(results)}

## Native (headless renderer)

\`envmap-bench\` (bench/native_bench.cpp): one process, one context, textures uploaded once, ${m.nativeFrames}
warm frames per cell after 3 warm-up frames; the run's median, then the median of ${m.runs} runs with OSMesa and EGL alternating.
Cube map: ${main.label}.

${native.frames}

${native.readback}

${chart('native')}

Start-up to the first PNG: the wall time of one \`envmap-render\` process (load the faces, make the
context, compile, upload, draw, read back, write the PNG).

${native.startup}
${native.phases}

${chart('native-startup')}

## How cost grows

Frame time of W07P3 against the subdivision level (${results.subdivisions.set} faces), each page loaded once a run and its
sphere rebuilt at each level; ${m.scaleFrames} frames a level.

${scaling.subdivisions}

${chart('subdivisions')}

Faces scaled from ${results.faceSize.source} to each size (JPEG quality 90): frame time of W07P3 and
time to the first frame.

${scaling.frame}

${chart('face-size-frame')}

${scaling.first}

${chart('face-size-first-frame')}
`;
  const console = `Targets\n${targets}\n\nFirst frame\n${firstFrameTable(results)}`;
  return {markdown, table: console};
}
