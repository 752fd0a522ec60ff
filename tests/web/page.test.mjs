// The course page in headless Chromium (run through run.mjs, which checks the prerequisites).
//
// - For each part, the page's render of a view fixed by URL parameters matches envmap-render and
//   the CPU reference at >= 40 dB away from silhouettes, through every folder layout (the course's
//   upside-down cm_* files included).
// - Loading: all six faces are requested at once, nothing is drawn before all six are in, progress
//   shows "k / 6 faces", and "ready" follows the first frame.
// - Errors: a 404 face, a corrupt face, faces of mixed sizes, a face that is not square, file://,
//   no WebGL2, bad URL values; messages name the file and the problem, and are text, not HTML.
// - The course layout, and the controls: part buttons and keys, the cube-map menu, drag and wheel.
// - Hardening: texture limits from the file headers before anything is decoded (the core's caps,
//   the device's limits, the memory budget); a lost WebGL context comes back by itself with the
//   same picture; cubemap=/normalmap= only inside the site; no parameter reaches the DOM as markup;
//   a shader the driver cannot compile shows its log on the page and in the console.
//
// ENVMAP_WEB_TEST_OUT=DIR keeps the renders, references, masks and screenshots there.
import assert from 'node:assert/strict';
import {execFileSync, spawnSync} from 'node:child_process';
import {copyFileSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, unlinkSync, writeFileSync} from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {pathToFileURL} from 'node:url';
import {gunzipSync} from 'node:zlib';
import {after, before, describe, test} from 'node:test';

import {launch} from './browser.mjs';
import {serve} from '../../web/serve.mjs';

const SITE = process.env.ENVMAP_WEB_SITE;
const RENDER = process.env.ENVMAP_RENDER_EXE;
// A box room off the sphere's centre (its centre is 0.5,0.5,-0.25) and a probe 0.40 from the origin
// and 0.35 from that centre: tests/render/room_render_test.cpp's.
const ROOM = '-3,-2,-4,4,3,3.5', PROBE = '0.3,0.25,-0.1';
const TOOL = process.env.ENVMAP_WEB_TOOL;
const MIN_PSNR = 40;
const FACE_SIZE = 16;
const TIMEOUT = 90_000;  // SwiftShader on a busy 2-core machine: a page can take several seconds
// The test servers (loopback, any free port) close themselves after this, should the suite never get
// to its after(): longer than ctest lets the whole suite run (600 s).
const SERVER_LIFETIME = 20 * 60_000;

let data, out, server, base, browser;

const tool = (...args) => execFileSync(TOOL, args, {encoding: 'utf8'});
const FACES = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'];

// Only the start of a PNG, up to its IHDR chunk (CRC left zero): a header that claims a size.
function pngHeader(width, height) {
  const bytes = Buffer.alloc(33);
  Buffer.from('89504e470d0a1a0a0000000d49484452', 'hex').copy(bytes);
  bytes.writeUInt32BE(width, 16);
  bytes.writeUInt32BE(height, 20);
  bytes[24] = 8, bytes[25] = 6;  // 8-bit RGBA
  return bytes;
}
// Only the start of a baseline JPEG: SOI, a JFIF APP0 segment (to be skipped) and SOF0.
function jpegHeader(width, height) {
  const bytes = Buffer.from('ffd8ffe000104a46494600010100000100010000ffc0001108000000000301220002110103110100', 'hex');
  bytes.writeUInt16BE(height, 25);
  bytes.writeUInt16BE(width, 27);
  return bytes;
}
function writeFaces(folder, extension, bytes) {
  mkdirSync(path.join(data, folder));
  for (const face of FACES) writeFileSync(path.join(data, folder, face + extension), bytes);
}

before(async () => {
  data = mkdtempSync(path.join(os.tmpdir(), 'envmap-web-'));
  out = process.env.ENVMAP_WEB_TEST_OUT || path.join(data, 'out');
  mkdirSync(out, {recursive: true});
  // A random 16x16 cube map in each of the four layouts, and a random normal map.
  for (let layout = 0; layout < 4; ++layout)
    tool('cubemap', '--out', path.join(data, `random-${layout}`), '--layout', `${layout}`,
         '--face-size', `${FACE_SIZE}`, '--seed', `${100 + layout}`);
  tool('normalmap', '--out', path.join(data, 'normal.png'), '--seed', '7');
  // For roughness against the GGX integral: 64x64 faces (16 are too coarse for a lobe of r = 0.25,
  // as the native render tests found), 8-bit and HDR.
  tool('cubemap', '--out', path.join(data, 'glossy-64'), '--layout', '0', '--face-size', '64', '--seed', '601');
  tool('cubemap', '--out', path.join(data, 'glossy-64-hdr'), '--layout', '0', '--face-size', '64', '--seed', '602', '--hdr', 'on');
  // Broken cube maps.
  tool('cubemap', '--out', path.join(data, 'missing'), '--layout', '0', '--face-size', '16', '--seed', '1');
  unlinkSync(path.join(data, 'missing', 'negy.png'));
  tool('cubemap', '--out', path.join(data, 'corrupt'), '--layout', '0', '--face-size', '16', '--seed', '1');
  writeFileSync(path.join(data, 'corrupt', 'negz.png'), Buffer.from('\x89PNG\r\n\x1a\nthis is not the rest of a PNG', 'latin1'));
  // Half a download: a real face cut in the middle of its pixel data.
  tool('cubemap', '--out', path.join(data, 'half'), '--layout', '0', '--face-size', '64', '--seed', '3');
  const whole = readFileSync(path.join(data, 'half', 'posy.png'));
  writeFileSync(path.join(data, 'half', 'posy.png'), whole.subarray(0, whole.length >> 1));
  tool('cubemap', '--out', path.join(data, 'mixed'), '--layout', '0', '--face-size', '16', '--seed', '1',
       '--face', '3:8x8');
  tool('cubemap', '--out', path.join(data, 'oblong'), '--layout', '1', '--face-size', '16', '--seed', '1',
       '--face', '2:16x12');
  tool('cubemap', '--out', path.join(data, 'gif'), '--layout', '0', '--face-size', '16', '--seed', '1');
  writeFileSync(path.join(data, 'gif', 'posz.png'), Buffer.from('474946383961010001000000002c00000000010001000002003b', 'hex'));
  // Headers that claim more than the page may take: over the core's 8192 cap (PNG and JPEG), over
  // the 512 MiB budget alone (6000^2 faces), and just under it alone but over it with the default
  // 512x256 normal map (4728^2 faces: 511.6 MiB + 0.5 MiB).
  writeFaces('huge-png', '.png', pngHeader(9000, 9000));
  writeFaces('huge-jpeg', '.jpg', jpegHeader(10000, 10000));
  writeFaces('over-budget', '.png', pngHeader(6000, 6000));
  writeFaces('budget', '.png', pngHeader(4728, 4728));
  writeFileSync(path.join(data, 'huge-normal.png'), pngHeader(9000, 9000));
  // One file as the whole environment: crosses and strips of the random cube maps (seed 100 + i),
  // panoramas of a smooth function, a constant HDR world (L = 1), and bad ones.
  const environment = (name, ...args) => tool('environment', '--out', path.join(data, name), ...args);
  ['hcross', 'vcross', 'hstrip', 'vstrip'].forEach((kind, i) =>
    environment(`${kind}.png`, '--kind', kind, '--face-size', `${FACE_SIZE}`, '--seed', `${100 + i}`));
  tool('cubemap', '--out', path.join(data, 'random-hdr'), '--layout', '3', '--face-size', `${FACE_SIZE}`,
       '--seed', '103', '--hdr', 'on');
  environment('hcross.hdr', '--kind', 'hcross', '--face-size', `${FACE_SIZE}`, '--seed', '100', '--hdr', 'on');
  environment('panorama.png', '--kind', 'panorama', '--face-size', '32', '--seed', '1');
  environment('panorama.hdr', '--kind', 'panorama', '--face-size', '32', '--seed', '1', '--hdr', 'on');
  environment('constant.hdr', '--kind', 'hstrip', '--face-size', '8', '--seed', '1', '--hdr', 'on', '--value', '1');
  environment('large.hdr', '--kind', 'panorama', '--face-size', '512', '--seed', '1', '--hdr', 'on');  // 1.8 MB
  const rle = readFileSync(path.join(data, 'panorama.hdr'));
  writeFileSync(path.join(data, 'truncated.hdr'), rle.subarray(0, Math.floor(rle.length * 0.9)));
  execFileSync('convert', ['-size', '50x20', 'xc:#336699', path.join(data, 'oblong.png')]);
  writeFileSync(path.join(data, 'notes.txt'), 'not a picture');
  server = await serve({'/': SITE, '/test-data/': data}, {lifetimeMs: SERVER_LIFETIME});
  base = server.url;
  browser = await launch();
});

after(async () => {
  await browser?.close();
  await server?.close();
  if (!process.env.ENVMAP_WEB_TEST_OUT) rmSync(data, {recursive: true, force: true});
});

// Opens the page with a query and waits until it is ready or failed. `setup(page)` runs first
// (routes, init scripts). Collects the URLs it requested.
async function open(query = '', {viewport = {width: 1280, height: 800}, setup, wait = true, in: chosen} = {}) {
  const page = await (chosen ?? browser).newPage({viewport, deviceScaleFactor: 1});
  page.requested = [];
  page.foreign = [];  // requests to any other origin: there must be none
  page.on('request', (request) => {
    const url = new URL(request.url());
    if (url.origin === new URL(base).origin) page.requested.push(url.pathname);
    else if (url.protocol !== 'data:') page.foreign.push(url.href);
  });
  page.errors = [];
  page.on('pageerror', (error) => page.errors.push(error.message));
  page.console = [];
  page.on('console', (message) => message.type() === 'error' && page.console.push(message.text()));
  page.dialogs = [];
  page.on('dialog', (dialog) => (page.dialogs.push(dialog.message()), dialog.dismiss()));
  if (setup) await setup(page);
  await page.goto(base + query);
  if (wait) await settled(page);
  return page;
}

// Settled: failed, or drawn with the controls in (web/controls.js comes in after the first frame).
async function settled(page) {
  await page.waitForFunction(() => document.body.dataset.state !== 'loading' &&
                                   (document.body.dataset.state !== 'ready' || document.body.dataset.controls === 'ready'),
                             null, {timeout: TIMEOUT});
  return page.evaluate(() => document.body.dataset.state);
}

const state = (page) => page.evaluate(() => document.body.dataset.state);
const alertText = (page) => page.evaluate(() => {
  const alert = document.querySelector('[role=alert]');
  return alert && !alert.hidden ? alert.textContent : '';
});

// A part 6 view with its controls in, and its shader open in the editor: the page, the files'
// picture and the editor's text.
async function openPartSixEditor(query, options) {
  const page = await open(query, options);
  assert.equal(await state(page), 'ready', await alertText(page));
  await page.waitForFunction(() => document.body.dataset.controls === 'ready', null, {timeout: TIMEOUT});
  const files = await snapshot(page);
  await page.locator('#part6 summary').click();
  await page.locator('#part6 button', {hasText: 'Edit'}).click();
  await page.locator('#part6 .cm-editor').waitFor({timeout: TIMEOUT});
  return {page, files, original: await page.evaluate(() => window.envmap.editor.text())};
}

// The current frame, read back from GL by the page, as PNG bytes (null before it can draw).
async function snapshot(page) {
  const url = await page.evaluate(() => window.envmap && window.envmap.snapshot());
  return url && Buffer.from(url.slice(url.indexOf(',') + 1), 'base64');
}

describe('renders match the native renderer and the CPU reference', {timeout: 10 * TIMEOUT}, () => {
  // Each part through another layout (part 4 through the course's cm_* files), from the oblique
  // view of the brief, and part 4 once more from below.
  const views = [
    {part: 1, layout: 0, eye: '1.6,0.9,2.2'},
    {part: 2, layout: 1, eye: '1.6,0.9,2.2'},
    {part: 3, layout: 2, eye: '1.6,0.9,2.2'},
    {part: 4, layout: 3, eye: '1.6,0.9,2.2'},
    {part: 4, layout: 3, eye: '-1.2,-2.1,-1.9', fovy: '50'},
    // Part 5, the glass ball, with and without Fresnel and dispersion, from two sides.
    {part: 5, layout: 0, eye: '1.6,0.9,2.2'},
    {part: 5, layout: 1, eye: '-1.2,-2.1,-1.9', fovy: '50', ior: '1.33', fresnel: 'off'},
    {part: 5, layout: 3, eye: '0.4,1.1,2.6', ior: '1.7', dispersion: '0.05'},
    // Part 3 with a roughness: against the brute-force GGX integral (envmap-web-tool compare
    // draws it at every other pixel, so a smaller share of the picture is compared).
    {part: 3, layout: 0, eye: '1.6,0.9,2.2', roughness: '0.5'},
    // Settings the CPU reference leaves to the native renderer (the glass's prefiltered lookups and
    // mipmaps): the page against envmap-render alone.
    {part: 5, layout: 2, eye: '1.6,0.9,2.2', roughness: '0.25', nativeOnly: true},
    {part: 3, layout: 0, eye: '0,0.6,7.5', mipmaps: 'on', nativeOnly: true},
    // Part 6, the environment as light: the default material (diffuse light from the faces read back
    // and projected, the DFG table uploaded) and the diffuse term alone, against both; gold and the
    // specular term alone through the glossy map, which the reference holds only in a constant
    // environment: a grey metal in the white furnace against both, the others against envmap-render.
    {part: 6, layout: 0, eye: '1.6,0.9,2.2'},
    {part: 6, layout: 2, eye: '1.6,0.9,2.2', lighting: 'diffuse', 'base-color': '0.9,0.9,0.9'},
    {part: 6, layout: 0, eye: '1.6,0.9,2.2', furnace: 'on', roughness: '0.5', metallic: '1', 'base-color': '0.5,0.5,0.5'},
    {part: 6, layout: 1, eye: '-1.2,-2.1,-1.9', fovy: '50', roughness: '0.5', metallic: '1', 'base-color': '1,0.766,0.336',
     nativeOnly: true},
    {part: 6, layout: 3, eye: '0.4,1.1,2.6', lighting: 'specular', roughness: '0.25', metallic: '0.5', nativeOnly: true},
    {part: 6, layout: 0, eye: '1.6,0.9,2.2', grid: 'on', 'base-color': '0.955,0.638,0.538', nativeOnly: true},
    // Box projection (room=, probe=): the background from the eye, the mirror, and the glass's ways
    // out from where they leave the ball, in a room off the sphere's centre with an off-centre probe.
    {part: 2, layout: 1, eye: '1.6,0.9,2.2', room: ROOM, probe: PROBE},
    {part: 3, layout: 0, eye: '1.6,0.9,2.2', room: ROOM, probe: PROBE},
    {part: 5, layout: 3, eye: '-1.2,-1.6,-1.9', fovy: '50', room: ROOM, probe: PROBE, dispersion: '0.04'},
    // The moon (moon=): beside and behind the sphere, in the frame and the mirror; behind the eye,
    // in the mirror alone, one face of its dynamic map a frame (a still has all six).
    {part: 3, layout: 0, eye: '1.2,0.8,2.5', moon: '-1.6,0.2,-1,0.5'},
    {part: 3, layout: 2, eye: '1.2,0.8,2.5', moon: '2.2,1.6,4.4,0.8', 'dynamic-faces-per-frame': '1'},
  ];
  for (const view of views) {
    const extra = Object.fromEntries(['ior', 'dispersion', 'fresnel', 'roughness', 'mipmaps', 'metallic', 'base-color', 'lighting',
                                      'furnace', 'grid', 'room', 'probe', 'moon', 'dynamic-faces-per-frame']
      .filter((name) => view[name] !== undefined).map((name) => [name, view[name]]));
    test(`part ${view.part} through layout ${view.layout} from ${view.eye} ${new URLSearchParams(extra)}`, async () => {
      const scene = {part: view.part, eye: view.eye, fovy: view.fovy ?? '45', size: '256x256', subdivisions: 6, ...extra};
      const query = `?${new URLSearchParams({...scene, animate: 0, cubemap: `test-data/random-${view.layout}`,
                                             normalmap: 'test-data/normal.png'})}`;
      const page = await open(query);
      assert.equal(await state(page), 'ready', await alertText(page));
      const canvas = await page.evaluate(() => {
        const c = document.getElementById('view');
        return [c.width, c.height, c.getBoundingClientRect().width, c.getBoundingClientRect().height];
      });
      assert.deepEqual(canvas, [256, 256, 256, 256], 'size=256x256 sets the drawing buffer and the CSS size');

      const name = `part${view.part}-layout${view.layout}-${view.eye}${Object.values(extra).map((v) => `-${v}`).join('')}`;
      const browserPng = path.join(out, `${name}-browser.png`);
      const nativePng = path.join(out, `${name}-native.png`);
      writeFileSync(browserPng, await snapshot(page));
      await page.close();

      const sceneArgs = Object.entries(scene).map(([k, v]) => `--${k}=${v}`);
      const normalmap = path.join(data, 'normal.png');
      execFileSync(RENDER, [...sceneArgs, `--cubemap=${path.join(data, `random-${view.layout}`)}`,
                            `--normalmap=${normalmap}`, `--output=${nativePng}`]);
      const result = JSON.parse(tool('compare', '--browser', browserPng, '--native', nativePng,
                                     '--face-size', `${FACE_SIZE}`, '--seed', `${100 + view.layout}`,
                                     '--normalmap', normalmap, '--dump', path.join(out, name), ...sceneArgs));
      console.log(`# ${name}: ${JSON.stringify(result)}`);
      assert.ok(result.compared > (view.roughness && view.part === 3 ? 0.1 : 0.5), `the mask leaves too little to compare: ${result.compared}`);
      if (view.nativeOnly) {
        assert.ok(result.browser_vs_native_plain >= MIN_PSNR, `browser vs native: ${result.browser_vs_native_plain} dB`);
        return;
      }
      assert.ok(result.browser_vs_reference >= MIN_PSNR, `browser vs reference: ${result.browser_vs_reference} dB`);
      assert.ok(result.browser_vs_native >= MIN_PSNR, `browser vs native: ${result.browser_vs_native} dB`);
    });
  }
});

describe('loading', {timeout: 4 * TIMEOUT}, () => {
  test('all six faces are requested at once, nothing is drawn before the sixth, then "ready"', async () => {
    // Hold back the last face until everything else has been seen.
    let release;
    const held = new Promise((resolve) => (release = resolve));
    const page = await open('?cubemap=test-data/random-0&animate=0', {
      wait: false,
      setup: (p) => p.route('**/test-data/random-0/negz.png', async (route) => {
        await held;
        await route.continue();
      }),
    });
    await page.waitForFunction(() => /5 \/ 6 faces/.test(document.getElementById('progress').textContent),
                               null, {timeout: TIMEOUT});
    const faces = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map((s) => `/test-data/random-0/${s}.png`);
    for (const face of faces) assert.ok(page.requested.includes(face), `${face} requested while negz is held`);
    assert.equal(await state(page), 'loading');
    assert.equal(await snapshot(page), null, 'nothing can be drawn with five faces');
    await page.waitForTimeout(300);
    assert.equal(await state(page), 'loading', 'still loading with five faces');
    release();
    assert.equal(await settled(page), 'ready', await alertText(page));
    assert.ok(await snapshot(page));
    assert.equal(await page.evaluate(() => document.getElementById('progress').textContent), '');
    await page.close();
  });

  test('parts 1-3 and 5 are ready without the normal map and ask for it after; part 4 waits for it', async () => {
    const normalMap = '/textures/normalmap.png';
    for (const part of [1, 2, 3, 5]) {
      // Every fetch, with the page's state when it was made.
      const page = await open(`?part=${part}&animate=0`, {
        setup: (p) => p.addInitScript(() => {
          const fetch = window.fetch;
          window.fetched = [];
          window.fetch = (url, ...rest) => (window.fetched.push([String(url), document.body?.dataset.state]), fetch(url, ...rest));
        }),
      });
      assert.equal(await state(page), 'ready', await alertText(page));
      await page.waitForFunction(() => window.fetched.some(([url]) => url.endsWith('normalmap.png')), null, {timeout: TIMEOUT});
      assert.deepEqual(await page.evaluate(() => window.fetched.filter(([url]) => url.endsWith('normalmap.png'))),
                       [['textures/normalmap.png', 'ready']], `part ${part}: the normal map is asked for once, after "ready"`);
      await page.waitForFunction(() => performance.getEntriesByType('resource').some((r) => r.name.endsWith('/normalmap.png')),
                                 null, {timeout: TIMEOUT});
      assert.equal(await page.evaluate(() => document.getElementById('progress').textContent), '', 'no loading line after "ready"');
      await page.close();
    }
    // Part 4 with the normal map held back: the faces are in, and still no picture.
    let release;
    const held = new Promise((resolve) => (release = resolve));
    const page = await open('?part=4&animate=0', {
      wait: false,
      setup: (p) => p.route(`**${normalMap}`, async (route) => (await held, route.continue())),
    });
    await page.waitForFunction(() => /6 \/ 6 faces, normal map …/.test(document.getElementById('progress').textContent),
                               null, {timeout: TIMEOUT});
    await page.waitForTimeout(300);
    assert.equal(await state(page), 'loading', 'part 4 waits for its normal map');
    release();
    assert.equal(await settled(page), 'ready', await alertText(page));
    await page.close();
  });

  test('the server sends code and text gzip-compressed where asked, images as they are', async () => {
    const get = (file, encoding) => new Promise((resolve, reject) => {
      http.get(`${base}${file}`, {headers: encoding ? {'Accept-Encoding': encoding} : {}}, (response) => {
        const chunks = [];
        response.on('data', (chunk) => chunks.push(chunk));
        response.on('end', () => resolve({headers: response.headers, body: Buffer.concat(chunks)}));
      }).on('error', reject);
    });
    for (const file of ['index.html', 'main.js', 'envmap.wasm', 'style.css', 'shaders/envmap.frag']) {
      const plain = readFileSync(path.join(SITE, file));
      const zipped = await get(file, 'gzip, deflate, br');
      assert.equal(zipped.headers['content-encoding'], 'gzip', file);
      assert.equal(Number(zipped.headers['content-length']), zipped.body.length, file);
      assert.ok(gunzipSync(zipped.body).equals(plain), `${file}: the same bytes once unzipped`);
      const asIs = await get(file);
      assert.equal(asIs.headers['content-encoding'], undefined, `${file} without Accept-Encoding`);
      assert.ok(asIs.body.equals(plain), file);
    }
    const face = await get('textures/sky/posx.jpg', 'gzip');
    assert.equal(face.headers['content-encoding'], undefined, 'a JPEG goes as it is');
    assert.ok(face.body.equals(readFileSync(path.join(SITE, 'textures/sky/posx.jpg'))));
  });

  test('the default page loads the sky and the normal map, and is ready', async () => {
    const page = await open('');
    assert.equal(await state(page), 'ready', await alertText(page));
    for (const file of ['/textures/normalmap.png', '/shaders/envmap.vert', '/shaders/envmap.frag', '/envmap.wasm'])
      assert.ok(page.requested.includes(file), `${file} requested`);
    for (const stem of ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'])
      assert.ok(page.requested.includes(`/textures/sky/${stem}.jpg`), `the sky's ${stem}.jpg requested`);
    assert.deepEqual(page.foreign, [], 'nothing from another origin');
    // The icon is inline, so no request for /favicon.ico (a 404 on most servers).
    assert.match(await page.locator('link[rel=icon]').getAttribute('href'), /^data:image\/svg\+xml,<svg /);
    assert.ok(!page.requested.includes('/favicon.ico'));
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  // The first frame compiles envmap.vert's and envmap.frag's copies for its own part, both in
  // shaders/first/PART/envmap.glsl, which the head asks for from part=; C++ reads the address too,
  // and where it is given twice takes the last.
  test('the first frame fetches its own part\'s shader copies, also where part= is given twice', async () => {
    const copies = (page) => page.requested.filter((url) => url.startsWith('/shaders/first/'));
    const page = await open('?part=5&animate=0&size=64x64&cubemap=test-data/random-0');
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.deepEqual(copies(page), ['/shaders/first/5/envmap.glsl']);
    const twice = await open('?part=2&part=4&animate=0&size=64x64&cubemap=test-data/random-0');
    assert.equal(await state(twice), 'ready', await alertText(twice));
    assert.equal(await twice.evaluate(() => document.querySelector('.parts input:checked').value), '4');
    assert.deepEqual(copies(twice), ['/shaders/first/2/envmap.glsl', '/shaders/first/4/envmap.glsl'],
                     'part 4\'s copies after the head\'s guess of 2');
    // Parts switched after the first frame build from the files themselves.
    await twice.keyboard.press('5');
    await twice.waitForFunction(() => document.querySelector('.parts input:checked').value === '5', null, {timeout: TIMEOUT});
    assert.equal(await state(twice), 'ready', await alertText(twice));
    assert.deepEqual([...page.errors, ...twice.errors], []);
    await Promise.all([page.close(), twice.close()]);
  });

  // envmap.wasm is in two (web/split.mjs): a call of a function that is in envmap-later.wasm,
  // made before that module has come in on its own, fetches it there and then and goes on.
  test('a function of envmap-later.wasm called before it is in is fetched then, and gives the same picture', async () => {
    const query = '?animate=0&size=96x96&part=3';
    const plain = await open(query);
    assert.equal(await state(plain), 'ready', await alertText(plain));
    const expected = await snapshot(plain);
    await plain.close();

    let release;
    const held = new Promise((resolve) => (release = resolve));
    const kinds = [];
    const page = await open(query, {
      wait: false,
      setup: (p) => p.route('**/envmap-later.wasm', async (route) => {
        const kind = route.request().resourceType();
        kinds.push(kind);
        if (kind !== 'xhr') await held;  // the page's own fetch after the first frame waits
        await route.continue();
      }),
    });
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, {timeout: TIMEOUT});
    assert.notEqual(await page.evaluate(() => document.body.dataset.controls), 'ready', 'the controls wait for it');
    // window.envmap.snapshot() runs envmap_snapshot, which no first frame runs.
    const picture = await snapshot(page);
    assert.deepEqual(kinds.sort(), ['fetch', 'xhr'], 'fetched after the first frame, and then at once when needed');
    assert.ok(picture.equals(expected), 'the same picture as the page with both modules in');
    release();
    assert.equal(await settled(page), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(expected), 'and the same once its own fetch is in too');
    assert.deepEqual(page.errors, []);
    await page.close();
  });
});

describe('errors', {timeout: 10 * TIMEOUT}, () => {
  const cases = [
    ['a face that is not there', '?cubemap=test-data/missing', ['test-data/missing/negy.png', 'HTTP 404']],
    ['a corrupt face', '?cubemap=test-data/corrupt', ['test-data/corrupt/negz.png', 'cannot be decoded']],
    ['faces of mixed sizes', '?cubemap=test-data/mixed',
     ['test-data/mixed/negy.png: 8x8', 'test-data/mixed/posx.png is 16x16', 'must be the same size']],
    ['a face that is not square', '?cubemap=test-data/oblong',
     ['test-data/oblong/py.png: 16x12', 'must be square']],
    ['a folder with no cube map', '?cubemap=test-data/nothing-here', ['test-data/nothing-here', 'no cube map']],
    ['a normal map that is not there', '?normalmap=test-data/none.png', ['test-data/none.png', 'HTTP 404']],
    ['a panorama that is not there', '?cubemap=test-data/none.hdr', ['test-data/none.hdr', 'HTTP 404']],
    ['a bad eye', '?eye=1,2', ['eye', 'expected three numbers']],
    ['an unknown part', '?part=7', ['part', 'expected 1, 2, 3 or 4']],
    ['the eye at the target', '?eye=0,0,0', ['eye', 'target']],
    ['a cube map from another site', '?cubemap=//example.invalid/sky', ['only paths on this site']],
    ['a half-downloaded face', '?cubemap=test-data/half', ['test-data/half/posy.png', 'cannot be decoded']],
    ['a face that is a GIF', '?cubemap=test-data/gif', ['test-data/gif/posz.png', 'not a PNG, JPEG or Radiance .hdr image']],
    // Part 6's options, named as the URL names them.
    ['a metallic out of range', '?part=6&metallic=2', ['metallic', 'expected a number from 0 to 1', '"2"']],
    ['a base colour of two numbers', '?part=6&base-color=1,1', ['base-color', 'expected three numbers', '"1,1"']],
    ['a lighting that is none', '?part=6&lighting=sideways', ['lighting', 'expected both, diffuse, specular or dfg']],
    ['a window that is none', '?part=6&sh-window=box', ['sh-window', 'expected none or hanning']],
    ['a grid neither on nor off', '?part=6&grid=maybe', ['grid', 'expected on or off']],
    // Box projection's, as the URL names them.
    ['a room whose far corner is not above its near one', '?room=1,1,1,0,0,0', ['room', 'expected six numbers', '"1,1,1,0,0,0"']],
    ['a probe outside the room', '?room=-3,-2,-4,4,3,3.5&probe=5,0,0', ['probe and room', 'the probe must be inside the room']],
    ['an eye outside the room', '?room=-2,-2,-2,2,2,2&eye=0,0,3', ['eye and room', 'the eye must be inside the room']],
    ['a room the sphere does not fit in', '?room=-0.5,-2,-4,4,3,3.5', ['room', 'the sphere (radius 1, at the origin) must be inside']],
    // The moon's.
    ['a moon of radius 0', '?moon=2,0,0,0', ['moon', 'expected four numbers x,y,z,r', '"2,0,0,0"']],
    ['a moon that overlaps the mirror', '?moon=0,1.2,0,0.5', ['moon and the mirror sphere overlap', '1 + R = 1.5', 'not 1.2']],
    ['a moon that holds the eye', '?eye=0,0,3&moon=0,0,3,0.5', ['moon and eye', 'the eye must be outside the moon']],
    ['a moon in a room', '?moon=2,0,0,0.5&room=-4,-4,-4,4,4,4', ['moon and room', 'a cube map at infinity']],
    ['a dynamic map too large', '?moon=2,0,0,0.5&dynamic-size=4096', ['dynamic-size', 'from 16 to 2048', '"4096"']],
    ['no faces a frame', '?moon=2,0,0,0.5&dynamic-faces-per-frame=0', ['dynamic-faces-per-frame', 'from 1 to 6']],
  ];
  for (const [what, query, words] of cases) {
    test(what, async () => {
      const page = await open(query);
      assert.equal(await state(page), 'error');
      const text = await alertText(page);
      for (const word of words) assert.ok(text.includes(word), `"${text}" should say "${word}"`);
      assert.deepEqual(page.errors, []);
      assert.deepEqual(page.foreign, []);
      await page.close();
    });
  }

  test('a size= larger than the browser gives the canvas is refused with both sizes', async () => {
    // Browsers shrink a drawing buffer they cannot allocate; this one is made to give 320 wide.
    const page = await open('?size=640x480', {setup: (p) => p.addInitScript(() => {
      const width = Object.getOwnPropertyDescriptor(WebGL2RenderingContext.prototype, 'drawingBufferWidth');
      Object.defineProperty(WebGL2RenderingContext.prototype, 'drawingBufferWidth',
                            {get() { return Math.min(width.get.call(this), 320); }});
    })});
    assert.equal(await state(page), 'error');
    assert.equal(await alertText(page), 'size=640x480: this browser gives the canvas only 320x480 pixels');
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  test('opened from file:// it says to serve it over http, with the README command', async () => {
    const page = await browser.newPage();
    await page.goto(pathToFileURL(path.join(SITE, 'index.html')).href);
    assert.equal(await settled(page), 'error');
    const text = await alertText(page);
    for (const word of ['http', 'scripts/run']) assert.ok(text.includes(word), `"${text}" should say "${word}"`);
    await page.close();
  });

  test('without WebGL2 it says so', async () => {
    const page = await open('', {
      setup: (p) => p.addInitScript(() => {
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
          return kind === 'webgl2' ? null : getContext.call(this, kind, ...rest);
        };
      }),
    });
    assert.equal(await state(page), 'error');
    assert.match(await alertText(page), /WebGL2/);
    await page.close();
  });
});

describe('the page and its controls', {timeout: 6 * TIMEOUT}, () => {
  test('the course layout: four exercises and the glass ball, each with text, a formula and the shader source', async () => {
    const page = await open('?animate=0');
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.match(await page.locator('h1').textContent(), /Environment mapping and normal mapping/);
    for (let part = 1; part <= 5; ++part) {
      const section = page.locator(`section[data-part="${part}"]`);
      assert.match(await section.locator('h2').textContent(), part <= 4 ? new RegExp(`W07P${part}`) : /a glass ball/);
      assert.ok((await section.locator('p').count()) >= 2);
      assert.ok((await section.locator('math').count()) >= 1, `part ${part} has a formula`);
      await section.locator('summary').click();
      await section.locator('details pre').first().waitFor();  // the listings come after the first frame
      const source = await section.locator('details').textContent();
      for (const text of ['shaders/envmap.vert', 'shaders/envmap.frag', 'MODE_MIRROR', 'samplerCube'])
        assert.ok(source.includes(text), `part ${part}'s source shows ${text}`);
      assert.ok((await section.locator('details .mark').count()) > 0, `part ${part} marks its lines`);
      // The shaders' part markers: every line of the part's own lookup in envmap.frag and envmap.wgsl
      // is marked, and no line of another part's block.
      const listings = await section.locator('details pre').evaluateAll((pres) => pres.map((pre) =>
        [...pre.children].map((span) => ({text: span.textContent.trimEnd(), marked: span.classList.contains('mark')}))));
      for (const lines of listings) {
        let block = null;
        for (const {text, marked} of lines) {
          block = /^\s*\/\/ part (\d):/.exec(text)?.[1] ?? block;
          if (block) assert.equal(marked, block === String(part), `part ${part}'s listing, part ${block}'s line: ${text}`);
          if (/^\s*\/\/ end of part \d$/.test(text)) block = null;
        }
      }
      const shown = listings.flat().filter((line) => line.marked).map((line) => line.text.trim());
      const lookups = {1: 'seen(texture(u_cube_map, normalize(v_normal)).rgb, v_normal);', 2: 'toward(u_eye, v_direction)',
                       3: 'environment(reflect(v_position - u_eye, normalize(v_normal)));', 4: 'rotate_to_normal(n, n_tangent)',
                       5: 'through_ball(i, n, u_ior.r)'};
      assert.ok(shown.some((line) => line.includes(lookups[part])), `part ${part}'s lookup is marked`);
    }
    for (const [width, height] of [[1280, 800], [390, 844]]) {
      await page.setViewportSize({width, height});
      await page.waitForTimeout(200);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `no sideways scrolling at ${width}x${height} (${overflow}px too wide)`);
      await page.screenshot({path: path.join(out, `page-${width}x${height}.png`)});
    }
    await page.close();
  });

  test('parts, keys, drag and wheel change the picture without fetching textures again', async () => {
    const page = await open('?animate=0&size=128x128&cubemap=test-data/random-0');
    assert.equal(await state(page), 'ready', await alertText(page));
    const fetched = page.requested.length;
    const pictures = new Set([(await snapshot(page)).toString('base64')]);
    const expectNew = async (what) => {
      const picture = (await snapshot(page)).toString('base64');
      assert.ok(!pictures.has(picture), `${what} changes the picture`);
      pictures.add(picture);
    };
    await page.locator('.parts label', {hasText: '1 Sphere'}).click();
    assert.match(await page.locator('#caption').textContent(), /W07P1/);
    await expectNew('part 1');
    await page.locator('body').press('4');
    assert.match(await page.locator('#caption').textContent(), /W07P4/);
    assert.ok(await page.locator('#part4').evaluate((s) => s.classList.contains('current')));
    await expectNew('key 4');
    await page.locator('section[data-part="2"] button[data-show]').click();
    assert.match(await page.locator('#caption').textContent(), /W07P2/);
    await expectNew('"Show part 2 live"');
    const box = await page.locator('#view').boundingBox();
    await page.mouse.move(box.x + 64, box.y + 64);
    await page.mouse.down();
    await page.mouse.move(box.x + 100, box.y + 70, {steps: 4});
    await page.mouse.up();
    await expectNew('dragging');
    await page.mouse.wheel(0, 400);
    await expectNew('the wheel');
    // A pinch: two pointers that move apart.
    await page.locator('#view').evaluate((canvas) => {
      const at = (type, pointerId, x) => canvas.dispatchEvent(new PointerEvent(type, {
        pointerId, pointerType: 'touch', isPrimary: pointerId === 11, bubbles: true,
        clientX: canvas.getBoundingClientRect().left + x, clientY: canvas.getBoundingClientRect().top + 64}));
      at('pointerdown', 11, 50);
      at('pointerdown', 12, 78);
      at('pointermove', 12, 100);
      at('pointermove', 11, 30);
      at('pointerup', 11, 30);
      at('pointerup', 12, 100);
    });
    await expectNew('a pinch');
    await page.locator('#subdivisions').fill('2');
    assert.match(await page.locator('#subdivisions-out').textContent(), /^2 · 64 triangles/);
    await page.locator('.parts label', {hasText: '1 Sphere'}).click();
    await expectNew('subdivision level 2');
    assert.deepEqual(page.requested.slice(fetched), [], 'nothing fetched again');
    await page.close();
  });

  test('the cube-map menu switches to the debug map and back', async () => {
    const page = await open('?animate=0&size=128x128');
    assert.equal(await state(page), 'ready', await alertText(page));
    const sky = (await snapshot(page)).toString('base64');
    await page.locator('#cubemap').selectOption('textures/debug');
    assert.equal(await settled(page), 'ready', await alertText(page));
    assert.ok(page.requested.includes('/textures/debug/negz.png'));
    const debug = (await snapshot(page)).toString('base64');
    assert.notEqual(debug, sky);
    await page.locator('#cubemap').selectOption('textures/sky');
    assert.equal(await settled(page), 'ready');
    assert.equal((await snapshot(page)).toString('base64'), sky, 'back to the same sky picture');
    await page.close();
  });

  test('a WebGL context lost before the wasm is in comes back, and the page is ready with the same picture',
       async () => {
    const query = '?animate=0&size=128x128&part=4&cubemap=test-data/random-0';
    const plain = await open(query);
    assert.equal(await state(plain), 'ready', await alertText(plain));
    const expected = await snapshot(plain);
    await plain.close();

    // The wasm is held back: the page has made its context, but nothing of C++ is there yet.
    let release, asked;
    const held = new Promise((resolve) => (release = resolve));
    const requested = new Promise((resolve) => (asked = resolve));
    const page = await open(query, {
      wait: false,
      setup: (p) => p.route('**/envmap.wasm', async (route) => {
        asked();
        await held;
        await route.continue();
      }),
    });
    await requested;
    // The page sizes the canvas (size=128x128) and makes its context in the same task.
    await page.waitForFunction(() => document.getElementById('view').width === 128, null, {timeout: TIMEOUT});
    await page.evaluate(() => {
      window.loseContext = document.getElementById('view').getContext('webgl2').getExtension('WEBGL_lose_context');
      window.loseContext.loseContext();
    });
    await page.waitForFunction(() => document.body.dataset.state === 'restoring', null, {timeout: TIMEOUT});
    release();  // C++ starts on a lost context ...
    await page.waitForTimeout(1000);
    assert.equal(await state(page), 'restoring', await alertText(page));
    await page.evaluate(() => window.loseContext.restoreContext());  // ... and builds everything when it is back
    await page.waitForFunction(() => document.body.dataset.state !== 'restoring', null, {timeout: TIMEOUT});
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(expected), 'the same picture as a load without the loss');
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  test('a lost WebGL context: drawing stops, the page says it is restoring, then the same picture comes back ' +
       'without downloading anything', async () => {
    // Counts the draw calls the page makes.
    const page = await open('?animate=0&size=128x128&part=4&cubemap=test-data/random-0', {
      setup: (p) => p.addInitScript(() => {
        window.draws = 0;
        for (const name of ['drawArrays', 'drawElements']) {
          const draw = WebGL2RenderingContext.prototype[name];
          WebGL2RenderingContext.prototype[name] = function (...args) {
            ++window.draws;
            return draw.apply(this, args);
          };
        }
      }),
    });
    assert.equal(await state(page), 'ready', await alertText(page));
    const before = await snapshot(page);
    const fetched = page.requested.length;
    await page.evaluate(() => {
      window.loseContext = document.getElementById('view').getContext('webgl2').getExtension('WEBGL_lose_context');
    });
    for (let round = 1; round <= 2; ++round) {
      await page.evaluate(() => window.loseContext.loseContext());
      await page.waitForFunction(() => document.body.dataset.state === 'restoring', null, {timeout: TIMEOUT});
      assert.ok(await page.locator('#progress').isVisible(), 'the restoring message is shown');
      assert.match(await page.locator('#progress').textContent(), /lost; restoring/);
      assert.equal(await alertText(page), '');
      if (round === 1) await page.screenshot({path: path.join(out, 'context-lost.png')});
      assert.equal(await snapshot(page), null, 'nothing can be drawn without a context');
      // With the orbit on, a page that kept drawing would draw every frame.
      const draws = await page.evaluate(() => window.draws);
      await page.locator('#animate').check();
      await page.waitForTimeout(400);
      await page.locator('#animate').uncheck();
      assert.equal(await page.evaluate(() => window.draws), draws, 'no draw calls while the context is lost');
      assert.equal(await state(page), 'restoring');

      await page.evaluate(() => window.loseContext.restoreContext());
      // (settled() takes "restoring" as settled: the restored context's first frame is waited for.)
      await page.waitForFunction(() => /^(ready|error)$/.test(document.body.dataset.state), null, {timeout: TIMEOUT});
      assert.equal(await state(page), 'ready', await alertText(page));
      assert.equal(await page.locator('#progress').textContent(), '');
      assert.ok((await snapshot(page)).equals(before), `round ${round}: the same picture as before the loss`);
    }
    assert.deepEqual(page.requested.slice(fetched), [], 'nothing downloaded again (shaders and textures kept)');
    assert.deepEqual(page.errors, []);
    await page.close();
  });
});

// Runs `check(value)` for every value, a few pages at a time.
async function eachOf(values, check, at = 2) {
  for (let i = 0; i < values.length; i += at) await Promise.all(values.slice(i, i + at).map(check));
}

describe('texture limits, checked from the file headers before anything is decoded', {timeout: 10 * TIMEOUT}, () => {
  // Records the size of every file the page has the browser decode (the refused ones here are
  // headers of at most 41 bytes).
  const countDecodes = (p) => p.addInitScript(() => {
    window.decoded = [];
    const decode = window.createImageBitmap;
    window.createImageBitmap = (blob, ...rest) => (window.decoded.push(blob.size), decode(blob, ...rest));
  });
  const headersDecoded = (page) => page.evaluate(() => window.decoded.filter((size) => size <= 41).length);
  // A device with smaller limits than SwiftShader's (16384 cube map, 8192 texture), e.g. a phone.
  const deviceLimit = (name, value) => (p) => p.addInitScript(([name, value]) => {
    const get = WebGL2RenderingContext.prototype.getParameter;
    WebGL2RenderingContext.prototype.getParameter = function (which) {
      return which === name ? value : get.call(this, which);
    };
  }, [name, value]);
  const MAX_CUBE_MAP_TEXTURE_SIZE = 0x851c, MAX_TEXTURE_SIZE = 0x0d33;
  const normalSize = () => {
    const png = readFileSync(path.join(data, 'normal.png'));
    return `${png.readUInt32BE(16)}x${png.readUInt32BE(20)}`;
  };

  const cases = [
    ['PNG faces over the 8192 cap', '?cubemap=test-data/huge-png', countDecodes,
     [/test-data\/huge-png\/\w+\.png: 9000x9000 is larger than the limit of 8192 pixels a side for a cube-map face/]],
    ['JPEG faces over the 8192 cap', '?cubemap=test-data/huge-jpeg', countDecodes,
     [/test-data\/huge-jpeg\/\w+\.jpg: 10000x10000 is larger than the limit of 8192 pixels a side for a cube-map face/]],
    ['a normal map over the 8192 cap', '?cubemap=test-data/random-0&normalmap=test-data/huge-normal.png', countDecodes,
     [/^test-data\/huge-normal\.png: 9000x9000 is larger than (this device's )?limit of 8192 pixels a side for a normal map$/]],
    ['faces larger than the device takes', '?cubemap=test-data/random-0', deviceLimit(MAX_CUBE_MAP_TEXTURE_SIZE, 8),
     [/test-data\/random-0\/\w+\.png: 16x16 is larger than this device's limit of 8 pixels a side for a cube-map face/]],
    ['a normal map larger than the device takes', '?cubemap=test-data/random-0&normalmap=test-data/normal.png',
     deviceLimit(MAX_TEXTURE_SIZE, 8),
     [() => new RegExp(`^test-data/normal\\.png: ${normalSize()} is larger than this device's limit of 8 pixels a ` +
                       'side for a normal map$')]],
    ['faces over the texture memory budget', '?cubemap=test-data/over-budget', countDecodes,
     [/test-data\/over-budget\/\w+\.png: six faces of 6000x6000 need 824 MiB of texture memory, more than (the limit of 512 MiB|the 511\.5 MiB left \(all textures together may take 512 MiB\))/]],
  ];
  for (const [what, query, setup, patterns] of cases) {
    test(what, async () => {
      const page = await open(query, {setup});
      assert.equal(await state(page), 'error');
      const text = await alertText(page);
      for (const pattern of patterns) assert.match(text, typeof pattern === 'function' ? pattern() : pattern);
      if (setup === countDecodes)
        assert.equal(await headersDecoded(page), 0, 'none of the refused images was decoded');
      assert.ok(page.console.some((line) => line.includes(text)), 'the message is in the console too');
      await page.waitForTimeout(200);  // the other downloads finish meanwhile: no progress over the message
      assert.equal(await page.locator('#progress').textContent(), '');
      assert.deepEqual(page.errors, []);
      await page.screenshot({path: path.join(out, `limit-${what.replaceAll(' ', '-')}.png`)});
      await page.close();
    });
  }

  test('the budget is for the cube map and the normal map together', async () => {
    // 4728^2 faces alone (511.6 MiB) would fit in 512 MiB; with the default normal map they do not.
    const page = await open('?animate=0&size=64x64', {setup: countDecodes});
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.evaluate(() => document.getElementById('cubemap').add(new Option('budget', 'test-data/budget')));
    await page.locator('#cubemap').selectOption('test-data/budget');
    await page.waitForFunction(() => document.body.dataset.state === 'error', null, {timeout: TIMEOUT});
    assert.match(await alertText(page), /^(test-data\/budget\/\w+\.png: six faces of 4728x4728 need 511\.6 MiB of texture memory, more than the 511\.5 MiB left|textures\/normalmap\.png: 512x256 needs 0\.5 MiB of texture memory, more than the 0\.4 MiB left) \(all textures together may take 512 MiB\)$/);
    assert.equal(await headersDecoded(page), 0, 'none of the faces was decoded');
    assert.ok(await snapshot(page), 'the sky is still there to draw');
    await page.close();
  });
});

describe('hostile addresses', {timeout: 10 * TIMEOUT}, () => {
  const refused = [
    '//example.invalid/sky', 'http://example.invalid/sky', 'https://example.invalid/sky', 'javascript:alert(1)',
    'JaVaScRiPt:alert(1)', ' javascript:alert(1)', 'data:image/png;base64,iVBORw0KGgo=', 'blob:x', 'textures\\sky',
    '\\\\example.invalid\\sky', '/textures/sky', '../textures/sky', 'textures/../../textures/sky', '%2e%2e/textures/sky',
    'textures/%2f/sky', 'textures/sky#x', 'textures/sky?x=1', 'textures/sk\ty',
  ];
  // normalmap= goes through the same check: a few of them.
  for (const [name, values] of [['cubemap', refused], ['normalmap', refused.filter((v, i) => i % 3 === 0)]]) {
    test(`${name}= outside the site is refused`, async () => {
      await eachOf(values, async (value) => {
        const page = await open(`?${new URLSearchParams({[name]: value})}`);
        assert.equal(await state(page), 'error', value);
        const text = await alertText(page);
        assert.equal(text, `${name}=${value}: only paths on this site, inside this page's folder, are allowed ` +
                           '(such as textures/debug)', JSON.stringify(value));
        // The default textures are requested before the address is read (they download while the
        // wasm compiles); nothing else is.
        const defaults = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map((s) => `/textures/sky/${s}.jpg`)
          .concat('/textures/normalmap.png');
        assert.deepEqual(page.requested.filter((p) => p.startsWith('/textures/') && !defaults.includes(p)), [],
                         `${value}: nothing fetched`);
        assert.deepEqual(page.foreign, [], value);
        assert.deepEqual(page.dialogs, [], value);
        assert.deepEqual(page.errors, [], value);
        if (value === values[0]) await page.screenshot({path: path.join(out, `refused-${name}.png`)});
        await page.close();
      }, 2);
    });
  }

  test('".." that stays inside the page\'s folder is fine', async () => {
    const page = await open('?animate=0&size=64x64&cubemap=test-data/../textures/debug/&normalmap=./textures/normalmap.png');
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.ok(page.requested.includes('/textures/debug/negz.png'));
    await page.close();
  });

  test('no parameter reaches the page as markup', async () => {
    const markup = '<img src=x id=injected onerror="window.pwned=1"><script>window.pwned=2</script>' +
                   '<svg onload="window.pwned=3"></svg>';
    const names = ['part', 'eye', 'target', 'up', 'fovy', 'near', 'far', 'size', 'animate', 'subdivisions',
                   'cubemap', 'normalmap'];
    await eachOf([...names, 'unknown', markup], async (name) => {
      const query = new URLSearchParams(name === markup ? {[markup]: '1'} : {[name]: markup});
      const page = await open(`?animate=0&size=64x64&${query}`);
      const known = names.includes(name);
      assert.equal(await state(page), known ? 'error' : 'ready', `${name}: ${await alertText(page)}`);
      // (the core quotes at most 64 characters of a bad value)
      if (known) assert.ok((await alertText(page)).includes(markup.slice(0, 64)), `${name}: the value shown as text`);
      const found = await page.evaluate(() => ({
        pwned: window.pwned ?? null,
        injected: document.querySelectorAll('#injected, img, svg, [role=alert] *, [onerror], [onload]').length,
        scripts: [...document.scripts].map((s) => s.getAttribute('src')),
      }));
      assert.deepEqual(found, {pwned: null, injected: 0, scripts: [null, 'main.js']}, name);  // index.html's head script, then main.js
      assert.ok(!page.requested.includes('/x'), `${name}: no <img src=x> was made`);
      assert.deepEqual(page.dialogs, [], name);
      assert.deepEqual(page.errors, [], name);
      await page.close();
    });
  });
});

describe('shaders the driver cannot compile', {timeout: 4 * TIMEOUT}, () => {
  // The page from a server whose shaders/ folder holds a broken copy of one stage.
  const stages = [
    // The background's lookup: a program the first frame (part 3, from its copies in first/3/) builds.
    ['fragment', 'envmap.frag', (text) => text.replace('toward(u_eye, v_direction)', 'toward(u_eyee, v_direction)'),
     'u_eyee', 'first/3/envmap.glsl'],
    ['vertex', 'envmap.vert', (text) => text.replace('u_model * p', 'u_modell * p'), 'u_modell', 'first/3/envmap.glsl'],
  ];
  for (const [stage, file, breakIt, word, firstCopy] of stages) {
    test(`a broken ${stage} shader shows the driver's log on the page and in the console`, async () => {
      const shaders = path.join(data, `broken-${stage}`);
      // Both the file and its first-frame copy (shaders/first/, which the first frame compiles).
      mkdirSync(path.join(shaders, 'first', '3'), {recursive: true});
      for (const name of ['envmap.vert', 'envmap.frag', 'prefilter.frag', 'first/3/envmap.glsl'])
        copyFileSync(path.join(SITE, 'shaders', name), path.join(shaders, name));
      for (const copy of [file, firstCopy]) {
        const text = readFileSync(path.join(shaders, copy), 'utf8');
        assert.ok(breakIt(text) !== text, `the ${copy} the test breaks still has the line it changes`);
        writeFileSync(path.join(shaders, copy), breakIt(text));
      }
      const broken = await serve({'/': SITE, '/shaders/': shaders}, {lifetimeMs: SERVER_LIFETIME});
      try {
        const page = await browser.newPage({viewport: {width: 1280, height: 800}});
        const logged = [];
        page.on('console', (message) => message.type() === 'error' && logged.push(message.text()));
        await page.goto(`${broken.url}?animate=0`);
        assert.equal(await settled(page), 'error');
        const shown = await alertText(page);
        assert.match(shown, new RegExp(`^shaders/${file.replace('.', '\\.')}( \\(MODE \\d\\))?: ${stage} shader failed to compile:\n`));
        assert.ok(shown.includes(word), `the driver's log names ${word}: "${shown}"`);
        assert.match(shown, /ERROR|error/, 'the log is the driver\'s');
        assert.ok(logged.some((line) => line.includes(shown)), `the log is in the console: ${logged}`);
        await page.waitForTimeout(200);
        assert.equal(await page.locator('#progress').textContent(), '', 'no progress over the log');
        // Shown over the canvas, not a blank canvas.
        const [alert, canvas] = await Promise.all(['#alert', '#view'].map((s) => page.locator(s).boundingBox()));
        assert.ok(await page.locator('#alert').isVisible());
        assert.ok(alert.x >= canvas.x && alert.y >= canvas.y && alert.x + alert.width <= canvas.x + canvas.width &&
                  alert.y + alert.height <= canvas.y + canvas.height, 'the log is shown on the canvas');
        await page.screenshot({path: path.join(out, `broken-${stage}-shader.png`)});
        await page.close();
      } finally {
        await broken.close();
      }
    });
  }
});

// PSNR of two PNG snapshots (bytes), over RGB, decoded by the page itself.
async function psnrOf(page, a, b) {
  return page.evaluate(async ([a, b]) => {
    const pixels = async (base64) => {
      const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${base64}`)).blob());
      const context = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
    };
    const [p, q] = await Promise.all([pixels(a), pixels(b)]);
    let sum = 0;
    for (let i = 0; i < p.length; ++i) if (i % 4 !== 3) sum += (p[i] - q[i]) ** 2;
    return sum === 0 ? Infinity : 10 * Math.log10(255 ** 2 / (sum / (p.length * 0.75)));
  }, [a.toString('base64'), b.toString('base64')]);
}

// From the frame drawn now: a check that the frame has changed since the last look, for each step
// of a test that moves a control (`what` names the step in the failure).
async function pictureChanges(page) {
  let picture = await snapshot(page);
  return async (what) => {
    const now = await snapshot(page);
    assert.ok(!now.equals(picture), `${what} changes the picture`);
    picture = now;
  };
}

describe('the surface settings: glass, roughness and mipmaps', {timeout: 4 * TIMEOUT}, () => {
  test('the sliders and switches change the picture; a slider that breaks eta - S >= 1 moves the other, an address is refused', async () => {
    const page = await open('?part=5&animate=0&size=128x128&cubemap=test-data/random-0');
    assert.equal(await state(page), 'ready', await alertText(page));
    const fetched = page.requested.length;
    assert.ok(await page.locator('#ior').isVisible(), 'part 5 shows the glass controls');
    const expectChange = await pictureChanges(page);
    await page.locator('#ior').fill('1.2');
    assert.equal(await page.locator('#ior-out').textContent(), '1.20');
    await expectChange('ior 1.2');
    await page.locator('#fresnel').uncheck();
    await expectChange('Fresnel off');
    await page.locator('#dispersion').fill('0.05');
    await expectChange('dispersion 0.05');
    // eta 1.02 with S = 0.05 would send red in below 1: as the desktop's I key, the slider's eta wins
    // and S comes down to 0.02 (the core's one rule for interactive changes), both sliders showing it.
    await page.locator('#ior').fill('1.02');
    assert.equal(await page.locator('#surface-note').isHidden(), true, 'no complaint');
    assert.equal(await page.locator('#ior-out').textContent(), '1.02');
    assert.equal(await page.locator('#dispersion-out').textContent(), '0.020');
    await expectChange('ior 1.02, dispersion 0.02');
    await page.locator('#dispersion').fill('0.1');  // and the other way: eta goes up to 1.1
    assert.equal(await page.locator('#ior-out').textContent(), '1.10');
    await expectChange('dispersion 0.1, ior 1.1');
    await page.locator('#roughness').fill('0.5');
    await expectChange('roughness 0.5 (the prefiltered map, built now)');
    await page.locator('.parts label', {hasText: '1 Sphere'}).click();
    assert.ok(await page.locator('#material').isHidden(), 'part 1 has no surface controls');
    await page.locator('.parts label', {hasText: '3 Mirror'}).click();
    assert.ok(await page.locator('#roughness').isVisible() && await page.locator('#ior').isHidden(),
              'the mirror shows roughness only');
    assert.deepEqual(page.requested.slice(fetched).filter((url) => !url.endsWith('.js')), [], 'nothing fetched again');
    await page.close();
    // The same pair given explicitly, in the address: refused by both names.
    const refused = await open('?part=5&animate=0&size=64x64&ior=1.02&dispersion=0.05&cubemap=test-data/random-0');
    assert.equal(await state(refused), 'error');
    assert.match(await alertText(refused), /ior and dispersion: ior - dispersion must be at least 1/);
    await refused.close();
  });
});

describe('part 6, the environment as light', {timeout: 4 * TIMEOUT}, () => {
  // The lowest and highest channel value of the frame (red, green and blue).
  const range = (page) => page.evaluate(async () => {
    const image = new Image();
    image.src = await window.envmap.snapshot();
    await image.decode();
    const canvas = new OffscreenCanvas(image.width, image.height), context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const data = context.getImageData(0, 0, image.width, image.height).data;
    let low = 255, high = 0;
    for (let i = 0; i < data.length; ++i) if (i % 4 !== 3) (low = Math.min(low, data[i]), high = Math.max(high, data[i]));
    return [low, high];
  });

  test('its section and controls come in after the first frame; the material, the presets and the terms change the picture', async () => {
    const page = await open('?animate=0&size=128x128&cubemap=test-data/random-0');
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.ok(page.requested.includes('/part6.html'), 'web/controls.js fetched the section');
    assert.match(await page.locator('#part6 h2').textContent(), /the environment as light/);
    assert.ok(await page.locator('#metallic').isHidden(), 'part 3 hides part 6\'s controls');
    await page.keyboard.press('6');  // the digit selects the part, as 1-5 do
    assert.equal(await page.evaluate(() => document.querySelector('input[name=part]:checked').value), '6');
    for (const id of ['roughness', 'metallic', 'base-color', 'lighting', 'sh-window', 'furnace'])
      assert.ok(await page.locator(`#${id}`).isVisible(), `part 6 shows #${id}`);
    assert.ok(await page.locator('#ior').isHidden(), 'and not the glass\'s');
    const expectChange = await pictureChanges(page);
    await page.locator('#metallic').fill('1');
    assert.equal(await page.locator('#metallic-out').textContent(), '1.00');
    await expectChange('metallic 1');
    await page.locator('button[data-preset=gold]').click();
    assert.equal(await page.locator('#roughness-out').textContent(), '0.30');
    assert.equal(await page.locator('#base-color-out').textContent(), '1.00, 0.77, 0.34');
    await expectChange('the gold preset');
    await page.locator('#check').hover();  // the check's lines show the view now drawn
    const lines = await page.locator('#reference-cli').textContent();
    for (const option of ['--part=6', '--base-color=1,0.766,0.336', '--metallic=1', '--roughness=0.3'])
      assert.ok(lines.split(' ').includes(option), `${option} in ${lines}`);
    await page.locator('#base-color').fill('#ffffff');
    assert.equal(await page.locator('#base-color-out').textContent(), '1.00, 1.00, 1.00');
    await expectChange('a white base colour');
    await page.locator('button[data-preset=chalk]').click();
    await expectChange('the chalk preset');
    await page.locator('#lighting').selectOption('diffuse');
    await expectChange('the diffuse term alone');
    await page.locator('#sh-window').selectOption('hanning');
    await expectChange('Hanning\'s window');
    await page.locator('#lighting').selectOption('dfg');
    await expectChange('the DFG table');
    await page.locator('#show-grid').click();
    assert.ok(await page.locator('#grid').isChecked());
    assert.equal(await page.locator('#lighting').inputValue(), 'both');
    await expectChange('the material grid');
    await page.locator('.parts label', {hasText: '3 Mirror'}).click();
    assert.ok(await page.locator('#metallic').isHidden() && await page.locator('#roughness').isVisible());
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  // An independent implementation: three.js's LightProbeGenerator (an npm dependency of the bench)
  // against the core's projection of the same files (envmap-web-tool sh), each of the 27
  // coefficients within 1% of the DC term:
  // - the default sky's six JPEG faces by fromCubeTexture, which mirrors x (its face 0, +X, is
  //   looked up at x = -1): its x, xy and xz terms change sign;
  // - the sunny HDR panorama through a half-float cube render target (fromEquirectangularTexture,
  //   then fromCubeRenderTarget): no sign changes.
  const LIGHT_PROBES = {
    'textures/sky': {mirrored: [3, 4, 7], script: `
      const names = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map((face) => face + '.jpg');
      const texture = await new THREE.CubeTextureLoader().setPath('/textures/sky/').loadAsync(names);
      texture.colorSpace = THREE.SRGBColorSpace;
      return LightProbeGenerator.fromCubeTexture(texture);`},
    'textures/sunsky.hdr': {mirrored: [], script: `
      const renderer = new THREE.WebGLRenderer();
      const texture = await new HDRLoader().loadAsync('/textures/sunsky.hdr');
      texture.mapping = THREE.EquirectangularReflectionMapping;
      const target = new THREE.WebGLCubeRenderTarget(256, {type: THREE.HalfFloatType});
      target.fromEquirectangularTexture(renderer, texture);
      return LightProbeGenerator.fromCubeRenderTarget(renderer, target);`},
  };
  for (const [environment, {mirrored, script}] of Object.entries(LIGHT_PROBES)) {
    test(`the spherical harmonics of ${environment} are three.js LightProbeGenerator's, within 1% of the DC term`, async () => {
      const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', '..');
      const server = await serve({'/': SITE, '/three/': path.join(root, 'node_modules', 'three')}, {lifetimeMs: SERVER_LIFETIME});
      const page = await browser.newPage();
      try {
        await page.goto(`${server.url}none.html`);
        await page.setContent(`<script type="importmap">{"imports": {"three": "/three/build/three.module.js"}}</script>
          <script type="module">
            import * as THREE from 'three';
            import {HDRLoader} from '/three/examples/jsm/loaders/HDRLoader.js';
            import {LightProbeGenerator} from '/three/examples/jsm/lights/LightProbeGenerator.js';
            (async () => {${script}})().then((probe) => (window.sh = probe.sh.coefficients.map((c) => [c.x, c.y, c.z])),
                                              (error) => (window.sh = String(error)));
          </script>`);
        await page.waitForFunction(() => window.sh, null, {timeout: TIMEOUT});
        const theirs = await page.evaluate(() => window.sh);
        assert.ok(Array.isArray(theirs), `three.js: ${theirs}`);
        const ours = JSON.parse(tool('sh', '--cubemap', path.join(SITE, ...environment.split('/'))));
        let worst = 0;
        for (let k = 0; k < 9; ++k)
          for (let c = 0; c < 3; ++c)
            worst = Math.max(worst, Math.abs(ours[k][c] - (mirrored.includes(k) ? -1 : 1) * theirs[k][c]) / ours[0][c]);
        const shown = (sh) => JSON.stringify(sh.map((v) => v.map((x) => +x.toFixed(4))));
        console.log(`# SH of ${environment}: ours ${shown(ours)}, three.js ${shown(theirs)}, worst ${(100 * worst).toFixed(3)}% of DC`);
        assert.ok(worst <= 0.01, `the largest difference is ${(100 * worst).toFixed(2)}% of the DC term`);
      } finally {
        await page.close();
        server.close();
      }
    });
  }

  test('"The white furnace": a white ball disappears (255 +- 3) at every roughness, metal or not; off, the environment is back', async () => {
    const page = await open('?part=6&animate=0&size=128x128&cubemap=test-data/random-0');
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.locator('#show-furnace').click();
    assert.ok(await page.locator('#furnace').isChecked());
    for (const metallic of ['0', '1']) {
      await page.locator('#metallic').fill(metallic);
      for (const roughness of ['0', '0.25', '0.5', '0.75', '1']) {
        await page.locator('#roughness').fill(roughness);
        const [low, high] = await range(page);
        assert.ok(low >= 252 && high <= 255, `metallic ${metallic}, roughness ${roughness}: ${low}..${high}`);
      }
    }
    await page.locator('#furnace').uncheck();
    const [low] = await range(page);
    assert.ok(low < 200, `the random cube map is back: lowest ${low}`);
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  // Part 6's material is worked out at the vertices (envmap.vert's shade_lit); the fragment stage,
  // which the editor edits on WebGL2, looks C_r(r) up and weighs it by what the vertices give.
  test('"Edit" on part 6: the fragment weighs its lookup by the vertex stage\'s weights; without the specular one, no reflection', async () => {
    const {page, files, original} = await openPartSixEditor('?part=6&animate=0&size=128x128&cubemap=test-data/random-0&metallic=1&roughness=0.25');
    const weighed = 'v_specular*prefiltered + v_ambient';
    assert.ok(original.includes(weighed), 'envmap.frag weighs the lookup');
    const tinted = await page.locator('#part6 .cm-part-line').allTextContents();
    assert.ok(tinted.some((line) => line.includes(weighed)), 'the line is one of part 6\'s');
    await page.evaluate((text) => window.envmap.editor.setText(text), original.replace(weighed, 'v_ambient'));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    const [low, high] = await range(page);
    assert.ok(high - low > 0 && !(await snapshot(page)).equals(files), `the edit draws: a metal without its reflection (${low}..${high})`);
    await page.locator('#part6 .editor-bar button', {hasText: 'Reset'}).click();
    assert.match(await page.locator('.editor-status').textContent(), /^Back to the original file/);
    assert.ok((await snapshot(page)).equals(files), 'Reset draws the files\' picture again');
    await page.close();
  });
});

// Near things: the default room's folder brings its own box and probe (textures/room/room.txt), as
// it does for envmap-render; room=off in the address wins; the section's two buttons show the room
// with box projection and the same faces at infinity.
describe('near things: the box-projected room', {timeout: 4 * TIMEOUT}, () => {
  const scene = {part: 3, eye: '1.2,0.5,2.6', size: '128x128'};
  const viewLine = (page) => page.locator('#reference-cli').textContent();
  test('cubemap=textures/room draws the room as envmap-render does, box projected; room=off draws it at infinity', async () => {
    const pictures = {};
    for (const room of [undefined, 'off']) {
      const given = room ? {room} : {};
      const page = await open(`?${new URLSearchParams({...scene, ...given, animate: 0, cubemap: 'textures/room'})}`);
      assert.equal(await state(page), 'ready', await alertText(page));
      const line = await viewLine(page);
      if (room) assert.ok(!/--room=-/.test(line), line);
      else assert.match(line, /--room=-4,-1\.5,-5,4,3,4 --probe=0\.2,0\.1,-0\.3/, 'the folder\'s room in the view');
      const png = path.join(out, `room-${room ?? 'projected'}-browser.png`);
      writeFileSync(png, pictures[room ?? 'projected'] = await snapshot(page));
      assert.deepEqual(page.errors, []);
      await page.close();
      const args = [...Object.entries({...scene, ...given}).map(([k, v]) => `--${k}=${v}`),
                    `--cubemap=${path.join(SITE, 'textures', 'room')}`, `--compare=${png}`, '--min-psnr=40'];
      const cli = spawnSync(RENDER, args, {encoding: 'utf8'});
      console.log(`# the room ${room ? 'at infinity' : 'box projected'}, page vs envmap-render: ${cli.stdout.trim()}`);
      assert.equal(cli.status, 0, cli.stdout + cli.stderr);
    }
    assert.ok(!pictures.projected.equals(pictures.off), 'box projection changes the picture');
  });

  test('"The room, box projected" and "The same faces at infinity" show the two, and the sky again has no room', async () => {
    const page = await open('?animate=0&size=128x128');
    assert.equal(await state(page), 'ready', await alertText(page));
    const sky = await snapshot(page);
    await page.locator('#show-room').click();
    await page.waitForFunction(() => /--room=-4/.test(document.getElementById('reference-cli').textContent), null, {timeout: TIMEOUT});
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, {timeout: TIMEOUT});
    const projected = await snapshot(page);
    assert.equal(await page.locator('#cubemap').inputValue(), 'textures/room');
    await page.locator('#show-room-infinite').click();
    await page.waitForFunction(() => !/--room=-4/.test(document.getElementById('reference-cli').textContent), null, {timeout: TIMEOUT});
    const infinite = await snapshot(page);
    assert.ok(!projected.equals(infinite) && !projected.equals(sky), 'three different pictures');
    await page.locator('#cubemap').selectOption('textures/sky');
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, {timeout: TIMEOUT});
    assert.ok(!/--room=/.test(await viewLine(page)), 'the sky has no room');
    assert.ok((await snapshot(page)).equals(sky), 'the sky as it was');
    assert.deepEqual(page.errors, []);
    await page.close();
  });
});

// Near things, the moon: the section's button puts it beside the mirror (orbiting), its menu sets
// the faces a frame, and "Measure each choice" says what each costs; the room menu takes it away
// (a room's cube map is not at infinity), with no error.
describe('near things: the moon and its dynamic cube map', {timeout: 4 * TIMEOUT}, () => {
  const viewLine = (page) => page.locator('#reference-cli').textContent();
  test('"The moon, orbiting", its faces a frame, the measured cost, and the room menu after it', async () => {
    const page = await open('?animate=0&size=128x128');
    assert.equal(await state(page), 'ready', await alertText(page));
    const sky = await snapshot(page);
    await page.locator('#show-moon').scrollIntoViewIfNeeded();
    await page.locator('#moon-faces').selectOption('2');
    await page.locator('#show-moon').click();
    await page.waitForFunction(() => /--moon=2\.4,0\.3,0\.4,0\.45/.test(document.getElementById('reference-cli').textContent),
                               null, {timeout: TIMEOUT});
    assert.match(await viewLine(page), /--dynamic-faces-per-frame=2/);
    assert.equal(await page.evaluate(() => document.getElementById('animate').checked), true, 'it orbits');
    assert.ok(!(await snapshot(page)).equals(sky), 'the moon is in the picture');
    await page.locator('#moon-faces').selectOption('6');
    assert.ok(!/--dynamic-faces-per-frame/.test(await viewLine(page)), '6 is the default');
    await page.locator('#measure-moon').click();
    await page.waitForFunction(() => /without the moon/.test(document.getElementById('moon-cost').textContent), null,
                               {timeout: 4 * TIMEOUT});
    const cost = await page.locator('#moon-cost').textContent();
    assert.match(cost, /without the moon [\d.]+ ms; with it, by faces a frame, 1: [\d.]+ ms, 2: [\d.]+ ms, 3: [\d.]+ ms, 6: [\d.]+ ms\./);
    console.log(`# ${cost}`);
    assert.match(await viewLine(page), /--moon=2\.4/, 'the moon stays after the measurement');
    await page.locator('#cubemap').selectOption('textures/room');
    await page.waitForFunction(() => /--room=-4/.test(document.getElementById('reference-cli').textContent), null, {timeout: TIMEOUT});
    assert.ok(!/--moon=/.test(await viewLine(page)), 'the room comes without the moon');
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.deepEqual(page.errors, []);
    await page.close();
  });
});

// A dropped picture: a DataTransfer with the file, as a drop from the desktop delivers it.
async function dropPicture(page, file, name) {
  const bytes = readFileSync(file).toString('base64');
  await page.evaluate(([bytes, name]) => {
    const data = new DataTransfer();
    data.items.add(new File([Uint8Array.from(atob(bytes), (c) => c.charCodeAt(0))], name, {type: 'image/png'}));
    document.getElementById('check-drop').dispatchEvent(new DragEvent('drop', {dataTransfer: data, bubbles: true, cancelable: true}));
  }, [bytes, name]);
  await page.waitForFunction(() => !document.getElementById('check-verdict').hidden, null, {timeout: TIMEOUT});
  return page.locator('#check-verdict').textContent();
}

describe('the workbench: editing a part\'s shader, and checking a picture', {timeout: 6 * TIMEOUT}, () => {
  const view = '?part=3&animate=0&size=128x128&eye=1.6,0.9,2.2&cubemap=test-data/random-0';
  const editorText = (page) => page.evaluate(() => window.envmap.editor.text());
  const setEditorText = (page, text) => page.evaluate((text) => window.envmap.editor.setText(text), text);
  const built = (page) => page.waitForFunction(() => /^(Built|Not built)/.test(document.querySelector('.editor-status')?.textContent ?? ''),
                                               null, {timeout: TIMEOUT});

  test('an error is shown at its line, the last good program keeps drawing, a correct rewrite draws the same, Reset restores', async () => {
    const page = await open(view);
    assert.equal(await state(page), 'ready', await alertText(page));
    const before = await snapshot(page);
    await page.locator('#part3 summary').click();
    await page.locator('#part3 button', {hasText: 'Edit'}).click();
    await page.locator('#part3 .cm-editor').waitFor({timeout: TIMEOUT});
    const original = await editorText(page);
    const lines = original.split('\n');
    const at = lines.findIndex((line) => line.includes('#elif MODE == MODE_MIRROR')) + 2;  // the line after it, 1-based
    const broken = [...lines.slice(0, at - 1), '    vec3 oops = ;', ...lines.slice(at - 1)].join('\n');
    await setEditorText(page, broken);
    await built(page);
    assert.match(await page.locator('.editor-status').textContent(), new RegExp(`^Not built \\(line ${at}\\)`));
    assert.equal(await page.locator('.cm-error-line').count(), 1, 'one line is marked');
    const marked = await page.locator('.cm-error-line').evaluate((line) => line.textContent);
    assert.equal(marked.trim(), 'vec3 oops = ;', 'the marked line is the broken one');
    assert.match(await alertText(page), /ERROR|error/, 'the driver\'s log is in the page\'s alert');
    assert.ok((await snapshot(page)).equals(before), 'the last good program keeps drawing');

    // reflect() written out by hand: the same picture.
    const byHand = original.replace('environment(reflect(v_position - u_eye, normalize(v_normal)))',
      'environment((v_position - u_eye) - 2.0*dot(normalize(v_normal), v_position - u_eye)*normalize(v_normal))');
    assert.notEqual(byHand, original, 'the test still finds the mirror\'s lookup');
    await page.waitForTimeout(50);
    await setEditorText(page, byHand);
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    const db = await psnrOf(page, await snapshot(page), before);
    console.log(`# reflect by hand against reflect(): ${db.toFixed(1)} dB`);
    assert.ok(db >= 40, `a correct rewrite draws the same picture: ${db} dB`);

    // The eye ray reversed: a wrong picture.
    await setEditorText(page, original.replace('reflect(v_position - u_eye,', 'reflect(u_eye - v_position,'));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    const wrong = await psnrOf(page, await snapshot(page), before);
    assert.ok(wrong < 30, `the eye ray reversed is a different picture: ${wrong} dB`);
    const liveCheck = async () => {
      await page.locator('#part3 .editor-bar button', {hasText: 'Compare with the reference'}).click();
      // The comparison runs in the environment module (loaded on first use): done when the line says so.
      await page.waitForFunction(() => !/^(Comparing…)?$/.test(document.querySelector('#part3 .editor-compare p').textContent),
                                 null, {timeout: TIMEOUT});
      return page.locator('#part3 .editor-compare p').textContent();
    };
    // ... and names it, with where to look (the page's catalogue, web/check.js).
    assert.match(await liveCheck(), /: differs; likely mistake: eye-reversed: .* dB\)Where to look: the incident ray/,
                 'the live check catches the reversed eye ray, and names it');
    // +X and -X swapped (and mirrored): caught.
    await setEditorText(page, original.replace('vec3 environment(vec3 direction) {', 'vec3 environment(vec3 direction) {\n    direction.x = -direction.x;'));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    const swapped = await liveCheck();
    console.log(`# live check, x mirrored: ${swapped}`);
    assert.match(swapped, /: differs; likely mistake: /, 'the live check catches two faces swapped');
    // M_tex left out of the background: the quad's own NDC position as the direction.
    await setEditorText(page, original.replace('toward(u_eye, v_direction)', 'toward(u_eye, v_position)'));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    const noMtex = await liveCheck();
    console.log(`# live check, M_tex left out: ${noMtex}`);
    assert.match(noMtex, /: differs; likely mistake: /, 'the live check catches M_tex left out');
    await setEditorText(page, byHand);
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    assert.match(await liveCheck(), /: matches$/, 'the live check passes the hand-written reflect');

    // Kept in this browser, but not built when the page opens again: it offers to restore them.
    await page.reload();
    await settled(page);
    assert.ok((await snapshot(page)).equals(before), 'stored edits are not built on load');
    await page.locator('#part3 summary').click();
    await page.locator('#part3 button', {hasText: 'Restore my edits'}).click();
    await page.locator('#part3 .cm-editor').waitFor({timeout: TIMEOUT});
    await page.waitForFunction(() => document.querySelector('.editor-status')?.textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    assert.equal(await editorText(page), byHand, 'the last edits come back');
    await page.locator('#part3 .editor-bar button', {hasText: 'Reset'}).click();
    assert.ok((await snapshot(page)).equals(before), 'Reset draws the original program again');
    assert.equal(await editorText(page), original);
    assert.equal(await page.evaluate(() => localStorage.getItem('envmap-edit-part-3')), null, 'Reset forgets the edits');
    await page.close();
  });

  test('the editor warns of a loop without a constant bound', async () => {
    const page = await open(view);
    await page.locator('#part3 summary').click();
    await page.locator('#part3 button', {hasText: 'Edit'}).click();
    await page.locator('#part3 .cm-editor').waitFor({timeout: TIMEOUT});
    const original = await editorText(page);
    await setEditorText(page, original.replace('void main() {', 'void main() {\n    for (int k = 0; k < int(u_eye.x); ++k) {}'));
    await built(page);
    assert.match(await page.locator('.editor-warning').textContent(), /loop without a constant bound/);
    await page.close();
  });

  test('"Check my picture": the native renderer\'s picture of the view matches, a mirrored one differs, a non-image is named', async () => {
    const native = path.join(out, 'check-native.png');
    execFileSync(RENDER, ['--part=3', '--size=128x128', '--eye=1.6,0.9,2.2', `--cubemap=${path.join(data, 'random-0')}`,
                          `--output=${native}`]);
    const mirrored = path.join(out, 'check-mirrored.png');
    execFileSync('convert', [native, '-flop', mirrored]);
    const page = await open(view);
    assert.equal(await state(page), 'ready', await alertText(page));
    const verdict = await dropPicture(page, native, 'mine.png');
    console.log(`# check, native picture: ${verdict}`);
    assert.match(verdict, /^mine\.png: \d+\.\d dB PSNR, .*: matches$/);
    assert.ok(Number(/(\d+\.\d) dB/.exec(verdict)[1]) >= 35);
    assert.ok(await page.locator('#check-pictures').isVisible());
    assert.match(await dropPicture(page, mirrored, 'mirrored.png'), /^mirrored\.png: .*: differs$/);
    assert.match(await page.locator('#check-verdict').getAttribute('class'), /differs/);
    writeFileSync(path.join(out, 'not-an-image.png'), 'this is text');
    assert.match(await dropPicture(page, path.join(out, 'not-an-image.png'), 'notes.png'), /^notes\.png: not a picture/);
    const cli = await page.locator('#reference-cli').textContent();
    assert.match(cli, /^envmap-render --part=3 --size=128x128 --eye=1\.6,0\.9,2\.2 --target=0,0,0 --up=0,1,0 --fovy=45 /);
    await page.locator('#check').scrollIntoViewIfNeeded();
    await page.screenshot({path: path.join(out, 'check-my-picture.png'), fullPage: false});
    await page.close();
  });
});

describe('the workbench as a student uses it', {timeout: 8 * TIMEOUT}, () => {
  const caption = (page) => page.locator('#caption-code').textContent();
  // Part 3's editor opened as a student opens it: the listing, then "Edit".
  async function openPart3Editor(options) {
    const page = await open('?part=3&animate=0&size=64x64&cubemap=test-data/random-0', options);
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.locator('#part3 summary').click();
    await page.locator('#part3 button', {hasText: 'Edit'}).click();
    await page.locator('#part3 .cm-editor').waitFor({timeout: TIMEOUT});
    return page;
  }

  test('digits typed into the shader editor are the editor\'s: the part stays, the keys work again outside it', async () => {
    const page = await openPart3Editor();
    // Real keys into CodeMirror's editable area (a synthetic event types nothing there).
    await page.locator('#part3 .cm-content').click();
    await page.keyboard.press('Control+End');
    await page.keyboard.type('// 0.5*1234');
    assert.equal(await caption(page), 'W07P3', 'the part stays 3 while typing digits in the editor');
    assert.equal(await page.evaluate(() => window.envmap.editor.text().endsWith('// 0.5*1234')), true,
                 'the digits went into the editor');
    await page.locator('#part3 .cm-content').press('5');
    assert.equal(await caption(page), 'W07P3');
    // Outside the editor the part keys act as before, on the page and on a focused part radio.
    await page.locator('#caption').click();
    await page.keyboard.press('4');
    assert.equal(await caption(page), 'W07P4');
    await page.locator('input[name=part][value="2"]').focus();
    await page.keyboard.press('1');
    assert.equal(await caption(page), 'W07P1');
    await page.close();
  });

  test('the editor opens at the part\'s lines; a missing ; points at its line; a stale comparison goes, and none of a program that does not build', async () => {
    const page = await openPart3Editor();
    // Part 3's block is tinted and in sight, not line 1.
    const tinted = await page.locator('#part3 .cm-part-line').allTextContents();
    assert.ok(tinted.some((line) => line.includes('environment(reflect(v_position - u_eye, normalize(v_normal)));')), tinted.join('\n'));
    assert.ok(tinted.every((line) => !line.includes('rotate_to_normal')), 'only part 3\'s lines');
    assert.ok(await page.locator('#part3 .cm-part-line').first().isVisible(), 'scrolled to the part\'s lines');
    // CodeMirror scrolls in its next measure (an animation frame after the editor is made): within
    // a second, not at once. (Read at once, this failed about one run in three on a loaded machine.)
    await page.waitForFunction(() => document.querySelector('#part3 .cm-scroller').scrollTop > 0, null, {timeout: 1000})
      .catch(() => {});
    const scrolled = await page.locator('#part3 .cm-scroller').evaluate((scroller) => scroller.scrollTop);
    assert.ok(scrolled > 0, `the editor opens at the part's lines, not at line 1 (scrollTop ${scrolled})`);
    const original = await page.evaluate(() => window.envmap.editor.text());
    const lines = original.split('\n');
    const lookup = lines.findIndex((line) => line.includes('vec3 colour = environment(reflect(v_position - u_eye')) + 1;

    // A comparison (of an edit that builds), then an edit: the figures of the text before it go.
    await page.evaluate((text) => window.envmap.editor.setText(text), original.replace('void main() {', 'void main() {  // mine'));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    const compare = page.locator('#part3 .editor-bar button', {hasText: 'Compare with the reference'});
    await compare.click();
    await page.waitForFunction(() => /: (matches|differs)$/.test(document.querySelector('#part3 .editor-compare p').textContent),
                               null, {timeout: TIMEOUT});
    assert.match(await page.locator('#part3 .heat-key').textContent(), /the same.*32 levels off.*64.*96 or more.*outline/);
    // The ';' of part 3's lookup left out: the compiler names a later line; the status names this one.
    await page.evaluate((text) => window.envmap.editor.setText(text),
                        original.replace('normalize(v_normal)));\n', 'normalize(v_normal)))\n'));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Not built'), null, {timeout: TIMEOUT});
    const status = await page.locator('.editor-status').textContent();
    const reported = Number(/^Not built \(line (\d+)/.exec(status)[1]);
    assert.ok(reported > lookup, `the compiler reports line ${reported}, after the lookup's line ${lookup}`);
    assert.match(status, new RegExp(`the cause may be on line ${lookup}, the last line of code before it`));
    assert.equal(await page.locator('#part3 .editor-compare').isHidden(), true, 'the comparison before the edit is gone');
    await compare.click();
    assert.match(await page.locator('#part3 .editor-compare p').textContent(), /^Not compared: your program does not build/);
    // Reset: back to the file, no comparison left on screen.
    await page.locator('#part3 .editor-bar button', {hasText: 'Reset'}).click();
    assert.equal(await page.locator('#part3 .editor-compare').isHidden(), true);
    assert.match(await page.locator('.editor-status').textContent(), /^Back to the original file/);
    await page.close();
  });

  test('a message over the picture can be closed; the key hint is beside the picture and names the arrow keys', async () => {
    const page = await open('?part=3&animate=0&size=64x64&cubemap=test-data/random-0&ior=9');
    assert.equal(await state(page), 'error');
    assert.match(await alertText(page), /ior: expected a number from 1 to 3/);
    await page.locator('#alert-close').click();
    assert.equal(await page.locator('#alert').isHidden(), true, 'Close hides it');
    assert.equal(await page.locator('#alert-close').isHidden(), true, 'and its button');
    const hint = await page.locator('#viewer .hint').textContent();
    assert.match(hint, /arrow keys/);
    assert.match(hint, /\+/);
    const [caption, hintBox] = await Promise.all([page.locator('#caption').boundingBox(), page.locator('#viewer .hint').boundingBox()]);
    assert.ok(hintBox.y - caption.y < 60, `the hint is just under the caption (${hintBox.y - caption.y}px)`);
    await page.close();
  });

  test('on a phone, a small picture stays in sight while the shader is edited', async () => {
    const page = await openPart3Editor({viewport: {width: 390, height: 844}});
    await page.locator('#part3 .editor-bar').scrollIntoViewIfNeeded();
    const box = await page.locator('#view').boundingBox();
    assert.ok(box.width >= 100 && box.width <= 240, `a small picture (${box.width}px wide)`);
    assert.ok(box.y >= 0 && box.y + box.height <= 844 && box.x >= 0 && box.x + box.width <= 390, `in sight: ${JSON.stringify(box)}`);
    const editor = await page.locator('#part3 .editor-bar').boundingBox();
    assert.ok(editor.y >= 0 && editor.y < 844, 'beside the editor');
    const before = await snapshot(page);
    await page.evaluate(() => window.envmap.editor.setText(window.envmap.editor.text()
      .replace('environment(reflect(v_position - u_eye, normalize(v_normal)))', 'environment(normalize(v_normal))')));
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
    assert.ok(!(await snapshot(page)).equals(before), 'the small picture shows the edited program');
    await page.screenshot({path: path.join(out, 'editor-phone.png')});
    await page.close();
  });

  test('"Download these faces" gives the course\'s six files in one .zip, which draw the same picture natively', async () => {
    const {unzipSync} = await import('fflate');
    for (const [source, extension] of [['random-0', '.png'], ['random-hdr', '.hdr']]) {
      const page = await open(`?part=3&animate=0&size=64x64&cubemap=test-data/${source}`);
      assert.equal(await state(page), 'ready', await alertText(page));
      const [download] = await Promise.all([page.waitForEvent('download', {timeout: TIMEOUT}),
                                            page.locator('#download-faces').click()]);
      assert.equal(download.suggestedFilename(), 'envmap-faces-course.zip');
      const zip = unzipSync(readFileSync(await download.path()));
      const names = ['cm_left', 'cm_right', 'cm_top', 'cm_bottom', 'cm_back', 'cm_front'].map((stem) => stem + extension);
      assert.deepEqual(Object.keys(zip).sort(), [...names].sort());
      const folder = path.join(out, `downloaded-${source}`);
      mkdirSync(folder, {recursive: true});
      for (const name of names) writeFileSync(path.join(folder, name), zip[name]);
      const render = (cubemap, file) => {
        execFileSync(RENDER, ['--part=3', '--size=64x64', '--eye=1.6,0.9,2.2', `--cubemap=${cubemap}`, `--output=${file}`]);
        return readFileSync(file);
      };
      const mine = render(folder, path.join(out, `downloaded-${source}.png`));
      const theirs = render(path.join(data, source), path.join(out, `source-${source}.png`));
      const db = await psnrOf(page, mine, theirs);
      console.log(`# downloaded ${source} faces against the source: ${db === Infinity ? 'identical' : `${db.toFixed(1)} dB`}`);
      assert.ok(extension === '.png' ? db === Infinity : db >= 45, `${source}: ${db} dB`);
      assert.match(await page.locator('#download-faces + .hint-inline').textContent(), /cm_left/);
      await page.close();
    }
  });

  test('"Check your own solution": a coarser sphere (subdivision 4) matches the reference view at 6, a level-3 one differs', async () => {
    const page = await open('?part=3&animate=0&size=128x128&cubemap=test-data/random-0');
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.locator('#use-reference-view').click();
    await page.waitForFunction(() => /--size=512x512/.test(document.getElementById('reference-cli').textContent), null, {timeout: TIMEOUT});
    const options = (await page.locator('#reference-cli').textContent()).replace(/^envmap-render /, '').replace(/ --output reference\.png$/, '').split(' ');
    for (const [level, verdict] of [[4, /; the reference's sphere at subdivision 4\): matches$/], [3, /: differs$/]]) {
      const picture = path.join(out, `check-subdivision-${level}.png`);
      execFileSync(RENDER, [...options.filter((word) => !word.startsWith('--subdivisions=')), `--subdivisions=${level}`,
                            `--cubemap=${path.join(data, 'random-0')}`, `--output=${picture}`]);
      const text = await dropPicture(page, picture, `level-${level}.png`);
      console.log(`# check, a sphere at subdivision ${level}: ${text}`);
      assert.match(text, verdict);
    }
    await page.close();
  });

  // The CPU reference's own mistaken pictures (envmap-web-tool mistake): the page names each as
  // envmap-render --compare does, with its hint, and says "none known" for a picture of nothing in
  // the catalogue.
  test('a picture that differs is told its likely mistake and where to look, as envmap-render --compare tells it', async () => {
    const scene = ['--part=3', '--size=128x128', '--eye=1.6,0.9,2.2'];
    tool('cubemap', '--out', path.join(data, 'smooth'), '--layout', '0', '--face-size', '1', '--seed', '0', '--panorama', 'on');
    const page = await open('?part=3&size=128x128&eye=1.6,0.9,2.2&animate=0&cubemap=test-data/smooth');
    assert.equal(await state(page), 'ready', await alertText(page));
    const named = async (picture, name) => {
      await dropPicture(page, picture, name);
      await page.waitForFunction(() => /^likely mistake: /.test(document.getElementById('check-mistake')?.textContent),
                                 null, {timeout: TIMEOUT});
      return page.locator('#check-mistake').textContent();
    };
    for (const id of ['flipped-vertically', 'x-faces-swapped', 'faces-not-flipped', 'eye-reversed', 'reflect-arguments-swapped']) {
      const picture = path.join(out, `mistake-${id}.png`);
      tool('mistake', '--out', picture, '--id', id, '--face-size', '1', '--seed', '0', '--panorama', 'on', ...scene);
      const line = await named(picture, `${id}.png`);
      console.log(`# the page on ${id}.png: ${line}`);
      assert.match(await page.locator('#check-verdict').textContent(), new RegExp(`^${id}\\.png: .*: differs$`));
      const cli = spawnSync(RENDER, [...scene, `--cubemap=${path.join(data, 'smooth')}`, `--compare=${picture}`],
                            {encoding: 'utf8'});
      assert.equal(cli.status, 1, cli.stderr);
      const cliId = /^likely mistake: ([a-z0-9-]+):/m.exec(cli.stdout)?.[1];
      assert.equal(cliId, id, `envmap-render --compare: ${cli.stdout}`);
      assert.match(line, new RegExp(`^likely mistake: ${id}: .* \\(\\d+\\.\\d dB\\)Where to look: \\S`));
    }
    // Noise is no mistake of the catalogue.
    const noise = path.join(out, 'mistake-noise.png');
    execFileSync('convert', ['-size', '128x128', 'xc:', '+noise', 'Random', noise]);
    assert.equal(await named(noise, 'noise.png'), 'likely mistake: none known');
    // A match has no such line.
    const right = path.join(out, 'mistake-none.png');
    execFileSync(RENDER, [...scene, `--cubemap=${path.join(data, 'smooth')}`, `--output=${right}`]);
    assert.match(await dropPicture(page, right, 'right.png'), /: matches$/);
    assert.equal(await page.locator('#check-mistake').isVisible(), false);
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  // The command line the section shows, as arguments for envmap-render (without its --output).
  const shownOptions = async (page) => (await page.locator('#reference-cli').textContent())
    .replace(/^envmap-render /, '').replace(/ --output reference\.png$/, '').split(' ');
  test('with orbit on, the check holds the view still: the view it shows, rendered 3 s later, matches', async () => {
    const page = await open('?part=3&size=128x128&cubemap=test-data/random-0');  // orbit on, the default
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.equal(await page.locator('#animate').isChecked(), true, 'the orbit runs');
    await page.locator('#check').scrollIntoViewIfNeeded();
    await page.locator('#check-drop').hover();
    const options = await shownOptions(page);
    assert.equal(await page.locator('#animate').isChecked(), false, 'using the section stops the orbit');
    const picture = path.join(out, 'check-orbit.png');
    execFileSync(RENDER, [...options, `--cubemap=${path.join(data, 'random-0')}`, `--output=${picture}`]);
    await page.waitForTimeout(3000);  // the student saves their picture, then drops it
    assert.deepEqual(await shownOptions(page), options, 'the lines did not move');
    const verdict = await dropPicture(page, picture, 'mine.png');
    console.log(`# check with orbit on, 3 s later: ${verdict}`);
    assert.match(verdict, /^mine\.png: .*: matches$/);
    await page.close();
  });

  test('"Use the reference view" sets the course\'s 512x512 view; Copy copies each line', async () => {
    const context = await browser.newContext({viewport: {width: 1280, height: 800}, deviceScaleFactor: 1,
                                              permissions: ['clipboard-read', 'clipboard-write']});
    const page = await open('?part=3&size=128x128&cubemap=test-data/random-0', {in: context});
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.locator('#use-reference-view').click();
    await page.waitForFunction(() => /--size=512x512/.test(document.getElementById('reference-cli').textContent),
                               null, {timeout: TIMEOUT});
    assert.equal(await page.locator('#reference-cli').textContent(),
                 'envmap-render --part=3 --size=512x512 --eye=1.9,0.45,2 --target=0,0,0 --up=0,1,0 --fovy=45 ' +
                 '--near=0.1 --far=10 --subdivisions=6 --output reference.png');
    assert.match(await page.locator('#reference-url').textContent(),
                 /\?part=3&size=512x512&eye=1\.9,0\.45,2&target=0,0,0&up=0,1,0&fovy=45&near=0\.1&far=10&subdivisions=6&animate=0$/);
    assert.equal(await page.locator('#animate').isChecked(), false);
    assert.match(await page.locator('#subdivisions-out').textContent(), /^6 /);
    const picture = path.join(out, 'check-reference-view.png');
    execFileSync(RENDER, [...await shownOptions(page), `--cubemap=${path.join(data, 'random-0')}`, `--output=${picture}`]);
    assert.match(await dropPicture(page, picture, 'reference-view.png'), /^reference-view\.png: .*: matches$/);
    for (const [index, id] of [[0, 'reference-cli'], [1, 'reference-url']]) {
      await page.locator('#check button.copy').nth(index).click();
      await page.waitForFunction((index) => document.querySelectorAll('#check button.copy')[index].textContent !== 'Copy',
                                 index, {timeout: TIMEOUT});
      assert.equal(await page.evaluate(() => navigator.clipboard.readText()), await page.locator(`#${id}`).textContent());
    }
    await context.close();
  });
});

// "Try it yourself": each part's starting shader draws, its checkpoint says ✘ and names the likely
// mistake; the student's fix (typed into the editor) says ✔, and the progress is kept.
describe('the lab: Try it yourself', {timeout: 12 * TIMEOUT}, () => {
  const FIXES = {
    1: ['vec3 colour = 0.5 + 0.5*n;', 'vec3 colour = texture(u_cube_map, n).rgb;', 'none known'],
    2: ['vec3 colour = vec3(0.1);', 'vec3 colour = texture(u_cube_map, v_direction).rgb;', 'part-1'],
    3: ['vec3 direction = n;', 'vec3 direction = reflect(v_position - u_eye, n);', 'normal-lookup'],
    4: ['vec3 bumped = n;', 'vec3 bumped = normalize(rotate_to_normal(n, 2.0*c - 1.0));', 'part-3'],
  };
  const checkpoint = (page) => page.waitForFunction(() => /^[✔✘]/.test(document.querySelector('.editor-compare p')?.textContent ?? ''),
                                                    null, {timeout: TIMEOUT}).then(() => page.locator('.editor-compare p').textContent());
  for (const [part, [todo, fix, mistake]] of Object.entries(FIXES)) {
    test(`part ${part}: the starting shader draws and is told ✘ ${mistake}…; the fix is told ✔`, async () => {
      const page = await open(`?part=${part}&size=96x96&cubemap=test-data/random-0`);  // orbit on: the lab stops it
      assert.equal(await state(page), 'ready', await alertText(page));
      const before = await snapshot(page);
      await page.locator(`#part${part} summary`).click();
      await page.locator(`#part${part} button`, {hasText: 'Try it yourself'}).click();
      await page.locator(`#part${part} .cm-editor`).waitFor({timeout: TIMEOUT});
      assert.equal(await page.locator('#animate').isChecked(), false, 'the lab holds the view still');
      assert.match(await page.evaluate(() => window.envmap.editor.text()), /TODO/);
      const wrong = await checkpoint(page);
      console.log(`# lab part ${part}, the starting shader: ${wrong}`);
      assert.match(wrong, new RegExp(`^✘ .*: differs; likely mistake: ${mistake}`));
      assert.ok(!(await snapshot(page)).equals(before), 'the picture shows the student\'s program');
      await page.evaluate(([todo, fix]) => window.envmap.editor.setText(window.envmap.editor.text().replace(todo, fix)), [todo, fix]);
      await page.waitForFunction(() => /^✔/.test(document.querySelector('.editor-compare p')?.textContent ?? ''), null, {timeout: TIMEOUT});
      assert.match(await page.locator('.editor-compare p').textContent(), /^✔ .*: matches$/);
      assert.match(await page.locator('.editor-progress').textContent(), new RegExp(`part ${part} ✔`));
      assert.equal(JSON.parse(await page.evaluate(() => localStorage.getItem('envmap-lab')))[part], true);
      assert.deepEqual(page.errors, []);
      await page.close();
    });
  }
});

describe('bring your own environment', {timeout: 30 * TIMEOUT}, () => {
  const scene = {size: '128x128', eye: '1.6,0.9,2.2', fovy: '45', subdivisions: 6};
  const query = (extra) => `?${new URLSearchParams({...scene, animate: 0, ...extra})}`;

  // The page's render against envmap-render's of the same file and view, and (for crosses and
  // strips, which hold random_cube_map(16, seed) texel for texel) against the CPU reference.
  async function matches(cubemap, extra, {seed, panorama, hdrFaces} = {}) {
    const page = await open(query({cubemap: `test-data/${cubemap}`, ...extra}));
    assert.equal(await state(page), 'ready', await alertText(page));
    const name = `environment-${cubemap}-${Object.values(extra).join('-')}`;
    const browserPng = path.join(out, `${name}-browser.png`), nativePng = path.join(out, `${name}-native.png`);
    writeFileSync(browserPng, await snapshot(page));
    const hdr = await page.evaluate(() => document.body.dataset.hdr);
    const toneShown = await page.locator('#tone').isVisible();
    await page.close();
    const sceneArgs = Object.entries({...scene, ...extra}).map(([k, v]) => `--${k}=${v}`);
    execFileSync(RENDER, [...sceneArgs, `--cubemap=${path.join(data, cubemap)}`, `--output=${nativePng}`]);
    const result = JSON.parse(tool('compare', '--browser', browserPng, '--native', nativePng, '--face-size', `${FACE_SIZE}`,
                                   '--seed', `${seed ?? 1}`, ...(panorama ? ['--panorama', panorama] : []),
                                   ...(hdrFaces ? ['--hdr', 'on'] : []),
                                   '--dump', path.join(out, name), ...sceneArgs));
    console.log(`# ${name}: ${JSON.stringify(result)}`);
    assert.ok(result.browser_vs_native_plain >= MIN_PSNR, `browser vs native: ${result.browser_vs_native_plain} dB`);
    if (seed !== undefined || panorama) {
      assert.ok(result.browser_vs_reference >= MIN_PSNR, `browser vs reference: ${result.browser_vs_reference} dB`);
      assert.ok(result.native_vs_reference >= MIN_PSNR, `native vs reference: ${result.native_vs_reference} dB`);
    }
    return {hdr, toneShown};
  }

  test('crosses and strips: the same pictures as the six faces they hold, on the page and natively', async () => {
    await matches('hcross.png', {part: 2}, {seed: 100});
    await matches('vcross.png', {part: 3}, {seed: 101});
    await matches('hstrip.png', {part: 1}, {seed: 102});
    const {hdr, toneShown} = await matches('vstrip.png', {part: 5}, {seed: 103});
    assert.equal(hdr, '0');
    assert.equal(toneShown, false, 'no exposure slider for an 8-bit environment');
  });

  test('panoramas (PNG and .hdr) and an .hdr cross: the page draws what envmap-render draws, and what the CPU reference draws of the function the panoramas were made from', async () => {
    await matches('panorama.png', {part: 2}, {panorama: 'on'});
    const {hdr, toneShown} = await matches('panorama.hdr', {part: 3}, {panorama: 'hdr'});
    assert.equal(hdr, '1');
    assert.equal(toneShown, true, 'an HDR environment gets the exposure slider and the tone map');
    await matches('hcross.hdr', {part: 2, exposure: '-1', tonemap: 'reinhard'});
    // A folder of .hdr faces in the course's upside-down layout, decoded by the environment module.
    await matches('random-hdr', {part: 3, tonemap: 'clamp'}, {seed: 103, hdrFaces: true});
  });

  // RGBA of some pixels of the page's current frame.
  const pixels = (page, points) => page.evaluate(async (points) => {
    const image = await createImageBitmap(await (await fetch(await window.envmap.snapshot())).blob());
    const canvas = new OffscreenCanvas(image.width, image.height), context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    return points.map(([x, y]) => [...context.getImageData(x, y, 1, 1).data.slice(0, 3)]);
  }, points);
  const srgb = (x) => (x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055);
  const TONEMAPS = {
    aces: (x) => Math.min(1, Math.max(0, (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14))),
    reinhard: (x) => x / (1 + x),
    clamp: (x) => Math.min(1, x),
  };

  test('exposure and tone maps at known values, from the address and from the slider', async () => {
    // A world of radiance 1 everywhere: every pixel of part 2 is srgb(tonemap(2^EV)).
    const cases = [['aces', 0, 232], ['reinhard', 0, 188], ['clamp', -1, 188], ['reinhard', 2, 231], ['aces', -3, 115]];
    for (const [tonemap, exposure, expected] of cases) {
      const value = Math.round(255 * srgb(TONEMAPS[tonemap](2 ** exposure)));
      assert.equal(value, expected, `the test's own figure for ${tonemap} at ${exposure} EV`);
      const page = await open(query({part: 2, cubemap: 'test-data/constant.hdr', tonemap, exposure}));
      assert.equal(await state(page), 'ready', await alertText(page));
      for (const pixel of await pixels(page, [[5, 5], [64, 64], [120, 30]]))
        for (const channel of pixel) assert.ok(Math.abs(channel - expected) <= 1, `${tonemap} ${exposure} EV: ${pixel} vs ${expected}`);
      await page.close();
    }
    // The slider and the menu: reinhard at -2 EV is srgb(0.25 / 1.25).
    const page = await open(query({part: 2, cubemap: 'test-data/constant.hdr'}));
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.locator('#tonemap').selectOption('reinhard');
    await page.locator('#exposure').evaluate((slider) => {
      slider.value = '-2';
      slider.dispatchEvent(new Event('input', {bubbles: true}));
    });
    assert.equal(await page.locator('#exposure-out').textContent(), '-2 EV');
    const expected = Math.round(255 * srgb(0.2));
    for (const channel of (await pixels(page, [[64, 64]]))[0]) assert.ok(Math.abs(channel - expected) <= 1, `${channel} vs ${expected}`);
    await page.close();
  });

  test('the debug views match envmap-render; the face view names each face\'s file; uv is part 4\'s only', async () => {
    for (const [part, view] of [[3, 'face'], [2, 'direction'], [5, 'direction'], [4, 'uv'], [5, 'face']]) {
      const page = await open(query({part, view, cubemap: 'test-data/random-0', normalmap: 'test-data/normal.png'}));
      assert.equal(await state(page), 'ready', await alertText(page));
      const name = `view-${view}-part${part}`;
      const browserPng = path.join(out, `${name}-browser.png`), nativePng = path.join(out, `${name}-native.png`);
      writeFileSync(browserPng, await snapshot(page));
      assert.ok(await page.locator('#view-help').isVisible());
      if (part === 5) assert.match(await page.locator('#view-explain').textContent(), /exit ray t₂/);
      if (view === 'face') {
        const legend = await page.locator('#face-legend li').allTextContents();
        assert.deepEqual(legend, ['+X posx.png', '−X negx.png', '+Y posy.png', '−Y negy.png', '+Z posz.png', '−Z negz.png']);
      }
      await page.close();
      const args = Object.entries({...scene, part, view}).map(([k, v]) => `--${k}=${v}`);
      execFileSync(RENDER, [...args, `--cubemap=${path.join(data, 'random-0')}`, `--normalmap=${path.join(data, 'normal.png')}`,
                            `--output=${nativePng}`]);
      const result = JSON.parse(tool('compare', '--browser', browserPng, '--native', nativePng, '--face-size', `${FACE_SIZE}`,
                                     '--seed', '100', '--normalmap', path.join(data, 'normal.png'), ...args));
      console.log(`# ${name}: ${JSON.stringify(result)}`);
      assert.ok(result.browser_vs_native_plain >= MIN_PSNR, `${name}: browser vs native ${result.browser_vs_native_plain} dB`);
      assert.ok(result.browser_vs_reference >= MIN_PSNR, `${name}: browser vs reference ${result.browser_vs_reference} dB`);
    }
    const refused = await open(query({part: 3, view: 'uv'}));
    assert.equal(await state(refused), 'error');
    assert.match(await alertText(refused), /^In the address: view: uv .*part 4/);
    await refused.close();
    // Leaving part 4 in the uv view goes back to the shaded picture.
    const page = await open(query({part: 4, view: 'uv'}));
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.keyboard.press('3');
    assert.equal(await page.locator('#debug-view').inputValue(), 'shaded');
    assert.ok(await page.locator('#view-help').isHidden());
    await page.close();
  });

  // Drops files (read here, by name) on the page's body, as a person's drop of files would.
  async function drop(page, files) {
    const list = files.map(([file, name]) => [readFileSync(file).toString('base64'), name ?? path.basename(file)]);
    // The load is over once the state has been "loading" and is something else again.
    await page.evaluate((list) => {
      window.dropLoading = false;
      new MutationObserver((records, observer) => {
        if (records.some((r) => r.oldValue === 'loading' || r.target.dataset.state === 'loading'))
          window.dropLoading = true, observer.disconnect();
      }).observe(document.body, {attributes: true, attributeOldValue: true, attributeFilter: ['data-state']});
      const data = new DataTransfer();
      for (const [bytes, name] of list) data.items.add(new File([Uint8Array.from(atob(bytes), (c) => c.charCodeAt(0))], name));
      document.body.dispatchEvent(new DragEvent('drop', {dataTransfer: data, bubbles: true, cancelable: true}));
    }, list);
    await page.waitForFunction(() => window.dropLoading && document.body.dataset.state !== 'loading', null, {timeout: TIMEOUT});
    return state(page);
  }
  const pictureOf = async (cubemap, extra = {}) => {
    const page = await open(query({part: 3, cubemap, ...extra}));
    assert.equal(await state(page), 'ready', await alertText(page));
    const picture = await snapshot(page);
    await page.close();
    return picture;
  };

  test('dropped files: six faces, one file, a chosen folder; nothing is fetched, and a lost context keeps them', async () => {
    const six = await pictureOf('test-data/random-0'), cross = await pictureOf('test-data/hcross.hdr');
    const course = await pictureOf('test-data/random-3');
    const page = await open(query({part: 3}));
    assert.equal(await state(page), 'ready', await alertText(page));
    const fetched = page.requested.length;
    assert.equal(await drop(page, FACES.map((face) => [path.join(data, 'random-0', `${face}.png`)])), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(six), 'six dropped faces draw as the same folder over http');
    assert.equal(await drop(page, [[path.join(data, 'hcross.hdr')]]), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(cross), 'a dropped .hdr cross draws as cubemap= of it');
    assert.equal(await page.evaluate(() => document.body.dataset.hdr), '1');
    assert.match(await page.locator('#cubemap option:checked').textContent(), /^Yours: hcross\.hdr$/);
    // The folder input (a folder cannot be dropped by a test: webkitGetAsEntry is null then): the
    // course's own textures/ folder, its cm_* faces among other pictures and files.
    const textures = path.join(data, 'course-textures');
    mkdirSync(textures, {recursive: true});
    for (const file of readdirSync(path.join(data, 'random-3'))) copyFileSync(path.join(data, 'random-3', file), path.join(textures, file));
    copyFileSync(path.join(data, 'normal.png'), path.join(textures, 'normalmap.png'));
    copyFileSync(path.join(data, 'random-0', 'posx.png'), path.join(textures, 'earth.png'));
    writeFileSync(path.join(textures, 'readme.txt'), 'the course\'s textures');
    await page.locator('#environment-folder').setInputFiles(textures);
    assert.equal(await settled(page), 'ready', await alertText(page));
    await page.waitForFunction(() => document.body.dataset.hdr === '0', null, {timeout: TIMEOUT});
    assert.ok((await snapshot(page)).equals(course), 'the course\'s upside-down cm_* files, from a chosen folder');
    assert.deepEqual(page.requested.slice(fetched).filter((url) => url.startsWith('/test-data/')), [],
                     'the files are read in the page, not fetched');
    // A lost context comes back with the dropped environment, without asking for it again.
    await page.evaluate(() => {
      const lose = document.getElementById('view').getContext('webgl2').getExtension('WEBGL_lose_context');
      lose.loseContext();
      setTimeout(() => lose.restoreContext(), 200);
    });
    await page.waitForFunction(() => document.body.dataset.state === 'ready', null, {timeout: TIMEOUT});
    assert.ok((await snapshot(page)).equals(course), 'the same picture after the context came back');
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  test('bad files are named with what is wrong, and the last good environment stays', async () => {
    const page = await open(query({part: 3, cubemap: 'test-data/random-0'}));
    assert.equal(await state(page), 'ready', await alertText(page));
    const before = await snapshot(page);
    const cases = [
      [[[path.join(data, 'oblong.png')]], /^oblong\.png: 50x20 is not the shape of an environment/],
      [[[path.join(data, 'truncated.hdr')]], /^truncated\.hdr: .*cut short/],
      [[[path.join(data, 'notes.txt')]], /no PNG, JPEG or \.hdr image/],
      [FACES.slice(0, 5).map((face) => [path.join(data, 'random-0', `${face}.png`)]), /negz \(-Z\) is missing/],
      [FACES.map((face) => [path.join(data, 'mixed', `${face}.png`)]), /negy\.png: 8x8, but posx\.png is 16x16/],
    ];
    for (const [files, message] of cases) {
      assert.equal(await drop(page, files), 'error');
      assert.match(await alertText(page), message);
      assert.ok((await snapshot(page)).equals(before), 'the last good picture is still drawn');
    }
    assert.equal(page.url(), base + query({part: 3, cubemap: 'test-data/random-0'}), 'the browser did not leave the page');
    await page.close();
  });

  test('a large file shows its progress in bytes', async () => {
    const page = await open(query({part: 3}));
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.evaluate(() => {
      window.progressSeen = [];
      new MutationObserver(() => window.progressSeen.push(document.getElementById('progress').textContent))
        .observe(document.getElementById('progress'), {childList: true, characterData: true, subtree: true});
    });
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Network.emulateNetworkConditions', {offline: false, latency: 0, downloadThroughput: 2 << 20, uploadThroughput: -1});
    await page.locator('#cubemap').evaluate((select) => {
      select.add(new Option('large', 'test-data/large.hdr'));
      select.value = 'test-data/large.hdr';
      select.dispatchEvent(new Event('change'));
    });
    assert.equal(await settled(page), 'ready', await alertText(page));
    const seen = await page.evaluate(() => window.progressSeen);
    assert.ok(seen.some((text) => /^Loading test-data\/large\.hdr: \d+(\.\d)? \/ \d+(\.\d)? MB$/.test(text)), seen.join(' | '));
    assert.ok(seen.some((text) => /^Converting test-data\/large\.hdr/.test(text)), seen.join(' | '));
    await page.close();
  });
});

describe('the WebGPU twin (backend=webgpu)', {timeout: 30 * TIMEOUT}, () => {
  let gpuBrowser;
  before(async () => (gpuBrowser = await launch({webgpu: true})));
  after(async () => gpuBrowser?.close());
  const scene = {size: '128x128', fovy: '45', subdivisions: 6, animate: 0, normalmap: 'test-data/normal.png'};
  const picture = async (query) => {
    const page = await open(query, {in: gpuBrowser});
    assert.equal(await state(page), 'ready', await alertText(page));
    const backend = await page.evaluate(() => document.body.dataset.backend);
    const png = await snapshot(page);
    await page.close();
    return {backend, png};
  };

  // Each part through another layout (part 4 through the course's cm_* files), an HDR one-file
  // environment, mipmaps on a minified mirror and the debug views: WebGPU against the CPU reference
  // (where it models the view) and against WebGL2 in the same browser.
  const views = [
    {part: 1, layout: 0, eye: '1.6,0.9,2.2'},
    {part: 2, layout: 1, eye: '1.6,0.9,2.2'},
    {part: 3, layout: 2, eye: '1.6,0.9,2.2'},
    {part: 4, layout: 3, eye: '1.6,0.9,2.2'},
    {part: 4, layout: 3, eye: '-1.2,-2.1,-1.9', fovy: '50'},
    {part: 5, layout: 0, eye: '1.6,0.9,2.2'},
    {part: 5, layout: 3, eye: '0.4,1.1,2.6', ior: '1.7', dispersion: '0.05'},
    {part: 5, layout: 1, eye: '-1.2,-2.1,-1.9', ior: '1.33', fresnel: 'off'},
    {part: 3, layout: 0, eye: '1.6,0.9,2.2', view: 'face'},
    {part: 5, layout: 0, eye: '1.6,0.9,2.2', view: 'direction'},
    {part: 4, layout: 3, eye: '1.6,0.9,2.2', view: 'uv'},
    {part: 3, layout: 0, eye: '0,0.6,7.5', mipmaps: 'on', glOnly: true},
    {part: 2, cubemap: 'hcross.hdr', eye: '1.6,0.9,2.2', exposure: '-1', tonemap: 'reinhard', glOnly: true},
    {part: 3, cubemap: 'panorama.hdr', eye: '1.6,0.9,2.2', glOnly: true},
    // Part 6: its light from the faces (read again by web/webgpu.js, projected by the core) and the
    // DFG table; the diffuse term alone from an HDR environment; gold through the glossy map (which
    // the reference models only in the furnace) and a grey metal in the white furnace.
    {part: 6, layout: 0, eye: '1.6,0.9,2.2'},
    {part: 6, cubemap: 'panorama.hdr', eye: '1.6,0.9,2.2', lighting: 'diffuse', 'base-color': '0.9,0.9,0.9', glOnly: true},
    {part: 6, layout: 1, eye: '-1.2,-2.1,-1.9', roughness: '0.5', metallic: '1', 'base-color': '1,0.766,0.336', glOnly: true},
    {part: 6, layout: 2, eye: '1.6,0.9,2.2', furnace: 'on', roughness: '0.75', metallic: '1', 'base-color': '0.5,0.5,0.5'},
    {part: 6, layout: 3, eye: '1.6,0.9,2.2', lighting: 'dfg'},
    {part: 6, layout: 0, eye: '1.6,0.9,2.2', grid: 'on', glOnly: true},
    // Box projection: the background, the bumpy mirror, the glass and part 6's specular in a room.
    {part: 2, layout: 1, eye: '1.6,0.9,2.2', room: ROOM, probe: PROBE},
    {part: 4, layout: 3, eye: '1.6,0.9,2.2', room: ROOM, probe: PROBE},
    {part: 5, layout: 0, eye: '1.6,0.9,2.2', room: ROOM, probe: PROBE, dispersion: '0.04'},
    {part: 6, layout: 2, eye: '1.6,0.9,2.2', room: ROOM, probe: PROBE, metallic: '1', 'base-color': '0.9,0.9,0.9'},
    // The moon: its dynamic map drawn by WebGPU (the faces' rows run the other way there), the
    // mirror, the glass and the moon in the frame, in front of the sphere; and from an HDR panorama.
    {part: 3, layout: 0, eye: '1.2,0.8,2.5', moon: '-1.6,0.2,-1,0.5'},
    {part: 5, layout: 1, eye: '1.2,0.8,2.5', moon: '2.2,1.6,4.4,0.8'},
    {part: 2, layout: 3, eye: '1.2,0.8,2.5', moon: '0.37,0.73,1.55,0.35'},
    {part: 3, cubemap: 'panorama.hdr', eye: '1.2,0.8,2.5', moon: '2.2,1.6,4.4,0.8', glOnly: true},
  ];
  for (const view of views) {
    const extra = Object.fromEntries(['fovy', 'ior', 'dispersion', 'fresnel', 'view', 'mipmaps', 'exposure', 'tonemap',
                                      'roughness', 'metallic', 'base-color', 'lighting', 'furnace', 'grid', 'room', 'probe', 'moon']
      .filter((name) => view[name] !== undefined).map((name) => [name, view[name]]));
    const cubemap = view.cubemap ?? `random-${view.layout}`;
    test(`part ${view.part}, ${cubemap}, ${view.eye} ${new URLSearchParams(extra)}`, async () => {
      const settings = {...scene, part: view.part, eye: view.eye, ...extra};
      const query = (backend) => `?${new URLSearchParams({...settings, cubemap: `test-data/${cubemap}`, backend})}`;
      const gpu = await picture(query('webgpu')), gl = await picture(query('webgl2'));
      assert.equal(gpu.backend, 'webgpu');
      assert.equal(gl.backend, 'webgl2');
      const name = `webgpu-part${view.part}-${cubemap}-${view.eye}${Object.values(extra).map((v) => `-${v}`).join('')}`;
      const gpuPng = path.join(out, `${name}-webgpu.png`), glPng = path.join(out, `${name}-webgl2.png`);
      writeFileSync(gpuPng, gpu.png);
      writeFileSync(glPng, gl.png);
      const args = Object.entries(settings).filter(([k]) => k !== 'animate' && k !== 'normalmap').map(([k, v]) => `--${k}=${v}`);
      const result = JSON.parse(tool('compare', '--browser', gpuPng, '--native', glPng, '--face-size', `${FACE_SIZE}`,
                                     '--seed', `${100 + (view.layout ?? 0)}`, '--normalmap', path.join(data, 'normal.png'),
                                     '--dump', path.join(out, name), ...args));
      console.log(`# ${name}: ${JSON.stringify(result)} (browser: WebGPU, native: WebGL2)`);
      assert.ok(result.browser_vs_native_plain >= MIN_PSNR, `WebGPU vs WebGL2: ${result.browser_vs_native_plain} dB`);
      if (!view.glOnly) assert.ok(result.browser_vs_reference >= MIN_PSNR, `WebGPU vs reference: ${result.browser_vs_reference} dB`);
    });
  }

  // Roughness: the glossy map that prefilter.wgsl draws against WebGL2's (prefilter.frag), on the
  // three parts that reflect, from an 8-bit and an HDR environment; part 3 against the CPU
  // reference's brute-force GGX integral too, as the native render tests have it. Each page is
  // opened once and its roughness slider moved, as a student would.
  const GLOSSY_PSNR = 35;
  for (const hdr of [false, true]) {
    for (const part of [3, 4, 5]) {
      test(`roughness 0.25, 0.5 and 1 on part ${part}, ${hdr ? 'HDR' : '8-bit'}: WebGPU's glossy map is WebGL2's`, async () => {
        const cubemap = hdr ? 'glossy-64-hdr' : 'glossy-64', seed = hdr ? 602 : 601;
        const settings = {...scene, part, eye: '1.6,0.9,2.2', roughness: '0.25'};
        const pages = {};
        for (const backend of ['webgpu', 'webgl2']) {
          pages[backend] = await open(`?${new URLSearchParams({...settings, cubemap: `test-data/${cubemap}`, backend})}`, {in: gpuBrowser});
          assert.equal(await state(pages[backend]), 'ready', await alertText(pages[backend]));
          await pages[backend].waitForFunction(() => document.body.dataset.controls === 'ready', null, {timeout: TIMEOUT});
        }
        for (const roughness of ['0.25', '0.5', '1']) {
          const name = `webgpu-glossy-part${part}-${cubemap}-r${roughness}`, png = {};
          for (const [backend, page] of Object.entries(pages)) {
            await page.locator('#roughness').fill(roughness);
            assert.equal(await page.locator('#roughness-out').textContent(), Number(roughness).toFixed(2));
            png[backend] = path.join(out, `${name}-${backend}.png`);
            writeFileSync(png[backend], await snapshot(page));
          }
          const args = Object.entries({...settings, roughness}).filter(([k]) => k !== 'animate' && k !== 'normalmap')
            .map(([k, v]) => `--${k}=${v}`);
          const result = JSON.parse(tool('compare', '--browser', png.webgpu, '--native', png.webgl2, '--face-size', '64',
                                         '--seed', `${seed}`, '--hdr', hdr ? 'on' : 'off', '--normalmap', path.join(data, 'normal.png'),
                                         '--dump', path.join(out, name), ...args));
          console.log(`# ${name}: ${JSON.stringify(result)} (browser: WebGPU, native: WebGL2)`);
          assert.ok(result.compared > 0.1, `the mask leaves too little to compare: ${result.compared}`);
          assert.ok(result.browser_vs_native_plain >= MIN_PSNR, `r ${roughness}: WebGPU vs WebGL2: ${result.browser_vs_native_plain} dB`);
          if (part === 3) {
            assert.ok(result.browser_vs_reference >= GLOSSY_PSNR, `r ${roughness}: WebGPU vs the GGX integral: ${result.browser_vs_reference} dB`);
            assert.ok(result.native_vs_reference >= GLOSSY_PSNR, `r ${roughness}: WebGL2 vs the GGX integral: ${result.native_vs_reference} dB`);
          }
        }
        for (const page of Object.values(pages)) {
          assert.deepEqual(page.errors, []);
          await page.close();
        }
      });
    }
  }

  test('a lost device (device.destroy()) comes back with the same picture, without downloading anything', async () => {
    const page = await open(`?${new URLSearchParams({...scene, part: 4, cubemap: 'test-data/random-0', backend: 'webgpu'})}`,
                            {in: gpuBrowser});
    assert.equal(await state(page), 'ready', await alertText(page));
    const before = await snapshot(page), fetched = page.requested.length;
    for (let round = 1; round <= 2; ++round) {
      await page.evaluate(() => window.envmap.device().destroy());
      // The state and its message read together: a second restoring can be over before a later read.
      const restoring = await page.waitForFunction(() => document.body.dataset.state === 'restoring' &&
                                                         document.getElementById('progress').textContent, null, {timeout: TIMEOUT});
      assert.match(await restoring.jsonValue(), /WebGPU device was lost \(destroyed/);
      await page.waitForFunction(() => document.body.dataset.state !== 'restoring', null, {timeout: TIMEOUT});
      assert.equal(await state(page), 'ready', await alertText(page));
      assert.ok((await snapshot(page)).equals(before), `round ${round}: the same picture`);
    }
    assert.deepEqual(page.requested.slice(fetched).filter((url) => !url.endsWith('.js')), [], 'nothing downloaded again');
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  test('a device lost while the prefilter loads, and after the glossy map is made, comes back with the same picture', async () => {
    const settings = {...scene, part: 3, eye: '1.6,0.9,2.2', cubemap: 'test-data/glossy-64', backend: 'webgpu'};
    const fresh = await open(`?${new URLSearchParams({...settings, roughness: '0.5'})}`, {in: gpuBrowser});
    assert.equal(await state(fresh), 'ready', await alertText(fresh));
    const expected = await snapshot(fresh);
    await fresh.close();

    // The mirror first; roughness 0.5 fetches prefilter.wgsl, and the device goes while it is on its way.
    let lostDuringFetch;
    const lost = new Promise((resolve) => (lostDuringFetch = resolve));
    const page = await open(`?${new URLSearchParams({...settings, roughness: '0'})}`, {
      in: gpuBrowser,
      setup: (p) => p.route('**/shaders/prefilter.wgsl', async (route) => {
        await p.evaluate(() => window.envmap.device().destroy());
        await p.waitForFunction(() => document.body.dataset.state === 'restoring', null, {timeout: TIMEOUT});
        lostDuringFetch();
        await route.continue();
      }),
    });
    assert.equal(await state(page), 'ready', await alertText(page));
    await page.waitForFunction(() => document.body.dataset.controls === 'ready', null, {timeout: TIMEOUT});
    await page.locator('#roughness').fill('0.5');
    await lost;  // the device was lost while prefilter.wgsl loaded
    await page.waitForFunction(() => document.body.dataset.state !== 'restoring', null, {timeout: TIMEOUT});
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(expected), 'the glossy picture after the loss');
    // Lost again with the glossy map made: the new device makes it again.
    await page.evaluate(() => window.envmap.device().destroy());
    await page.waitForFunction(() => document.body.dataset.state === 'restoring', null, {timeout: TIMEOUT});
    await page.waitForFunction(() => document.body.dataset.state !== 'restoring', null, {timeout: TIMEOUT});
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(expected), 'the glossy picture after the second loss');
    assert.equal(page.requested.filter((url) => url.endsWith('/shaders/prefilter.wgsl')).length, 1, 'prefilter.wgsl fetched once');
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  // The device is set up while the faces still download: a face that comes in after the renderer
  // took the images it had (here, while a glossy first frame waits for prefilter.wgsl) is drawn
  // too. (The renderer once read the images before its awaits only, and waited for ever.)
  test('faces that arrive while the device is being set up are drawn, not waited for for ever', async () => {
    const query = `?${new URLSearchParams({...scene, part: 3, eye: '1.6,0.9,2.2', cubemap: 'test-data/glossy-64',
                                           backend: 'webgpu', roughness: '0.5'})}`;
    const fresh = await open(query, {in: gpuBrowser});
    assert.equal(await state(fresh), 'ready', await alertText(fresh));
    const expected = await snapshot(fresh);
    await fresh.close();

    let prefilterAsked;
    const asked = new Promise((resolve) => (prefilterAsked = resolve));
    const page = await open(query, {
      in: gpuBrowser,
      setup: async (p) => {
        await p.route('**/test-data/glossy-64/negz.png', async (route) => (await asked, route.continue()));
        await p.route('**/shaders/prefilter.wgsl', async (route) => {
          prefilterAsked();
          await new Promise((resolve) => setTimeout(resolve, 1500));  // the last face comes in meanwhile
          await route.continue();
        });
      },
    });
    assert.equal(await state(page), 'ready', await alertText(page));
    assert.ok((await snapshot(page)).equals(expected), 'the same picture');
    assert.deepEqual(page.errors, []);
    await page.close();
  });

  // "Check your own solution" on WebGPU: the reference and every named mistake drawn offscreen by
  // WebGPU and read back (rows padded to 256 bytes: a 200x150 picture has rows of 800), compared by
  // the same core code as on WebGL2. Each picture gets the same verdict, PSNR within 0.5 dB, and
  // the same likely mistake on both.
  test('the picture check on WebGPU: the verdict, PSNR and likely mistake of WebGL2', async () => {
    tool('cubemap', '--out', path.join(data, 'smooth-gpu'), '--layout', '0', '--face-size', '1', '--seed', '0', '--panorama', 'on');
    const scene = ['--part=3', '--size=128x128', '--eye=1.6,0.9,2.2'];
    const pictures = [];
    const native = (name, options) => {
      const picture = path.join(out, `gpu-check-${name}.png`);
      execFileSync(RENDER, [...scene, ...options, `--cubemap=${path.join(data, 'smooth-gpu')}`, `--output=${picture}`]);
      pictures.push(picture);
      return picture;
    };
    native('right', []);
    native('other-size', ['--size=200x150']);
    execFileSync('convert', [pictures[0], '-flop', path.join(out, 'gpu-check-mirrored.png')]);
    pictures.push(path.join(out, 'gpu-check-mirrored.png'));
    for (const id of ['flipped-vertically', 'x-faces-swapped', 'faces-not-flipped', 'eye-reversed', 'reflect-arguments-swapped']) {
      const picture = path.join(out, `gpu-check-${id}.png`);
      tool('mistake', '--out', picture, '--id', id, '--face-size', '1', '--seed', '0', '--panorama', 'on', ...scene);
      pictures.push(picture);
    }
    const verdicts = {};
    for (const backend of ['webgpu', 'webgl2']) {
      const page = await open(`?part=3&size=128x128&eye=1.6,0.9,2.2&animate=0&cubemap=test-data/smooth-gpu&backend=${backend}`, {in: gpuBrowser});
      assert.equal(await state(page), 'ready', await alertText(page));
      assert.equal(await page.evaluate(() => document.body.dataset.backend), backend);
      verdicts[backend] = [];
      for (const picture of pictures) {
        const name = path.basename(picture);
        const verdict = await dropPicture(page, picture, name);
        let mistake = '';
        if (/differs$/.test(verdict)) {
          await page.waitForFunction(() => /^likely mistake: /.test(document.getElementById('check-mistake')?.textContent), null, {timeout: TIMEOUT});
          mistake = /^likely mistake: ([a-z0-9-]+|none known)/.exec(await page.locator('#check-mistake').textContent())[1];
        }
        verdicts[backend].push({name, verdict, mistake});
      }
      assert.deepEqual(page.errors, []);
      await page.close();
    }
    const db = (verdict) => (/: identical PSNR/.test(verdict) ? Infinity : Number(/: (\d+\.\d) dB PSNR/.exec(verdict)[1]));
    for (const [i, gpu] of verdicts.webgpu.entries()) {
      const gl = verdicts.webgl2[i];
      console.log(`# check ${gpu.name}: WebGPU "${gpu.verdict}" ${gpu.mistake} | WebGL2 "${gl.verdict}" ${gl.mistake}`);
      assert.equal(/matches$/.test(gpu.verdict), /matches$/.test(gl.verdict), `${gpu.name}: the same verdict`);
      assert.ok(Math.abs(db(gpu.verdict) - db(gl.verdict)) <= 0.5 || db(gpu.verdict) === db(gl.verdict), `${gpu.name}: PSNR within 0.5 dB`);
      assert.equal(gpu.mistake, gl.mistake, `${gpu.name}: the same likely mistake`);
    }
    assert.deepEqual(verdicts.webgpu.map((v) => /matches$/.test(v.verdict)), [true, true, false, false, false, false, false, false]);
    assert.deepEqual(verdicts.webgpu.slice(3).map((v) => v.mistake),
                     ['flipped-vertically', 'x-faces-swapped', 'faces-not-flipped', 'eye-reversed', 'reflect-arguments-swapped']);
  });

  // side-by-side=on: WebGL2 on the page's canvas, WebGPU beside it, the PSNR between them and the
  // frame time of each, for every part; the switch turns it off and on; a lost device comes back.
  test('side by side: every part at 40 dB or more between WebGL2 and WebGPU, with both frame times', async () => {
    const figures = async (page) => {
      await page.waitForFunction(() => /^WebGL2 and WebGPU: /.test(document.getElementById('pair-figures')?.textContent ?? ''),
                                 null, {timeout: TIMEOUT});
      return page.locator('#pair-figures').textContent();
    };
    for (const part of [1, 2, 3, 4, 5]) {
      const page = await open(`?${new URLSearchParams({...scene, part, eye: '1.6,0.9,2.2', cubemap: 'test-data/random-1', 'side-by-side': 'on'})}`,
                              {in: gpuBrowser});
      assert.equal(await state(page), 'ready', await alertText(page));
      const text = await figures(page);
      console.log(`# side by side, part ${part}: ${text}`);
      const match = /^WebGL2 and WebGPU: (identical|(\d+\.\d) dB PSNR) .*Frame time: WebGL2 (\d+(\.\d)?) ms, WebGPU (\d+(\.\d)?) ms \(medians of \d+/.exec(text);
      assert.ok(match, text);
      assert.ok(match[1] === 'identical' || Number(match[2]) >= MIN_PSNR, `part ${part}: ${match[1]}`);
      assert.ok(Number(match[3]) > 0 && Number(match[5]) > 0, 'both frame times');
      assert.ok(await page.locator('#side-by-side').isChecked(), 'the switch says on');
      assert.equal(await page.locator('.pair-label').allTextContents().then((l) => l.join(' ')), 'WebGL2 WebGPU');
      if (part === 4) {
        // A lost device: WebGPU's side comes back with the same picture; WebGL2's never stopped.
        const before = await page.evaluate(async () => {
          const pixels = await window.envmap.sideBySide.snapshot();
          return Array.from(pixels.data.subarray(0, 4096));
        });
        await page.evaluate(() => window.envmap.sideBySide.device().destroy());
        await page.waitForFunction(() => /WebGPU device was lost/.test(document.getElementById('pair-figures').textContent), null, {timeout: TIMEOUT});
        await page.waitForFunction(() => /^WebGPU is back|^WebGL2 and WebGPU/.test(document.getElementById('pair-figures').textContent), null, {timeout: TIMEOUT});
        const after = await page.evaluate(async () => {
          const pixels = await window.envmap.sideBySide.snapshot();
          return Array.from(pixels.data.subarray(0, 4096));
        });
        assert.deepEqual(after, before, 'the same picture after the loss');
        assert.equal(await state(page), 'ready');
        // Off: one canvas again, and the address says so; on again: the figures come back.
        await page.locator('#side-by-side').uncheck();
        assert.equal(await page.locator('#gpu-view').count(), 0);
        assert.match(await page.evaluate(() => location.search), /side-by-side=off/);
        await page.locator('#side-by-side').check();
        assert.match(await figures(page), /^WebGL2 and WebGPU: /);
      }
      assert.deepEqual(page.errors, []);
      await page.close();
    }
    // A value it cannot read is refused, naming the parameter, before anything is drawn.
    const bad = await open('?side-by-side=maybe&animate=0&size=64x64', {in: gpuBrowser});
    assert.equal(await state(bad), 'error');
    assert.match(await alertText(bad), /side-by-side/);
    await bad.close();
  });

  // "Try it yourself" on WebGPU: the lab's WGSL twins (shaders/lab/partN.wgsl), each starting shader
  // told its mistake as the GLSL one is, and each fix told ✔; kept apart from the GLSL lab.
  test('the lab on WebGPU: each WGSL starting shader is told its mistake, and the fix ✔', async () => {
    const FIXES = {
      1: ['let colour = 0.5 + 0.5 * n;', 'let colour = textureSample(cube_map, cube_sampler, n).rgb;', 'none known'],
      2: ['colour = vec3<f32>(0.1);', 'colour = textureSample(cube_map, cube_sampler, in.direction).rgb;', 'part-1'],
      3: ['let direction = n;', 'let direction = reflect(in.position - u.eye.xyz, n);', 'normal-lookup'],
      4: ['let bumped = n;', 'let bumped = normalize(rotate_to_normal(n, 2.0 * c - 1.0));', 'part-3'],
    };
    const checkpoint = (page) => page.waitForFunction(() => /^[✔✘]/.test(document.querySelector('.editor-compare p')?.textContent ?? ''),
                                                      null, {timeout: TIMEOUT}).then(() => page.locator('.editor-compare p').textContent());
    for (const [part, [todo, fix, mistake]] of Object.entries(FIXES)) {
      const page = await open(`?part=${part}&size=96x96&cubemap=test-data/random-0&normalmap=test-data/normal.png&backend=webgpu`, {in: gpuBrowser});
      assert.equal(await state(page), 'ready', await alertText(page));
      await page.locator(`#part${part} summary`).click();
      await page.locator(`#part${part} button`, {hasText: 'Try it yourself'}).click();
      await page.locator(`#part${part} .cm-editor`).waitFor({timeout: TIMEOUT});
      const titles = await page.locator(`#part${part} p.file`).allTextContents();
      assert.ok(titles.some((title) => title.startsWith(`shaders/lab/part${part}.wgsl: Try it yourself`)), titles.join(' | '));
      assert.ok((await page.evaluate(() => window.envmap.editor.text())).includes(todo));
      const wrong = await checkpoint(page);
      console.log(`# WebGPU lab part ${part}, the starting shader: ${wrong}`);
      if (part === '3') {
        // An error is named at its line in the lab's file, though it is compiled after envmap.wgsl.
        const start = await page.evaluate(() => window.envmap.editor.text());
        const line = start.split('\n').findIndex((text) => text.includes(todo)) + 1;
        await page.evaluate(([todo]) => window.envmap.editor.setText(window.envmap.editor.text().replace(todo, 'let direction = wrong;')), [todo]);
        await page.waitForFunction(() => /^Not built/.test(document.querySelector('.editor-status')?.textContent ?? ''), null, {timeout: TIMEOUT});
        assert.match(await alertText(page), new RegExp(`^shaders/lab/part3\\.wgsl:${line}:25: .*wrong`));
        await page.evaluate((start) => window.envmap.editor.setText(start), start);
        await page.waitForFunction(() => /^[✔✘]/.test(document.querySelector('.editor-compare p')?.textContent ?? ''), null, {timeout: TIMEOUT});
      }
      assert.match(wrong, new RegExp(`^✘ .*: differs; likely mistake: ${mistake}`));
      await page.evaluate(([todo, fix]) => window.envmap.editor.setText(window.envmap.editor.text().replace(todo, fix)), [todo, fix]);
      await page.waitForFunction(() => /^✔/.test(document.querySelector('.editor-compare p')?.textContent ?? ''), null, {timeout: TIMEOUT});
      assert.match(await page.locator('.editor-compare p').textContent(), /^✔ .*: matches$/);
      const kept = await page.evaluate(() => [localStorage.getItem('envmap-lab-wgsl'), localStorage.getItem('envmap-lab')]);
      assert.equal(JSON.parse(kept[0])[part], true);
      assert.equal(kept[1], null, 'the GLSL lab\'s progress is its own');
      assert.deepEqual(page.errors, []);
      await page.close();
    }
  });

  test('mistakes.wgsl, the look-up mistakes\' WebGPU twin, builds a pipeline for every mode and mistake', async () => {
    // envmap.wgsl, then mistakes.wgsl's entry point, as the module is put together.
    const code = ['envmap.wgsl', 'mistakes.wgsl'].map((file) => readFileSync(new URL(`../../shaders/${file}`, import.meta.url), 'utf8'))
      .join('\n');
    const page = await open('?backend=webgpu&animate=0', {in: gpuBrowser});
    const found = await page.evaluate(async (code) => {
      const device = await (await navigator.gpu.requestAdapter()).requestDevice();
      const module = device.createShaderModule({code});
      const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error')
        .map((m) => `${m.lineNum}:${m.linePos} ${m.message}`);
      for (const MODE of [1, 2, 3]) {
        for (const MISTAKE of [1, 2, 3, 4, 5]) {
          device.pushErrorScope('validation');
          const buffers = [{arrayStride: 12, attributes: [{shaderLocation: 0, offset: 0, format: 'float32x3'}]}];
          await device.createRenderPipelineAsync({
            layout: 'auto', primitive: {topology: 'triangle-list'},
            vertex: {module, entryPoint: 'vertex_main', constants: {MODE}, buffers},
            fragment: {module, entryPoint: 'mistake_main', constants: {MODE, MISTAKE}, targets: [{format: 'rgba8unorm'}]},
          }).catch((error) => errors.push(`MODE ${MODE}, MISTAKE ${MISTAKE}: ${error.message}`));
          const error = await device.popErrorScope();
          if (error) errors.push(`MODE ${MODE}, MISTAKE ${MISTAKE}: ${error.message}`);
        }
      }
      device.destroy();
      return errors;
    }, code);
    assert.deepEqual(found, []);
    await page.close();
  });

  test('without an adapter the page names the cause and offers WebGL2; the switch shows only where an adapter is found', async () => {
    const page = await open('?backend=webgpu&animate=0&size=64x64');  // the default browser: no WebGPU adapter
    assert.equal(await state(page), 'error');
    assert.match(await alertText(page), /WebGPU .*(no adapter|navigator\.gpu)/);
    const offer = await page.locator('#alert a.offer').getAttribute('href');
    assert.match(offer, /backend=webgl2/);
    await page.close();
    const plain = await open('?animate=0&size=64x64');
    assert.equal(await state(plain), 'ready');
    await plain.waitForTimeout(1000);
    assert.ok(await plain.locator('#backend').isHidden(), 'no switch without an adapter');
    await plain.close();
    const withAdapter = await open('?animate=0&size=64x64', {in: gpuBrowser});
    assert.equal(await state(withAdapter), 'ready');
    await withAdapter.waitForFunction(() => !document.getElementById('backend').hidden, null, {timeout: TIMEOUT});
    assert.match(await withAdapter.locator('#backend a[data-backend=webgpu]').getAttribute('href'), /backend=webgpu/);
    await withAdapter.close();
  });

  test('a WGSL error in the file is shown at its line; the listings show the WGSL beside the GLSL', async () => {
    const wgsl = readFileSync(path.join(SITE, 'shaders', 'envmap.wgsl'), 'utf8');
    const lines = wgsl.split('\n'), line = lines.findIndex((text) => text.includes('let a = -1.0 / (1.0 + abs(n.z));')) + 1;
    assert.ok(line > 0);
    const broken = wgsl.replace('let a = -1.0 / (1.0 + abs(n.z));', 'let a: i32 = -1.0 / (1.0 + abs(n.z));');
    const page = await open('?backend=webgpu&animate=0&size=64x64', {
      in: gpuBrowser,
      setup: (p) => p.route('**/shaders/envmap.wgsl', (route) => route.fulfill({body: broken, contentType: 'text/plain'})),
    });
    assert.equal(await state(page), 'error');
    assert.match(await alertText(page), new RegExp(`^shaders/envmap\\.wgsl:${line}:\\d+: `));
    await page.close();

    const rough = await open(`?${new URLSearchParams({...scene, part: 3, roughness: '0.5', backend: 'webgpu'})}`, {in: gpuBrowser});
    assert.equal(await state(rough), 'ready', await alertText(rough));
    assert.ok(await rough.locator('#surface-note').isHidden(), 'roughness is drawn here: nothing to say');
    await rough.locator('details[data-source="3"] summary').click();
    await rough.locator('details[data-source="3"] button', {hasText: 'Edit'}).waitFor({timeout: TIMEOUT});
    const files = await rough.locator('details[data-source="3"] p.file').allTextContents();
    assert.deepEqual(files, ['shaders/envmap.vert', 'shaders/envmap.frag', 'shaders/envmap.wgsl'], 'the WGSL beside the GLSL');
    // Part 3's lines are marked in the WGSL too: its branch of fragment_main, and not part 4's.
    const marked = await rough.locator('details[data-source="3"] pre').nth(2).locator('span.mark').allTextContents();
    assert.ok(marked.some((line) => line.includes('colour = environment(reflect(in.position - u.eye.xyz, normalize(in.normal)));')), marked.join(''));
    assert.ok(!marked.some((line) => line.includes('textureSample(normal_map')), 'part 4\'s lookup is not part 3\'s');
    await rough.close();
  });

  // The WGSL editor, as the GLSL one: "Edit" opens envmap.wgsl (the file WebGPU draws with), an error
  // is marked at the line and column getCompilationInfo names while the last program that built
  // keeps drawing, a correct rewrite draws the same picture (the live check says identical), a
  // mistake is named, the edits are kept per backend and never built on load, Reset and Download.
  test('the WGSL editor: errors at their line and column, the last good pipeline draws on, a rewrite draws the same', async () => {
    const query = `?${new URLSearchParams({...scene, part: 3, eye: '1.6,0.9,2.2', cubemap: 'test-data/random-0', backend: 'webgpu'})}`;
    const page = await open(query, {in: gpuBrowser});
    assert.equal(await state(page), 'ready', await alertText(page));
    const files = await snapshot(page);
    await page.locator('#part3 summary').click();
    await page.locator('#part3 button', {hasText: 'Edit'}).click();
    await page.locator('#part3 .cm-editor').waitFor({timeout: TIMEOUT});
    const original = await page.evaluate(() => window.envmap.editor.text());
    assert.equal(original, readFileSync(path.join(SITE, 'shaders', 'envmap.wgsl'), 'utf8'), 'the editor holds envmap.wgsl');
    const lookup = 'colour = environment(reflect(in.position - u.eye.xyz, normalize(in.normal)));';
    const line = original.split('\n').findIndex((text) => text.includes(lookup)) + 1;
    const column = original.split('\n')[line - 1].indexOf(lookup) + 'colour = environment(reflect('.length + 1;
    const edit = async (text, status) => {
      await page.evaluate((text) => window.envmap.editor.setText(text), text);
      await page.waitForFunction((status) => new RegExp(status).test(document.querySelector('.editor-status')?.textContent ?? ''),
                                 status, {timeout: TIMEOUT});
      return page.locator('.editor-status').textContent();
    };
    const compare = async () => {
      await page.locator('#part3 .editor-bar button', {hasText: 'Compare with the reference'}).click();
      await page.waitForFunction(() => !/^(Comparing|Looking)/.test(document.querySelector('#part3 .editor-compare p').textContent),
                                 null, {timeout: TIMEOUT});
      return page.locator('#part3 .editor-compare p').textContent();
    };

    // The reflection written out by hand: the same picture, and the live check says so.
    const rewrite = original.replace(lookup, 'let i = in.position - u.eye.xyz; let n = normalize(in.normal); colour = environment(i - 2.0 * dot(n, i) * n);');
    assert.match(await edit(rewrite, '^Built'), /^Built: the picture shows your program/);
    assert.match(await compare(), /^identical against the reference, 0\.00% of pixels more than 8 levels off: matches$/);
    assert.ok((await snapshot(page)).equals(files), 'the rewrite draws the files\' picture');

    // An undeclared name at a known line and column: marked there; the rewrite keeps drawing.
    const broken = rewrite.replace('colour = environment(i - 2.0 * dot(n, i) * n);', 'colour = environment(wrong - 2.0 * dot(n, i) * n);');
    const brokenColumn = broken.split('\n')[line - 1].indexOf('wrong') + 1;
    const status = await edit(broken, '^Not built');
    assert.match(status, new RegExp(`^Not built \\(line ${line}:${brokenColumn}\\): The last program that built keeps drawing`));
    assert.match(await alertText(page), new RegExp(`^shaders/envmap\\.wgsl:${line}:${brokenColumn}: .*wrong`));
    assert.equal(await page.locator('#part3 .cm-error-at').textContent(), 'w', 'the column is marked');
    assert.ok((await snapshot(page)).equals(files), 'the last program that built draws on');
    assert.match(await compare(), /^Not compared: your program does not build/);

    // A mistake the catalogue knows: named, as on WebGL2.
    await edit(original.replace(lookup, lookup.replace('in.position - u.eye.xyz', 'u.eye.xyz - in.position')), '^Built');
    assert.match(await compare(), /: differs; likely mistake: eye-reversed: /);
    const mistaken = await snapshot(page);
    assert.ok(!mistaken.equals(files), 'the mistake is drawn');
    // A lost device comes back drawing the reader's program, made again from its text.
    await page.evaluate(() => window.envmap.device().destroy());
    await page.waitForFunction(() => document.body.dataset.state === 'restoring', null, {timeout: TIMEOUT});
    await page.waitForFunction(() => document.body.dataset.state !== 'restoring', null, {timeout: TIMEOUT});
    assert.ok((await snapshot(page)).equals(mistaken), 'the edited program after the loss');
    const keys = await page.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('envmap-edit')));
    assert.deepEqual(keys, ['envmap-edit-wgsl-part-3'], 'kept per backend: the GLSL edits are another key');

    // Download: the text as envmap.wgsl.
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#part3 .editor-bar button', {hasText: 'Download'}).click()]);
    assert.equal(download.suggestedFilename(), 'envmap.wgsl');
    assert.match(readFileSync(await download.path(), 'utf8'), /u\.eye\.xyz - in\.position/);
    // Reset: the file's own program again.
    await page.locator('#part3 .editor-bar button', {hasText: 'Reset'}).click();
    await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Back to the original'), null, {timeout: TIMEOUT});
    assert.ok((await snapshot(page)).equals(files), 'Reset draws the files\' picture');

    // Kept edits are never built on load: the file draws, and "Restore my edits" asks.
    await edit(original.replace(lookup, lookup.replace('in.position - u.eye.xyz', 'u.eye.xyz - in.position')), '^Built');
    await page.reload();
    await settled(page);
    assert.ok((await snapshot(page)).equals(files), 'the file draws after a reload');
    await page.locator('#part3 summary').click();
    assert.equal(await page.locator('#part3 button', {hasText: 'Restore my edits'}).count(), 1);
    assert.deepEqual(page.errors, []);
    assert.deepEqual(page.console.filter((text) => /WebGPU|WGSL/.test(text)), [], 'the compiler\'s errors are the editor\'s, not the console\'s');
    await page.close();
  });

  test('the WGSL editor on part 6: the vertex stage\'s material is there to edit; the fragment weighs the lookup by it', async () => {
    const query = `?${new URLSearchParams({...scene, part: 6, eye: '1.6,0.9,2.2', cubemap: 'test-data/random-0', metallic: 1,
                                            roughness: 0.25, backend: 'webgpu'})}`;
    const {page, files, original} = await openPartSixEditor(query, {in: gpuBrowser});
    for (const line of ['let lit = shade_lit(irradiance_sh(n), dfg);', 'in.specular * prefiltered + in.ambient'])
      assert.ok(original.includes(line), `envmap.wgsl holds ${line}`);
    const edit = async (text) => {
      await page.evaluate((text) => window.envmap.editor.setText(text), text);
      await page.waitForFunction(() => document.querySelector('.editor-status').textContent.startsWith('Built'), null, {timeout: TIMEOUT});
      return snapshot(page);
    };
    // The material's Fresnel at normal incidence F0 (the vertex stage's), made 0: a black metal.
    const black = await edit(original.replace('let fss_ess = f0 * dfg.x + dfg.y;', 'let fss_ess = vec3<f32>(0.0);'));
    assert.ok(!black.equals(files), 'an edit of the vertex stage\'s material draws');
    // The fragment's weighing written the other way round: the same picture.
    assert.ok((await edit(original.replace('in.specular * prefiltered + in.ambient', 'in.ambient + prefiltered * in.specular'))).equals(files),
              'the same weights, added the other way, draw the files\' picture');
    await page.close();
  });

  test('no navigator.gpu, or a device that cannot be made: the cause is named and WebGL2 offered', async () => {
    const cases = [
      [() => Object.defineProperty(Navigator.prototype, 'gpu', {get: () => undefined}), /no WebGPU \(navigator\.gpu is missing\)/],
      [() => {
        const request = GPUAdapter.prototype.requestDevice;
        GPUAdapter.prototype.requestDevice = () => Promise.reject(new Error('out of devices'));
        void request;
      }, /WebGPU could not make a device: out of devices/],
    ];
    for (const [script, message] of cases) {
      const page = await open('?backend=webgpu&animate=0&size=64x64', {in: gpuBrowser, setup: (p) => p.addInitScript(script)});
      assert.equal(await state(page), 'error');
      assert.match(await alertText(page), message);
      assert.match(await page.locator('#alert a.offer').getAttribute('href'), /backend=webgl2/);
      await page.close();
    }
  });
});
