// The byte budget of the course page's first frame, shared by tests/web/budget.test.mjs and the
// benchmark (bench/run.mjs):
// - code before the first frame: every resource other than the HTML document that had finished
//   loading (PerformanceResourceTiming responseEnd) when document.body.dataset.state first became
//   "ready", images aside (anything under textures/, and .png .jpg .jpeg .hdr files); JS, wasm,
//   CSS and shaders. A resource still loading then, or asked for later, does not count.
// - the HTML document (index.html), budgeted on its own.
// Each file counts once, as its bytes on disk in the site folder (as served) under gzip -9.
import {readFileSync} from 'node:fs';
import path from 'node:path';
import {gzipSync} from 'node:zlib';

export const CODE_TARGET = 30 * 1024;  // issue 25's targets, gzip bytes (this round's; 25 KB after it)
export const HTML_TARGET = 8 * 1024;

const IMAGE = /(^\/textures\/)|\.(png|jpe?g|hdr)$/i;

// Runs in the page before its scripts (addInitScript): notes performance.now() when data-state
// first becomes "ready" (or the page's error), with room for every resource timing entry.
export function readyClock() {
  performance.setResourceTimingBufferSize(100000);
  const clock = (window.__firstFrameBytes = {});
  const observer = new MutationObserver(() => {
    const state = document.body && document.body.dataset.state;
    if (state === 'ready') clock.ready = performance.now(), observer.disconnect();
    else if (state === 'error') clock.error = (document.getElementById('alert') || document.body).textContent.trim() || 'error';
  });
  observer.observe(document, {subtree: true, attributes: true, attributeFilter: ['data-state']});
}

const gzipOf = (file) => {
  const bytes = readFileSync(file);
  return {raw: bytes.length, gzip: gzipSync(bytes, {level: 9}).length};
};

// From resource timing entries [{name: URL pathname, start, end}] and the time of "ready" (ms since
// navigation start): {files: [{path, gzip, raw}] (largest first), code (their gzip total), html}.
export function bytesBefore(resources, ready, site) {
  const root = path.resolve(site);
  const paths = new Set(resources.filter((r) => r.start <= ready && r.end > 0 && r.end <= ready).map((r) => r.name));
  const files = [];
  for (const name of paths) {
    if (IMAGE.test(name)) continue;
    const file = path.join(root, decodeURIComponent(name).replace(/\/$/, '/index.html'));
    if (!file.startsWith(root + path.sep)) throw new Error(`first-frame bytes: ${name} is not in ${root}`);
    if (file === path.join(root, 'index.html')) continue;
    files.push({path: name, ...gzipOf(file)});
  }
  files.sort((a, b) => b.gzip - a.gzip || a.path.localeCompare(b.path));
  return {files, code: files.reduce((total, f) => total + f.gzip, 0), html: gzipOf(path.join(root, 'index.html')).gzip};
}

// page: a playwright page whose context had readyClock as an init script before it navigated to
// the site. Waits for "ready" and measures (same-origin resources only).
export async function measureFirstFrame(page, {site, timeoutMs = 90_000} = {}) {
  await page.waitForFunction(() => window.__firstFrameBytes.ready !== undefined || window.__firstFrameBytes.error,
                             null, {timeout: timeoutMs});
  const {ready, error, resources} = await page.evaluate(() => ({
    ...window.__firstFrameBytes,
    resources: performance.getEntriesByType('resource').filter((r) => new URL(r.name).origin === location.origin)
      .map((r) => ({name: new URL(r.name).pathname, start: r.startTime, end: r.responseEnd})),
  }));
  if (error) throw new Error(`${page.url()}: the page failed before its first frame: ${error}`);
  return bytesBefore(resources, ready, site);
}

// Opens url in a fresh context (empty cache) of browser, measures, and closes it.
export async function firstFrameBytes(browser, url, {site, timeoutMs} = {}) {
  const context = await browser.newContext({viewport: {width: 1280, height: 800}, deviceScaleFactor: 1});
  try {
    await context.addInitScript(readyClock);
    const page = await context.newPage();
    await page.goto(url);
    return await measureFirstFrame(page, {site, timeoutMs});
  } finally {
    await context.close();
  }
}
