// What the first frame does not need of the core, loaded by the page only when asked for: the
// picture checks (comparePictures), and environments that are not six PNG or JPEG faces over http,
// loaded when one is chosen: files the reader drops on the page or chooses (six faces, a folder, or one file), one file
// as the whole environment (cubemap=pictures/sky.hdr: a panorama, a cross or a strip), and Radiance
// .hdr faces. The work is the core's, in a second wasm module (src/web/environment.cpp, fetched on
// first use): the same decoders, checks and messages as natively. Nothing leaves the machine: dropped
// files are read here, in the page.
//
// Every function resolves to six faces for main.js's useCubeMap, in GL order:
//   {url, width, height, hdr, pixels}  pixels: RGBA8 (Uint8Array) or half floats (Uint16Array)
//   {url, width, height, hdr: false, image}  an ImageBitmap the browser decoded (PNG or JPEG faces)
let environment = null;  // the module, once asked for
const module = () => (environment ??= import('./envmap-environment.js').then(({default: create}) => create()));

const IMAGE = /\.(png|jpe?g|hdr)$/i;
const isRadiance = (bytes) => /^#\?(RADIANCE|RGBE)\b/.test(String.fromCharCode(...bytes.subarray(0, 12)));
const megabytes = (n) => (n / 1048576).toFixed(n < 10485760 ? 1 : 0);

// Two pictures of the page's current view (`view`: its envmap_view_options), both `width` x
// `height` RGBA with the top row first, compared as envmap-render --compare does. Resolves to
// {psnr, off, compared, pixels, matches, threshold, heat: ImageData}, or throws the reason.
export async function comparePictures(reference, picture, width, height, view, name) {
  const E = await module();
  const at = E._environment_pictures(width, height);
  if (!at) throw new Error(`${name}: ${width}x${height} is larger than any picture this page draws`);
  E.HEAPU8.set(reference, at);
  E.HEAPU8.set(picture, at + reference.length);
  const error = E.ccall('environment_compare', 'string', ['string', 'number', 'number', 'string'], [view, width, height, name]);
  if (error) throw new Error(error);
  const figures = JSON.parse(E.ccall('environment_comparison', 'string', [], []));
  const heat = E._environment_heat_map();
  return {...figures, psnr: figures.psnr ?? Infinity,
          heat: new ImageData(new Uint8ClampedArray(E.HEAPU8.slice(heat, heat + width * height * 4)), width, height)};
}

// The course's fixed reference view as options: "--size=512x512 --eye=1.9,0.45,2.0 ...".
// "likely mistake: ID: what (NN.N dB)\nwhere to look", or "likely mistake: none known" (id "").
export async function mistakeLine(id, psnr) {
  return (await module()).ccall('environment_mistake_line', 'string', ['string', 'number'], [id, psnr]);
}

export async function referenceView() {
  return (await module()).ccall('environment_reference_view', 'string', [], []);
}

// "Download these faces": the six faces the page draws with (main.js's: ImageBitmaps, or the module's
// pixels), GL order and orientation, as the files of `layout` (course, posx, px, right) that the
// core writes: [{name, bytes}], PNG or .hdr.
export async function faceFiles(faces, layout) {
  const E = await module();
  faces.forEach((face, i) => {
    const side = face.width, hdr = !!face.hdr;
    const at = E._environment_face_buffer(i, side, hdr ? 1 : 0);
    if (!at) throw new Error(`${face.url}: not enough memory for the faces`);
    let pixels = face.pixels;
    if (!pixels) {  // an ImageBitmap, already in GL orientation: its pixels as they are
      const canvas = new OffscreenCanvas(side, side).getContext('2d', {willReadFrequently: true});
      canvas.drawImage(face.image, 0, 0);
      pixels = canvas.getImageData(0, 0, side, side, {colorSpace: 'srgb'}).data;
    }
    if (hdr) new Uint16Array(E.HEAPU8.buffer, at, side * side * 4).set(pixels);
    else E.HEAPU8.set(pixels, at);
  });
  const {files, error} = JSON.parse(E.ccall('environment_face_files', 'string', ['string'], [layout]));
  if (error) throw new Error(error);
  return files.map(({name, at, length}) => ({name, bytes: E.HEAPU8.slice(at, at + length)}));
}

// All the bytes of a stream, telling `progress(text)` how far it is when it is large.
async function readAll(stream, total, name, progress) {
  const reader = stream.getReader(), chunks = [];
  let done = 0, shown = 0;
  for (;;) {
    const {value, done: end} = await reader.read();
    if (end) break;
    chunks.push(value);
    done += value.length;
    if (total > 1 << 20 && performance.now() - shown > 100) {
      shown = performance.now();
      progress(`Loading ${name}: ${megabytes(done)} / ${megabytes(total)} MB`);
    }
  }
  const bytes = new Uint8Array(done);
  let at = 0;
  for (const chunk of chunks) bytes.set(chunk, at), at += chunk.length;
  return bytes;
}

const fileBytes = (file, progress) => readAll(file.stream(), file.size, file.name, progress);

// The module's faces, copied out (they outlive the module's memory and a lost context).
function takeFaces(E, url, count) {
  const side = E._environment_width(), height = E._environment_height(), hdr = !!E._environment_hdr();
  const faces = [];
  for (let i = 0; i < count; ++i) {
    const start = E._environment_face(i), length = side * height * 4;
    const pixels = hdr ? new Uint16Array(E.HEAPU8.buffer.slice(start, start + 2 * length))
                       : E.HEAPU8.slice(start, start + length);
    faces.push({url, width: side, height, hdr, pixels});
  }
  E._environment_release();
  return faces;
}

function put(E, bytes) {
  const at = E._environment_buffer(bytes.length);
  if (!at) throw new Error('not enough memory for the file');
  E.HEAPU8.set(bytes, at);
}

// One file as the whole environment: checked from its header (the kind by its aspect, the sizes
// and the budget in `limits`, the page's envmap_environment_limits), decoded and converted into six
// faces. `progress` hears of the download and of the conversion, whose time it is told.
export async function convertFile(url, bytes, limits, progress) {
  const E = await module();
  put(E, bytes);
  progress(`Converting ${url}…`);
  await new Promise((resolve) => setTimeout(resolve, 0));  // the message is shown first
  const start = performance.now();
  const {maxCubeFace, maxTexture, bytesLeft} = JSON.parse(limits);
  const {kind, error} = JSON.parse(E.ccall('environment_convert', 'string', ['number', 'string', 'number', 'number', 'number'],
                                           [bytes.length, url, maxCubeFace, maxTexture, bytesLeft]));
  if (error) throw new Error(error);
  const faces = takeFaces(E, url, 6);
  const milliseconds = Math.round(performance.now() - start);
  console.info(`envmap: ${url} (${kind}) converted into six ${faces[0].width}x${faces[0].width} faces in ${milliseconds} ms`);
  return Object.assign(faces, {kind, milliseconds});
}

// A Radiance .hdr face of a six-face cube map, checked from its header against `limits` and decoded
// by the module (upside down if `flip`).
export async function decodeRadiance(url, bytes, flip, limits) {
  const E = await module();
  put(E, bytes);
  const {maxCubeFace, maxTexture, bytesLeft} = JSON.parse(limits);
  const error = E.ccall('environment_decode', 'string', ['number', 'string', 'number', 'number', 'number', 'number'],
                        [bytes.length, url, flip ? 1 : 0, maxCubeFace, maxTexture, bytesLeft]);
  if (error) throw new Error(error);
  return takeFaces(E, url, 1)[0];
}

export {isRadiance};

// cubemap=FILE: one file on this site as the whole environment, from its response (checked by the page).
export async function loadFileUrl(url, response, {limits, progress}) {
  const bytes = await readAll(response.body, Number(response.headers.get('content-length')) || 0, url, progress);
  return convertFile(url, bytes, limits(), progress);
}

// The files of a drop or of the "Choose…" inputs: one image file is the whole environment; more
// are six faces (and anything else), matched by the layouts' names as a folder's are.
// `page` is the page's: decodeFace(name, bytes, flip);
// limits(); progress(text).
export async function loadFiles(fileList, page) {
  const files = [...fileList].filter((file) => IMAGE.test(file.name));
  const what = describe(fileList);
  if (!files.length) throw new Error(`${what}: no PNG, JPEG or .hdr image there`);
  if (files.length === 1) return convertFile(files[0].name, await fileBytes(files[0], page.progress), page.limits(), page.progress);
  const E = await module();
  const {flip, names, error} = JSON.parse(E.ccall('environment_match_faces', 'string', ['string', 'string'],
                                                 [files.map((file) => file.name).join('\n'), what]));
  if (error) throw new Error(error);
  let loaded = 0;
  page.progress(`Loading 0 / 6 faces from ${what}`);
  return Promise.all(names.map(async (name) => {
    const file = files.find((f) => f.name === name);
    const face = await page.decodeFace(name, await fileBytes(file, () => {}), flip);
    page.progress(`Loading ${++loaded} / 6 faces from ${what}`);
    return face;
  }));
}

// "the folder sky" (a folder input or a dropped folder: the files' common folder), else "the dropped
// files" or the one file's name.
function describe(fileList) {
  const folders = new Set([...fileList].map((file) => (file.webkitRelativePath || '').split('/')[0]).filter(Boolean));
  if (folders.size === 1) return `the folder ${[...folders][0]}`;
  return fileList.length === 1 ? fileList[0].name : 'the chosen files';
}

// The files of a drop: a dropped folder (a person's drop: webkitGetAsEntry) is read one level deep,
// with the folder's name kept for messages, as the folder input gives it.
export async function droppedFiles(transfer) {
  const entries = [...(transfer.items || [])].map((item) => item.webkitGetAsEntry?.()).filter(Boolean);
  const folder = entries.length === 1 && entries[0].isDirectory ? entries[0] : null;
  if (!folder) return [...transfer.files];
  const reader = folder.createReader(), list = [];
  for (let batch; (batch = await new Promise((resolve, reject) => reader.readEntries(resolve, reject))).length;)
    list.push(...batch.filter((entry) => entry.isFile));
  const files = await Promise.all(list.map((entry) => new Promise((resolve, reject) => entry.file(resolve, reject))));
  return files.map((file) => Object.defineProperty(file, 'webkitRelativePath', {value: `${folder.name}/${file.name}`}));
}
