// "Check my picture": the reader's screenshot against the page's own render of the same view,
// compared in C++ (core/compare.hpp, as envmap-render --compare does). Loaded when a picture is
// chosen or dropped; the picture never leaves the page.
const toImageData = (rgba, width, height) => new ImageData(new Uint8ClampedArray(rgba), width, height);

function paint(canvas, data) {
  canvas.width = data.width;
  canvas.height = data.height;
  canvas.getContext('2d').putImageData(data, 0, 0);
}

// `file`: a File or Blob; `wasm`: {M, call}; `$`: the page's getElementById. Resolves to the verdict
// text, or throws an Error whose message names the file and what is wrong.
export async function checkPicture(file, {M, call, $}) {
  const name = file.name || 'the picture';
  let bitmap;
  try {
    bitmap = await createImageBitmap(file, {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
  } catch {
    throw new Error(`${name}: not a picture this browser can read (a PNG or JPEG screenshot of your canvas)`);
  }
  const {width, height} = bitmap;
  const buffer = M._envmap_picture_buffer(width, height);
  if (!buffer) throw new Error(`${name}: ${width}x${height} is larger than any picture this page draws`);
  const scratch = new OffscreenCanvas(width, height).getContext('2d', {willReadFrequently: true});
  scratch.drawImage(bitmap, 0, 0);
  bitmap.close();
  const yours = scratch.getImageData(0, 0, width, height);
  M.HEAPU8.set(yours.data, buffer);
  const error = call('envmap_check_picture', width, height, name);
  if (error) throw new Error(error);

  const [psnr, off, compared, pixels, matches, threshold] = call('envmap_check_line').split(' ');
  const bytes = width * height * 4;
  const copy = (pointer) => M.HEAPU8.slice(pointer, pointer + bytes);
  paint($('check-yours'), yours);
  paint($('check-reference'), toImageData(copy(M._envmap_check_reference()), width, height));
  paint($('check-heat'), toImageData(copy(M._envmap_check_heat_map()), width, height));
  $('check-pictures').hidden = false;
  const db = psnr === 'inf' ? 'identical' : `${Number(psnr).toFixed(1)} dB`;
  const share = Number(off).toFixed(2);
  const left = (100 * (1 - Number(compared) / Number(pixels))).toFixed(1);
  const verdict = $('check-verdict');
  verdict.textContent = `${name}: ${db} PSNR, ${share}% of pixels more than 8 levels off ` +
    `(${left}% left out along the outline; a match needs ${threshold} dB): ${matches === '1' ? 'matches' : 'differs'}`;
  verdict.className = matches === '1' ? 'verdict' : 'verdict differs';
  verdict.hidden = false;
  return verdict.textContent;
}
