// The page's WebGPU renderer: the WebGPU twin of src/gl/renderer.cpp, loaded by main.js only when
// backend=webgpu. It draws what the wasm describes (core/draw.hpp's DrawDescription, read as bytes
// from its memory: the same camera, M_tex, sphere mesh and uniforms as the GL renderer's, with
// clip-space depth from 0 to 1) with shaders/envmap.wgsl. It owns every GPU object it makes; the
// page keeps the decoded images, so that a lost device is rebuilt without a download.
//
// Roughness above 0 reads a glossy cube map that shaders/prefilter.wgsl draws, level by level and
// face by face, from the environment's mipmaps (box-filtered here: WebGPU has no generateMipmap),
// fetched and built the first time a frame is glossy.
//
// The shader editor's programs (the reader's envmap.wgsl, per part) are kept as text, and made again
// on a new device.

// The renderer on a new device, or an Error that says why WebGPU cannot draw here, in a sentence a
// student can act on. onLost(reason, message) hears of every loss of the device.
export async function startWebGPU(canvas, onLost) {
  const device = await newDevice();
  // Every loss is reported, "destroyed" included (device.destroy() is how the tests cause one);
  // a validation error would otherwise go unseen.
  device.lost.then((info) => onLost(info.reason, info.message));
  device.addEventListener('uncapturederror', (event) => console.error(`envmap: WebGPU: ${event.error.message}`));
  return new GpuRenderer(canvas, device);
}

// A device, or the Error that says why there is none.
async function newDevice() {
  if (!navigator.gpu) throw new Error('This browser has no WebGPU (navigator.gpu is missing). Use a current Chrome or Edge, or WebGL2.');
  let adapter = null;
  try {
    adapter = await navigator.gpu.requestAdapter();
  } catch (error) {
    throw new Error(`WebGPU found no adapter: ${error.message}.`);
  }
  if (!adapter) throw new Error('WebGPU is there, but it found no adapter (no GPU it may use, or WebGPU is switched off).');
  let device;
  try {
    device = await adapter.requestDevice();
  } catch (error) {
    throw new Error(`WebGPU could not make a device: ${error.message}.`);
  }
  return device;
}

import {BINDING, DESCRIPTION, DFG_SIZE, DRAW_CALL, DYNAMIC, GLOSSY, GLOSSY_LEVELS, MODE, QUAD, TEXTURE_UNIT} from './constants.js';

const PREFILTER = 'shaders/prefilter.wgsl';

// The course page on WebGPU (web/main.js, backend=webgpu): the renderer on a device, made again
// after a loss from what the page keeps (nothing is downloaded again), drawing each frame the core
// describes (envmap_gpu_frame) with the sphere of its subdivision level. `page`: W (the wasm's
// exports), heap(), canvas, shader ({path, text} of envmap.wgsl), fetchText(path), kept() ({faces,
// normalMap}, the decoded images), lost(text) (says so on the page; false: the page has failed, do not
// restore) and failed(message). Throws where the device or the shader cannot be made.
export async function startPage({W, call, heap, canvas, shader, fetchText, kept, lost, failed}) {
  let gpu = null, meshLevel = -1, prefilter = null, preparing = null, mistakes = null;
  const editedText = new Map();  // part: [the reader's WGSL that last built, the lab's path or null]
  // Part 6 before a frame is described: the environment in use as the core says (the white furnace
  // or the faces), and the faces' light projected by the core the first time a frame is lit, from
  // the pixels as they were uploaded (read again here: the page keeps the images).
  let furnace = 0;
  const light = () => {
    const {faces} = kept(), wanted = W.envmap_gpu_furnace();
    if (wanted !== furnace && faces) gpu.setCubeMap((furnace = wanted) ? FURNACE : faces);
    if (!W.envmap_gpu_needs_radiance()) return;
    const pixels = faces.map((face) => face.pixels ?? rgbaOf(face.image)), bytes = pixels[0].byteLength;
    const at = W.malloc(6 * bytes);
    pixels.forEach((face, i) => heap().set(new Uint8Array(face.buffer, face.byteOffset, bytes), at + i * bytes));
    const start = performance.now();
    W.envmap_gpu_radiance(faces[0].width, faces[0].hdr ? 1 : 0, at);
    performance.measure('envmap-radiance', {start});  // the core's projection alone (bench/lighting.mjs)
    W.free(at);
  };
  const describe = (at) => {
    const description = readDescription(heap(), at);
    if (!gpu.dfgIn && lit(description)) gpu.setDfg(new Uint16Array(heap().buffer, W.envmap_gpu_dfg(), 4 * DFG_SIZE * DFG_SIZE));
    if (description.subdivisions !== meshLevel) {
      const count = W.envmap_gpu_mesh(description.subdivisions), memory = W.memory.buffer;
      const positions = new Float32Array(memory, W.envmap_gpu_positions(), 3 * W.envmap_gpu_vertex_count());
      gpu.setMesh(positions.slice(), new Uint32Array(memory, W.envmap_gpu_indices(), count).slice());
      meshLevel = description.subdivisions;
    }
    return description;
  };
  // The prefilter's pipeline on this device: prefilter.wgsl is fetched once, when a frame is first
  // glossy (or at the start, if the first frame is).
  const usePrefilter = async (renderer) => {
    const {path, text} = await (prefilter ??= fetchText(PREFILTER));
    const errors = await renderer.setPrefilter(path, text);
    if (errors.length) throw new Error(errors.join('\n'));
  };
  const start = async () => {
    const renderer = await startWebGPU(canvas, (reason, message) => {
      W.envmap_gpu_ready(0);
      if (lost(`The WebGPU device was lost (${reason || 'unknown'}${message ? `: ${message}` : ''}); restoring it…`)) start().then(() => W.envmap_gpu_ready(1), (error) => failed(error.message));
    });
    // The shader, and the first frame's pipelines and draw routines, are built in the GPU's process
    // while the images are read and copied here.
    const compiled = renderer.setShader(shader.path, shader.text, readDescription(heap(), W.envmap_gpu_describe()).draws);
    const {faces, normalMap} = kept();
    if (faces) renderer.setCubeMap(faces);
    if (normalMap) renderer.setNormalMap(normalMap);
    const errors = await compiled;
    if (errors.length) throw new Error(errors.join('\n'));
    if (prefilter || W.envmap_glossy()) await usePrefilter(renderer);
    for (const [part, [code, lab]] of editedText) await renderer.setEdited(part, ...reader(code, lab), []);
    // Images that came in meanwhile: the page keeps them while there is no renderer to give them to.
    const now = kept();
    if (now.faces !== faces) renderer.setCubeMap(now.faces);
    if (now.normalMap !== normalMap) renderer.setNormalMap(now.normalMap);
    gpu = renderer;
    meshLevel = -1;
    furnace = 0;  // the faces are in: the furnace goes in again if the frame has it
  };
  // A glossy frame before the prefilter is in is not drawn: once it is, the frame is drawn again
  // (envmap_gpu_ready), unless the device was lost meanwhile (its restart draws it).
  const prepare = (description) => {
    if (gpu.canDraw(description)) return Promise.resolve();
    return preparing ??= usePrefilter(gpu).finally(() => (preparing = null));
  };
  const drawLater = (description) => {
    const renderer = gpu;
    prepare(description).then(() => renderer === gpu && !renderer.lost && W.envmap_gpu_ready(1),
                              (error) => renderer.lost || failed(error.message));
  };
  // How a reader's text is compiled (setEdited's path, code, the text it comes after, entry point):
  // envmap.wgsl as a whole; a lab file after the files' module, as mistakes.wgsl is.
  const reader = (code, lab) => (lab ? [lab, code, shader.text, 'lab_main'] : [shader.path, code, null, 'fragment_main']);
  // What a frame draws: its description, or part 6's grid cell by cell (envmap_gpu_cells).
  const drawnFrame = (at) => {
    const count = W.envmap_gpu_cells();
    return count ? Array.from({length: count}, (_, i) => describe(W.envmap_gpu_cell(i))) : [describe(at)];
  };
  // The program the page draws the current part with: the reader's, if they edited it.
  const drawnBy = () => ({program: gpu.edited.get(W.envmap_part())});
  // What renderView and renderMistake draw, as the core describes it (envmap_gpu_describe_offscreen):
  // RGBA bytes, top row first, or what the core says.
  const offscreen = async (index, width, height, edited, subdivisions = -1) => {
    light();
    const said = call('envmap_gpu_describe_offscreen', index, width, height, edited, gpu.edited?.has(W.envmap_part()) ? 1 : 0, subdivisions);
    if (said) return said;
    const [at, MISTAKE, flipFaces, flipPicture, ...source] = new Int32Array(heap().buffer, W.envmap_gpu_offscreen(), 10);
    const description = describe(at), drawn = edited ? drawnBy() : {};
    if (MISTAKE) {
      mistakes ??= fetchText('shaders/mistakes.wgsl').catch((error) => ((mistakes = null), Promise.reject(error)));
      drawn.program = await gpu.mistakeProgram(MISTAKE, shader, await mistakes);
    }
    if (flipFaces || source.some((from, face) => from !== face)) drawn.cube = gpu.variantCube(kept().faces, source, !!flipFaces);
    await prepare(description);
    const pixels = (await gpu.snapshot(description, drawn)).data;
    return flipPicture ? upsideDown(pixels, height) : pixels;
  };
  await start();
  return {
    get device() {
      return gpu.device;
    },
    setCubeMap: (faces) => ((furnace = 0), gpu.setCubeMap(faces)),
    setNormalMap: (image) => gpu.setNormalMap(image),
    // Draws the frame when it has changed and can be drawn now: 1, else 0.
    frame(time) {
      light();
      const at = W.envmap_gpu_frame(time);
      if (!at) return 0;
      const descriptions = drawnFrame(at), waiting = descriptions.find((description) => !gpu.canDraw(description));
      if (waiting) return drawLater(waiting), 0;
      gpu.draw(descriptions, drawnBy());
      return 1;
    },
    // Draws the current frame and resolves once the GPU has finished it (bench/webgpu.mjs).
    async drawNow() {
      light();
      const at = W.envmap_gpu_snapshot();
      let descriptions = at ? drawnFrame(at) : [];
      const waiting = descriptions.find((description) => !gpu.canDraw(description));
      if (waiting) {  // the prefilter first: the frame described again after it
        await prepare(waiting);
        descriptions = W.envmap_gpu_snapshot() ? drawnFrame(W.envmap_gpu_snapshot()) : [];
      }
      if (descriptions.length) gpu.draw(descriptions, drawnBy());
      await gpu.device.queue.onSubmittedWorkDone();
    },
    // The picture check and the editor's live check (web/check.js, web/controls.js): the view at
    // width x height by the files' program (`edited` 0) or the reader's (1), its sphere at
    // `subdivisions` (the view's if not a level), as RGBA bytes, top row first; or why not.
    renderView: (width, height, edited, subdivisions = -1) => offscreen(-1, width, height, edited, subdivisions),
    // Variant `index` of the part's named mistakes (core/mistakes.hpp), drawn as the core says
    // (envmap_gpu_mistake): RGBA bytes, or "end", "skip" or why not. -1: a new set of scores.
    renderMistake: (index, width, height) => (index < 0 ? call('envmap_render_mistake', -1, width, height)
                                                         : offscreen(index, width, height, 0)),
    // The current frame as ImageData, or null before it can be drawn.
    async snapshot() {
      light();
      let at = W.envmap_gpu_snapshot();
      if (at) for (const description of drawnFrame(at)) await prepare(description);
      return (at = W.envmap_gpu_snapshot()) ? gpu.snapshot(drawnFrame(at), drawnBy()) : null;
    },
    // The shader editor: the reader's envmap.wgsl for `part`, or in the lab (`lab`: its file's
    // path) their lab_main, checked by the compiler and made into the pipelines of the part's
    // current draws. Resolves to "" (the part now draws with it) or the errors, one
    // "PATH:LINE:COLUMN: message" a line, the last program that built drawing on.
    async editShader(part, code, lab = null) {
      const at = W.envmap_gpu_snapshot(), draws = at ? describe(at).draws : [];
      const errors = await gpu.setEdited(part, ...reader(code, lab), draws);
      if (errors.length) return errors.join('\n');
      editedText.set(part, [code, lab]);
      W.envmap_gpu_ready(1);  // drawn again
      return '';
    },
    resetShader(part) {
      editedText.delete(part);
      gpu.edited.delete(part);
      W.envmap_gpu_ready(1);
    },
  };
}

const FORMAT_8 = 'rgba8unorm', FORMAT_HDR = 'rgba16float';
// The draws of the quad, its corners in clip space: the background, and part 6's DFG table.
const quad = (mode) => mode === MODE.BACKGROUND || mode === MODE.DFG;
// The size of the target a frame's descriptions tile: [width, height].
const extent = (descriptions) => [Math.max(...descriptions.map(({x, width}) => x + width)),
                                  Math.max(...descriptions.map(({y, height}) => y + height))];
const lit = (description) => description.draws.some(({mode}) => mode === MODE.LIT || mode === MODE.DFG);
// Part 6's white furnace: a constant radiance of 1 (half float 1 is 0x3c00), 4 texels a side as the core's.
const FURNACE = Array.from({length: 6}, () => ({width: 4, height: 4, hdr: true, pixels: new Uint16Array(4 * 4 * 4).fill(0x3c00)}));

// A copy of a description's uniforms (core/draw.hpp's DrawUniforms, which begins with the view, the
// projection and M_tex, 64 bytes each) with these of them in place.
function withMatrices(uniforms, view, projection = null, texture = null) {
  const copy = uniforms.slice(), floats = new Float32Array(copy.buffer, copy.byteOffset, 48);
  [view, projection, texture].forEach((matrix, k) => matrix && floats.set(matrix, 16 * k));
  return copy;
}

// An ImageBitmap's RGBA bytes, read through a 2D canvas. Writing these into a texture is quicker
// than copyExternalImageToTexture of the bitmap: for the 6 faces of 512x512 of the default sky, in
// headless Chromium with SwiftShader, 130 ms to the GPU's done against 350 (issue 22's note).
// One canvas reads all six faces: its 2D context costs most (43 ms of the faces' 100 here). It
// copies, not blends, each bitmap over the one before.
let reader = null;
function rgbaOf(bitmap) {
  const {width, height} = bitmap;
  if (reader?.canvas.width !== width || reader.canvas.height !== height) {
    reader = new OffscreenCanvas(width, height).getContext('2d', {willReadFrequently: true});
    reader.globalCompositeOperation = 'copy';
  }
  const context = reader;
  context.drawImage(bitmap, 0, 0);
  return context.getImageData(0, 0, width, height).data;
}

// A copy of `rows` rows of pixels (any typed array), the last row first.
function upsideDown(pixels, rows) {
  const row = pixels.length / rows, flipped = new pixels.constructor(pixels.length);
  for (let y = 0; y < rows; ++y) flipped.set(pixels.subarray(y * row, (y + 1) * row), (rows - 1 - y) * row);
  return flipped;
}

// A description read from the wasm's memory at `at` (core/draw.hpp's DrawDescription, its byte layout
// from constants.js): its numbers, its draws in order, and the uniforms' bytes.
export function readDescription(heap, at) {
  const int = (offset) => new DataView(heap.buffer).getInt32(at + offset, true);
  const draws = Array.from({length: int(DESCRIPTION.drawCount)}, (_, i) => {
    const call = DESCRIPTION.draws + i * DRAW_CALL.bytes;
    return {mode: int(call + DRAW_CALL.mode), plain: int(call + DRAW_CALL.plain), glossy: int(call + DRAW_CALL.glossy),
            room: int(call + DRAW_CALL.room), dynamic: (int(call + DRAW_CALL.textures) >> TEXTURE_UNIT.DYNAMIC) & 1};
  });
  const uniforms = at + DESCRIPTION.uniforms, moon = at + DYNAMIC.at, matrices = moon + DYNAMIC.matrices;
  return {
    // The moon's dynamic cube map, or null; the moon is drawn as the background is (its PLAIN).
    dynamic: int(DYNAMIC.at + DYNAMIC.size) ? {
      size: int(DYNAMIC.at + DYNAMIC.size), faces: int(DYNAMIC.at + DYNAMIC.faces), hdr: int(DYNAMIC.at + DYNAMIC.hdr),
      moonFaces: int(DYNAMIC.at + DYNAMIC.moonFaces),
      plain: int(DESCRIPTION.draws + DRAW_CALL.bytes + DRAW_CALL.plain),
      matrices: new Float32Array(heap.buffer.slice(matrices, matrices + 14 * 64)),
    } : null,
    width: int(DESCRIPTION.width), height: int(DESCRIPTION.height), x: int(DESCRIPTION.x), y: int(DESCRIPTION.y),
    subdivisions: int(DESCRIPTION.subdivisions),
    mipmaps: int(DESCRIPTION.mipmaps), draws, uniforms: heap.slice(uniforms, uniforms + DESCRIPTION.uniformBytes),
    clear: new Float32Array(heap.buffer.slice(uniforms + DESCRIPTION.clearColour, uniforms + DESCRIPTION.clearColour + 16)),
  };
}

class GpuRenderer {
  constructor(canvas, device) {
    this.device = device;
    device.lost.then(() => (this.lost = true));
    this.context = canvas.getContext('webgpu');
    this.format = navigator.gpu.getPreferredCanvasFormat();
    this.context.configure({device, format: this.format, alphaMode: 'opaque'});
    this.uniforms = device.createBuffer({size: DESCRIPTION.uniformBytes, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST});
    this.quad = this.buffer(new Float32Array(QUAD), GPUBufferUsage.VERTEX);
    const visible = GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT;
    this.layout = device.createBindGroupLayout({entries: [
      {binding: BINDING.u, visibility: visible, buffer: {type: 'uniform'}},
      {binding: BINDING.cube_sampler, visibility: GPUShaderStage.FRAGMENT, sampler: {}},
      {binding: BINDING.cube_map, visibility: GPUShaderStage.FRAGMENT, texture: {viewDimension: 'cube'}},
      {binding: BINDING.normal_sampler, visibility: GPUShaderStage.FRAGMENT, sampler: {}},
      {binding: BINDING.normal_map, visibility: GPUShaderStage.FRAGMENT, texture: {}},
      {binding: BINDING.glossy_sampler, visibility: visible, sampler: {}},  // visible: part 6's vertex stage reads the DFG table
      {binding: BINDING.glossy_map, visibility: GPUShaderStage.FRAGMENT, texture: {viewDimension: 'cube'}},
      {binding: BINDING.dfg_map, visibility: visible, texture: {}},
    ]});
    // Linear filtering as the GL renderer's: level 0 only (the course), or trilinear with mipmaps.
    this.samplers = [
      device.createSampler({magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'nearest', lodMaxClamp: 0}),
      device.createSampler({magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'linear'}),
    ];
    this.normalSampler = device.createSampler({magFilter: 'linear', minFilter: 'linear', addressModeU: 'repeat'});
    // Part 6's DFG table: a texel of nothing, until a frame is lit (setDfg).
    this.dfg = device.createTexture({size: [1, 1], format: 'rg16float', usage: GPUTextureUsage.TEXTURE_BINDING});
    this.dfgIn = false;
    // Until the normal map is in (only part 4 waits for it): a flat one, 1x1.
    this.normal = device.createTexture({size: [1, 1], format: FORMAT_8, usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
    device.queue.writeTexture({texture: this.normal}, new Uint8Array([128, 128, 255, 255]), {bytesPerRow: 4}, [1, 1]);
    // Until a frame is glossy: a 1x1 cube that no pipeline of this frame reads.
    this.glossy = device.createTexture({size: [1, 1, 6], format: FORMAT_HDR, usage: GPUTextureUsage.TEXTURE_BINDING});
    this.glossyBuilt = false;
    this.edited = new Map();  // part: the reader's program (setEdited)
    this.forgetGroups();
  }

  buffer(data, usage) {
    const buffer = this.device.createBuffer({size: Math.max(4, data.byteLength), usage: usage | GPUBufferUsage.COPY_DST});
    this.device.queue.writeBuffer(buffer, 0, data);
    return buffer;
  }

  // A module of `code`, after the text `after` where given (the files' module, whose declarations
  // mistakes.wgsl and the lab's files use), or the compiler's errors as "PATH:LINE:COLUMN: message"
  // lines (getCompilationInfo), the lines counted in `code` itself.
  async compile(path, code, after = null) {
    const module = this.module(path, code, after);
    const errors = await this.errorsOf(module, path, after);
    return errors.length ? {errors} : {module};
  }
  module(path, code, after = null) {
    this.device.pushErrorScope('validation');  // the errors are the caller's to show, not the console's
    const module = this.device.createShaderModule({code: after === null ? code : `${after}\n${code}`, label: path});
    this.device.popErrorScope();
    return module;
  }
  async errorsOf(module, path, after = null) {
    const skipped = after === null ? 0 : after.split('\n').length;
    const info = await module.getCompilationInfo();
    return info.messages.filter((m) => m.type === 'error').map((m) => `${path}:${m.lineNum - skipped}:${m.linePos}: ${m.message}`);
  }

  // A program: the pipelines of a module's fragment entry point (with its own override constants,
  // beside MODE, PLAIN, GLOSSY and ROOM), one per draw kind, made the first time a frame draws it;
  // warm(kinds) makes some at once, asynchronously, and resolves to [] or why they cannot be made.
  program(module, path, entryPoint = 'fragment_main', constants = {}) {
    const layout = this.pipelineLayout ??= this.device.createPipelineLayout({bindGroupLayouts: [this.layout]});
    // `format`: into the moon's dynamic cube map (its format, no depth) instead of the canvas.
    const describe = ({mode, plain, glossy, room}, format = null) => ({
      layout,
      vertex: {module, entryPoint: 'vertex_main', constants: {MODE: mode},
               buffers: [{arrayStride: 12, attributes: [{shaderLocation: 0, offset: 0, format: 'float32x3'}]}]},
      fragment: {module, entryPoint, constants: {...constants, MODE: mode, PLAIN: plain, GLOSSY: glossy, ROOM: room ?? 0},
                 targets: [{format: format ?? this.format}]},
      // Into a face of the dynamic map the projection turns y over (core/draw.hpp): the moon's front
      // faces turn clockwise (the quad's corners are in clip space already).
      primitive: {topology: quad(mode) ? 'triangle-strip' : 'triangle-list', cullMode: 'back',
                  frontFace: format && !quad(mode) ? 'cw' : 'ccw'},
      ...(format ? {} : {depthStencil: {format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less'}}),
    });
    const made = new Map();
    const key = ({mode, plain, glossy, room}, format = null) =>
      mode + 8 * plain + 16 * glossy + 32 * (room ?? 0) + 64 * (format === FORMAT_HDR ? 2 : format ? 1 : 0);
    return {
      pipeline: (draw, format = null) => made.get(key(draw, format)) ??
        made.set(key(draw, format), this.device.createRenderPipeline(describe(draw, format))).get(key(draw, format)),
      warm: (kinds) => Promise.all(kinds.map(async (draw) => {
        if (!made.has(key(draw))) made.set(key(draw), await this.device.createRenderPipelineAsync(describe(draw)));
      })).then(() => [], (error) => [`${path}: ${error.message}`]),
    };
  }

  // The files' program from the WGSL source, each pipeline made the first time a frame draws it:
  // the first frame's two then, not all five before it. Resolves to [] or the compiler's errors,
  // the program staying as it was.
  // `first`: the first frame's draws, drawn at once into a 1x1 target from 1x1 textures, so that the
  // GPU's process builds their pipelines and the driver its draw routines while the page reads the
  // faces (SwiftShader compiles a routine at a pipeline's first draw).
  async setShader(path, code, first = []) {
    const module = this.module(path, code), program = this.program(module, path);
    if (first.length) this.prime(program, first);
    const errors = await this.errorsOf(module, path);
    if (errors.length) return errors;
    this.files = program;
    this.mistakes = new Map();  // mistakes.wgsl's programs come after this module
    return [];
  }
  prime(program, draws) {
    const device = this.device;
    device.pushErrorScope('validation');  // a module that does not compile says so by its errors
    const target = device.createTexture({size: [1, 1], format: this.format, usage: GPUTextureUsage.RENDER_ATTACHMENT});
    const cube = device.createTexture({size: [1, 1, 6], format: FORMAT_8, usage: GPUTextureUsage.TEXTURE_BINDING});
    const depth = device.createTexture({size: [1, 1], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT});
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{view: target.createView(), loadOp: 'clear', storeOp: 'store'}],
      depthStencilAttachment: {view: depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store'},
    });
    pass.setBindGroup(0, this.makeGroup(0, cube));
    pass.setVertexBuffer(0, this.quad);
    for (const draw of draws) {
      pass.setPipeline(program.pipeline(draw));
      pass.draw(quad(draw.mode) ? 4 : 3);
    }
    pass.end();
    device.queue.submit([encoder.finish()]);
    for (const texture of [target, cube, depth]) texture.destroy();
    device.popErrorScope();
  }

  // The reader's program for `part` (the shader editor, the lab), `code` after `after` (see
  // compile), with the pipelines of `draws` made now: [] or the compiler's errors, the part's last
  // program that built staying.
  async setEdited(part, path, code, after, entryPoint, draws) {
    const {module, errors} = await this.compile(path, code, after);
    if (errors) return errors;
    const program = this.program(module, path, entryPoint);
    const failed = await program.warm(draws);
    if (!failed.length) this.edited.set(part, program);
    return failed;
  }

  // The program of the picture check's named look-up mistake MISTAKE (shaders/mistakes.wgsl's entry
  // point after the files' module, as mistakes.frag's main after envmap.frag's declarations).
  async mistakeProgram(MISTAKE, files, mistakes) {
    if (!this.mistakes.has(MISTAKE)) {
      const {module, errors} = await this.compile(mistakes.path, mistakes.text, files.text);
      if (errors) throw new Error(errors.join('\n'));
      this.mistakes.set(MISTAKE, this.program(module, mistakes.path, 'mistake_main', {MISTAKE}));
    }
    return this.mistakes.get(MISTAKE);
  }

  // The faces of a named cube-map mistake: face i from face source[i] of `faces`, upside down where
  // `flip`, in a texture of its own (level 0 only).
  variantCube(faces, source, flip) {
    const key = `${source} ${flip}`;
    if (this.variant?.key === key) return this.variant.texture;
    this.variant?.texture.destroy();
    const size = faces[0].width, hdr = !!faces[0].hdr;
    const texture = this.device.createTexture({size: [size, size, 6], format: hdr ? FORMAT_HDR : FORMAT_8,
                                               usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
    source.forEach((from, layer) => this.upload(texture, layer, faces[from], flip));
    this.variant = {key, texture};
    return texture;
  }

  // The prefilter's pipeline from prefilter.wgsl: [] or the compiler's errors (as setShader's).
  async setPrefilter(path, code) {
    const {module, errors} = await this.compile(path, code);
    if (errors) return errors;
    try {
      this.prefilter = await this.device.createRenderPipelineAsync({
        layout: 'auto', vertex: {module, entryPoint: 'vertex_main'},
        fragment: {module, entryPoint: 'fragment_main', targets: [{format: FORMAT_HDR}]},
      });
    } catch (error) {
      return [`${path}: ${error.message}`];
    }
    this.glossyBuilt = false;
    return [];
  }

  // Whether a description can be drawn now: a glossy one needs the prefilter's pipeline.
  canDraw(description) {
    return !!this.prefilter || !description.draws.some((call) => call.glossy);
  }

  // The six faces (GL order, oriented as for WebGL2): ImageBitmaps ({image}) or the environment
  // module's pixels ({pixels, hdr}), into a 6-layer texture viewed as a cube, layer i at z = i.
  setCubeMap(faces) {
    const size = faces[0].width, hdr = !!faces[0].hdr;
    this.cube?.destroy();
    this.cube = this.device.createTexture({
      size: [size, size, 6], format: hdr ? FORMAT_HDR : FORMAT_8, mipLevelCount: Math.floor(Math.log2(size)) + 1,
      usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT,
    });
    faces.forEach((face, layer) => this.upload(this.cube, layer, face, false));
    this.variant?.texture.destroy();
    this.variant = null;
    this.mipmapped = this.glossyBuilt = this.dynamicComplete = false;
    this.forgetGroups();
  }
  // The bind groups made of the textures (made again when one changes).
  forgetGroups() {
    this.groups = [null, null];
    this.dynamicGroups = [null, null];
    this.faceGroups = [[], []];
  }

  // A face into layer `layer` of a cube texture's level 0, its rows upside down where `flip`.
  upload(texture, layer, face, flip) {
    const size = face.width, pixels = face.pixels ?? rgbaOf(face.image);
    this.device.queue.writeTexture({texture, origin: [0, 0, layer]}, flip ? upsideDown(pixels, size) : pixels,
                                   {bytesPerRow: pixels.byteLength / size, rowsPerImage: size}, [size, size, 1]);
  }

  // Part 6's DFG table: RGBA half floats, DFG_SIZE a side (the core's, envmap_gpu_dfg).
  setDfg(texels) {
    this.dfg.destroy();
    this.dfg = this.device.createTexture({size: [DFG_SIZE, DFG_SIZE], format: FORMAT_HDR,
                                          usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
    this.device.queue.writeTexture({texture: this.dfg}, texels, {bytesPerRow: 8 * DFG_SIZE}, [DFG_SIZE, DFG_SIZE]);
    this.dfgIn = true;
    this.forgetGroups();
  }

  setNormalMap(bitmap) {
    const {width, height} = bitmap;
    this.normal?.destroy();
    this.normal = this.device.createTexture({size: [width, height], format: FORMAT_8,
                                             usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
    this.device.queue.writeTexture({texture: this.normal}, rgbaOf(bitmap), {bytesPerRow: 4 * width, rowsPerImage: height}, [width, height, 1]);
    this.forgetGroups();
  }

  setMesh(positions, indices) {
    this.positions?.destroy();
    this.indices?.destroy();
    this.positions = this.buffer(positions, GPUBufferUsage.VERTEX);
    this.indices = this.buffer(indices, GPUBufferUsage.INDEX);
    this.indexCount = indices.length;
  }

  // The cube map's mip levels, each the 2x2 box average of the one above (what generateMipmap does
  // on WebGL2), made the first time a frame asks for mipmaps.
  makeMipmaps() {
    const format = this.cube.format, device = this.device;
    this.blit ??= new Map();
    if (!this.blit.has(format)) {
      const module = device.createShaderModule({code: `
        @group(0) @binding(0) var source: texture_2d<f32>;
        @group(0) @binding(1) var box: sampler;
        struct Out { @builtin(position) clip: vec4<f32>, @location(0) uv: vec2<f32> }
        @vertex fn vertex_main(@builtin(vertex_index) i: u32) -> Out {
          let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
          return Out(vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0), vec2<f32>(corner.x, 1.0 - corner.y));
        }
        @fragment fn fragment_main(in: Out) -> @location(0) vec4<f32> { return textureSampleLevel(source, box, in.uv, 0.0); }`});
      this.blit.set(format, device.createRenderPipeline({layout: 'auto', vertex: {module, entryPoint: 'vertex_main'},
                                                          fragment: {module, entryPoint: 'fragment_main', targets: [{format}]}}));
    }
    const pipeline = this.blit.get(format), sampler = this.samplers[0];
    const encoder = device.createCommandEncoder();
    for (let level = 1; level < this.cube.mipLevelCount; ++level) {
      for (let layer = 0; layer < 6; ++layer) {
        const view = (baseMipLevel) => this.cube.createView({dimension: '2d', baseMipLevel, mipLevelCount: 1, baseArrayLayer: layer, arrayLayerCount: 1});
        const pass = encoder.beginRenderPass({colorAttachments: [{view: view(level), loadOp: 'clear', storeOp: 'store'}]});
        pass.setPipeline(pipeline);
        pass.setBindGroup(0, device.createBindGroup({layout: pipeline.getBindGroupLayout(0),
                                                     entries: [{binding: 0, resource: view(level - 1)}, {binding: 1, resource: sampler}]}));
        pass.draw(3);
        pass.end();
      }
    }
    device.queue.submit([encoder.finish()]);
    this.mipmapped = true;
  }

  // The glossy cube map (GLOSSY_LEVELS levels, GLOSSY.baseSize a side at level 0, in half floats):
  // level k holds the environment prefiltered for roughness k / (levels - 1), drawn from its
  // mipmaps face by face with GLOSSY.samples[k] samples per texel, as the GL renderer draws it.
  buildGlossy() {
    const device = this.device, source = this.cube.width;
    if (!this.mipmapped) this.makeMipmaps();
    if (this.glossy.width !== GLOSSY.baseSize) {
      this.glossy.destroy();
      this.glossy = device.createTexture({size: [GLOSSY.baseSize, GLOSSY.baseSize, 6], format: FORMAT_HDR, mipLevelCount: GLOSSY_LEVELS,
                                          usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.RENDER_ATTACHMENT});
    }
    // prefilter.wgsl's struct Level for every level and face, 256 bytes apart (a uniform binding's offset alignment).
    const STRIDE = 256, values = new ArrayBuffer(STRIDE * GLOSSY_LEVELS * 6);
    for (let level = 0; level < GLOSSY_LEVELS; ++level) {
      const size = GLOSSY.baseSize >> level;
      for (let face = 0; face < 6; ++face) {
        const at = STRIDE * (6 * level + face);
        new Float32Array(values, at, 4).set([level / (GLOSSY_LEVELS - 1), source, Math.max(0, Math.log2(source / size)), size]);
        new Uint32Array(values, at + 16, 2).set([GLOSSY.samples[level], face]);
      }
    }
    const buffer = this.buffer(values, GPUBufferUsage.UNIFORM), environment = this.cube.createView({dimension: 'cube'});
    const encoder = device.createCommandEncoder();
    for (let level = 0; level < GLOSSY_LEVELS; ++level) {
      for (let face = 0; face < 6; ++face) {
        const view = this.glossy.createView({dimension: '2d', baseMipLevel: level, mipLevelCount: 1, baseArrayLayer: face, arrayLayerCount: 1});
        const pass = encoder.beginRenderPass({colorAttachments: [{view, loadOp: 'clear', storeOp: 'store'}]});
        pass.setPipeline(this.prefilter);
        pass.setBindGroup(0, device.createBindGroup({layout: this.prefilter.getBindGroupLayout(0), entries: [
          {binding: 0, resource: {buffer, offset: STRIDE * (6 * level + face), size: 32}},
          {binding: 1, resource: this.samplers[1]},
          {binding: 2, resource: environment},
        ]}));
        pass.draw(3);
        pass.end();
      }
    }
    device.queue.submit([encoder.finish()]);
    buffer.destroy();  // once the queue is done with it
    this.glossyBuilt = true;
    this.forgetGroups();
  }

  // The bind group of a frame, with the environment or, for a named mistake, `cube`.
  group(mipmaps, cube = null) {
    if (cube) return this.makeGroup(mipmaps, cube);
    return this.groups[mipmaps] ??= this.makeGroup(mipmaps, this.cube);
  }
  makeGroup(mipmaps, cube, uniforms = this.uniforms) {
    return this.device.createBindGroup({layout: this.layout, entries: [
      {binding: BINDING.u, resource: {buffer: uniforms}},
      {binding: BINDING.cube_sampler, resource: this.samplers[mipmaps]},
      {binding: BINDING.cube_map, resource: cube.createView({dimension: 'cube', mipLevelCount: mipmaps ? undefined : 1})},
      {binding: BINDING.normal_sampler, resource: this.normalSampler},
      {binding: BINDING.normal_map, resource: this.normal.createView()},
      {binding: BINDING.glossy_sampler, resource: this.samplers[1]},
      {binding: BINDING.glossy_map, resource: this.glossy.createView({dimension: 'cube'})},
      {binding: BINDING.dfg_map, resource: this.dfg.createView()},
    ]});
  }

  // The moon's dynamic cube map (core/draw.hpp's DynamicMap): `dynamic.faces` of its faces (all six
  // while it is new or the environment changed), round robin, each the background and then the
  // moon as stored (PLAIN), from the mirror's centre, by the files' program.
  drawDynamic({dynamic, uniforms}, mipmaps) {
    const device = this.device, format = dynamic.hdr ? FORMAT_HDR : FORMAT_8;
    if (this.dynamicMap?.width !== dynamic.size || this.dynamicMap.format !== format) {
      this.dynamicMap?.destroy();
      this.dynamicMap = device.createTexture({size: [dynamic.size, dynamic.size, 6], format,
                                              usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.RENDER_ATTACHMENT});
      this.faceUniforms ??= Array.from({length: 7}, () => device.createBuffer(
        {size: DESCRIPTION.uniformBytes, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST}));
      this.dynamicComplete = false;
      this.forgetGroups();
    }
    const matrix = (k) => dynamic.matrices.subarray(16 * k, 16 * k + 16);
    const background = this.files.pipeline({mode: MODE.BACKGROUND, plain: 1, glossy: 0}, format);
    const moon = this.files.pipeline({mode: MODE.NORMAL, plain: 1, glossy: 0}, format);
    const count = this.dynamicComplete ? Math.min(6, Math.max(1, dynamic.faces)) : 6;
    const encoder = device.createCommandEncoder();
    for (let k = 0; k < count; ++k) {
      const face = this.nextFace ?? 0;
      this.nextFace = (face + 1) % 6;
      device.queue.writeBuffer(this.faceUniforms[face], 0, withMatrices(uniforms, matrix(2 + face), matrix(1), matrix(8 + face)));
      const view = this.dynamicMap.createView({dimension: '2d', baseArrayLayer: face, arrayLayerCount: 1});
      const pass = encoder.beginRenderPass({colorAttachments: [{view, loadOp: 'clear', storeOp: 'store'}]});
      pass.setBindGroup(0, this.faceGroups[mipmaps][face] ??= this.makeGroup(mipmaps, this.cube, this.faceUniforms[face]));
      pass.setPipeline(background);
      pass.setVertexBuffer(0, this.quad);
      pass.draw(4);
      if (dynamic.moonFaces & (1 << face)) this.drawSphere(pass, moon);  // else the moon is not in its view
      pass.end();
    }
    device.queue.submit([encoder.finish()]);
    this.dynamicComplete = true;
    // The moon in the frame: the frame's uniforms with the moon's placing in its view.
    device.queue.writeBuffer(this.faceUniforms[6], 0, withMatrices(uniforms, matrix(0)));
  }
  drawSphere(pass, pipeline) {
    pass.setPipeline(pipeline);
    pass.setVertexBuffer(0, this.positions);
    pass.setIndexBuffer(this.indices, 'uint32');
    pass.drawIndexed(this.indexCount);
  }

  // Draws a description into its rectangle of `target` (a texture view of the canvas's format,
  // `size` [width, height]: the frame's, or the whole grid's for a cell of part 6's grid) with the
  // files' program or `program`, and the environment or `cube`; the first of a frame clears it all.
  encode(description, target, {program = this.files, cube = null} = {}, first = true, size = [description.width, description.height]) {
    const {width, height} = description, device = this.device;
    if (this.depth?.width !== size[0] || this.depth?.height !== size[1]) {
      this.depth?.destroy();
      this.depth = device.createTexture({size, format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT});
    }
    const mipmaps = description.mipmaps ? 1 : 0;
    if (mipmaps && !this.mipmapped) this.makeMipmaps();
    if (!this.glossyBuilt && description.draws.some((call) => call.glossy)) this.buildGlossy();
    device.queue.writeBuffer(this.uniforms, 0, description.uniforms);
    const {dynamic} = description;
    if (dynamic) this.drawDynamic(description, mipmaps);
    const [r, g, b] = description.clear;
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{view: target, clearValue: {r, g, b, a: 1}, loadOp: first ? 'clear' : 'load', storeOp: 'store'}],
      depthStencilAttachment: {view: this.depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store'},
    });
    pass.setViewport(description.x, size[1] - description.y - height, width, height, 0, 1);  // y: WebGPU's from the top
    const group = this.group(mipmaps, cube);
    pass.setBindGroup(0, group);
    // The draws in the description's order: the sphere (with a moon, reading its dynamic map), the
    // moon, then the background quad (in clip space).
    for (const draw of description.draws) {
      const {mode} = draw;
      if (quad(mode)) {
        pass.setPipeline(program.pipeline(draw));
        pass.setVertexBuffer(0, this.quad);
        pass.draw(4);
        continue;
      }
      if (draw.dynamic) pass.setBindGroup(0, this.dynamicGroups[mipmaps] ??= this.makeGroup(mipmaps, this.dynamicMap));
      this.drawSphere(pass, program.pipeline(draw));
      if (!dynamic) continue;
      pass.setBindGroup(0, this.faceGroups[mipmaps][6] ??= this.makeGroup(mipmaps, this.cube, this.faceUniforms[6]));
      this.drawSphere(pass, program.pipeline({mode: MODE.NORMAL, plain: dynamic.plain, glossy: 0}));
      pass.setBindGroup(0, group);
    }
    pass.end();
    return encoder;
  }

  // A frame's descriptions (one, or a grid's cells) each after the one before: each writes the
  // uniform buffer, so each goes in its own submit.
  submitAll(descriptions, target, drawn, last = (encoder) => encoder) {
    const size = extent(descriptions);
    descriptions.forEach((description, i) => {
      const encoder = this.encode(description, target, drawn, i === 0, size);
      this.device.queue.submit([(i === descriptions.length - 1 ? last(encoder) : encoder).finish()]);
    });
  }

  draw(descriptions, drawn) {
    this.submitAll([].concat(descriptions), this.context.getCurrentTexture().createView(), drawn);
  }

  // The picture of a frame's descriptions, read back: RGBA rows top first (WebGPU's order), as ImageData.
  async snapshot(descriptions, drawn = {}) {
    descriptions = [].concat(descriptions);
    for (const {dynamic} of descriptions) if (dynamic) dynamic.faces = 6;  // a still: every face of the moon's map
    const [width, height] = extent(descriptions), device = this.device;
    const texture = device.createTexture({size: [width, height], format: this.format,
                                          usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC});
    const row = Math.ceil(width * 4 / 256) * 256;  // copies go in rows of a multiple of 256 bytes
    const read = device.createBuffer({size: row * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ});
    this.submitAll(descriptions, texture.createView(), drawn,
                   (encoder) => (encoder.copyTextureToBuffer({texture}, {buffer: read, bytesPerRow: row}, [width, height]), encoder));
    await read.mapAsync(GPUMapMode.READ);
    const bytes = new Uint8Array(read.getMappedRange()), pixels = new ImageData(width, height);
    const bgra = this.format.startsWith('bgra');
    for (let y = 0; y < height; ++y)
      for (let x = 0; x < width; ++x) {
        const from = y * row + x * 4, to = (y * width + x) * 4;
        pixels.data[to] = bytes[from + (bgra ? 2 : 0)];
        pixels.data[to + 1] = bytes[from + 1];
        pixels.data[to + 2] = bytes[from + (bgra ? 0 : 2)];
        pixels.data[to + 3] = 255;
      }
    read.destroy();
    texture.destroy();
    return pixels;
  }
}
