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

function paint(canvas, data) {
  canvas.width = data.width;
  canvas.height = data.height;
  canvas.getContext('2d').putImageData(data, 0, 0);
}

// `file`: a File or Blob; `page`: renderView(width, height, edited) (the page's own render of the
// view, or why not), environment() (the module that compares), call, and getElementById. Resolves
// to the verdict text, or throws an Error whose message names the file and what is wrong.
export async function checkPicture(file, {renderView, environment, call, $}) {
  const name = file.name || 'the picture';
  let bitmap;
  try {
    bitmap = await createImageBitmap(file, {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
  } catch {
    throw new Error(`${name}: not a picture this browser can read (a PNG or JPEG screenshot of your canvas)`);
  }
  const {width, height} = bitmap;
  const reference = renderView(width, height, 0);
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
    const other = renderView(width, height, 0, level);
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
  return verdict.textContent;
}
