// The byte budget of the course page's first frame (run through run.mjs, like page.test.mjs):
// gzip -9 of the code that had finished loading when the page first set data-state="ready" (JS,
// wasm, CSS, shaders; textures and the HTML document aside), and of the HTML document on its own.
// See first-frame-bytes.mjs. Measured for the default page and for the benchmark's view.
import assert from 'node:assert/strict';
import {readFileSync} from 'node:fs';
import {after, before, describe, test} from 'node:test';

import {launch} from './browser.mjs';
import {CODE_TARGET, HTML_TARGET, firstFrameBytes} from './first-frame-bytes.mjs';
import {exportsOf, importsOf, readNames} from '../../web/names.mjs';
import {serve} from '../../web/serve.mjs';

// A ratchet: issue 25's target of 30 KB is met (30,581 B, the three views alike), and
// then 29 KB (29,155 B); next is 25 KB. Each lowering towards it is a commit.
const CODE_CEILING_KB = 29;
const CODE_CEILING = CODE_CEILING_KB * 1024;

const SITE = process.env.ENVMAP_WEB_SITE;
const TIMEOUT = 90_000;  // SwiftShader on a busy 2-core machine
const VIEWS = {
  'the default page': '',
  // bench/run.mjs's pageUrl() for our page with its own sky (the first-frame and code figures).
  "the benchmark's view": '?part=3&animate=0&size=512x512&eye=0,0,3&subdivisions=6',
  // bench/run.mjs's view of the 1024² set: a folder given, found by the page's probe.
  "the benchmark's view of a folder": '?part=3&animate=0&size=512x512&eye=0,0,3&subdivisions=6&cubemap=textures/debug',
};

let server, browser;
before(async () => {
  server = await serve({'/': SITE}, {lifetimeMs: 10 * 60_000});  // closes itself should after() never run
  browser = await launch();
});
after(async () => {
  await browser?.close();
  await server?.close();
});

const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KB`;
const against = (bytes, limit, name) =>
  `${name} ${kb(limit)}: ${bytes <= limit ? 'met' : `over by ${kb(bytes - limit)}`}`;

for (const [view, query] of Object.entries(VIEWS)) {
  describe(`first frame of ${view} (/${query})`, {timeout: 3 * TIMEOUT}, () => {
    let measured;
    before(async () => {
      measured = await firstFrameBytes(browser, server.url + query, {site: SITE, timeoutMs: TIMEOUT});
    });

    test('something was measured: a .wasm and a .js, nothing from textures/ nor an image', () => {
      const paths = measured.files.map((f) => f.path);
      assert.ok(paths.some((p) => p.endsWith('.wasm')), `no .wasm among ${paths.join(', ')}`);
      assert.ok(paths.some((p) => p.endsWith('.js')), `no .js among ${paths.join(', ')}`);
      assert.deepEqual(paths.filter((p) => p.startsWith('/textures/') || /\.(png|jpe?g|hdr)$/i.test(p)), []);
      assert.ok(!paths.some((p) => /\/(index\.html)?$/.test(p)), 'the HTML document is budgeted on its own');
    });

    // web/split.mjs: what no first frame runs is envmap-later.wasm (web/later-functions.txt). Were
    // the first frame to call one of its functions, the page would fetch it before "ready".
    test('envmap-later.wasm is not loaded before the first frame', () => {
      assert.ok(!measured.files.some((f) => f.path === '/envmap-later.wasm'),
                'envmap-later.wasm came in before the first frame: a function the first frame runs is in ' +
                'web/later-functions.txt (node bench/floor.mjs --write makes the list again)');
    });

    test(`the code before the first frame is at most ${CODE_CEILING_KB} KB gzip (target ${kb(CODE_TARGET)})`, (t) => {
      t.diagnostic(`code before the first frame of ${view}, gzip -9:`);
      for (const f of measured.files)
        t.diagnostic(`  ${f.path.padEnd(28)} ${String(f.raw).padStart(8)} raw ${String(f.gzip).padStart(7)} gzip`);
      t.diagnostic(`  ${'total'.padEnd(28)} ${String(measured.code).padStart(20)} gzip = ${kb(measured.code)}; ` +
                   `${against(measured.code, CODE_CEILING, 'ceiling')}; ${against(measured.code, CODE_TARGET, 'target')}`);
      assert.ok(measured.code <= CODE_CEILING, `${kb(measured.code)} of code before the first frame, over the ` +
                `${CODE_CEILING_KB} KB ceiling: ${measured.files.map((f) => `${f.path} ${f.gzip}`).join(', ')}`);
    });

    test(`the HTML document is at most ${kb(HTML_TARGET)} gzip`, (t) => {
      t.diagnostic(`index.html ${measured.html} gzip = ${kb(measured.html)}; ${against(measured.html, HTML_TARGET, 'target')}`);
      assert.ok(measured.html <= HTML_TARGET, `index.html is ${kb(measured.html)} gzip, over ${kb(HTML_TARGET)}`);
    });
  });
}

// web/split.mjs: envmap-later.wasm reaches envmap.wasm's functions without exports of wasm-split's
// (which were 0.6 KB of the first frame): by copies of its own, the glue, or the table's slots.
// So envmap.wasm exports the functions the glue calls and the C library's, and no others.
describe('the two modules of envmap.wasm', () => {
  const read = (file) => readFileSync(`${SITE}/${file}`);
  test('envmap-later.wasm imports no function from envmap.wasm\'s exports', () => {
    const imports = importsOf(read('envmap-later.wasm'));
    assert.deepEqual(imports.filter((i) => i.module === 'primary' && i.kind === 0).map((i) => i.field), []);
    assert.ok(imports.some((i) => i.module === 'slot'), 'no slot imports: is this web/split.mjs\'s output?');
  });
  test('envmap.wasm exports only the page\'s functions and the C library\'s', () => {
    // split.mjs's table of short names (build/web/names.json, beside the site) holds the page's.
    const page = new Set(Object.values(readNames(`${SITE}/../names.json`)));
    const library = ['malloc', 'free', '_initialize', 'stackSave', 'stackRestore', 'stackAlloc'];
    const functions = exportsOf(read('envmap.wasm')).filter((e) => e.kind === 0).map((e) => e.name);
    assert.deepEqual(functions.filter((f) => !page.has(f) && !library.includes(f)), []);
    assert.ok(functions.length > 40, `only ${functions.length} exported functions: the page calls more`);
  });
});
