// The course page: DOM, fetches, image decoding and input. The scene itself (URL values, camera,
// textures, drawing) lives in C++ (src/web/main.cpp), compiled to envmap.wasm; this file calls its
// exported functions. Every message reaches the page as text (textContent), never as HTML.
'use strict';
(() => {
  const $ = (id) => document.getElementById(id);
  const body = document.body;
  const canvas = $('view');
  // The vertex and fragment stages of every part, and the roughness prefilter (compiled only when used).
  const SHADERS = ['shaders/envmap.vert', 'shaders/envmap.frag', 'shaders/prefilter.frag'];
  const WGSL = 'shaders/envmap.wgsl';  // the WebGPU twin of both stages
  const DEFAULT_CUBEMAP = 'textures/sky';
  const DEFAULT_NORMALMAP = 'textures/normalmap.png';
  // The core's first cube-map layout and its file extensions (cubemap.cpp), known before the wasm
  // is, so that faces download while it compiles: the default sky's (tools/make_textures.cpp), and
  // a cubemap= folder's if it has that layout. findLayout checks these against the core's.
  const FIRST_LAYOUT = 'posx negx posy negy posz negz'.split(' ');
  const EXTENSIONS = ['.png', '.jpg', '.jpeg', '.hdr'];
  // One file as the whole environment (a panorama, a cross, a strip), by its extension.
  const ONE_FILE = /\.(png|jpe?g|hdr)$/i;
  const early = new Map();  // url -> its fetch, started at once
  let probe = null;  // {folder, extension: a promise} of the early look at a cubemap= folder
  const TITLES = ['', 'Cube-mapped sphere', 'Environment background', 'Mirror sphere', 'Bump-mapped mirror', 'Glass ball'];
  const PARTS = TITLES.length - 1;

  // Which backend draws (backend=, checked again by C++ with the other settings): WebGL2, or WebGPU
  // (web/webgpu.js, loaded only then). The two cannot share a canvas, so this is decided first.
  const BACKEND = new URLSearchParams(location.search).get('backend') === 'webgpu' ? 'webgpu' : 'webgl2';
  body.dataset.backend = BACKEND;
  let gpu = null;  // the WebGPU renderer
  let M = null;  // the wasm module
  let generation = 0;  // of cube-map loads: a newer choice makes older faces stale
  const progress = {faces: 0, normalMap: false};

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

  function showProgress() {
    if (body.dataset.state !== 'error') $('progress').textContent = `Loading ${progress.faces} / 6 faces` +
      (progress.normalMap ? ', normal map ✓' : ', normal map …');
  }

  // From the first moment, files dropped anywhere on the page are the page's: the browser would
  // otherwise leave the page to show them. Once the page is up they become the environment.
  let dropped = null;
  document.addEventListener('dragover', (e) => e.preventDefault());
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    dropped?.(e.dataTransfer);
  });
  // The module for environments other than six PNG or JPEG faces (web/environment.js), on first use.
  const environment = () => import('./environment.js');

  if (location.protocol === 'file:') {
    fail('This page has to be served over http: browsers do not let a page opened from a file fetch ' +
         'its textures and shaders. In the project folder, run scripts/run and open the address it ' +
         'prints (http://127.0.0.1:8000/ by default).');
    return;
  }

  // Calls into C++: strings in, "" or a message out.
  const call = (name, ...args) =>
    M.ccall(name, 'string', args.map((a) => (typeof a === 'string' ? 'string' : 'number')), args);
  const check = (message) => {
    if (message) throw new Error(message);
  };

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
    let response;
    try {
      response = await (early.get(url) || fetch(url));
      early.delete(url);
    } catch (error) {
      throw new Error(`${url}: could not be fetched (${error.message})`);
    }
    if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`.trim());
    return decodeBytes(url, new Uint8Array(await response.arrayBuffer()), kind, flip);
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

  // The cube-map layouts of the core (cubemap.hpp), read from the wasm so that the page looks for
  // exactly the names the native build does: [{stems, flip}] in the core's order, and extensions.
  function cubeMapLayouts() {
    const lines = M.UTF8ToString(M._envmap_layouts()).split('\n');
    const extensions = lines.pop().split(' ');
    const layouts = lines.map((line) => {
      const [flip, ...stems] = line.split(' ');
      return {flip: Number(flip), stems};
    });
    return {layouts, extensions};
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
    const urls = EXTENSIONS.map((extension) => `${folder}/${FIRST_LAYOUT[0]}${extension}`);
    const found = (await Promise.all(urls.map((url) => fetchEarly(url).then((r) => r.ok, () => false)))).indexOf(true);
    urls.forEach((url, i) => i !== found && early.delete(url));
    if (found >= 0) for (const stem of FIRST_LAYOUT.slice(1)) fetchEarly(`${folder}/${stem}${EXTENSIONS[found]}`);
    return EXTENSIONS[found];
  }

  // Which layout and extension a folder uses. The core's order decides: for each layout in turn,
  // its first face is asked for (HEAD) with every extension at once (the first layout may have
  // been looked for already, by probeFirstLayout).
  async function findLayout(folder) {
    const {layouts, extensions} = cubeMapLayouts();
    const same = layouts[0].stems.join() === FIRST_LAYOUT.join() && extensions.join() === EXTENSIONS.join();
    if (folder === DEFAULT_CUBEMAP && same) return {layout: layouts[0], extension: '.jpg'};
    const probed = same && probe?.folder === folder && await probe.extension;
    if (probed) return {layout: layouts[0], extension: probed};
    for (const layout of layouts) {
      const found = await Promise.all(extensions.map((extension) =>
        fetch(`${folder}/${layout.stems[0]}${extension}`, {method: 'HEAD'}).then((r) => r.ok, () => false)));
      if (found.includes(true)) return {layout, extension: extensions[found.indexOf(true)]};
    }
    throw new Error(`${folder}: no cube map there (looked for ${layouts.map((l) => l.stems[0]).join(', ')} ` +
                    `as ${extensions.join(', ')})`);
  }

  // Requests all six faces at once; resolves to them decoded, counting them in as they arrive.
  function fetchFaces(folder, {layout, extension}) {
    progress.faces = 0;
    showProgress();
    const mine = generation;
    return Promise.all(layout.stems.map(async (stem) => {
      const face = await decode(`${folder}/${stem}${extension}`, 0, layout.flip);
      if (mine === generation) ++progress.faces, showProgress();
      return face;
    }));
  }

  // Six decoded faces become the cube map once C++ has checked them as the native build does
  // (square, all the same size): a ready counter of six gates the drawing. The bitmaps are kept,
  // to build the textures again after a lost context.
  let keptFaces = null;  // for a WebGPU device made again
  function useCubeMap(faces) {
    M._envmap_begin_cube_map();
    faces.forEach(({url, width, height, hdr}, i) => check(call('envmap_face', i, width, height, hdr ? 1 : 0, url)));
    check(call('envmap_check_faces'));
    M.faces?.forEach((face) => face.close?.());
    // What upload_kept_image (main.cpp) takes: the ImageBitmap, or the face with its pixels.
    M.faces = faces.map((face) => face.image ?? face);
    M._envmap_use_faces();
    keptFaces = faces;
    gpu?.setCubeMap(faces);
    showEnvironment(faces);
    mark('cube-map');
  }

  // One file as the whole environment (cubemap=FILE), converted by the environment module.
  async function fetchOneFile(url) {
    progress.faces = 0;
    const {loadFileUrl} = await environment();
    return loadFileUrl(url, {limits: () => call('envmap_environment_limits'), progress: showStatus});
  }
  const showStatus = (text) => body.dataset.state !== 'error' && ($('progress').textContent = text);

  // Files the reader dropped or chose: six faces (matched by the layouts' names), a folder of them,
  // or one file as the whole environment. The old environment stays until the new one is in.
  async function useFiles(files) {
    const mine = ++generation;
    body.dataset.state = 'loading';
    $('alert').hidden = true;
    const {loadFiles} = await environment();
    const faces = await loadFiles(files, {
      progress: showStatus,
      limits: () => call('envmap_environment_limits'),
      match: (names, what) => {
        const [flip, ...six] = call('envmap_match_faces', names.join('\n'), what).split('\n');
        if (flip.startsWith('!')) throw new Error(flip.slice(1));
        return {flip: flip === '1', names: six};
      },
      decodeFace: (name, bytes, flip) => decodeBytes(name, bytes, 0, flip),
    });
    if (mine !== generation) return;
    useCubeMap(faces);
    const select = $('cubemap'), label = faces.kind ? files.length === 1 ? files[0].name : faces[0].url : 'your files';
    let mineOption = [...select.options].find((o) => o.value === '');
    if (!mineOption) select.add(mineOption = new Option('', ''));
    mineOption.textContent = `Yours: ${label}`;
    select.value = '';
  }

  // The cube-map menu: the old map stays on screen until the new one is complete.
  async function switchCubeMap(folder) {
    const mine = ++generation;
    body.dataset.state = 'loading';
    $('alert').hidden = true;
    const faces = ONE_FILE.test(folder) ? await fetchOneFile(folder) : await fetchFaces(folder, await findLayout(folder));
    if (mine === generation) useCubeMap(faces);
  }

  function useNormalMap({url, image}) {
    check(call('envmap_check_image', 1, image.width, image.height, url));
    M.normalMap = image;
    gpu?.setNormalMap(image);
    M._envmap_use_normal_map();
  }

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
    if (M._envmap_value(3)) return setCanvasSize(M._envmap_value(1), M._envmap_value(2), true);
    const resize = () => {
      const [width, height] = cssSize();
      setCanvasSize(width, height, false);
      M._envmap_resize(width, height);
    };
    new ResizeObserver(resize).observe(canvas);
    resize();
  }

  // The first WebGL context of a browser session is slow to set up (the GPU process starts), and the
  // first call that needs it (even resizing the canvas) waits for that. So the canvas gets its size
  // and its context before anything else, and the set-up overlaps the downloads. The size here is
  // only a first guess from the address (C++ parses size= for real, in sizeCanvas); C++
  // (envmap_start) then gets this same context, so these are main.cpp's attributes.
  function warmUpContext() {
    const size = /^(\d{1,4})x(\d{1,4})$/.exec(new URLSearchParams(location.search).get('size') || '');
    if (size) setCanvasSize(Number(size[1]), Number(size[2]), true);
    else setCanvasSize(...cssSize(), false);
    if (BACKEND === 'webgpu') return;
    canvas.getContext('webgl2', {alpha: false, antialias: false, depth: true, stencil: false, premultipliedAlpha: false});
    watchContext();
  }

  // The shader sources, shown in each part's "Read the shader source", with the lines that matter
  // for that part marked: in main(), the part's own `#if MODE ==` block; elsewhere the lines that
  // match, and for part 4 its two functions.
  // The same for the WGSL twin: its `if (MODE == ...)` chain in fragment_main, and the same names
  // (u.eye, in.normal, textureSample(cube_map ...).
  const MARKS = {
    1: ['MODE_NORMAL', /MODE_NORMAL|v_normal|in\.normal|texture(Sample)?\((u_)?cube_map/],
    2: ['MODE_BACKGROUND', /MODE_BACKGROUND|v_direction|in\.direction|u_texture_matrix|u\.texture_matrix|texture(Sample)?\((u_)?cube_map/],
    3: ['MODE_MIRROR', /MODE_MIRROR|u_eye|u\.eye|v_position|in\.position|v_normal|in\.normal|environment\(|texture(Sample)?\((u_)?cube_map/],
    4: ['MODE_BUMP_MIRROR', /MODE_BUMP_MIRROR|u_normal_map|normal_map|u_eye|u\.eye|v_position|in\.position|v_normal|in\.normal|environment\(|texture(Sample)?\((u_)?cube_map/,
        /^(vec[23]|fn) (rotate_to_normal|spherical_uv)\(/],
    5: ['MODE_GLASS', /MODE_GLASS|u_eye|u\.eye|u_ior|u\.ior|u_fresnel|v_position|in\.position|v_normal|in\.normal|environment\(/,
        /^(vec3 through_ball|float schlick|fn through_ball|fn schlick)\(/],
  };
  function showSources(sources) {
    for (const details of document.querySelectorAll('details[data-source]')) {
      const [mode, lineMark, blockMark] = MARKS[details.dataset.source];
      sources.forEach(({path, text}) => {
        const title = document.createElement('p');
        title.className = 'file';
        title.textContent = path;
        const pre = document.createElement('pre');
        let inBlock = false, chain = null;  // chain: in main()'s #if MODE blocks, whether in this part's
        for (const line of text.replace(/\n$/, '').split('\n')) {
          const branch = /^#(el)?if MODE == (\w+)/.exec(line) ||
                         /^ {4}(\} else )?if \(MODE == (\w+)\) \{$|^ {4}\} else \{ {2}\/\/ ()(MODE_\w+)$/.exec(line);
          if (branch) chain = (branch[2] ?? branch[4]) === mode;
          if (blockMark && blockMark.test(line)) inBlock = true;
          const span = document.createElement('span');
          span.textContent = line + '\n';
          if (chain ?? (inBlock || lineMark.test(line))) span.className = 'mark';
          if ((line === '#endif' || line === '    }') && chain !== null) chain = null;
          if (inBlock && line === '}') inBlock = false;
          pre.append(span);
        }
        if (path.endsWith('.frag')) details.append(title, editButtons(Number(details.dataset.source), path, text, pre), pre);
        else details.append(title, pre);
      });
    }
  }

  // "Edit" turns a part's fragment shader into an editor (web/editor.js, loaded only then) whose
  // program draws that part. Edits are kept in this browser only, and never built on load: a loop
  // that never ends would freeze the tab before the reader could undo it; "Restore my edits" asks.
  const editKey = (part) => `envmap-edit-part-${part}`;
  const stored = (part) => {
    try {
      return localStorage.getItem(editKey(part));
    } catch {
      return null;
    }
  };
  function editButtons(part, path, original, listing) {
    const row = document.createElement('div');
    row.className = 'actions';
    if (BACKEND === 'webgpu') {  // the editor builds GLSL programs: WebGL2's
      const note = document.createElement('p');
      note.className = 'note';
      note.append('Editing the shader is not on WebGPU yet. ', offerWebGL2('Edit it with WebGL2'));
      row.append(note);
      return row;
    }
    const open = async (text) => {
      row.remove();
      setPart(part);
      const {openEditor} = await import('./editor.js');
      window.envmap.editor = openEditor({listing, path, original, text, page: {
        build: (source) => call('envmap_edit_shader', part, source),
        reset: () => M._envmap_reset_shader(part),
        // The live check: this view by the edited program against the file's, as a heat map.
        compare: () => {
          const error = call('envmap_check_edit');
          if (error) return {error};
          const width = M._envmap_value(1), height = M._envmap_value(2), pointer = M._envmap_check_heat_map();
          const heat = new ImageData(new Uint8ClampedArray(M.HEAPU8.slice(pointer, pointer + width * height * 4)), width, height);
          const [psnr, off, , , matches] = call('envmap_check_line').split(' ');
          return {heat, line: `${psnr === 'inf' ? 'identical' : `${Number(psnr).toFixed(1)} dB`} against the reference, ` +
                  `${Number(off).toFixed(2)}% of pixels more than 8 levels off: ${matches === '1' ? 'matches' : 'differs'}`};
        },
        alert: (text) => Object.assign($('alert'), {textContent: text, hidden: !text}),
        store: (text) => {
          try {
            if (text === null) localStorage.removeItem(editKey(part));
            else localStorage.setItem(editKey(part), text);
          } catch {}
        },
      }});
    };
    const add = (label, text) => {
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = label;
      button.addEventListener('click', () => open(text).catch((error) => fail(`The editor did not load: ${error.message}`)));
      row.append(button);
    };
    add('Edit', original);
    const edits = stored(part);
    if (edits !== null && edits !== original) add('Restore my edits', edits);
    return row;
  }

  // Controls.
  function setPart(part) {
    M._envmap_set_part(part);
    document.querySelector(`input[name=part][value="${part}"]`).checked = true;
    $('caption-code').textContent = part <= 4 ? `W07P${part}` : `Part ${part}`;
    $('caption-title').textContent = TITLES[part];
    for (const section of document.querySelectorAll('section[data-part]'))
      section.classList.toggle('current', section.dataset.part === String(part));
    // The surface controls that this part uses (data-parts), the others hidden.
    for (const control of document.querySelectorAll('#material [data-parts]'))
      control.hidden = !control.dataset.parts.split(' ').includes(String(part));
    $('material').hidden = !document.querySelector('#material [data-parts]:not([hidden])');
    // The normal map's (u, v) exists in part 4 only: elsewhere the view goes back to the shaded one.
    const uv = $('debug-view').querySelector('option[value=uv]');
    uv.hidden = uv.disabled = part !== 4;
    if (part !== 4 && $('debug-view').value === 'uv') change('view', 'shaded'), showView();
    else showView();
  }

  // The environment's controls: exposure and tone map for an HDR one, and the face view's legend
  // (each face's colour, and the file it came from).
  let faceFiles = [];
  function showEnvironment(faces) {
    faceFiles = faces.map((face) => face.url);
    const hdr = call('envmap_get', 'hdr') === '1';
    body.dataset.hdr = hdr ? '1' : '0';
    $('tone').hidden = !hdr && call('envmap_get', 'exposure') === '0' && call('envmap_get', 'tonemap') === 'auto';
    showView();
  }
  const LABELS = ['+X', '−X', '+Y', '−Y', '+Z', '−Z'];
  const EXPLAIN = {
    direction: 'Each lookup direction d as the colour 0.5 + 0.5 d: red grows towards +x, green towards +y (up), ' +
      'blue towards +z. It changes smoothly everywhere, whatever the files hold, so a seam in the shaded ' +
      'picture where this view is smooth is in the pictures, not in the lookup.',
    face: 'Which face each lookup lands on, one flat colour a face, with the file it came from. Switch back and ' +
      'forth with Shaded: a seam in the shaded picture that runs along a border here means that the face ' +
      'on one side is the wrong file, or mirrored, or turned; the legend names the file.',
    uv: 'The normal map\'s coordinates (u, v) as red and green: u runs once around the sphere, v from the top down.',
  };
  function showView() {
    const view = call('envmap_get', 'view');
    $('debug-view').value = view;
    $('view-help').hidden = view === 'shaded';
    const glass = view !== 'uv' && M._envmap_value(0) === 5;
    $('view-explain').textContent = (EXPLAIN[view] || '') +
      (glass ? ' In part 5 it shows the refracted exit ray t₂, the direction the glass looks the cube map up with.' : '');
    const legend = $('face-legend');
    legend.hidden = view !== 'face';
    if (view !== 'face') return;
    const colours = call('envmap_face_colours').split(' ');
    legend.replaceChildren(...colours.map((colour, i) => {
      const item = document.createElement('li'), swatch = document.createElement('i'), label = document.createElement('span');
      swatch.style.background = colour;
      const file = faceFiles[i] || '';
      label.textContent = `${LABELS[i]} ${file.slice(file.lastIndexOf('/') + 1)}`;
      label.title = file;
      item.append(swatch, label);
      return item;
    }));
  }
  function showTone() {
    const exposure = Number(call('envmap_get', 'exposure'));
    $('exposure').value = exposure;
    $('exposure-out').textContent = `${exposure > 0 ? '+' : ''}${exposure} EV`;
    const tonemap = call('envmap_get', 'tonemap');
    $('tonemap').value = tonemap === 'auto' ? 'aces' : tonemap;
  }

  // A surface setting (roughness, mipmaps, ior, dispersion, fresnel), by its URL name: the core
  // checks it with the rest of the view; a refused one leaves the view as it was and says why.
  function change(name, value) {
    const error = call('envmap_change', name, String(value));
    const note = $('surface-note');
    note.textContent = error;
    // Roughness needs the GGX prefilter, which WebGPU does not have yet: the mirror stays exact.
    if (!error && BACKEND === 'webgpu' && Number(call('envmap_get', 'roughness')) > 0)
      note.append('Roughness above 0 is not on WebGPU yet (it needs its own prefilter pass): the mirror stays exact here. ',
                  offerWebGL2('See it with WebGL2'));
    note.hidden = !note.textContent;
    return !error;
  }
  // The surface controls show the view's settings (the address's, or the core's defaults).
  const SURFACE = {roughness: (v) => v.toFixed(2), ior: (v) => v.toFixed(2), dispersion: (v) => v.toFixed(3)};
  function showSurface() {
    for (const [name, format] of Object.entries(SURFACE)) {
      const value = Number(call('envmap_get', name));
      $(name).value = value;
      $(`${name}-out`).textContent = format(value);
    }
    $('fresnel').checked = call('envmap_get', 'fresnel') === '1';
    $('mipmaps').checked = call('envmap_get', 'mipmaps') === '1';
  }
  function setSubdivisions(level) {
    M._envmap_set_subdivisions(level);
    $('subdivisions').value = level;
    $('subdivisions-out').textContent = `${level} · ${(4 * 4 ** level).toLocaleString('en')} triangles`;
  }

  // The reference view (the current one) for a student's own code, as options and as an address.
  function showReferenceView() {
    const options = call('envmap_view_options');
    $('reference-cli').textContent = `envmap-render ${options} --output reference.png`;
    const query = options.split(' ').map((word) => word.slice(2)).join('&');
    $('reference-url').textContent = `${new URL('.', location.href).href}?${query}&animate=0`;
  }

  // "Check my picture": a dropped or chosen screenshot against the page's render (web/check.js).
  function wireCheck() {
    const zone = $('check-drop');
    const check = (file) => {
      if (!file) return;
      showReferenceView();
      $('check-verdict').hidden = true;
      if (BACKEND === 'webgpu') {  // the reference is drawn offscreen by the GL renderer
        const verdict = $('check-verdict');
        verdict.replaceChildren('The check draws its reference with WebGL2. ', offerWebGL2('Check it with WebGL2'));
        verdict.className = 'verdict';
        verdict.hidden = false;
        return;
      }
      import('./check.js').then(({checkPicture}) => checkPicture(file, {M, call, $})).catch((error) => {
        const verdict = $('check-verdict');
        verdict.textContent = error.message;
        verdict.className = 'verdict differs';
        verdict.hidden = false;
        $('check-pictures').hidden = true;
      });
    };
    $('check-file').addEventListener('change', (e) => check(e.target.files[0]));
    zone.addEventListener('dragover', (e) => (e.preventDefault(), zone.classList.add('over')));
    zone.addEventListener('dragleave', () => zone.classList.remove('over'));
    zone.addEventListener('drop', (e) => {
      e.preventDefault();
      e.stopPropagation();  // a screenshot to check, not an environment
      zone.classList.remove('over');
      check(e.dataTransfer.files[0]);
    });
    // The view changes as the reader orbits: the lines follow whenever the section comes into sight
    // or the pointer enters it.
    new IntersectionObserver((entries) => entries.some((e) => e.isIntersecting) && showReferenceView()).observe($('check'));
    $('check').addEventListener('pointerenter', showReferenceView);
  }

  function wireControls() {
    for (const radio of document.querySelectorAll('input[name=part]'))
      radio.addEventListener('change', () => setPart(Number(radio.value)));
    $('subdivisions').addEventListener('input', (e) => setSubdivisions(Number(e.target.value)));
    $('animate').addEventListener('change', (e) => M._envmap_set_animate(e.target.checked ? 1 : 0));
    for (const name of Object.keys(SURFACE)) {
      $(name).addEventListener('input', (e) => {
        if (change(name, e.target.value)) $(`${name}-out`).textContent = SURFACE[name](Number(e.target.value));
        else showSurface();
      });
    }
    for (const name of ['fresnel', 'mipmaps'])
      $(name).addEventListener('change', (e) => change(name, e.target.checked ? 'on' : 'off') || showSurface());
    // The mipmap lesson: the mirror from far away, turning, without mipmaps, where the sky sparkles.
    $('show-sparkle').addEventListener('click', () => {
      setPart(3);
      change('eye', '0,0.6,7.5');
      change('mipmaps', 'off');
      change('roughness', 0);
      showSurface();
      M._envmap_set_animate(1);
      $('animate').checked = true;
      $('viewer').scrollIntoView({behavior: 'smooth', block: 'nearest'});
    });
    // The HDR lesson: the sun in the mirror, saturated at 0 EV; the slider brings its disc out.
    $('show-sun').addEventListener('click', () => {
      setPart(3);
      $('cubemap').value = 'textures/sunsky.hdr';
      switchCubeMap('textures/sunsky.hdr').then(() => $('exposure').focus({preventScroll: true}))
        .catch((error) => fail(error.message));
      $('viewer').scrollIntoView({behavior: 'smooth', block: 'nearest'});
    });
    $('cubemap').addEventListener('change', (e) => e.target.value && switchCubeMap(e.target.value).catch((error) => fail(error.message)));
    // Bring your own: the pickers, and files dropped anywhere on the page (a folder only by a person:
    // a page cannot make a folder drop).
    const useChosen = (files) => files.length && useFiles(files).catch((error) => fail(error.message));
    for (const id of ['environment-files', 'environment-folder'])
      $(id).addEventListener('change', (e) => (useChosen([...e.target.files]), e.target.value = ''));
    dropped = (transfer) => environment().then(({droppedFiles}) => droppedFiles(transfer)).then(useChosen)
      .catch((error) => fail(error.message));
    $('exposure').addEventListener('input', (e) => change('exposure', e.target.value) && showTone());
    $('tonemap').addEventListener('change', (e) => change('tonemap', e.target.value) && showTone());
    $('debug-view').addEventListener('change', (e) => (change('view', e.target.value), showView()));
    for (const button of document.querySelectorAll('button[data-show]')) {
      button.addEventListener('click', () => {
        setPart(Number(button.dataset.show));
        const box = $('viewer').getBoundingClientRect();
        if (box.bottom < 0 || box.top > window.innerHeight) $('viewer').scrollIntoView({behavior: 'smooth'});
      });
    }
    document.addEventListener('keydown', (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey || e.target.matches('select, textarea, input[type=text]')) return;
      if (e.key >= '1' && e.key <= String(PARTS)) setPart(Number(e.key));
    });
    // The keys that move the camera: core/viewer.hpp's ViewerKey numbers, as in the desktop window.
    const KEYS = {ArrowLeft: 0, ArrowRight: 1, ArrowUp: 2, ArrowDown: 3, '+': 4, '=': 4, '-': 5};
    canvas.addEventListener('keydown', (e) => {
      const key = KEYS[e.key];
      if (typeof key !== 'number') return;
      M._envmap_key(key);
      e.preventDefault();
    });

    // One pointer drags the orbit; two pinch the zoom.
    const pointers = new Map();
    const spread = () => {
      const [a, b] = [...pointers.values()];
      return Math.hypot(a.x - b.x, a.y - b.y);
    };
    let lastSpread = 0;
    canvas.addEventListener('pointerdown', (e) => {
      try {
        canvas.setPointerCapture(e.pointerId);  // keep the drag when the pointer leaves the canvas
      } catch {}
      pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
      if (pointers.size === 2) lastSpread = spread();
    });
    canvas.addEventListener('pointermove', (e) => {
      const last = pointers.get(e.pointerId);
      if (!last) return;
      if (pointers.size === 1) M._envmap_drag(e.clientX - last.x, e.clientY - last.y, canvas.clientHeight);
      pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
      if (pointers.size === 2) {
        const now = spread();
        if (lastSpread > 0 && now > 0) M._envmap_zoom(lastSpread / now);
        lastSpread = now;
      }
    });
    const release = (e) => pointers.delete(e.pointerId);
    canvas.addEventListener('pointerup', release);
    canvas.addEventListener('pointercancel', release);
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      M._envmap_zoom_steps(-e.deltaY / (e.deltaMode === 1 ? 3 : 100));  // a notch: 3 lines or 100 pixels
    }, {passive: false});
  }

  // Context loss, from the moment the context exists (it can go while the faces download): stop
  // drawing and ask for the context back; when it comes back, C++ makes every GL object again from
  // the shaders and textures kept, and the next frame makes the page "ready".
  function watchContext() {
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      M?._envmap_context_lost();
      if (body.dataset.state === 'error') return;
      body.dataset.state = 'restoring';
      $('progress').textContent = 'The graphics context was lost; restoring it…';
    });
    canvas.addEventListener('webglcontextrestored', () => {
      const error = M && call('envmap_context_restored');
      if (error) fail(error);
    });
  }

  // Draws on every animation frame that has something new; "ready" after the first complete one.
  let afterFirstFrame = null;
  function loop(time) {
    if ((gpu ? drawGpu(time) : M._envmap_frame(time)) && /^(loading|restoring)$/.test(body.dataset.state)) {
      body.dataset.state = 'ready';
      $('progress').textContent = '';
      performance.mark('envmap-first-frame');
      if (afterFirstFrame) setTimeout(afterFirstFrame), afterFirstFrame = null;
    }
    requestAnimationFrame(loop);
  }

  // WebGPU: the frame the core describes, when it has changed (core/draw.hpp), with the sphere of
  // its subdivision level.
  let meshLevel = -1, readDescription = null;
  function describe(at) {
    const description = readDescription(M.HEAPU8, at);
    if (description.subdivisions !== meshLevel) {
      const count = M._envmap_gpu_mesh(description.subdivisions);
      const positions = new Float32Array(M.HEAPU8.buffer, M._envmap_gpu_positions(), 3 * M._envmap_gpu_vertex_count());
      gpu.setMesh(positions.slice(), new Uint32Array(M.HEAPU8.buffer, M._envmap_gpu_indices(), count).slice());
      meshLevel = description.subdivisions;
    }
    return description;
  }
  function drawGpu(time) {
    const at = M._envmap_gpu_frame(time);
    if (!at) return 0;
    gpu.draw(describe(at));
    return 1;
  }

  // The WebGPU device, made (again after a loss) from what the page keeps: the shader's text, the
  // decoded images. Nothing is downloaded again.
  async function startGpu(shader) {
    const webgpu = await import('./webgpu.js');
    readDescription = webgpu.readDescription;
    gpu = await webgpu.startWebGPU(canvas, gpuLost);
    meshLevel = -1;
    const errors = await gpu.setShader(shader.path, shader.text);
    if (errors.length) throw new Error(errors.join('\n'));
    if (keptFaces) gpu.setCubeMap(keptFaces);
    if (M.normalMap) gpu.setNormalMap(M.normalMap);
  }
  let gpuShader = null;
  function gpuLost(reason, message) {
    M._envmap_gpu_ready(0);
    if (body.dataset.state === 'error') return;
    body.dataset.state = 'restoring';
    $('progress').textContent = `The WebGPU device was lost (${reason || 'unknown'}${message ? `: ${message}` : ''}); restoring it…`;
    startGpu(gpuShader).then(() => M._envmap_gpu_ready(1), (error) => fail(error.message));
  }

  async function drawNow() {
    if (!gpu) return M._envmap_snapshot() && canvas.getContext('webgl2').readPixels(0, 0, 1, 1, 0x1908, 0x1401, new Uint8Array(4));
    const at = M._envmap_gpu_snapshot();
    if (at) gpu.draw(describe(at));
    await gpu.device.queue.onSubmittedWorkDone();
  }

  // For tests and bug reports: the current frame, read back from GL or WebGPU, as a PNG data URL.
  async function snapshot() {
    if (gpu) {
      const at = M._envmap_gpu_snapshot();
      return at ? pictureUrl(await gpu.snapshot(describe(at))) : null;
    }
    if (!M._envmap_snapshot()) return null;
    const width = M._envmap_value(1), height = M._envmap_value(2), row = width * 4;
    const gl = canvas.getContext('webgl2'), read = new Uint8Array(row * height);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, read);
    const pixels = new ImageData(width, height);  // top row first; GL's rows start at the bottom
    for (let y = 0; y < height; ++y) pixels.data.set(read.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    return pictureUrl(pixels);
  }
  function pictureUrl(pixels) {
    const copy = document.createElement('canvas'), {width, height} = pixels;
    copy.width = width;
    copy.height = height;
    copy.getContext('2d').putImageData(pixels, 0, 0);
    return copy.toDataURL('image/png');
  }

  async function fetchText(path) {
    const response = await fetch(path);
    if (!response.ok) throw new Error(`${path}: HTTP ${response.status} ${response.statusText}`.trim());
    return {path, text: await response.text()};
  }

  // Where the time goes before the first frame (see the performance panel, or bench/).
  const mark = (name) => performance.mark(`envmap-${name}`);

  async function start() {
    const given = new URLSearchParams(location.search);
    if (!given.has('cubemap')) for (const stem of FIRST_LAYOUT) fetchEarly(`${DEFAULT_CUBEMAP}/${stem}.jpg`);
    else if (given.getAll('cubemap').length === 1) {
      let folder = null;
      try {
        folder = localPath(given.get('cubemap'), 'cubemap');  // checked again, and reported, below
      } catch {}
      if (folder && !ONE_FILE.test(folder)) probe = {folder, extension: probeFirstLayout(folder)};
    }
    if (!given.has('normalmap')) fetchEarly(DEFAULT_NORMALMAP);
    const shaderTexts = Promise.all((BACKEND === 'webgpu' ? [WGSL, ...SHADERS] : SHADERS).map(fetchText));
    showProgress();
    if (typeof createEnvmap !== 'function') throw new Error('envmap.js did not load');
    const module = createEnvmap();
    await new Promise((resolve) => setTimeout(resolve));  // lets the wasm compile start, off the main thread
    warmUpContext();
    M = await module;
    mark('wasm-ready');

    const params = new URLSearchParams(location.search);
    for (const [name, value] of params) {
      const error = call('envmap_setting', name, value);
      if (error) throw new Error(`In the address: ${error}`);
    }
    // Motion only if the reader has not asked their system for less of it (animate= decides first).
    if (!params.has('animate') && matchMedia('(prefers-reduced-motion: reduce)').matches) M._envmap_set_animate(0);
    const invalid = call('envmap_check_settings');
    if (invalid) throw new Error(`In the address: ${invalid}`);
    const cubemap = params.has('cubemap') ? localPath(M.UTF8ToString(M._envmap_path(0)), 'cubemap') : DEFAULT_CUBEMAP;
    const normalmap = params.has('normalmap') ? localPath(M.UTF8ToString(M._envmap_path(1)), 'normalmap')
                                              : DEFAULT_NORMALMAP;

    // Every request goes out before the context is made (which can take a while): the faces and
    // the normal map download and decode meanwhile, and the shaders compile as soon as both the
    // context and their text are there.
    // One file as the whole environment is converted once the device's limits are known (below).
    const oneFile = ONE_FILE.test(cubemap);
    const found = oneFile ? null : await findLayout(cubemap);
    mark('layout');
    const textures = Promise.all([
      oneFile ? null : fetchFaces(cubemap, found),
      decode(normalmap, 1, true).then((image) => (progress.normalMap = true, showProgress(), image)),
    ]);
    textures.catch(() => {});  // handled below, after the context and the shaders

    sizeCanvas();
    if (BACKEND === 'webgl2') {
      const gl = canvas.getContext('webgl2');
      if (gl?.isContextLost()) M._envmap_context_lost();  // lost before the wasm was in
      check(call('envmap_start', '#view'));
      // size=WxH asks for that drawing buffer exactly; a browser gives a smaller one where it cannot
      // (its size and memory limits), and the pictures would not be the size asked for.
      const buffer = `${gl.drawingBufferWidth}x${gl.drawingBufferHeight}`;
      if (M._envmap_value(3) && !gl.isContextLost() && buffer !== `${canvas.width}x${canvas.height}`)
        throw new Error(`size=${canvas.width}x${canvas.height}: this browser gives the canvas only ${buffer} pixels`);
    }
    mark('context');

    const select = $('cubemap');
    if (![...select.options].some((o) => o.value === cubemap)) select.add(new Option(cubemap, cubemap));
    select.value = cubemap;
    setPart(M._envmap_value(0));
    setSubdivisions(M._envmap_value(5));
    showSurface();
    if (BACKEND === 'webgpu') change('roughness', call('envmap_get', 'roughness'));  // says so if above 0
    showTone();
    $('animate').checked = !!M._envmap_value(4);
    wireControls();
    wireCheck();
    showReferenceView();
    // device(): the WebGPU device, for tests that lose it (device.destroy()); drawNow(): draws the
    // current frame and resolves once the GPU has finished it (bench/webgpu.mjs times it).
    window.envmap = {snapshot, device: () => gpu?.device, drawNow};

    // The source listings are built once the first frame is out (or the shaders have failed): the
    // GLSL and, beside it, the WGSL of the WebGPU twin (fetched then, unless it drew).
    const sources = await shaderTexts;
    const glsl = BACKEND === 'webgpu' ? sources.slice(1, 3) : sources.slice(0, 2);
    const listings = async () => [...glsl, gpuShader ?? await fetchText(WGSL).catch(() => null)].filter(Boolean);
    afterFirstFrame = () => listings().then(showSources);
    if (BACKEND === 'webgpu') {
      gpuShader = sources[0];
      try {
        await startGpu(gpuShader);
      } catch (error) {
        afterFirstFrame();  // the listings beside the compiler's messages
        throw error;
      }
    } else {
      const error = call('envmap_set_shaders', ...sources.flatMap(({path, text}) => [path, text]));
      if (error) {
        afterFirstFrame();  // the listings beside the driver's log
        throw new Error(error);
      }
    }
    mark('shaders');

    const [faces, normalMap] = await textures;
    useCubeMap(faces ?? await fetchOneFile(cubemap));
    useNormalMap(normalMap);
    if (gpu) M._envmap_gpu_ready(1);
    requestAnimationFrame(loop);
    showBackendSwitch();
  }

  // The WebGL2 / WebGPU switch, shown only once an adapter has been found (navigator.gpu exists in
  // browsers where requestAdapter then fails). It opens this address with the other backend.
  function showBackendSwitch() {
    const offer = async () => gpu || (navigator.gpu && await navigator.gpu.requestAdapter().catch(() => null));
    setTimeout(() => offer().then((found) => {
      if (!found) return;
      for (const link of document.querySelectorAll('#backend a')) {
        const query = new URLSearchParams(location.search);
        query.set('backend', link.dataset.backend);
        link.href = `?${query}`;
        link.toggleAttribute('aria-current', link.dataset.backend === BACKEND);
      }
      $('backend').hidden = false;
    }), 0);
  }

  start().catch((error) => fail(error.message));
})();
