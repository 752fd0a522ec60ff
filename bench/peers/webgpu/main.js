// W07P3 in WebGPU, written plainly: a benchmark peer (bench/webgpu.mjs), the floor for the course
// page's WebGPU twin. window.bench: {device, drawNow()} (draws and resolves once the GPU is done).
'use strict';

const params = new URLSearchParams(location.search);

// Column-major 4x4 matrices, as WGSL's mat4x4f reads them.
function multiply(a, b) {
  const r = new Float32Array(16);
  for (let c = 0; c < 4; ++c)
    for (let row = 0; row < 4; ++row)
      for (let k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}
const unit = (v) => v.map((x) => x / Math.hypot(...v));
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
// The view matrix of an eye at `eye` looking at the origin, up +y, and its rotation's inverse.
function view(eye) {
  const f = unit(eye.map((x) => -x)), s = unit(cross(f, [0, 1, 0])), u = cross(s, f);
  const d = (a) => a[0] * eye[0] + a[1] * eye[1] + a[2] * eye[2];
  return {
    matrix: new Float32Array([s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, -d(s), -d(u), d(f), 1]),
    inverseRotation: new Float32Array([s[0], s[1], s[2], 0, u[0], u[1], u[2], 0, -f[0], -f[1], -f[2], 0, 0, 0, 0, 0]),
  };
}
// WebGPU's clip depth runs from 0 at the near plane to 1 at the far one; and P^-1 in closed form.
function projection(fovy, aspect, near, far) {
  const t = 1 / Math.tan(fovy * Math.PI / 360), a = far / (near - far), b = far * near / (near - far);
  return {
    matrix: new Float32Array([t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, a, -1, 0, 0, b, 0]),
    inverse: new Float32Array([aspect / t, 0, 0, 0, 0, 1 / t, 0, 0, 0, 0, 0, 1 / b, 0, 0, -1, a / b]),
  };
}

// The sphere: a tetrahedron whose triangles are split in four, level by level, onto the unit sphere.
function sphere(levels) {
  const corners = [[0, 0, 1], [0, 0.942809, -0.333333], [-0.816497, -0.471405, -0.333333], [0.816497, -0.471405, -0.333333]].map(unit);
  let triangles = [[0, 2, 3], [0, 3, 1], [0, 1, 2], [1, 3, 2]].map((t) => t.map((i) => corners[i]));
  const mid = (a, b) => unit([a[0] + b[0], a[1] + b[1], a[2] + b[2]]);
  for (let level = 0; level < levels; ++level)
    triangles = triangles.flatMap(([a, b, c]) => {
      const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      return [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]];
    });
  return new Float32Array(triangles.flat().flatMap((p) => [...p, 1]));
}

async function start() {
  const folder = params.get('cubemap') || '/textures/sky', ext = params.get('ext') || 'jpg';
  const faces = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map((name) =>
    fetch(`${folder}/${name}.${ext}`).then((r) => r.blob()).then((blob) => createImageBitmap(blob, {colorSpaceConversion: 'none'})));
  const adapter = await navigator.gpu.requestAdapter();
  const device = await adapter.requestDevice();
  const canvas = document.getElementById('canvas'), context = canvas.getContext('webgpu');
  const format = navigator.gpu.getPreferredCanvasFormat();
  context.configure({device, format, alphaMode: 'opaque'});

  const module = device.createShaderModule({code: document.getElementById('shader').textContent});
  const layout = device.createBindGroupLayout({entries: [
    {binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: {}},
    {binding: 1, visibility: GPUShaderStage.FRAGMENT, sampler: {}},
    {binding: 2, visibility: GPUShaderStage.FRAGMENT, texture: {viewDimension: 'cube'}}]});
  // The sphere (back faces culled) and the background quad (a strip): one module, two pipelines.
  const pipelineFor = (primitive) => device.createRenderPipeline({
    layout: device.createPipelineLayout({bindGroupLayouts: [layout]}),
    vertex: {module, entryPoint: 'vertex_main', buffers: [{arrayStride: 16, attributes: [{shaderLocation: 0, offset: 0, format: 'float32x4'}]}]},
    fragment: {module, entryPoint: 'fragment_main', targets: [{format}]},
    primitive,
    depthStencil: {format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less'},
  });
  const pipeline = pipelineFor({topology: 'triangle-list', cullMode: 'back'});
  const quadPipeline = pipelineFor({topology: 'triangle-strip'});

  const vertices = sphere(Number(params.get('subdivisions') || 6));
  const quad = new Float32Array([-1, -1, 0.999, 1, 1, -1, 0.999, 1, -1, 1, 0.999, 1, 1, 1, 0.999, 1]);
  const buffer = (data, usage) => {
    const b = device.createBuffer({size: data.byteLength, usage: usage | GPUBufferUsage.COPY_DST});
    device.queue.writeBuffer(b, 0, data);
    return b;
  };
  const sphereBuffer = buffer(vertices, GPUBufferUsage.VERTEX), quadBuffer = buffer(quad, GPUBufferUsage.VERTEX);

  const eye = [0, 0, 3], V = view(eye), P = projection(45, canvas.width / canvas.height, 0.1, 10);
  const identity = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  const uniforms = (mvp, texture, reflective) => {
    const data = new ArrayBuffer(160);
    new Float32Array(data, 0, 16).set(mvp);
    new Float32Array(data, 64, 16).set(texture);
    new Float32Array(data, 128, 4).set([...eye, 1]);
    new Uint32Array(data, 144, 1)[0] = reflective;
    return buffer(new Uint8Array(data), GPUBufferUsage.UNIFORM);
  };
  const sphereUniforms = uniforms(multiply(P.matrix, V.matrix), identity, 1);
  const quadUniforms = uniforms(identity, multiply(V.inverseRotation, P.inverse), 0);

  const bitmaps = await Promise.all(faces);
  const size = bitmaps[0].width;
  const cube = device.createTexture({size: [size, size, 6], format: 'rgba8unorm', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
  // Each face's bytes through a 2D canvas, then writeTexture: with SwiftShader, quicker than
  // copyExternalImageToTexture of the bitmaps (130 against 350 ms for six faces of 512x512).
  const canvas2d = new OffscreenCanvas(size, size).getContext('2d', {willReadFrequently: true});
  bitmaps.forEach((bitmap, layer) => {
    canvas2d.drawImage(bitmap, 0, 0);
    device.queue.writeTexture({texture: cube, origin: [0, 0, layer]}, canvas2d.getImageData(0, 0, size, size).data,
                              {bytesPerRow: 4 * size, rowsPerImage: size}, [size, size, 1]);
  });
  const sampler = device.createSampler({magFilter: 'linear', minFilter: 'linear'});
  const group = (u) => device.createBindGroup({layout, entries: [
    {binding: 0, resource: {buffer: u}}, {binding: 1, resource: sampler}, {binding: 2, resource: cube.createView({dimension: 'cube'})}]});
  const sphereGroup = group(sphereUniforms), quadGroup = group(quadUniforms);
  const depth = device.createTexture({size: [canvas.width, canvas.height], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT});

  function draw() {
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{view: context.getCurrentTexture().createView(), clearValue: {r: 0.09, g: 0.10, b: 0.12, a: 1},
                          loadOp: 'clear', storeOp: 'store'}],
      depthStencilAttachment: {view: depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store'},
    });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, sphereGroup);
    pass.setVertexBuffer(0, sphereBuffer);
    pass.draw(vertices.length / 4);
    pass.setPipeline(quadPipeline);
    pass.setBindGroup(0, quadGroup);
    pass.setVertexBuffer(0, quadBuffer);
    pass.draw(4);
    pass.end();
    device.queue.submit([encoder.finish()]);
  }
  draw();
  window.bench = {device, drawNow: () => (draw(), device.queue.onSubmittedWorkDone())};
  document.body.dataset.state = 'ready';
}

start().catch((error) => {
  console.error(error);
  document.body.dataset.state = 'error';
});
