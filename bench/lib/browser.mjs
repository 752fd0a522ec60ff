// Measurements in headless Chromium (SwiftShader), the same for our page and the peers:
// - first frame: navigation start (performance.timeOrigin) to the first complete frame. Every page
//   sets document.body.dataset.state = "ready" right after its first complete draw; an observer
//   installed before any page script runs then reads one pixel back (readPixels waits until the
//   GPU has finished the frame) and notes the time.
// - frame time: draw + 1x1 readPixels, on demand, repeated; the peers expose window.bench, and our
//   page window.envmap (setPart, setSubdivisions, draw: a draw of the current frame).
// - code bytes: every response body the page receives, textures aside, raw and gzip -9.
// - code before the first frame: what had finished loading when data-state became "ready", textures
//   and the HTML document aside, gzip -9 (tests/web/first-frame-bytes.mjs, as budget.test.mjs counts it).
import {gzipSync} from 'node:zlib';
import {chromium} from 'playwright-core';

import {CODE_TARGET, HTML_TARGET, bytesBefore} from '../../tests/web/first-frame-bytes.mjs';

export const CHROMIUM = process.env.ENVMAP_CHROMIUM || '/usr/bin/chromium';
export const FLAGS = [
  '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
  '--no-first-run',
  // Every load compiles its shaders again, as on a first visit (no program cache across loads).
  '--disable-gpu-program-cache', '--disable-gpu-shader-disk-cache',
];

// Runs in every page before its own scripts.
function instrument() {
  performance.setResourceTimingBufferSize(100000);  // every resource, for the code before the first frame
  const B = (window.__bench = {});
  const observer = new MutationObserver(() => {
    const state = document.body && document.body.dataset.state;
    if (state === 'ready' && B.firstFrame === undefined) {
      B.ready = performance.now();
      const gl = document.querySelector('canvas').getContext('webgl2');
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      B.firstFrame = performance.now();
      observer.disconnect();
    } else if (state === 'error') {
      B.error = (document.getElementById('alert') || document.body).textContent.trim() || 'error';
    }
  });
  observer.observe(document, {subtree: true, attributes: true, attributeFilter: ['data-state']});
}

// In the page: one draw-on-demand interface for all three pages.
function adapterSource() {
  return `(() => {
    if (window.bench) return window.bench;
    const E = window.envmap;
    return {
      gl: document.querySelector('canvas').getContext('webgl2'),
      setPart: (part) => E.setPart(part),
      setSubdivisions: (level) => E.setSubdivisions(level),
      draw: () => E.draw(),
    };
  })()`;
}

// programCache: keep Chromium's GPU program cache (shaders compiled by an earlier load are reused).
export function launchBrowser({programCache = false} = {}) {
  const args = programCache ? FLAGS.filter((flag) => !flag.includes('-cache')) : FLAGS;
  return chromium.launch({executablePath: CHROMIUM, headless: true, args});
}

async function newPage(browser, initScripts = []) {
  const context = await browser.newContext({viewport: {width: 1280, height: 900}, deviceScaleFactor: 1});
  await context.addInitScript(instrument);
  for (const script of initScripts) await context.addInitScript(script);
  const page = await context.newPage();
  return {context, page};
}

// Loads url in a fresh context (empty cache) and waits for the first complete frame.
// Returns {firstFrame, ready, marks, resources} (times in ms since navigation start) and the page,
// still open, for frame timing; call close() when done.
// initScripts: more functions to run in the page before its scripts (bench/profile.mjs).
// network: {throughput (bytes/s), latency (ms)}, a student's network emulated through CDP's
// Network.emulateNetworkConditions (download and upload both limited to `throughput`).
export async function loadPage(browser, url, {timeoutMs = 90000, onResponse, initScripts, network} = {}) {
  const {context, page} = await newPage(browser, initScripts);
  if (network) {
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.emulateNetworkConditions', {offline: false, latency: network.latency,
                   downloadThroughput: network.throughput, uploadThroughput: network.throughput});
  }
  if (onResponse) page.on('response', onResponse);
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => message.type() === 'error' && errors.push(`console: ${message.text()}`));
  await page.goto(url, {waitUntil: 'commit', timeout: timeoutMs});
  try {
    await page.waitForFunction(() => window.__bench && (window.__bench.firstFrame !== undefined || window.__bench.error),
                               null, {timeout: timeoutMs, polling: 100});
  } catch (error) {
    await context.close();
    throw new Error(`${url}: no first frame (${errors.join('; ') || error.message})`);
  }
  const info = await page.evaluate(() => ({
    firstFrame: window.__bench.firstFrame,
    ready: window.__bench.ready,
    error: window.__bench.error,
    marks: Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name, m.startTime])),
    resources: performance.getEntriesByType('resource').map((r) => ({
      name: new URL(r.name).pathname, start: r.startTime, end: r.responseEnd,
    })),
  }));
  if (info.error) {
    await context.close();
    throw new Error(`${url}: the page failed: ${info.error}`);
  }
  return {...info, page, close: () => context.close()};
}

// Frame times (ms) of draw + readPixels(1x1), for each part: {part: [ms, ...]}.
export async function frameTimes(page, {parts, frames, warmup = 3, subdivisions}) {
  return page.evaluate(`(() => {
    const A = ${adapterSource()};
    const gl = A.gl, pixel = new Uint8Array(4);
    const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    if (${subdivisions ?? 'undefined'} !== undefined) A.setSubdivisions(${subdivisions ?? 0});
    const out = {};
    for (const part of ${JSON.stringify(parts)}) {
      A.setPart(part);
      for (let i = 0; i < ${warmup}; ++i) A.draw(), sync();
      const times = [];
      for (let i = 0; i < ${frames}; ++i) {
        const t0 = performance.now();
        A.draw();
        sync();
        times.push(performance.now() - t0);
      }
      out[part] = times;
    }
    return out;
  })()`);
}

// The WebGL renderer string (SwiftShader's version) and the browser's version.
export async function describeBrowser(browser, url) {
  const loaded = await loadPage(browser, url);
  const renderer = await loaded.page.evaluate(() => {
    const gl = document.querySelector('canvas').getContext('webgl2');
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  await loaded.close();
  return {version: browser.version(), webgl: renderer};
}

// Every body the page gets, textures (images) aside: [{path, raw, gzip}] and the totals.
export async function codeBytes(browser, url) {
  const bodies = [];
  const onResponse = (response) => {
    const request = response.request();
    if (request.method() !== 'GET' || response.status() !== 200) return;
    const type = response.headers()['content-type'] || '';
    if (type.startsWith('image/')) return;
    bodies.push(response.body().then((body) => ({path: new URL(response.url()).pathname, body}), () => null));
  };
  const loaded = await loadPage(browser, url, {onResponse});
  // Whatever the page still fetches after its first frame (e.g. shader text for display) counts too.
  await loaded.page.waitForLoadState('networkidle').catch(() => {});
  await loaded.close();
  const files = (await Promise.all(bodies)).filter(Boolean).map(({path, body}) => ({
    path, raw: body.length, gzip: gzipSync(body, {level: 9}).length,
  }));
  files.sort((a, b) => b.gzip - a.gzip);
  const total = files.reduce((t, f) => ({raw: t.raw + f.raw, gzip: t.gzip + f.gzip}), {raw: 0, gzip: 0});
  return {files, ...total};
}

// The code before the first frame of one load of url, from the site folder's files: {files: [{path,
// raw, gzip}], code (gzip total), html (index.html's gzip), targets: {code, html}}.
export async function firstFrameCode(browser, url, site) {
  const loaded = await loadPage(browser, url);
  await loaded.close();
  return {...bytesBefore(loaded.resources, loaded.ready, site), targets: {code: CODE_TARGET, html: HTML_TARGET}};
}
