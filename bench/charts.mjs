#!/usr/bin/env node
// The benchmark's charts: SVG drawn here, turned into PNG by headless Chromium (no gnuplot needed).
//
//   node bench/charts.mjs [RESULTS.json [OUT_DIR]]   (default bench/results.json, bench/charts)
//
// bench/run.mjs calls drawCharts() itself; run this file alone to redraw the charts and rewrite
// RESULTS.md beside results.json from the same numbers.
import {mkdirSync, readFileSync, writeFileSync} from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

import {launchBrowser} from './lib/browser.mjs';
import {summary} from './lib/stats.mjs';
import {writeReport} from './lib/report.mjs';

const COLOURS = {ours: '#d9480f', hand: '#1971c2', three: '#2f9e44', osmesa: '#7048e8', egl: '#e8590c'};
const WIDTH = 860, HEIGHT = 480;
const M = {left: 78, right: 24, top: 70, bottom: 86};

const escape = (text) => String(text).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

// Round tick steps: 1, 2, 5 times a power of ten, about `count` of them up to max.
function ticks(max, count = 6) {
  const raw = max / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw);
  const list = [];
  for (let v = 0; v <= max + step * 1e-9; v += step) list.push(+v.toPrecision(12));
  if (list[list.length - 1] < max) list.push(list[list.length - 1] + step);
  return list;
}

function frame({title, subtitle, yLabel, yMax}) {
  const ys = ticks(yMax);
  const top = ys[ys.length - 1];
  const plotH = HEIGHT - M.top - M.bottom;
  const y = (v) => M.top + plotH * (1 - v / top);
  const parts = [
    `<rect width="${WIDTH}" height="${HEIGHT}" fill="#fff"/>`,
    `<text x="${M.left}" y="28" font-size="19" font-weight="700" fill="#212529">${escape(title)}</text>`,
    subtitle ? `<text x="${M.left}" y="50" font-size="13" fill="#495057">${escape(subtitle)}</text>` : '',
  ];
  for (const v of ys) {
    parts.push(`<line x1="${M.left}" x2="${WIDTH - M.right}" y1="${y(v)}" y2="${y(v)}" stroke="${v ? '#e9ecef' : '#868e96'}"/>`);
    parts.push(`<text x="${M.left - 8}" y="${y(v) + 4}" font-size="12" text-anchor="end" fill="#495057">${v}</text>`);
  }
  parts.push(`<text transform="translate(18 ${M.top + plotH / 2}) rotate(-90)" font-size="13" text-anchor="middle" fill="#343a40">${escape(yLabel)}</text>`);
  return {parts, y, plotH};
}

function legend(series) {
  let x = M.left;
  const out = [];
  for (const s of series) {
    out.push(`<rect x="${x}" y="${HEIGHT - 26}" width="14" height="14" fill="${s.colour}"/>`);
    out.push(`<text x="${x + 20}" y="${HEIGHT - 14}" font-size="13" fill="#343a40">${escape(s.label)}</text>`);
    x += 34 + s.label.length * 7.4;
  }
  return out;
}

// groups: [label]; series: [{label, colour}]; values[g][s]: {median, min, max} or null.
export function barChart({title, subtitle, yLabel, groups, series, values, digits = 0}) {
  const yMax = Math.max(...values.flat().filter(Boolean).map((v) => v.max)) * 1.08;
  const {parts, y} = frame({title, subtitle, yLabel, yMax});
  const plotW = WIDTH - M.left - M.right;
  const groupW = plotW / groups.length;
  const barW = Math.min(46, (groupW * 0.8) / series.length);
  groups.forEach((g, gi) => {
    const x0 = M.left + gi * groupW + (groupW - barW * series.length) / 2;
    series.forEach((s, si) => {
      const v = values[gi][si];
      if (!v) return;
      const x = x0 + si * barW;
      parts.push(`<rect x="${x + 1}" y="${y(v.median)}" width="${barW - 2}" height="${y(0) - y(v.median)}" fill="${s.colour}"/>`);
      const cx = x + barW / 2;
      parts.push(`<line x1="${cx}" x2="${cx}" y1="${y(v.min)}" y2="${y(v.max)}" stroke="#212529" stroke-width="1.3"/>`);
      parts.push(`<line x1="${cx - 5}" x2="${cx + 5}" y1="${y(v.min)}" y2="${y(v.min)}" stroke="#212529" stroke-width="1.3"/>`);
      parts.push(`<line x1="${cx - 5}" x2="${cx + 5}" y1="${y(v.max)}" y2="${y(v.max)}" stroke="#212529" stroke-width="1.3"/>`);
      parts.push(`<text x="${cx}" y="${y(v.max) - 5}" font-size="11" text-anchor="middle" fill="#212529">${v.median.toFixed(digits)}</text>`);
    });
    parts.push(`<text x="${M.left + gi * groupW + groupW / 2}" y="${HEIGHT - M.bottom + 20}" font-size="13" text-anchor="middle" fill="#343a40">${escape(g)}</text>`);
  });
  parts.push(...legend(series));
  return parts.join('\n');
}

// xs: [number]; series: [{label, colour, points: [{median, min, max} | null]}]. x is spaced evenly.
export function lineChart({title, subtitle, xLabel, yLabel, xs, xLabels = xs, series, digits = 0}) {
  const yMax = Math.max(...series.flatMap((s) => s.points.filter(Boolean).map((p) => p.max))) * 1.08;
  const {parts, y} = frame({title, subtitle, yLabel, yMax});
  const plotW = WIDTH - M.left - M.right;
  const x = (i) => M.left + 40 + (i * (plotW - 80)) / Math.max(1, xs.length - 1);
  xs.forEach((_, i) => {
    parts.push(`<line x1="${x(i)}" x2="${x(i)}" y1="${y(0)}" y2="${y(0) + 5}" stroke="#868e96"/>`);
    parts.push(`<text x="${x(i)}" y="${y(0) + 20}" font-size="12" text-anchor="middle" fill="#343a40">${escape(xLabels[i])}</text>`);
  });
  parts.push(`<text x="${M.left + plotW / 2}" y="${HEIGHT - M.bottom + 44}" font-size="13" text-anchor="middle" fill="#343a40">${escape(xLabel)}</text>`);
  for (const s of series) {
    const pts = s.points.map((p, i) => (p ? [x(i), p] : null)).filter(Boolean);
    const band = [...pts.map(([px, p]) => `${px},${y(p.max)}`), ...pts.reverse().map(([px, p]) => `${px},${y(p.min)}`)];
    pts.reverse();
    parts.push(`<polygon points="${band.join(' ')}" fill="${s.colour}" fill-opacity="0.15"/>`);
    parts.push(`<polyline points="${pts.map(([px, p]) => `${px},${y(p.median)}`).join(' ')}" fill="none" stroke="${s.colour}" stroke-width="2.5"/>`);
    for (const [px, p] of pts) parts.push(`<circle cx="${px}" cy="${y(p.median)}" r="4" fill="${s.colour}"/>`);
  }
  // Labels at the last point, nudged apart.
  const last = series.map((s) => ({s, p: s.points[s.points.length - 1]})).filter((e) => e.p).sort((a, b) => a.p.median - b.p.median);
  let prev = Infinity;
  for (const {s, p} of last) {
    let ly = y(p.median) + 4;
    if (prev - ly < 14) ly = prev - 14;
    prev = ly;
    parts.push(`<text x="${x(xs.length - 1) + 8}" y="${ly}" font-size="11" fill="${s.colour}">${p.median.toFixed(digits)}</text>`);
  }
  parts.push(...legend(series));
  return parts.join('\n');
}

// The charts of one run: [{name, file, title, svg}].
export function chartsOf(results) {
  const pages = Object.keys(results.pages);
  const pageSeries = pages.map((p) => ({label: results.pages[p].label, colour: COLOURS[p]}));
  const out = [];
  const add = (name, title, svg) => out.push({name, file: `${name}.png`, title, svg});
  const runs = `median of ${results.meta.runs} runs, bars from min to max`;
  const band = `median of ${results.meta.runs} runs, band from min to max`;

  add('first-frame', 'Time to the first complete frame', barChart({
    title: 'Time to the first complete frame (lower is better)',
    subtitle: `headless Chromium ${results.browser.version}, SwiftShader, 512x512, W07P3 · ${runs}`,
    yLabel: 'ms after navigation', groups: results.sets.map((s) => s.label), series: pageSeries,
    values: results.sets.map((s) => pages.map((p) => summary(results.firstFrame[s.name][p]))),
  }));

  const groups = [], values = [];
  for (const s of results.sets) {
    for (const part of [1, 2, 3, 4]) {
      const ft = results.frameTime[s.name];
      if (!pages.some((p) => ft[p][part])) continue;
      groups.push(`P${part} ${s.name}`);
      values.push(pages.map((p) => (ft[p][part] ? summary(ft[p][part]) : null)));
    }
  }
  add('frame-time', 'Frame time per part', barChart({
    title: 'Frame time per part (lower is better)',
    subtitle: `draw + readPixels, 512x512, level 6 sphere · ${runs}`,
    yLabel: 'ms per frame', groups, series: pageSeries, values, digits: 1,
  }));

  const s = results.subdivisions;
  add('subdivisions', 'Frame time against subdivision level', lineChart({
    title: 'Frame time against the sphere\'s subdivision level (W07P3)',
    subtitle: `${s.set} faces, 512x512 · ${band}`,
    xLabel: 'subdivision level (triangles)', yLabel: 'ms per frame', xs: s.levels,
    xLabels: s.levels.map((l) => `${l} (${(4 * 4 ** l).toLocaleString('en')})`),
    series: pages.map((p, i) => ({...pageSeries[i], points: s.levels.map((l) => summary(s[p][l]))})), digits: 1,
  }));

  const f = results.faceSize;
  add('face-size-frame', 'Frame time against face size', lineChart({
    title: 'Frame time against the cube map\'s face size (W07P3)',
    subtitle: `faces scaled from ${f.source}, 512x512 · ${band}`,
    xLabel: 'face size (pixels a side)', yLabel: 'ms per frame', xs: f.sizes, xLabels: f.sizes.map((x) => `${x}²`),
    series: pages.map((p, i) => ({...pageSeries[i], points: f.sizes.map((size) => summary(f.frame[p][size]))})), digits: 1,
  }));
  add('face-size-first-frame', 'Time to the first frame against face size', lineChart({
    title: 'Time to the first frame against the face size (W07P3)',
    subtitle: `faces scaled from ${f.source} · ${band}`,
    xLabel: 'face size (pixels a side)', yLabel: 'ms after navigation', xs: f.sizes, xLabels: f.sizes.map((x) => `${x}²`),
    series: pages.map((p, i) => ({...pageSeries[i], points: f.sizes.map((size) => summary(f.first[p][size]))})),
  }));

  const n = results.native;
  const nGroups = [], nValues = [];
  for (const size of n.sizes) {
    for (const part of n.parts) {
      nGroups.push(`P${part} ${size}²`);
      nValues.push(n.backends.map((b) => summary(n.frames[b][size][part].finish)));
    }
  }
  const backendSeries = n.backends.map((b) => ({label: b === 'egl' ? 'EGL surfaceless (llvmpipe)' : 'OSMesa (llvmpipe)', colour: COLOURS[b]}));
  add('native', 'Headless renderer: ms per warm frame', barChart({
    title: 'Headless renderer: ms per warm frame (lower is better)',
    subtitle: `envmap-bench, draw + glFinish inside one process · ${runs}`,
    yLabel: 'ms per frame', groups: nGroups, series: backendSeries, values: nValues, digits: 1,
  }));
  const sets = Object.keys(n.startup);
  add('native-startup', 'Headless renderer: start-up to the first PNG', barChart({
    title: 'Headless renderer: start-up to the first PNG (lower is better)',
    subtitle: `wall time of envmap-render --part 3 --size 512x512 · ${runs}`,
    yLabel: 'ms', groups: sets.map((set) => results.sets.find((x) => x.name === set)?.label ?? set), series: backendSeries,
    values: sets.map((set) => n.backends.map((b) => summary(n.startup[set][b]))),
  }));
  return out;
}

// Writes each chart as OUT_DIR/NAME.png; returns [{name, file, title}].
export async function drawCharts(results, outDir) {
  mkdirSync(outDir, {recursive: true});
  const charts = chartsOf(results);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({viewport: {width: WIDTH, height: HEIGHT}, deviceScaleFactor: 1});
    for (const c of charts) {
      await page.setContent(`<!doctype html><html><body style="margin:0;font-family:DejaVu Sans,Arial,sans-serif">` +
                            `<svg id="chart" xmlns="http://www.w3.org/2000/svg" width="${WIDTH}" height="${HEIGHT}" ` +
                            `font-family="DejaVu Sans, Arial, sans-serif">${c.svg}</svg></body></html>`);
      await page.locator('#chart').screenshot({path: path.join(outDir, c.file)});
    }
  } finally {
    await browser.close();
  }
  return charts.map(({name, file, title}) => ({name, file, title}));
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const here = path.dirname(fileURLToPath(import.meta.url));
  const input = process.argv[2] || path.join(here, 'results.json');
  const outDir = process.argv[3] || path.join(path.dirname(input), 'charts');
  const results = JSON.parse(readFileSync(input, 'utf8'));
  const charts = await drawCharts(results, outDir);
  writeFileSync(path.join(path.dirname(input), 'RESULTS.md'), writeReport(results, charts).markdown);
  console.log(`wrote ${charts.length} charts to ${outDir} and RESULTS.md beside ${input}`);
}
