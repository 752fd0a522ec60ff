// The course page, up to its first frame: the wasm (envmap.wasm, the core and the renderer in C++,
// src/web/main.cpp) with its own small glue, the fetches and the image decoding, the canvas and its
// context, and the drawing loop. Everything the first frame does not need (the controls, the
// source listings, the editor, the checks, other environments) is web/controls.js, loaded once the
// first frame is out. Every message reaches the page as text (textContent), never as HTML.
'use strict';
(() => {
  performance.mark('envmap-script');  // when this file starts running (bench/ reads the marks)
  const $ = (id) => document.getElementById(id);
  const body = document.body;
  const canvas = $('view');
  // From index.html's head: the core's first cube-map layout and its extensions (written in at
  // build time from the C++), the default textures and the shader files; and the downloads it
  // started (url -> its fetch).
  const SITE = window.envmapSite, early = window.envmapEarly;
  // A download the head (or fetchEarly) started, taken once; else a new one.
  const take = (url) => {
    const response = early.get(url) ?? fetch(url);
    early.delete(url);
    return response;
  };
  SITE.oneFile = new RegExp(`(${SITE.extensions.map((extension) => extension.replace('.', '\\.')).join('|')})$`, 'i');
  let probe = null;  // {folder, extension: a promise} of the early look at a cubemap= folder

  // Which backend draws (backend=, checked again by C++ with the other settings): WebGL2, or WebGPU
  // (web/webgpu.js, loaded only then). The two cannot share a canvas, so this is decided first.
  const BACKEND = new URLSearchParams(location.search).get('backend') === 'webgpu' ? 'webgpu' : 'webgl2';
  body.dataset.backend = BACKEND;
  let gpu = null;  // the WebGPU renderer
  let W = null;  // the wasm's exports
  // Cube-map loads (web/controls.js's switchCubeMap): a newer one makes older faces stale, and
  // while one is `switching` in, a frame drawn (of the old environment) does not make the page ready.
  const load = {generation: 0, switching: false};
  const progress = {faces: 0, normalMap: false};
  const hooks = {};  // what web/controls.js adds once it is in: environment(faces), dropped(transfer)

  // Every message over the picture can be closed; the picture (or the last good one) is under it.
  $('alert-close').onclick = () => ($('alert').hidden = true);
  function fail(message) {
    console.error(`envmap: ${message}`);
    body.dataset.state = 'error';
    $('progress').textContent = '';
    const alert = $('alert');
    alert.textContent = message;
    if (BACKEND === 'webgpu') alert.append(' ', offerWebGL2());
    alert.hidden = false;
  }
  // A link to this view drawn by WebGL2.
  function offerWebGL2(text = 'Open this view with WebGL2') {
    const link = document.createElement('a'), query = new URLSearchParams(location.search);
    query.set('backend', 'webgl2');
    link.href = `?${query}`;
    link.textContent = text;
    link.className = 'offer';
    return link;
  }
  const showStatus = (text) => body.dataset.state !== 'error' && ($('progress').textContent = text);
  // progress.normalMap: null where the first frame does not wait for it (parts other than 4).
  const showProgress = () => body.dataset.state === 'loading' && showStatus(`Loading ${progress.faces} / 6 faces` +
    (progress.normalMap === null ? '' : progress.normalMap ? ', normal map ✓' : ', normal map …'));

  // From the first moment, files dropped anywhere on the page are the page's: the browser would
  // otherwise leave the page to show them. Once the controls are in they become the environment.
  document.addEventListener('dragover', (e) => e.preventDefault());
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    hooks.dropped?.(e.dataTransfer);
  });
  // The module for environments other than six PNG or JPEG faces (web/environment.js), on first use.
  const environment = () => import('./environment.js');

  if (location.protocol === 'file:') {
    fail('This page has to be served over http: browsers do not let a page opened from a file fetch ' +
         'its textures and shaders. In the project folder, run scripts/run and open the address it ' +
         'prints (http://127.0.0.1:8000/ by default).');
    return;
  }

  // The wasm's glue. envmap.wasm is a standalone module: its imports are the WebGL calls of the
  // renderer (forwarded to `gl`, with GL's integer names for WebGL's objects), the browser's Math
  // functions (src/web/js_math.cpp) and three calls of the page's own. Strings cross as UTF-8 in
  // the wasm's memory, which can grow: the views are made afresh for each use.
  let gl = null;
  const images = [null];  // the decoded images C++ knows by handle (envmap_face, envmap_normal_map)
  const heap = () => new Uint8Array(W.memory.buffer);
  const i32 = () => new Int32Array(W.memory.buffer);
  const f32 = () => new Float32Array(W.memory.buffer);
  const decoder = new TextDecoder(), encoder = new TextEncoder();
  const text = (at, length) => {
    const bytes = heap();
    return decoder.decode(bytes.subarray(at, length === undefined ? bytes.indexOf(0, at) : at + length));
  };
  // Calls an export with numbers and strings; a string comes back as text where `string`.
  function run(name, args, string) {
    const held = [];
    const values = args.map((arg) => {
      if (typeof arg !== 'string') return arg;
      const bytes = encoder.encode(arg), at = W.malloc(bytes.length + 1);
      heap().set(bytes, at);
      heap()[at + bytes.length] = 0;
      held.push(at);
      return at;
    });
    try {
      const result = W[name](...values);
      return string ? text(result) : result;
    } finally {
      held.forEach(W.free);
    }
  }
  const call = (name, ...args) => run(name, args, true);  // "" or a message
  const invoke = (name, ...args) => run(name, args, false);  // a number, or nothing
  const check = (message) => {
    if (message) throw new Error(message);
  };
  function imports() {
    const objects = [null];  // GL names -> WebGL objects (0 is none)
    const put = (object) => (object ? objects.push(object) - 1 : 0);
    const get = (name) => objects[name] ?? null;
    const names = (count, at) => i32().subarray(at >> 2, (at >> 2) + count);
    const make = (create) => (count, at) => names(count, at).forEach((_, i, list) => (list[i] = put(gl[create]())));
    const remove = (method) => (count, at) => names(count, at).forEach((name) => (gl[method](get(name)), objects[name] = null));
    const bind = (method) => (target, name) => gl[method](target, get(name));
    const log = (method) => (name, size, lengthAt, at) => {
      const bytes = encoder.encode(gl[method](get(name)) || '').subarray(0, Math.max(0, size - 1));
      heap().set(bytes, at);
      heap()[at + bytes.length] = 0;
      if (lengthAt) i32()[lengthAt >> 2] = bytes.length;
    };
    const parameter = (method, logMethod) => (name, what, at) => {
      i32()[at >> 2] = what === 0x8B84 /* INFO_LOG_LENGTH */ ? (gl[logMethod](get(name)) || '').length + 1
                                                           : Number(gl[method](get(name), what));
    };
    const same = (method) => (...args) => gl[method](...args);
    const floats = (at, count) => new Float32Array(W.memory.buffer, at, count);
    const env = {
      glActiveTexture: same('activeTexture'), glAttachShader: (p, s) => gl.attachShader(get(p), get(s)),
      glBindBuffer: bind('bindBuffer'), glBindFramebuffer: bind('bindFramebuffer'),
      glBindRenderbuffer: bind('bindRenderbuffer'), glBindTexture: bind('bindTexture'),
      glBindVertexArray: (name) => gl.bindVertexArray(get(name)),
      glBufferData: (target, size, at, usage) => gl.bufferData(target, heap().subarray(at, at + size), usage),
      glCheckFramebufferStatus: same('checkFramebufferStatus'), glClear: same('clear'), glClearColor: same('clearColor'),
      glCompileShader: (name) => gl.compileShader(get(name)), glCreateProgram: () => put(gl.createProgram()),
      glCreateShader: (type) => put(gl.createShader(type)), glCullFace: same('cullFace'),
      glDeleteBuffers: remove('deleteBuffer'), glDeleteFramebuffers: remove('deleteFramebuffer'),
      glDeleteRenderbuffers: remove('deleteRenderbuffer'), glDeleteTextures: remove('deleteTexture'),
      glDeleteVertexArrays: remove('deleteVertexArray'),
      glDeleteProgram: (name) => (gl.deleteProgram(get(name)), objects[name] = null),
      glDeleteShader: (name) => (gl.deleteShader(get(name)), objects[name] = null),
      glDepthFunc: same('depthFunc'), glDisable: same('disable'), glEnable: same('enable'),
      glDrawArrays: same('drawArrays'), glDrawElements: same('drawElements'),
      glEnableVertexAttribArray: same('enableVertexAttribArray'),
      glFramebufferRenderbuffer: (target, attachment, kind, name) => gl.framebufferRenderbuffer(target, attachment, kind, get(name)),
      glFramebufferTexture2D: (target, attachment, kind, name, level) =>
        gl.framebufferTexture2D(target, attachment, kind, get(name), level),
      glGenBuffers: make('createBuffer'), glGenFramebuffers: make('createFramebuffer'),
      glGenRenderbuffers: make('createRenderbuffer'), glGenTextures: make('createTexture'),
      glGenVertexArrays: make('createVertexArray'), glGenerateMipmap: same('generateMipmap'),
      glGetProgramInfoLog: log('getProgramInfoLog'), glGetShaderInfoLog: log('getShaderInfoLog'),
      glGetProgramiv: parameter('getProgramParameter', 'getProgramInfoLog'),
      glGetShaderiv: parameter('getShaderParameter', 'getShaderInfoLog'),
      glGetUniformLocation: (program, at) => put(gl.getUniformLocation(get(program), text(at))) || -1,
      glLinkProgram: (name) => gl.linkProgram(get(name)), glPixelStorei: same('pixelStorei'),
      // RGBA bytes, or floats (0x1406, FLOAT: part 6 reads an HDR environment back).
      glReadPixels: (x, y, width, height, format, type, at) => gl.readPixels(x, y, width, height, format, type,
        type === 0x1406 ? floats(at, 4 * width * height) : heap().subarray(at, at + 4 * width * height)),
      glRenderbufferStorage: same('renderbufferStorage'), glScissor: same('scissor'),
      glShaderSource: (name, count, at, lengthsAt) => {
        let source = '';
        for (let i = 0; i < count; ++i) {
          const length = lengthsAt ? i32()[(lengthsAt >> 2) + i] : -1;
          source += text(i32()[(at >> 2) + i], length < 0 ? undefined : length);
        }
        gl.shaderSource(get(name), source);
      },
      glTexParameteri: same('texParameteri'), glTexStorage2D: same('texStorage2D'),
      // From memory, RGBA half floats only: part 6's DFG table.
      glTexSubImage2D: (target, level, x, y, width, height, format, type, at) => gl.texSubImage2D(target, level, x, y,
        width, height, format, type, new Uint16Array(W.memory.buffer, at, 4 * width * height)),
      glUniform1f: (location, value) => gl.uniform1f(get(location), value),
      glUniform1i: (location, value) => gl.uniform1i(get(location), value),
      // A view of just the values (the whole heap and an offset measured the same: 25.9 ms a frame).
      glUniform3fv: (location, count, at) => gl.uniform3fv(get(location), floats(at, 3 * count)),
      glUniformMatrix4fv: (location, count, transpose, at) => gl.uniformMatrix4fv(get(location), !!transpose, floats(at, 16 * count)),
      glUseProgram: (name) => gl.useProgram(get(name)), glVertexAttribPointer: same('vertexAttribPointer'),
      glViewport: same('viewport'),
      envmap_bound_framebuffer: () => Math.max(0, objects.indexOf(gl.getParameter(gl.FRAMEBUFFER_BINDING))),
      envmap_enable_extension: (at) => (gl.getExtension(text(at)) ? 1 : 0),
      // An ImageBitmap (what the browser decoded, already oriented: WebGL reads it as it was made and
      // ignores the UNPACK_* settings) goes in as RGBA8; a face the environment module made
      // (web/environment.js: {width, height, pixels, hdr}, rows in GL's order) as RGBA8 or, from
      // half floats, as RGBA16F.
      envmap_upload_image: (target, handle, flip) => {
        // Into the storage C++ made (texStorage2D): level 0, the image's own size. `flip`: upside
        // down, for a mistake's faces (web/check.js, loaded by then, makes the copy).
        const image = flip ? hooks.upsideDown(images[handle]) : images[handle];
        if (!image.pixels) return gl.texSubImage2D(target, 0, 0, 0, gl.RGBA, gl.UNSIGNED_BYTE, image);
        gl.texSubImage2D(target, 0, 0, 0, image.width, image.height, gl.RGBA, image.hdr ? gl.HALF_FLOAT : gl.UNSIGNED_BYTE,
                         image.pixels);
      },
      emscripten_notify_memory_growth: () => {},
    };
    for (const name of ['sin', 'cos', 'tan', 'asin', 'atan2', 'pow']) env[`Math_${name}`] = Math[name];
    return {env, wasi_snapshot_preview1: {proc_exit: (code) => {
      throw new Error(`envmap.wasm stopped (exit code ${code})`);
    }}};
  }
  // envmap.wasm is in two (web/split.mjs): what no first frame runs is envmap-later.wasm, which
  // comes in after the first frame (loadLater). A call of one of its functions before then finds a
  // placeholder in the table, which fetches and adds the module there and then (synchronously:
  // the call cannot wait) and goes on. Both modules share the memory, the table and the glue.
  // It calls envmap.wasm's functions by their places in the table (slot), and the table holds
  // each function itself: those calls go from wasm to wasm directly.
  let glue = null, laterIn = false;
  const slot = new Proxy({}, {get: (_, place) => W.__indirect_function_table.get(Number(place))});
  function addLater(module) {
    if (laterIn) return;
    new WebAssembly.Instance(module, {...glue, primary: W, slot});  // puts its functions in the table
    laterIn = true;
  }
  function laterNow() {
    const request = new XMLHttpRequest();
    request.open('GET', 'envmap-later.wasm', false);
    request.overrideMimeType('text/plain; charset=x-user-defined');  // the bytes, one per character
    request.send();
    if (request.status !== 200) throw new Error(`envmap-later.wasm: HTTP ${request.status} ${request.statusText}`.trim());
    addLater(new WebAssembly.Module(Uint8Array.from(request.responseText, (c) => c.charCodeAt(0) & 0xff)));
  }
  const loadLater = () => laterIn || WebAssembly.compileStreaming(fetch('envmap-later.wasm')).then(addLater);
  const placeholders = new Proxy({}, {get: (_, place) => (...args) => {
    if (!laterIn) laterNow();
    return slot[place](...args);
  }});
  async function loadWasm() {
    const response = take('envmap.wasm');
    glue = imports();
    const {instance} = await WebAssembly.instantiateStreaming(response, {...glue, placeholder: placeholders});
    W = instance.exports;
    W._initialize();
  }
  // Images by handle: `keep` gives one, `release` lets the old ones go (closing bitmaps).
  const keep = (image) => images.push(image) - 1;
  const release = (handles) => handles.forEach((handle) => (images[handle]?.close?.(), images[handle] = null));

  // [width, height] from a PNG's or JPEG's header; 0 for neither, null when no size is found.
  function imageSize(b) {
    const u16 = (i) => b[i] << 8 | b[i + 1], u32 = (i) => (u16(i) << 16 | u16(i + 2)) >>> 0;
    if (u32(0) === 0x89504e47) return u32(12) === 0x49484452 ? [u32(16), u32(20)].map((n) => Math.min(n, 2 ** 31 - 1)) : null;
    if (u16(0) !== 0xffd8) return 0;
    for (let i = 2, m; i + 9 < b.length && b[i] === 0xff; i += m === 0xff ? 1 : m === 1 || (m & 0xf8) === 0xd0 ? 2 : 2 + u16(i + 2)) {
      m = b[i + 1];
      if (m >= 0xc0 && m <= 0xcf && m !== 0xc4 && m !== 0xc8 && m !== 0xcc) return [u16(i + 7), u16(i + 5)];
    }
    return null;
  }

  // Fetches one image, checks the size in its header before anything is decoded, and has the
  // browser decode it with the file's own values (no colour management, no premultiplied alpha),
  // upside down if `flip`. The ImageBitmap goes to WebGL as it is. Errors name the file and what
  // went wrong.
  async function decode(url, kind, flip) {
    return decodeBytes(url, new Uint8Array(await (await fetched(url)).arrayBuffer()), kind, flip);
  }
  // The response to url, or an error that names it and what went wrong.
  async function fetched(url) {
    let response;
    try {
      response = await take(url);
    } catch (error) {
      throw new Error(`${url}: could not be fetched (${error.message})`);
    }
    if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`.trim());
    return response;
  }
  async function decodeBytes(url, bytes, kind, flip) {
    // A Radiance .hdr face: the browser cannot decode it, the environment module can.
    if (kind === 0 && bytes[0] === 0x23 && bytes[1] === 0x3f)
      return (await environment()).decodeRadiance(url, bytes, flip, call('envmap_environment_limits'));
    const size = imageSize(bytes);
    const bad = new Error(`${url}: ${size === 0 ? 'not a PNG, JPEG or Radiance .hdr image' : 'cannot be decoded (not a complete PNG or JPEG image)'}`);
    if (!size) throw bad;
    // A face (kind 0) or normal map (1) that large: the core's caps, the device's limits, the budget.
    check(call('envmap_check_image', kind, ...size, url));
    try {
      const bitmap = await createImageBitmap(new Blob([bytes]), {colorSpaceConversion: 'none', premultiplyAlpha: 'none',
                                                                 imageOrientation: flip ? 'flipY' : 'from-image'});
      return {url, width: bitmap.width, height: bitmap.height, hdr: false, image: bitmap};
    } catch {
      throw bad;
    }
  }

  function fetchEarly(url) {
    const response = fetch(url);
    response.catch(() => {});  // an error is reported where the response is used
    early.set(url, response);
    return response;
  }

  // Before the wasm is there: the first layout's first face is asked for in every extension at
  // once (GET, kept for decoding), and as soon as one is found the other five are asked for too.
  // Resolves to that extension, or undefined.
  async function probeFirstLayout(folder) {
    const first = SITE.layouts[0].stems;
    const urls = SITE.extensions.map((extension) => `${folder}/${first[0]}${extension}`);
    const found = (await Promise.all(urls.map((url) => fetchEarly(url).then((r) => r.ok, () => false)))).indexOf(true);
    urls.forEach((url, i) => i !== found && early.delete(url));
    if (found >= 0) for (const stem of first.slice(1)) fetchEarly(`${folder}/${stem}${SITE.extensions[found]}`);
    return SITE.extensions[found];
  }

  // Which layout and extension a folder uses. The core's order decides: for each layout in turn,
  // its first face is asked for (HEAD) with every extension at once (the first layout may have
  // been looked for already, by probeFirstLayout). The default sky's is known.
  async function findLayout(folder) {
    const {layouts, extensions} = SITE;
    if (folder === SITE.cubemap) return {layout: layouts[0], extension: SITE.cubemapExtension};
    const probed = probe?.folder === folder && await probe.extension;
    if (probed) return {layout: layouts[0], extension: probed};
    for (const layout of layouts) {
      const found = await Promise.all(extensions.map((extension) =>
        fetch(`${folder}/${layout.stems[0]}${extension}`, {method: 'HEAD'}).then((r) => r.ok, () => false)));
      if (found.includes(true)) return {layout, extension: extensions[found.indexOf(true)]};
    }
    throw new Error(`${folder}: no cube map there (looked for ${layouts.map((l) => l.stems[0]).join(', ')} ` +
                    `as ${extensions.join(', ')})`);
  }

  // Requests all six faces at once, and each becomes a face of the new cube map as soon as it is
  // decoded (WebGL2 uploads it then); resolves once all six are the cube map.
  function fetchFaces(folder, {layout, extension}) {
    progress.faces = 0;
    showProgress();
    const mine = load.generation;
    let add = null;  // made with the first face decoded, which says whether they are HDR
    let broken = false;  // a face could not be read: the others are let go as they come
    return Promise.all(layout.stems.map(async (stem, i) => {
      let face;
      try {
        face = await decode(`${folder}/${stem}${extension}`, 0, layout.flip);
      } catch (error) {
        broken = true;
        add?.abort();
        throw error;
      }
      if (mine !== load.generation || broken) return face.image?.close?.();  // a newer choice came meanwhile
      ++progress.faces, showProgress();
      (add ??= newCubeMap(face.hdr))(i, face);
    }));
  }
  // One file as the whole environment (cubemap=FILE), converted by the environment module.
  async function fetchOneFile(url) {
    progress.faces = 0;
    const [{loadFileUrl}, response] = await Promise.all([environment(), fetched(url)]);
    return loadFileUrl(url, response, {limits: () => call('envmap_environment_limits'), progress: showStatus});
  }

  // A new cube map: the function returned gives C++ face i (GL order) as soon as it is decoded.
  // C++ checks each face, and all six together with the last (square, all the same size), as the
  // native build does; a message is thrown, and the last cube map stays. The images are kept, to
  // build the textures again after a lost context.
  let keptFaces = null, faceHandles = [];
  function newCubeMap(hdr) {
    W.envmap_begin_faces(hdr ? 1 : 0);
    const faces = [], handles = [];
    let left = 6, failed = false;
    const add = (i, face) => {
      if (failed) return face.image?.close?.();
      faces[i] = face;
      handles[i] = keep(face.image ?? face);
      const error = call('envmap_face', i, face.width, face.height, handles[i], face.url);
      if (error) throw failed = true, release(handles.filter((handle) => handle)), new Error(error);
      if (--left) return;
      release(faceHandles);
      faceHandles = handles;
      keptFaces = faces;
      gpu?.setCubeMap(faces);
      hooks.environment?.(faces);
      mark('cube-map');
    };
    // A face that could not be read: those kept so far go, and those still to come are closed.
    add.abort = () => failed || (failed = true, release(handles.filter((handle) => handle)));
    return add;
  }
  // Six faces at once (one file, dropped files).
  function useCubeMap(faces) {
    const add = newCubeMap(faces[0].hdr);
    faces.forEach((face, i) => add(i, face));
  }
  let normalMap = null, normalHandle = 0;
  const kept = () => ({faces: keptFaces, normalMap});  // the decoded images, for WebGPU and the check
  function useNormalMap({url, image}) {
    const handle = keep(image);
    const error = call('envmap_normal_map', image.width, image.height, handle, url);
    if (error) throw release([handle]), new Error(error);
    release(normalHandle ? [normalHandle] : []);
    normalHandle = handle;
    normalMap = image;
    gpu?.setNormalMap(image);
  }

  // The room of the environment coming in: SITE.room's room.txt (fetched: roomText), or none.
  const roomText = (folder) => folder === SITE.room && fetchText(`${folder}/room.txt`);
  const useRoom = async (text) => {
    const file = await text;
    check(call('envmap_folder_room', file?.path ?? '', file?.text ?? ''));
  };

  // Same-origin relative paths only: a folder or file under this page's own folder. No scheme, no
  // "//host", no absolute path, no backslash, nothing percent-encoded, no "?" or "#", and no ".."
  // that climbs out of the page's folder (even where the URL would stop at the server's root).
  function localPath(path, what) {
    let depth = 0, out = false;
    for (const part of path.split('/')) if (part === '..') out ||= --depth < 0; else if (part && part !== '.') ++depth;
    if (out || /^\/|^[a-z][\w+.-]*:|[\\%?#\0-\x1f]/i.test(path) ||
        !new URL(path, location.href).href.startsWith(new URL('.', location.href).href))
      throw new Error(`${what}=${path}: only paths on this site, inside this page's folder, are allowed ` +
                      '(such as textures/debug)');
    return path.replace(/\/+$/, '');
  }

  // Canvas size: fixed by size=WxH (at devicePixelRatio 1), or the CSS size times the pixel ratio.
  function setCanvasSize(width, height, fixed) {
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== height) canvas.height = height;
    if (fixed) {
      canvas.style.width = `${width}px`;
      canvas.style.height = `${height}px`;
      $('stage').classList.add('fixed');
    }
  }
  const cssSize = () => {
    const ratio = window.devicePixelRatio || 1;
    return [Math.max(1, Math.round(canvas.clientWidth * ratio)), Math.max(1, Math.round(canvas.clientHeight * ratio))];
  };
  function sizeCanvas() {
    if (W.envmap_fixed_size()) return setCanvasSize(W.envmap_width(), W.envmap_height(), true);
    const resize = () => {
      const [width, height] = cssSize();
      setCanvasSize(width, height, false);
      W.envmap_resize(width, height);
    };
    new ResizeObserver(resize).observe(canvas);
    resize();
  }

  // The first WebGL context of a browser session is slow to set up (the GPU process starts), and the
  // first call that needs it (even resizing the canvas) waits for that. So the canvas gets its size
  // and its context before anything else, and the set-up overlaps the downloads. The size here is
  // only a first guess from the address (C++ parses size= for real, in sizeCanvas). The page's one
  // context: no antialiasing, so that its pixels are the native renderer's.
  function makeContext() {
    const size = /^(\d{1,4})x(\d{1,4})$/.exec(new URLSearchParams(location.search).get('size') || '');
    if (size) setCanvasSize(Number(size[1]), Number(size[2]), true);
    else setCanvasSize(...cssSize(), false);
    if (BACKEND === 'webgpu') return;
    gl = canvas.getContext('webgl2', {alpha: false, antialias: false, depth: true, stencil: false, premultipliedAlpha: false});
    watchContext();
  }

  // Context loss, from the moment the context exists (it can go while the faces download): stop
  // drawing and ask for the context back; when it comes back, C++ makes every GL object again from
  // the shaders and textures kept, and the next frame makes the page "ready".
  function watchContext() {
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      W?.envmap_context_lost();
      if (body.dataset.state === 'error') return;
      body.dataset.state = 'restoring';
      $('progress').textContent = 'The graphics context was lost; restoring it…';
    });
    canvas.addEventListener('webglcontextrestored', () => {
      const error = W && call('envmap_context_restored');
      if (error) fail(error);
    });
  }

  // Draws on every animation frame that has something new; "ready" after the first complete one,
  // and then the rest of the page (web/controls.js) comes in. On WebGPU, once the GPU has finished
  // that frame: its work (SwiftShader's pipelines, the uploads) would otherwise share the CPU with
  // the controls' (paired first frames 0.92-0.96x: README). WebGL2's GPU is done soon after, and a
  // fence gained nothing there.
  let afterFirstFrame = null;
  function loop(time) {
    if ((gpu ? gpu.frame(time) : W.envmap_frame(time)) && !load.switching && /^(loading|restoring)$/.test(body.dataset.state)) {
      body.dataset.state = 'ready';
      $('progress').textContent = '';
      performance.mark('envmap-first-frame');
      if (afterFirstFrame) gpu ? gpu.device.queue.onSubmittedWorkDone().then(afterFirstFrame, afterFirstFrame) : setTimeout(afterFirstFrame);
      afterFirstFrame = null;
    }
    requestAnimationFrame(loop);
  }

  // WebGPU: web/webgpu.js's page (startPage): the device made (again after a loss) from what the
  // page keeps, and each frame the core describes drawn by it.
  let gpuShader = null;
  async function startGpu(shader) {
    gpu = await (await import('./webgpu.js')).startPage({
      W, call, heap, canvas, shader, fetchText, kept, failed: fail,
      lost: (said) => body.dataset.state !== 'error' && (body.dataset.state = 'restoring', $('progress').textContent = said, true),
    });
  }

  // For tests, benches and bug reports (web/controls.js has them, loaded the first time one is
  // asked for, if the controls are not in yet): drawNow() draws the current frame and resolves once
  // it is done; snapshot() reads it back from GL or WebGPU, as a PNG data URL.
  // (The module's promise is kept: a second import() of it waits a frame or so, 17 ms a call here.)
  let controlsModule = null;
  const still = (name) => async () => (await (controlsModule ??= import('./controls.js')))[name]({W, gl, gpu});

  // The shader files themselves, once the first frame is out: every WebGL2 program from then on is
  // built from them (the listings show them too). Resolves to [vertex, fragment], each {path, text}.
  let whole = null;
  const wholeShaders = () => (whole ??= Promise.all(SITE.shaders.map(fetchText)).then((files) => {
    if (gl) invoke('envmap_whole_shaders', files[0].path, files[0].text, files[1].path, files[1].text);
    return files;
  }));

  async function fetchText(path) {
    const response = await take(path);
    if (!response.ok) throw new Error(`${path}: HTTP ${response.status} ${response.statusText}`.trim());
    return {path, text: await response.text()};
  }

  // Where the time goes before the first frame (see the performance panel, or bench/).
  const mark = (name) => performance.mark(`envmap-${name}`);

  async function start() {
    const given = new URLSearchParams(location.search);
    if (given.getAll('cubemap').length === 1) {
      let folder = null;
      try {
        folder = localPath(given.get('cubemap'), 'cubemap');  // checked again, and reported, below
      } catch {}
      // The default sky by name: its faces are known (findLayout does not look for them).
      if (folder === SITE.cubemap) SITE.layouts[0].stems.forEach((stem) => fetchEarly(`${folder}/${stem}${SITE.cubemapExtension}`));
      else if (folder && !SITE.oneFile.test(folder)) probe = {folder, extension: probeFirstLayout(folder)};
    }
    // The first frame compiles the shaders' stripped copies (shaders/first/: envmap.frag's with only
    // the code of the part the page opens on); the files themselves, comments and all, are what the
    // listings show and what every later program is built from, fetched once the frame is out.
    // Both GLSL stages are in one file (web/assemble.mjs), each from its own #version line.
    const stages = (path) => fetchText(path).then(({text}) => text.split(/(?=#version)/).map((stage) => ({text: stage})));
    let shaderTexts = BACKEND === 'webgpu' ? Promise.all([fetchText(SITE.wgsl)]) : stages(SITE.firstShaders);
    showProgress();
    const wasm = loadWasm();
    // A folder's faces are asked for as soon as the probe finds their extension, before the context
    // takes the main thread for a while (a round trip at most: the probe is the first request).
    if (probe) await probe.extension;
    makeContext();
    await wasm;
    mark('wasm-ready');

    const lines = [...given].map(([name, value]) => `${name}=${value.replace(/\n/g, ' ')}`);
    // Motion only if the reader has not asked their system for less of it (animate= decides first).
    if (!given.has('animate') && matchMedia('(prefers-reduced-motion: reduce)').matches) lines.push('animate=0');
    const invalid = call('envmap_settings', lines.join('\n'));
    if (invalid) throw new Error(`In the address: ${invalid}`);
    // The head read part= otherwise than C++ (given twice, C++ takes the last): that part's copies after all.
    if (BACKEND === 'webgl2' && W.envmap_part() !== SITE.firstPart)
      shaderTexts = stages(`shaders/first/${W.envmap_part()}/envmap.glsl`);
    const cubemap = given.has('cubemap') ? localPath(text(W.envmap_cubemap()), 'cubemap') : SITE.cubemap;
    if (cubemap === SITE.room) await useRoom(roomText(cubemap));  // its room.txt: --room and --probe unless given
    // The first copies leave the box room's code out (web/assemble.mjs), and part 1's where the part
    // has none: a room, and the moon (drawn as part 1's sphere), build from the files.
    if (gl && (given.has('room') || given.has('moon') || cubemap === SITE.room)) shaderTexts = wholeShaders();
    const normalmap = given.has('normalmap') ? localPath(text(W.envmap_normalmap()), 'normalmap') : SITE.normalmap;
    const prefilter = gl && W.envmap_glossy() ? fetchText(SITE.prefilter) : null;

    // Every request goes out before the context is made (which can take a while): the faces and
    // the normal map download and decode meanwhile, and the shaders compile as soon as both the
    // context and their text are there.
    // One file as the whole environment is converted once the device's limits are known (below).
    const oneFile = SITE.oneFile.test(cubemap);
    const found = oneFile ? null : await findLayout(cubemap);
    mark('layout');
    const faces = oneFile ? null : fetchFaces(cubemap, found);
    faces?.catch(() => {});  // handled below, after the context and the shaders
    // Only part 4 draws the normal map: in the other parts it is asked for once the first frame is
    // out, and its bytes do not share the network with the faces'.
    let firstFrame;
    const firstFrameOut = W.envmap_part() === 4 ? null : new Promise((resolve) => (firstFrame = resolve));
    if (firstFrameOut) progress.normalMap = null;
    const normal = Promise.resolve(firstFrameOut).then(() => decode(normalmap, 1, true))
      .then((image) => (progress.normalMap = true, showProgress(), image));
    normal.catch(() => {});

    sizeCanvas();
    if (gl) {
      if (gl.isContextLost()) W.envmap_context_lost();  // lost before the wasm was in
      W.envmap_start(gl.getParameter(gl.MAX_CUBE_MAP_TEXTURE_SIZE) || 0, gl.getParameter(gl.MAX_TEXTURE_SIZE) || 0);
      // size=WxH asks for that drawing buffer exactly; a browser gives a smaller one where it cannot
      // (its size and memory limits), and the pictures would not be the size asked for.
      const buffer = `${gl.drawingBufferWidth}x${gl.drawingBufferHeight}`;
      if (W.envmap_fixed_size() && !gl.isContextLost() && buffer !== `${canvas.width}x${canvas.height}`)
        throw new Error(`size=${canvas.width}x${canvas.height}: this browser gives the canvas only ${buffer} pixels`);
    } else if (BACKEND === 'webgl2') {
      throw new Error('This browser could not give the page a WebGL2 context, which it needs to draw. ' +
                      'Try a current Firefox, Chrome, Edge or Safari, with hardware acceleration on.');
    }
    mark('context');

    // device(): the WebGPU device, for tests that lose it (device.destroy()); drawNow(): draws the
    // current frame and resolves once the GPU has finished it (bench/webgpu.mjs times it);
    // setPart/setSubdivisions/draw: bench/'s frame timing.
    window.envmap = {snapshot: still('snapshot'), device: () => gpu?.device, drawNow: still('drawNow'),
                     setPart: async (part) => (await wholeShaders().catch(() => {}), W.envmap_set_part(part)),
                     setSubdivisions: (level) => W.envmap_set_subdivisions(level),
                     draw: () => W.envmap_snapshot(0)};

    // The rest of the page once the first frame is out (or the shaders have failed, to show the
    // listings beside the compiler's messages).
    const page = {W, call, invoke, heap, text, fail, offerWebGL2, showStatus, environment, decodeBytes, load, fetchFaces,
                  findLayout, fetchOneFile, useCubeMap, roomText, useRoom,
                  fetchText, hooks, SITE, BACKEND, canvas, cubemap, prefilterGiven: !!prefilter, kept,
                  gpu: () => gpu, gpuShader: () => gpuShader, wholeShaders};
    const controls = () => Promise.all([import('./controls.js'), loadLater(), wholeShaders().catch(() => {})])
      .then(([module]) => module.start(page)).catch((error) => fail(error.message));
    afterFirstFrame = () => (firstFrame?.(), controls());
    const [shader, fragment] = await shaderTexts;  // WebGPU: the WGSL; WebGL2: the two stages
    if (BACKEND === 'webgpu') {
      gpuShader = shader;
      try {
        await startGpu(gpuShader);
      } catch (error) {
        controls();
        throw error;
      }
    } else {
      if (prefilter) invoke('envmap_prefilter', SITE.prefilter, (await prefilter).text);  // before: the first frame needs it
      const error = call('envmap_set_shaders', SITE.shaders[0], shader.text, SITE.shaders[1], fragment.text);
      if (error) {
        controls();
        throw new Error(error);
      }
    }
    mark('shaders');

    await (faces ?? fetchOneFile(cubemap).then(useCubeMap));
    if (gpu) W.envmap_gpu_ready(1);
    requestAnimationFrame(loop);
    useNormalMap(await normal);
  }

  start().catch((error) => fail(error.message));
})();
