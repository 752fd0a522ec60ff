// Prints the size of the course page's code, raw and gzipped (each file on its own, as a server
// sends it): html, css, js, wasm and shaders, textures excluded. What the page loads only when asked
// for or after the first frame (the controls, the listings' shader files, the shader editor, the
// picture check) is counted apart. tests/web/budget.test.mjs counts what the first frame loads, in the browser.
//   node web/size-report.mjs [SITE]      (default build/web/site)
import {readdirSync, readFileSync, statSync} from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {gzipSync} from 'node:zlib';

const here = path.dirname(fileURLToPath(import.meta.url));
const site = process.argv[2] || path.join(here, '..', 'build', 'web', 'site');
const CODE = /\.(html|css|js|mjs|wasm|vert|frag|wgsl)$/;
const TARGET_KB = 30, HTML_TARGET_KB = 8;  // issue 25's: the first frame's code, and the HTML on its own

function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const full = path.join(dir, name);
    if (statSync(full).isDirectory()) return name === 'textures' ? [] : files(full);
    return CODE.test(name) ? [full] : [];
  });
}

const rows = files(site).map((file) => {
  const bytes = readFileSync(file);
  return {name: path.relative(site, file), raw: bytes.length, gzip: gzipSync(bytes, {level: 9}).length};
}).sort((a, b) => b.gzip - a.gzip);
if (!rows.length) {
  console.error(`size-report: no page in ${site} (cmake --preset web && cmake --build --preset web)`);
  process.exit(1);
}
const ON_DEMAND = new Set(['controls.js', 'shaders/envmap.vert', 'shaders/envmap.frag', 'shaders/prefilter.frag', 'editor.js', 'check.js', 'environment.js', 'envmap-environment.js', 'envmap-environment.wasm', 'webgpu.js', 'side-by-side.js',
                           'shaders/envmap.wgsl', 'shaders/prefilter.wgsl', 'constants.js', 'download.js', 'envmap-later.wasm',
                           'shaders/mistakes.frag', 'shaders/mistakes.wgsl', 'later.css', ...[1, 2, 3, 4].flatMap((n) => [`shaders/lab/part${n}.frag`, `shaders/lab/part${n}.wgsl`])]);
// The shaders' first-frame copies, one file per part (shaders/first/PART/envmap.glsl): the first frame loads
// its part's, the page's own (index.html's "part") unless the address says another.
const pagePart = /"part":(\d+)/.exec(readFileSync(path.join(site, 'index.html'), 'utf8'))?.[1];
const otherPart = (name) => /^shaders\/first\/\d+\//.test(name) && !name.startsWith(`shaders/first/${pagePart}/`);
const kb = (n) => (n / 1024).toFixed(1).padStart(6);
const sum = (list) => list.reduce((total, row) => ({raw: total.raw + row.raw, gzip: total.gzip + row.gzip}), {raw: 0, gzip: 0});
const later = rows.filter((row) => ON_DEMAND.has(row.name));
const others = rows.filter((row) => otherPart(row.name));
const first = rows.filter((row) => !ON_DEMAND.has(row.name) && !otherPart(row.name));
console.log('file                      raw KB  gzip KB');
for (const row of first) console.log(`${row.name.padEnd(24)} ${kb(row.raw)}   ${kb(row.gzip)}`);
if (later.length) {
  console.log('loaded after the first frame, or only when asked for:');
  for (const row of later) console.log(`${row.name.padEnd(24)} ${kb(row.raw)}   ${kb(row.gzip)}`);
  const extra = sum(later);
  console.log(`${'on demand, together'.padEnd(24)} ${kb(extra.raw)}   ${kb(extra.gzip)}`);
}
if (others.length) {
  console.log(`in place of shaders/first/${pagePart}/, where the address asks for another part:`);
  for (const row of others) console.log(`${row.name.padEnd(24)} ${kb(row.raw)}   ${kb(row.gzip)}`);
}
const html = first.filter((row) => row.name === 'index.html'), code = sum(first.filter((row) => row.name !== 'index.html'));
const verdict = (bytes, target) => `target: at most ${target} KB gzip: ${bytes <= target * 1024 ? 'met' : 'MISSED'}`;
console.log(`${'first frame, code'.padEnd(24)} ${kb(code.raw)}   ${kb(code.gzip)}   (${verdict(code.gzip, TARGET_KB)})`);
if (html.length) console.log(`${'first frame, HTML'.padEnd(24)} ${kb(html[0].raw)}   ${kb(html[0].gzip)}   (${verdict(html[0].gzip, HTML_TARGET_KB)})`);
