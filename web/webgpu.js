// The page's WebGPU renderer: the WebGPU twin of src/gl/renderer.cpp, loaded by main.js only when
// backend=webgpu. It draws what the wasm describes (core/draw.hpp's DrawDescription, read as bytes
// from its memory: the same camera, M_tex, sphere mesh and uniforms as the GL renderer's, with
// clip-space depth from 0 to 1) with shaders/envmap.wgsl. It owns every GPU object it makes; the
// page keeps the decoded images, so that a lost device is rebuilt without a download.
//
// Not here yet (the page says so and offers WebGL2): roughness above 0 and shader editing, which
// need their own prefilter passes (WebGPU has no generateMipmap).

// The renderer on a new device, or an Error that says why WebGPU cannot draw here, in a sentence a
// student can act on. onLost(reason, message) hears of every loss of the device.
export async function startWebGPU(canvas, onLost) {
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
  // Every loss is reported, "destroyed" included (device.destroy() is how the tests cause one);
  // a validation error would otherwise go unseen.
  device.lost.then((info) => onLost(info.reason, info.message));
  device.addEventListener('uncapturederror', (event) => console.error(`envmap: WebGPU: ${event.error.message}`));
  return new GpuRenderer(canvas, device);
}

import {BINDING, DESCRIPTION, DRAW_CALL, MODE, MODE_COUNT, QUAD} from './constants.js';

// The course page on WebGPU (web/main.js, backend=webgpu): the renderer on a device, made again
// after a loss from what the page keeps (nothing is downloaded again), drawing each frame the core
// describes (envmap_gpu_frame) with the sphere of its subdivision level. `page`: W (the wasm's
// exports), heap(), canvas, shader ({path, text} of envmap.wgsl), kept() ({faces, normalMap}, the
// decoded images), lost(reason, message) (false: the page has failed, do not restore) and
// failed(message). Throws where the device or the shader cannot be made.
export async function startPage({W, heap, canvas, shader, kept, lost, failed}) {
  let gpu = null, meshLevel = -1;
  const describe = (at) => {
    const description = readDescription(heap(), at);
    if (description.subdivisions !== meshLevel) {
      const count = W.envmap_gpu_mesh(description.subdivisions), memory = W.memory.buffer;
      const positions = new Float32Array(memory, W.envmap_gpu_positions(), 3 * W.envmap_gpu_vertex_count());
      gpu.setMesh(positions.slice(), new Uint32Array(memory, W.envmap_gpu_indices(), count).slice());
      meshLevel = description.subdivisions;
    }
    return description;
  };
  const start = async () => {
    gpu = await startWebGPU(canvas, (reason, message) => {
      W.envmap_gpu_ready(0);
      if (lost(reason, message)) start().then(() => W.envmap_gpu_ready(1), (error) => failed(error.message));
    });
    meshLevel = -1;
    const errors = await gpu.setShader(shader.path, shader.text);
    if (errors.length) throw new Error(errors.join('\n'));
    const {faces, normalMap} = kept();
    if (faces) gpu.setCubeMap(faces);
    if (normalMap) gpu.setNormalMap(normalMap);
  };
  await start();
  return {
    get device() {
      return gpu.device;
    },
    setCubeMap: (faces) => gpu.setCubeMap(faces),
    setNormalMap: (image) => gpu.setNormalMap(image),
    // Draws the frame when it has changed: 1, else 0.
    frame(time) {
      const at = W.envmap_gpu_frame(time);
      if (!at) return 0;
      gpu.draw(describe(at));
      return 1;
    },
    // Draws the current frame and resolves once the GPU has finished it (bench/webgpu.mjs).
    async drawNow() {
      const at = W.envmap_gpu_snapshot();
      if (at) gpu.draw(describe(at));
      await gpu.device.queue.onSubmittedWorkDone();
    },
    // The current frame as ImageData, or null before it can be drawn.
    async snapshot() {
      const at = W.envmap_gpu_snapshot();
      return at ? gpu.snapshot(describe(at)) : null;
    },
  };
}

const FORMAT_8 = 'rgba8unorm', FORMAT_HDR = 'rgba16float';

// A description read from the wasm's memory at `at` (core/draw.hpp's DrawDescription, its byte layout
// from constants.js): its numbers, its draws in order, and the uniforms' bytes.
export function readDescription(heap, at) {
  const int = (offset) => new DataView(heap.buffer).getInt32(at + offset, true);
  const draws = Array.from({length: int(DESCRIPTION.drawCount)}, (_, i) => {
    const call = DESCRIPTION.draws + i * DRAW_CALL.bytes;
    return {mode: int(call + DRAW_CALL.mode), plain: int(call + DRAW_CALL.plain)};
  });
  const uniforms = at + DESCRIPTION.uniforms;
  return {
    width: int(DESCRIPTION.width), height: int(DESCRIPTION.height), subdivisions: int(DESCRIPTION.subdivisions),
    mipmaps: int(DESCRIPTION.mipmaps), draws, uniforms: heap.slice(uniforms, uniforms + DESCRIPTION.uniformBytes),
    clear: new Float32Array(heap.buffer.slice(uniforms + DESCRIPTION.clearColour, uniforms + DESCRIPTION.clearColour + 16)),
  };
}

class GpuRenderer {
  constructor(canvas, device) {
    this.device = device;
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
    ]});
    // Linear filtering as the GL renderer's: level 0 only (the course), or trilinear with mipmaps.
    this.samplers = [
      device.createSampler({magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'nearest', lodMaxClamp: 0}),
      device.createSampler({magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'linear'}),
    ];
    this.normalSampler = device.createSampler({magFilter: 'linear', minFilter: 'linear', addressModeU: 'repeat'});
    // Until the normal map is in (only part 4 waits for it): a flat one, 1x1.
    this.normal = device.createTexture({size: [1, 1], format: FORMAT_8, usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
    device.queue.writeTexture({texture: this.normal}, new Uint8Array([128, 128, 255, 255]), {bytesPerRow: 4}, [1, 1]);
    this.pipelines = [];
    this.groups = [null, null];
  }

  buffer(data, usage) {
    const buffer = this.device.createBuffer({size: Math.max(4, data.byteLength), usage: usage | GPUBufferUsage.COPY_DST});
    this.device.queue.writeBuffer(buffer, 0, data);
    return buffer;
  }

  // Builds one PLAIN pipeline per MODE from the WGSL source (the course's own view; the others,
  // with the tone map and debug views, are built the first time a frame needs them). Resolves to
  // [] or the compiler's errors as "PATH:LINE:COLUMN: message" lines (getCompilationInfo), the
  // pipelines staying as they were.
  async setShader(path, code) {
    const module = this.device.createShaderModule({code, label: path});
    const info = await module.getCompilationInfo();
    const errors = info.messages.filter((m) => m.type === 'error').map((m) => `${path}:${m.lineNum}:${m.linePos}: ${m.message}`);
    if (errors.length) return errors;
    const layout = this.device.createPipelineLayout({bindGroupLayouts: [this.layout]});
    const describe = (mode, plain) => ({
      layout,
      vertex: {module, entryPoint: 'vertex_main', constants: {MODE: mode},
               buffers: [{arrayStride: 12, attributes: [{shaderLocation: 0, offset: 0, format: 'float32x3'}]}]},
      fragment: {module, entryPoint: 'fragment_main', constants: {MODE: mode, PLAIN: plain}, targets: [{format: this.format}]},
      primitive: {topology: mode === MODE.BACKGROUND ? 'triangle-strip' : 'triangle-list', cullMode: 'back', frontFace: 'ccw'},
      depthStencil: {format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less'},
    });
    try {
      const plain = await Promise.all(Array.from({length: MODE_COUNT}, (_, mode) => this.device.createRenderPipelineAsync(describe(mode, 1))));
      this.pipelines = [[], plain];  // [general ones, as they are needed; PLAIN ones]
      this.describePipeline = describe;
    } catch (error) {
      return [`${path}: ${error.message}`];
    }
    return [];
  }

  // The pipeline of a MODE, PLAIN (1) or not (0).
  pipeline(mode, plain) {
    return (this.pipelines[plain][mode] ??= this.device.createRenderPipeline(this.describePipeline(mode, plain)));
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
    faces.forEach((face, layer) => {
      if (face.pixels) {
        this.device.queue.writeTexture({texture: this.cube, origin: [0, 0, layer]}, face.pixels,
                                       {bytesPerRow: size * (hdr ? 8 : 4), rowsPerImage: size}, [size, size, 1]);
      } else {
        this.device.queue.copyExternalImageToTexture({source: face.image}, {texture: this.cube, origin: [0, 0, layer]}, [size, size]);
      }
    });
    this.mipmapped = false;
    this.groups = [null, null];
  }

  setNormalMap(bitmap) {
    this.normal?.destroy();
    this.normal = this.device.createTexture({
      size: [bitmap.width, bitmap.height], format: FORMAT_8,
      usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT,
    });
    this.device.queue.copyExternalImageToTexture({source: bitmap}, {texture: this.normal}, [bitmap.width, bitmap.height]);
    this.groups = [null, null];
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

  group(mipmaps) {
    return this.groups[mipmaps] ??= this.device.createBindGroup({layout: this.layout, entries: [
      {binding: BINDING.u, resource: {buffer: this.uniforms}},
      {binding: BINDING.cube_sampler, resource: this.samplers[mipmaps]},
      {binding: BINDING.cube_map, resource: this.cube.createView({dimension: 'cube'})},
      {binding: BINDING.normal_sampler, resource: this.normalSampler},
      {binding: BINDING.normal_map, resource: this.normal.createView()},
    ]});
  }

  // Draws a description into `target` (a texture view of the canvas's format and the frame's size).
  encode(description, target) {
    const {width, height} = description, device = this.device;
    if (this.depth?.width !== width || this.depth?.height !== height) {
      this.depth?.destroy();
      this.depth = device.createTexture({size: [width, height], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT});
    }
    const mipmaps = description.mipmaps ? 1 : 0;
    if (mipmaps && !this.mipmapped) this.makeMipmaps();
    device.queue.writeBuffer(this.uniforms, 0, description.uniforms);
    const [r, g, b] = description.clear;
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{view: target, clearValue: {r, g, b, a: 1}, loadOp: 'clear', storeOp: 'store'}],
      depthStencilAttachment: {view: this.depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store'},
    });
    pass.setViewport(0, 0, width, height, 0, 1);
    pass.setBindGroup(0, this.group(mipmaps));
    // The draws in the description's order: the sphere, then the background quad (in clip space).
    for (const {mode, plain} of description.draws) {
      pass.setPipeline(this.pipeline(mode, plain));
      if (mode === MODE.BACKGROUND) {
        pass.setVertexBuffer(0, this.quad);
        pass.draw(4);
      } else {
        pass.setVertexBuffer(0, this.positions);
        pass.setIndexBuffer(this.indices, 'uint32');
        pass.drawIndexed(this.indexCount);
      }
    }
    pass.end();
    return encoder;
  }

  draw(description) {
    this.device.queue.submit([this.encode(description, this.context.getCurrentTexture().createView()).finish()]);
  }

  // The picture of a description, read back: RGBA rows top first (WebGPU's order), as ImageData.
  async snapshot(description) {
    const {width, height} = description, device = this.device;
    const texture = device.createTexture({size: [width, height], format: this.format,
                                          usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC});
    const row = Math.ceil(width * 4 / 256) * 256;  // copies go in rows of a multiple of 256 bytes
    const read = device.createBuffer({size: row * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ});
    const encoder = this.encode(description, texture.createView());
    encoder.copyTextureToBuffer({texture}, {buffer: read, bytesPerRow: row}, [width, height]);
    device.queue.submit([encoder.finish()]);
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
