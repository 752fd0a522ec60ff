// Side by side (side-by-side=on, or the switch under the picture): the page's view drawn by WebGL2
// on the page's own canvas (left) and by WebGPU on a second one (right), each from the core's
// description of the same frame, with the PSNR between the two pictures and a heat map of where
// they differ (core/compare.hpp's, as the picture check compares), and the frame time of each: the
// median of the last samples of one frame drawn and finished by the GPU, the two taken in turn.
// Loaded by web/controls.js only then; the WebGPU renderer is web/webgpu.js's, the one
// backend=webgpu draws with, and a lost device comes back with the same picture.
import {heatKey} from './check.js';
import {DESCRIPTION} from './constants.js';
import {startPage} from './webgpu.js';

const SAMPLES = 15;         // frame times kept per backend
const EVERY_MS = 1500;      // the figures at most this often while the view changes
const median = (list) => [...list].sort((a, b) => a - b)[list.length >> 1];
const ms = (value) => (value < 10 ? value.toFixed(1) : value.toFixed(0));

// `page`: web/main.js's page (W, call, heap, fetchText, SITE, kept, environment) and renderView(width,
// height), WebGL2's offscreen picture of the view (web/controls.js's). Resolves to {stop()} once
// WebGPU draws, or throws why it cannot.
export async function startSideBySide(page) {
  const {W, call, heap, fetchText, SITE, kept, environment, renderView} = page;
  const main = document.getElementById('view'), stage = document.getElementById('stage');
  const canvas = document.createElement('canvas');
  canvas.id = 'gpu-view';
  canvas.setAttribute('aria-label', 'The same view drawn by WebGPU');
  const label = (text, right) => Object.assign(document.createElement('span'), {className: `pair-label${right ? ' right' : ''}`, textContent: text});
  const labels = [label('WebGL2', false), label('WebGPU', true)];
  const panel = document.createElement('div');
  panel.className = 'pair-panel';
  const heat = document.createElement('canvas'), figures = document.createElement('p'), words = document.createElement('div');
  figures.id = 'pair-figures';
  figures.setAttribute('role', 'status');
  figures.textContent = 'WebGPU is starting…';
  words.append(figures, heatKey());
  panel.append(heat, words);
  main.after(canvas, ...labels);
  stage.classList.add('pair');
  stage.after(panel);
  const size = () => {
    if (canvas.width !== main.width) canvas.width = main.width;
    if (canvas.height !== main.height) canvas.height = main.height;
  };
  size();

  let stopped = false, lostText = '', last = null;
  const remove = () => {
    stage.classList.remove('pair');
    for (const element of [canvas, ...labels, panel]) element.remove();
  };
  let gpu;
  try {
    const shader = await fetchText(SITE.wgsl);
    gpu = await startPage({W, call, heap, canvas, shader, fetchText, kept,
                           lost: (reason, message) => {
                             lostText = `The WebGPU device was lost (${reason || 'unknown'}${message ? `: ${message}` : ''}); restoring it…`;
                             figures.textContent = lostText;
                             last = null;  // drawn again once the new device is in
                             return !stopped;
                           },
                           failed: (message) => (figures.textContent = message)});
  } catch (error) {
    remove();
    throw error;
  }
  W.envmap_gpu_ready(1);

  // Each animation frame: WebGPU draws the frame when the core's description of it has changed (or
  // the images have), as WebGL2 draws it on the page's canvas.
  let shown = {}, changed = true, measuredAt = 0, measuring = false;
  const times = {gl: [], gpu: []};
  const draw = () => {
    if (stopped) return;
    size();
    const images = kept();
    if (images.faces && images.faces !== shown.faces) gpu.setCubeMap(images.faces), last = null;
    if (images.normalMap && images.normalMap !== shown.normalMap) gpu.setNormalMap(images.normalMap), last = null;
    shown = images;
    const at = W.envmap_gpu_snapshot();
    if (at) {
      const bytes = heap().slice(at, at + DESCRIPTION.bytes);
      if (!last || bytes.some((byte, i) => byte !== last[i])) {
        last = bytes;
        changed = true;
        if (lostText) lostText = '', figures.textContent = 'WebGPU is back.';
        gpu.drawNow().catch(() => {});
      }
    }
    if (changed && !measuring && performance.now() - measuredAt > EVERY_MS && !document.hidden) measure();
    requestAnimationFrame(draw);
  };

  // The figures: frame times (each backend draws the current frame and waits for the GPU, in
  // turn), then both pictures offscreen at the canvas's size, compared by the core.
  const measure = async () => {
    measuring = true;
    changed = false;
    try {
      for (let round = 0; round < 3; ++round) {
        for (const [name, drawNow] of [['gl', window.envmap.drawNow], ['gpu', gpu.drawNow]]) {
          const start = performance.now();
          await drawNow();
          times[name].push(performance.now() - start);
          if (times[name].length > SAMPLES) times[name].shift();
        }
      }
      const {width, height} = main;
      const pictures = [await renderView(width, height), await gpu.renderView(width, height, 0)];
      const error = pictures.find((picture) => typeof picture === 'string');
      if (error) throw new Error(error);
      const {comparePictures} = await environment();
      const {psnr, heat: map} = await comparePictures(...pictures, width, height, call('envmap_view_options'), 'WebGPU');
      heat.width = map.width;
      heat.height = map.height;
      heat.getContext('2d').putImageData(map, 0, 0);
      if (!lostText) {
        figures.textContent = `WebGL2 and WebGPU: ${psnr === Infinity ? 'identical' : `${psnr.toFixed(1)} dB PSNR`} ` +
          `(the outline left out, as the picture check). Frame time: WebGL2 ${ms(median(times.gl))} ms, ` +
          `WebGPU ${ms(median(times.gpu))} ms (medians of ${times.gl.length}, drawn and finished).`;
      }
    } catch (error) {
      if (!lostText) figures.textContent = `Not compared: ${error.message}`;
    } finally {
      measuredAt = performance.now();
      measuring = false;
    }
  };
  requestAnimationFrame(draw);

  const sideBySide = {
    device: () => gpu.device,
    snapshot: () => gpu.snapshot(),
    stop() {
      stopped = true;
      remove();
      gpu.device.destroy();
      if (window.envmap.sideBySide === sideBySide) delete window.envmap.sideBySide;
    },
  };
  window.envmap.sideBySide = sideBySide;  // for tests and bug reports
  return sideBySide;
}
