// "Check my picture": the reader's screenshot against the page's own render of the same view,
// compared in C++ by the environment module (core/compare.hpp, as envmap-render --compare does). Loaded when a picture is
// chosen or dropped; the picture never leaves the page.
import {FAIR_SUBDIVISIONS} from './constants.js';

const toImageData = (rgba, width, height) => new ImageData(new Uint8ClampedArray(rgba), width, height);

// The heat map's colour key (core/compare.hpp's difference_map: each pixel's largest channel
// difference, and the band along the outline that is left out, dimmed).
export function heatKey() {
  const key = document.createElement('div');
  key.className = 'heat-key';
  key.style.cssText = 'margin: 4px 0 0; font-size: 0.8rem';
  for (const [colour, words] of [['#000', 'the same'], ['#f00', '32 levels off'], ['#ff0', '64'], ['#fff', '96 or more'],
                                 ['#333', 'the outline, left out']]) {
    const swatch = document.createElement('i');
    swatch.style.cssText = `display: inline-block; width: 0.9em; height: 0.9em; margin: 0 3px 0 8px; vertical-align: -0.1em; border: 1px solid #888; background: ${colour}`;
    key.append(swatch, words);
  }
  return key;
}

// A face upside down, for the faces-not-flipped mistake (web/main.js uploads it where C++ asks for
// a face flipped): an ImageBitmap drawn flipped into a canvas, a face of pixels with its rows reversed.
const flipped = new WeakMap();
function upsideDown(image) {
  if (flipped.has(image)) return flipped.get(image);
  let copy;
  if (image.pixels) {
    const row = image.width * 4, pixels = new image.pixels.constructor(image.pixels.length);
    for (let y = 0; y < image.height; ++y) pixels.set(image.pixels.subarray(y * row, (y + 1) * row), (image.height - 1 - y) * row);
    copy = {...image, pixels};
  } else {
    copy = new OffscreenCanvas(image.width, image.height);
    const context = copy.getContext('2d');
    context.setTransform(1, 0, 0, -1, 0, image.height);
    context.drawImage(image, 0, 0);
  }
  flipped.set(image, copy);
  return copy;
}

// When a picture differs: the named mistake (core/mistakes.hpp) it most likely is, as
// envmap-render --compare names it. C++ draws each variant of the part's mistakes at the picture's
// size (envmap_render_mistake); each is compared with the picture as the reference was, and the core
// names the nearest (envmap_likely_mistake): "likely mistake: ID: what (NN.N dB)" and a hint, or
// "likely mistake: none known". The variants of a view are drawn once (`variants`).
let mistakesShader = null, variants = {key: null, pictures: []};
export async function likelyMistake(page, picture, width, height, view, name, best) {
  const {call, invoke, renderMistake, fetchText, hooks, environment} = page;
  if (!page.gpu) {  // WebGL2: mistakes.frag, for C++'s renderers (web/webgpu.js fetches mistakes.wgsl itself)
    hooks.upsideDown ??= upsideDown;
    mistakesShader ??= fetchText('shaders/mistakes.frag').then(({text}) => call('envmap_set_mistakes_shader', text))
      .catch((error) => {
        mistakesShader = null;  // asked for again by the next check
        throw error;
      });
    await mistakesShader;
  }
  const key = `${view} ${width}x${height}`;
  if (variants.key !== key || variants.faces !== page.faces()) {
    const pictures = [];
    for (let i = 0; ; ++i) {
      const drawn = await renderMistake(i, width, height);
      if (drawn === 'end') break;
      if (drawn === 'skip') continue;
      if (typeof drawn === 'string') throw new Error(drawn);
      pictures.push({index: i, pixels: drawn});
    }
    variants = {key, faces: page.faces(), pictures};
  }
  const {comparePictures, mistakeLine} = await environment();
  await renderMistake(-1, width, height);  // a new set of scores
  for (const {index, pixels: variant} of variants.pictures)
    invoke('envmap_score_mistake', index, (await comparePictures(variant, picture, width, height, view, name)).psnr);
  const [id = '', db] = call('envmap_likely_mistake', best.psnr, best.threshold).split(' ');
  return mistakeLine(id, db === 'inf' ? Infinity : Number(db));
}

function paint(canvas, data) {
  canvas.width = data.width;
  canvas.height = data.height;
  canvas.getContext('2d').putImageData(data, 0, 0);
}

// `file`: a File or Blob; `page`: renderView(width, height, edited) (the page's own render of the
// view, or why not), environment() (the module that compares), call, getElementById, and what
// likelyMistake needs. Resolves to the verdict text (and the likely mistake's line where it
// differs), or throws an Error whose message names the file and what is wrong.
export async function checkPicture(file, page) {
  const {renderView, environment, call, $} = page;
  const name = file.name || 'the picture';
  let bitmap;
  try {
    bitmap = await createImageBitmap(file, {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
  } catch {
    throw new Error(`${name}: not a picture this browser can read (a PNG or JPEG screenshot of your canvas)`);
  }
  const {width, height} = bitmap;
  const reference = await renderView(width, height, 0);
  if (typeof reference === 'string') throw new Error(/^\d/.test(reference) ? `${name}: ${reference}` : reference);
  const scratch = new OffscreenCanvas(width, height).getContext('2d', {willReadFrequently: true});
  scratch.drawImage(bitmap, 0, 0);
  bitmap.close();
  const yours = scratch.getImageData(0, 0, width, height);
  const {comparePictures} = await environment();
  const view = call('envmap_view_options');
  let best = {...await comparePictures(reference, yours.data, width, height, view, name), reference, level: 0};
  // A correct picture of a coarser sphere differs inside the outline too: the reference at the levels
  // a student's sphere may have (core/compare.hpp's kFairSubdivisions), the closest one deciding.
  const current = Number(call('envmap_get', 'subdivisions'));
  for (const level of FAIR_SUBDIVISIONS) {
    if (best.matches || level === current) continue;
    const other = await renderView(width, height, 0, level);
    if (typeof other === 'string') break;
    const closer = await comparePictures(other, yours.data, width, height, view, name);
    if (closer.psnr > best.psnr) best = {...closer, reference: other, level};
  }
  const {psnr, off, compared, pixels, matches, threshold, heat, level} = best;
  paint($('check-yours'), yours);
  paint($('check-reference'), toImageData(best.reference, width, height));
  paint($('check-heat'), heat);
  const caption = $('check-heat').nextElementSibling;
  if (!caption.querySelector('.heat-key')) caption.append(heatKey());
  $('check-pictures').hidden = false;
  const db = psnr === Infinity ? 'identical' : `${psnr.toFixed(1)} dB`;
  const share = off.toFixed(2);
  const left = (100 * (1 - compared / pixels)).toFixed(1);
  const verdict = $('check-verdict');
  verdict.textContent = `${name}: ${db} PSNR, ${share}% of pixels more than 8 levels off ` +
    `(${left}% left out along the outline; a match needs ${threshold} dB` +
    `${level ? `; the reference's sphere at subdivision ${level}` : ''}): ${matches ? 'matches' : 'differs'}`;
  verdict.className = matches ? 'verdict' : 'verdict differs';
  verdict.hidden = false;
  const mistake = $('check-mistake') ?? Object.assign(document.createElement('p'), {id: 'check-mistake', className: 'mistake'});
  verdict.after(mistake);
  mistake.hidden = matches;
  if (matches) return verdict.textContent;
  mistake.textContent = 'Looking for the likely mistake…';
  const [line, hint] = (await likelyMistake(page, yours.data, width, height, view, name, best)).split('\n');
  mistake.textContent = line;
  if (hint) mistake.append(document.createElement('br'), `Where to look: ${hint}`);
  return `${verdict.textContent}\n${mistake.textContent}`;
}
