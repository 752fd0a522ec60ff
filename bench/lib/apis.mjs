// Timing of the browser APIs that a page calls to load, decode, upload, compile and draw: each is
// wrapped before any page script runs, and every call is logged as [name, start, end, async].
// Used by bench/run.mjs (the profile in RESULTS.md) and bench/profile.mjs.

// Runs in the page before its scripts: wraps the APIs and logs [name, start, end] of each call.
export function wrapApis() {
  const calls = (window.__calls = []);
  const now = () => performance.now();
  const wrap = (object, name, label = name, isAsync = false) => {
    if (!object || typeof object[name] !== 'function') return;
    const original = object[name];
    object[name] = function (...args) {
      const start = now();
      const result = original.apply(this, args);
      if (isAsync && result && typeof result.then === 'function') {
        result.then(() => calls.push([label, start, now(), true]), () => calls.push([label, start, now(), true]));
      } else {
        calls.push([label, start, now(), false]);
      }
      return result;
    };
  };
  wrap(window, 'fetch', 'fetch', true);
  wrap(window, 'createImageBitmap', 'createImageBitmap', true);
  wrap(WebAssembly, 'instantiateStreaming', 'wasm instantiate', true);
  wrap(WebAssembly, 'instantiate', 'wasm instantiate', true);
  wrap(HTMLCanvasElement.prototype, 'getContext', 'getContext');
  for (const proto of [CanvasRenderingContext2D.prototype, OffscreenCanvasRenderingContext2D.prototype]) {
    wrap(proto, 'drawImage', '2d drawImage');
    wrap(proto, 'getImageData', '2d getImageData');
  }
  const gl = WebGL2RenderingContext.prototype;
  for (const name of ['texImage2D', 'texSubImage2D', 'texStorage2D', 'generateMipmap', 'compileShader', 'linkProgram',
                      'getProgramParameter', 'getShaderParameter', 'getUniformLocation', 'drawElements', 'drawArrays',
                      'readPixels', 'bufferData', 'clear']) {
    wrap(gl, name, `gl.${name}`);
  }
  // Emscripten's HEAPU8.set of the faces: TypedArray.prototype.set on big arrays.
  const set = Uint8Array.prototype.set;
  Uint8Array.prototype.set = function (source, offset) {
    const start = now();
    const result = set.call(this, source, offset);
    if (source && source.length > 65536) calls.push(['copy into wasm heap', start, now(), false]);
    return result;
  };
}

// Per name: main-thread ms in synchronous calls, when the last asynchronous one settled, and the
// number of calls, counting the calls that started before `until` (the first frame).
export function summarizeCalls(calls, until) {
  const sync = {}, asyncEnd = {}, count = {};
  for (const [name, start, end, isAsync] of calls) {
    if (start > until) continue;
    count[name] = (count[name] || 0) + 1;
    if (isAsync) asyncEnd[name] = Math.max(asyncEnd[name] || 0, end);
    else sync[name] = (sync[name] || 0) + (end - start);
  }
  return {sync, asyncEnd, count};
}
