// The work of a first frame, the same on the page's main thread or in a worker (bench/probes/
// worker.html, bench/profile.mjs --worker): a WebGL2 context on the canvas given, a program
// compiled and linked, the six faces fetched and decoded (createImageBitmap, as the course page
// does) and each uploaded as it is in (texStorage2D + texSubImage2D), then one draw that samples
// the cube map, synced by readPixels. Resolves to the ms spent in the context, in the program and
// from the first fetch to the last upload, each on the clock of the thread that ran it.
'use strict';
// eslint-disable-next-line no-unused-vars
async function firstFrame(canvas, folder) {
  const faces = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map((n) => fetch(`${folder}/${n}.jpg`));
  const t0 = performance.now();
  const gl = canvas.getContext('webgl2', {antialias: false, alpha: false});
  const t1 = performance.now();
  const shader = (type, text) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, `#version 300 es\nprecision highp float;\n${text}`);
    gl.compileShader(s);
    return s;
  };
  const program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER,
    'out vec2 v; void main() { v = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0; gl_Position = vec4(v, 0.5, 1.0); }'));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER,
    'uniform samplerCube c; in vec2 v; out vec4 o; void main() { o = texture(c, normalize(vec3(v, 1.0))); }'));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  const t2 = performance.now();
  const texture = gl.createTexture();
  let storage = false;
  await Promise.all(faces.map(async (response, i) => {
    const bitmap = await createImageBitmap(await (await response).blob(), {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, texture);
    if (!storage) gl.texStorage2D(gl.TEXTURE_CUBE_MAP, 1, gl.RGBA8, bitmap.width, bitmap.height), storage = true;
    gl.texSubImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
    bitmap.close();
  }));
  const t3 = performance.now();
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.useProgram(program);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const pixel = new Uint8Array(4);
  gl.readPixels(canvas.width >> 1, canvas.height >> 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  if (!pixel[3]) throw new Error('nothing drawn');
  return {context: t1 - t0, program: t2 - t1, faces: t3 - t2, draw: performance.now() - t3};
}
if (typeof document === 'undefined')  // in the worker: the canvas comes with the first message
  self.onmessage = ({data}) => firstFrame(data.canvas, data.folder).then((times) => postMessage(times),
                                                                        (error) => postMessage({error: error.message}));
