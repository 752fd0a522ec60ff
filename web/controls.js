// The course page after its first frame (web/main.js loads this once the frame is out): the
// controls and their events, each part's shader listing with its lines marked, the shader editor,
// "Check my picture", bring-your-own environments, and the WebGL2 / WebGPU switch. The scene is
// C++'s (src/web/main.cpp): every control calls its named functions, and shows what they say.
import {FACES, PARTS, PRESETS, TRIANGLES, VIEWER_KEY, VIEWS} from './constants.js';

let page, W, call, fail, offerWebGL2, environment, hooks, BACKEND, canvas;
const $ = (id) => document.getElementById(id);
const body = document.body;
const sentence = (words) => words.charAt(0).toUpperCase() + words.slice(1);

// The current view at `width` x `height` drawn offscreen, by the files' program (`edited` 0) or the
// reader's edited one (1), its sphere at `subdivisions` (the view's when not given): a promise of
// RGBA, top row first, or of the reason it cannot be drawn. WebGL2's C++ renderer or WebGPU's.
async function renderView(width, height, edited, subdivisions = -1) {
  if (page.gpu()) return page.gpu().renderView(width, height, edited, subdivisions);
  const error = call('envmap_render_view', width, height, edited, subdivisions);
  return error || pixels(width, height);
}
// Variant `index` of the view's named mistakes at `width` x `height` (-1: a new set of scores): a
// promise of RGBA, or of "end", "skip" or why it cannot be drawn.
async function renderMistake(index, width, height) {
  if (page.gpu()) return page.gpu().renderMistake(index, width, height);
  return call('envmap_render_mistake', index, width, height) || (index < 0 ? '' : pixels(width, height));
}
// The picture C++ drew last offscreen (envmap_pixels): RGBA, top row first.
function pixels(width, height) {
  const at = W.envmap_pixels();
  return page.heap().slice(at, at + width * height * 4);
}
// What web/check.js needs of the page to check a picture and name its likely mistake.
const checking = () => ({renderView, renderMistake, gpu: page.gpu(), environment, call, invoke: page.invoke, fetchText: page.fetchText,
                         hooks, faces: () => page.kept().faces, $});

// The cube-map menu, and files dropped or chosen: `folderOrFaces` is a folder, one file, or a
// function that resolves to six faces (given this load's number, to tell whether a newer one has
// come meanwhile). The old map stays on screen until the new one is complete, and until then a
// frame drawn (of the old environment) does not make the page ready (web/main.js's load). Resolves
// to whether this load is still the newest.
async function switchCubeMap(folderOrFaces) {
  const load = page.load, mine = ++load.generation;
  load.switching = true;
  body.dataset.state = 'loading';
  $('alert').hidden = true;
  try {
    const room = page.roomText(folderOrFaces);  // asked for beside the faces, used the moment they are in
    if (typeof folderOrFaces === 'string' && !page.SITE.oneFile.test(folderOrFaces)) {
      await page.fetchFaces(folderOrFaces, await page.findLayout(folderOrFaces));
    } else {
      const faces = typeof folderOrFaces !== 'string' ? await folderOrFaces(mine) : await page.fetchOneFile(folderOrFaces);
      if (mine === load.generation && faces) page.useCubeMap(faces);
    }
    if (mine === load.generation) await page.useRoom(room);
  } finally {
    if (mine === load.generation) load.switching = false;
  }
  return mine === load.generation;
}

// Files the reader dropped or chose: six faces (matched by the layouts' names), a folder of them,
// or one file as the whole environment. The old environment stays until the new one is in.
async function useFiles(files) {
  let label = 'your files';
  const loaded = await switchCubeMap(async () => {
    const {loadFiles} = await environment();
    const faces = await loadFiles(files, {
      progress: page.showStatus,
      limits: () => call('envmap_environment_limits'),
      decodeFace: (name, bytes, flip) => page.decodeBytes(name, bytes, 0, flip),
    });
    if (faces.kind) label = files.length === 1 ? files[0].name : faces[0].url;
    return faces;
  });
  if (!loaded) return;
  const select = $('cubemap');
  let mineOption = [...select.options].find((o) => o.value === '');
  if (!mineOption) select.add(mineOption = new Option('', ''));
  mineOption.textContent = `Yours: ${label}`;
  select.value = '';
}

// The shader sources, shown in each part's "Read the shader source", with the lines that matter
// for that part marked: its own blocks, between the shaders' "// part N: ..." and "// end of part N"
// markers (the lookup in main(), part 4's mappings, part 5's way through the ball); outside every
// part's block, the lines that use what the part uses. The same markers and names in the WGSL
// twin (u.eye, in.normal, textureSample(cube_map ...).
const USES = {
  1: /v_normal|in\.normal|texture(Sample)?\((u_)?cube_map/,
  2: /v_direction|in\.direction|u_texture_matrix|u\.texture_matrix|texture(Sample)?\((u_)?cube_map/,
  3: /u_eye|u\.eye|v_position|in\.position|v_normal|in\.normal|environment\(|texture(Sample)?\((u_)?cube_map/,
  4: /u_normal_map|normal_map|u_eye|u\.eye|v_position|in\.position|v_normal|in\.normal|environment\(|texture(Sample)?\((u_)?cube_map/,
  5: /u_eye|u\.eye|u_ior|u\.ior|u_fresnel|v_position|in\.position|v_normal|in\.normal|environment\(/,
  6: /u_irradiance|u\.irradiance|u_dfg|dfg_map|u_base_color|u_metallic|u\.material|u_eye|u\.eye|v_normal|in\.normal|environment\(/,
};
const BEGIN = /^\s*\/\/ part (\d):/, END = /^\s*\/\/ end of part (\d)$/;
function showSources(sources) {
  for (const details of document.querySelectorAll('details[data-source]')) {
    const part = details.dataset.source, uses = USES[part];
    sources.forEach(({path, text}) => {
      const title = document.createElement('p');
      title.className = 'file';
      title.textContent = path;
      const pre = document.createElement('pre');
      let block = null;  // the part whose block this line is in
      for (const line of text.replace(/\n$/, '').split('\n')) {
        block = BEGIN.exec(line)?.[1] ?? block;
        const span = document.createElement('span');
        span.textContent = line + '\n';
        if (block ? block === part : uses.test(line)) span.className = 'mark';
        if (END.exec(line)?.[1] === block) block = null;
        pre.append(span);
      }
      // The file the reader may edit: the fragment shader the backend draws with.
      if (BACKEND === 'webgpu' ? path === page.SITE.wgsl : path.endsWith('.frag'))
        details.append(title, editButtons(Number(part), path, text, pre, title), pre);
      else details.append(title, pre);
    });
  }
}

// "Edit" turns a part's fragment shader into an editor (web/editor.js, loaded only then) whose
// program draws that part: envmap.frag on WebGL2 (built by C++'s GL renderer), envmap.wgsl on
// WebGPU (by web/webgpu.js). Edits are kept in this browser only, per part and backend, and never
// built on load: a loop that never ends would freeze the tab before the reader could undo it;
// "Restore my edits" asks.
const editKey = (part) => `envmap-edit-${BACKEND === 'webgpu' ? 'wgsl-' : ''}part-${part}`;
const stored = (key) => {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
};
function editButtons(part, path, original, listing, title) {
  const row = document.createElement('div');
  row.className = 'actions';
  const gpu = page.gpu();
  const open = async (text, lab = null) => {
    row.remove();
    setPart(part);
    const {openEditor} = await import('./editor.js');
    if (lab) {
      await useReferenceView();  // the checkpoints are at the course's fixed view, held still
      title.textContent = `${lab.path}: Try it yourself, your program for part ${part}`;
    }
    const key = lab ? labKey(part) : editKey(part);
    window.envmap.editor = openEditor({listing, part, lab: !!lab, ...(lab ?? {path, original, text}), page: {
      checked: (matches) => labProgress(part, matches),
      build: (source) => (gpu ? gpu.editShader(part, source, lab?.path) : call('envmap_edit_shader', part, source)),
      reset: () => (gpu ? gpu.resetShader(part) : W.envmap_reset_shader(part)),
      // The live check: this view by the edited program against the file's, as a heat map.
      compare: async () => {
        const width = W.envmap_width(), height = W.envmap_height();
        const views = [await renderView(width, height, 0), await renderView(width, height, 1)];
        const error = views.find((view) => typeof view === 'string');
        if (error) return {error};
        const {comparePictures} = await environment();
        const view = call('envmap_view_options');
        const best = await comparePictures(...views, width, height, view, 'your shader');
        const {psnr, off, matches, heat} = best;
        const line = `${psnr === Infinity ? 'identical' : `${psnr.toFixed(1)} dB`} against the reference, ` +
                     `${off.toFixed(2)}% of pixels more than 8 levels off: ${matches ? 'matches' : 'differs'}`;
        if (matches) return {heat, line, matches};
        const {likelyMistake} = await import('./check.js');
        const [likely, hint] = (await likelyMistake(checking(), views[1], width, height, view, 'your shader', best)).split('\n');
        return {heat, line: `${line}; ${likely}`, hint, matches};
      },
      alert: showNote,
      store: (text) => {
        try {
          if (text === null) localStorage.removeItem(key);
          else localStorage.setItem(key, text);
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
  const edits = stored(editKey(part));
  if (edits !== null && edits !== original) add('Restore my edits', edits);
  if (part <= LAB_PARTS) {
    const button = document.createElement('button');
    button.type = 'button';
    button.textContent = 'Try it yourself';
    button.addEventListener('click', () => {
      const lab = `shaders/lab/part${part}.${gpu ? 'wgsl' : 'frag'}`;
      page.fetchText(lab).then(({text}) => open(null, {path: lab, original: text, text: stored(labKey(part)) ?? text}))
        .catch((error) => fail(`The lab did not load: ${error.message}`));
    });
    row.append(button);
  }
  return row;
}

// "Try it yourself" (parts 1-4): a short starting shader (shaders/lab/partN.frag), checked against
// the reference after every build. Each part's text and whether it last matched are kept in this
// browser; nothing is built on load.
const LAB_PARTS = 4;
const labKey = (part) => `envmap-lab-${BACKEND === 'webgpu' ? 'wgsl-' : ''}part-${part}`;
function labProgress(part, matches) {
  let done = {};
  const key = BACKEND === 'webgpu' ? 'envmap-lab-wgsl' : 'envmap-lab';  // per backend, as the texts
  try {
    done = JSON.parse(localStorage.getItem(key) ?? '{}');
    if (matches !== null) localStorage.setItem(key, JSON.stringify({...done, [part]: matches}));
  } catch {}
  if (matches !== null) done[part] = matches;
  return `Your progress: ${Array.from({length: LAB_PARTS}, (_, i) =>
    `part ${i + 1} ${done[i + 1] === true ? '✔' : done[i + 1] === false ? '✘' : '·'}`).join(', ')}`;
}

// Controls.
// Keys typed into a field are the field's: the shader editor (CodeMirror's contenteditable area),
// text and number inputs, menus. The part keys 1-5 act everywhere else, radios and sliders included.
const typing = (target) => target.isContentEditable ||
  target.matches('select, textarea, input:not([type=radio], [type=checkbox], [type=range], [type=button], [type=file])');
function setPart(part) {
  W.envmap_set_part(part);
  document.querySelector(`input[name=part][value="${part}"]`).checked = true;
  $('caption-code').textContent = PARTS[part].label;
  $('caption-title').textContent = sentence(PARTS[part].title);
  for (const section of document.querySelectorAll('section[data-part]'))
    section.classList.toggle('current', section.dataset.part === String(part));
  // The surface controls that this part uses (data-parts), the others hidden.
  for (const control of document.querySelectorAll('#material [data-parts]'))
    control.hidden = !control.dataset.parts.split(' ').includes(String(part));
  $('material').hidden = !document.querySelector('#material [data-parts]:not([hidden])');
  // The views this part has (the normal map's uv is part 4's); the core puts the view back to shaded.
  for (const option of $('debug-view').options) option.hidden = option.disabled = !VIEWS[option.value].includes(part);
  showView();
}

// The environment's controls: exposure and tone map for an HDR one, and the face view's legend
// (each face's colour, and the file it came from).
let faceFiles = [];
function showEnvironment(faces) {
  faceFiles = faces.map((face) => face.url);
  const hdr = W.envmap_hdr() === 1;
  body.dataset.hdr = hdr ? '1' : '0';
  $('tone').hidden = !hdr && call('envmap_get', 'exposure') === '0' && call('envmap_get', 'tonemap') === 'auto';
  showView();
}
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
  const glass = view !== 'uv' && W.envmap_part() === 5;
  $('view-explain').textContent = (EXPLAIN[view] || '') +
    (glass ? ' In part 5 it shows the refracted exit ray t₂, the direction the glass looks the cube map up with.' : '');
  const legend = $('face-legend');
  legend.hidden = view !== 'face';
  if (view !== 'face') return;
  legend.replaceChildren(...FACES.map(({label: name, colour}, i) => {
    const item = document.createElement('li'), swatch = document.createElement('i'), label = document.createElement('span');
    swatch.style.background = colour;
    const file = faceFiles[i] || '';
    label.textContent = `${name.replace('-', '−')} ${file.slice(file.lastIndexOf('/') + 1)}`;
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
  note.hidden = !note.textContent;
  return !error;
}
// The surface controls show the view's settings (the address's, or the core's defaults).
const SURFACE = {roughness: (v) => v.toFixed(2), ior: (v) => v.toFixed(2), dispersion: (v) => v.toFixed(3),
                 metallic: (v) => v.toFixed(2)};
const SWITCHES = ['fresnel', 'mipmaps', 'furnace', 'grid'], CHOICES = ['lighting', 'sh-window'];
// Part 6's base colour is linear (--base-color R,G,B); the colour picker's #rrggbb is sRGB.
const encodeSrgb = (c) => (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
const decodeSrgb = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const hex = (linear) => `#${linear.map((c) => Math.round(encodeSrgb(c) * 255).toString(16).padStart(2, '0')).join('')}`;
const linearOf = (picked) => [1, 3, 5].map((i) => decodeSrgb(parseInt(picked.slice(i, i + 2), 16) / 255).toFixed(3)).join(',');
function showSurface() {
  for (const [name, format] of Object.entries(SURFACE)) {
    const value = Number(call('envmap_get', name));
    $(name).value = value;
    $(`${name}-out`).textContent = format(value);
  }
  for (const name of SWITCHES) $(name).checked = call('envmap_get', name) === 'on';
  for (const name of CHOICES) $(name).value = call('envmap_get', name);
  const base = call('envmap_get', 'base-color').split(',').map(Number);
  $('base-color').value = hex(base);
  $('base-color-out').textContent = base.map((c) => c.toFixed(2)).join(', ');
}
// Part 6's controls and its section (web/part6.html) are not in index.html, so that its first frame
// does not wait for them: each element goes where its data-into says.
async function addPartSix() {
  const response = await fetch('part6.html');
  if (!response.ok) throw new Error(`part6.html: HTTP ${response.status} ${response.statusText}`.trim());
  const template = document.createElement('template');
  template.innerHTML = await response.text();
  const place = {parts: (e) => document.querySelector('fieldset.parts').append(e),
                 material: (e) => $('surface-note').before(...e.children),
                 course: (e) => $('part5').after(e), near: (e) => $('part6').after(e)};
  for (const element of [...template.content.querySelectorAll('[data-into]')]) place[element.dataset.into](element);
}
function setSubdivisions(level) {
  W.envmap_set_subdivisions(level);
  $('subdivisions').value = level;
  $('subdivisions-out').textContent = `${level} · ${TRIANGLES[level].toLocaleString('en')} triangles`;
}

// The reference view (the current one) for a student's own code, as options and as an address.
// The check draws at the size of the picture it is given; `size`, when the reader asked for the
// course's reference view, is the size the lines then ask for.
let referenceSize = null;
function showReferenceView() {
  let options = call('envmap_view_options');
  if (referenceSize) options = options.replace(/--size=\S+/, `--size=${referenceSize}`);
  $('reference-cli').textContent = `envmap-render ${options} --output reference.png`;
  const query = options.split(' ').map((word) => word.slice(2)).join('&');
  $('reference-url').textContent = `${new URL('.', location.href).href}?${query}&animate=0`;
}
// Using the check holds the picture still: the lines show the view that is drawn, and the check
// compares with it, so it must not orbit on while the reader sets it in their own code.
function holdStill() {
  if (W.envmap_animating()) {
    W.envmap_set_animate(0);
    $('animate').checked = false;
  }
  showReferenceView();
}
// The course's fixed reference view (core/compare.hpp's kReferenceView, the one README gives):
// its camera and sphere, at 512x512, held still.
async function useReferenceView() {
  const {referenceView} = await environment();
  const words = (await referenceView()).split(' ').map((word) => word.slice(2).split('='));
  for (const [name, value] of words) {
    if (name === 'size') referenceSize = value;
    else if (name === 'subdivisions') setSubdivisions(Number(value));
    else change(name, value);
  }
  holdStill();
}
// A Copy button beside each line of the view.
function copyButtons() {
  for (const line of document.querySelectorAll('#check .view-line')) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'copy';
    button.textContent = 'Copy';
    button.setAttribute('aria-label', `Copy ${line.id === 'reference-cli' ? 'the command line' : 'the address'}`);
    button.addEventListener('click', async () => {
      holdStill();
      try {
        await navigator.clipboard.writeText(line.textContent);
        button.textContent = 'Copied';
      } catch {  // no clipboard here (permissions): the line is selected, for Ctrl+C
        getSelection().selectAllChildren(line);
        button.textContent = 'Press Ctrl+C';
      }
      setTimeout(() => (button.textContent = 'Copy'), 2000);
    });
    line.after(button);
  }
}

// "Download these faces": the environment in use as the course's cm_*.png (or .hdr) files, one .zip
// (web/download.js, loaded then), for the student's own program.
function wireDownload() {
  const row = document.createElement('p');
  const button = document.createElement('button');
  button.type = 'button';
  button.id = 'download-faces';
  button.textContent = 'Download these faces';
  const note = document.createElement('span');
  note.className = 'hint-inline';
  note.textContent = ' the cube map in use, as the course names its files (cm_left.png …, upside down, for ' +
    'UNPACK_FLIP_Y), in one .zip';
  button.addEventListener('click', async () => {
    const {faces} = page.kept();
    if (!faces) return (note.textContent = ' the faces are still loading');
    note.textContent = ' making the .zip…';
    try {
      const {downloadFaces} = await import('./download.js');
      const names = await downloadFaces(faces, environment, 'course');
      note.textContent = ` ${names.join(', ')} in envmap-faces-course.zip`;
    } catch (error) {
      note.textContent = ` ${error.message}`;
    }
  });
  row.append(button, note);
  $('check-drop').before(row);
}

// "Check my picture": a dropped or chosen screenshot against the page's render (web/check.js).
function wireCheck() {
  const zone = $('check-drop');
  const check = (file) => {
    if (!file) return;
    holdStill();
    $('check-verdict').hidden = true;
    import('./check.js').then(({checkPicture}) => checkPicture(file, checking())).catch((error) => {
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
  // The view changes as the reader orbits or drags: the lines follow whenever the section comes into
  // sight or is used, and from then on the orbit holds still (the Orbit switch starts it again).
  new IntersectionObserver((entries) => entries.some((e) => e.isIntersecting) && holdStill()).observe($('check'));
  for (const event of ['pointerenter', 'focusin', 'dragenter']) $('check').addEventListener(event, holdStill);
  $('use-reference-view').addEventListener('click', () => useReferenceView().catch((error) => fail(error.message)));
  copyButtons();
}

function wireControls() {
  for (const radio of document.querySelectorAll('input[name=part]'))
    radio.addEventListener('change', () => setPart(Number(radio.value)));
  $('subdivisions').addEventListener('input', (e) => setSubdivisions(Number(e.target.value)));
  $('animate').addEventListener('change', (e) => W.envmap_set_animate(e.target.checked ? 1 : 0));
  for (const name of Object.keys(SURFACE)) {
    // The core may move the pair's other value (ior and dispersion): every control shows the view's.
    $(name).addEventListener('input', (e) => (change(name, e.target.value), showSurface()));
  }
  for (const name of SWITCHES)
    $(name).addEventListener('change', (e) => change(name, e.target.checked ? 'on' : 'off') || showSurface());
  for (const name of CHOICES) $(name).addEventListener('change', (e) => (change(name, e.target.value), showSurface()));
  $('base-color').addEventListener('input', (e) => (change('base-color', linearOf(e.target.value)), showSurface()));
  // Part 6's materials (core/lighting.hpp's kMaterialPresets), a button each.
  for (const [name, settings] of Object.entries(PRESETS)) {
    const button = Object.assign(document.createElement('button'), {type: 'button', textContent: sentence(name)});
    button.dataset.preset = name;
    button.addEventListener('click', () => {
      for (const [option, value] of Object.entries(settings)) change(option, value);
      change('furnace', 'off');
      showSurface();
    });
    $('presets').append(button);
  }
  // Part 6's lessons, each part 6 with these settings (and the sunny sky for the ringing): the white
  // furnace (a white ball that disappears at every roughness), the material grid, and the diffuse
  // light of the sunny sky, whose series rings (the window select beside it).
  const lesson = (id, settings, cubemap = null) => $(id).addEventListener('click', () => {
    setPart(6);
    for (const [name, value] of Object.entries(settings)) change(name, value);
    showSurface();
    showTone();
    if (cubemap) {
      $('cubemap').value = cubemap;
      switchCubeMap(cubemap).catch((error) => fail(error.message));
    }
    $('viewer').scrollIntoView({behavior: 'smooth', block: 'nearest'});
  });
  lesson('show-furnace', {furnace: 'on', 'base-color': '1,1,1', lighting: 'both', tonemap: 'clamp', exposure: 0});
  lesson('show-grid', {grid: 'on', furnace: 'off', lighting: 'both'});
  lesson('show-ringing', {furnace: 'off', 'base-color': '1,1,1', metallic: 0, lighting: 'diffuse'}, 'textures/sunsky.hdr');
  // Near things: the room's mirror with box projection (the room's own room.txt), and without.
  for (const [id, room] of [['show-room', null], ['show-room-infinite', 'off']]) {
    $(id).addEventListener('click', async () => {
      setPart(3);
      change('moon', 'off');
      $('cubemap').value = page.SITE.room;
      await switchCubeMap(page.SITE.room).catch((error) => fail(error.message));
      if (room) change('room', room);
      showReferenceView();
      $('viewer').scrollIntoView({behavior: 'smooth', block: 'nearest'});
    });
  }
  // The moon: orbiting the mirror, its dynamic cube map drawn K faces a frame (the menu), and what
  // each K costs here, measured (frames drawn and waited for, medians).
  $('show-moon').addEventListener('click', async () => {
    await showMoon();
    W.envmap_set_animate(1);
    $('animate').checked = true;
    $('viewer').scrollIntoView({behavior: 'smooth', block: 'nearest'});
  });
  $('moon-faces').addEventListener('change', (e) => {
    if (change('dynamic-faces-per-frame', e.target.value)) showReferenceView();
  });
  $('measure-moon').addEventListener('click', measureMoon);
  $('show-sparkle').addEventListener('click', () => {
    setPart(3);
    change('eye', '0,0.6,7.5');
    change('mipmaps', 'off');
    change('roughness', 0);
    showSurface();
    W.envmap_set_animate(1);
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
  // The view line follows: a folder may bring its own room (textures/room).
  // A room comes without the moon (which needs a cube map at infinity): the moon goes.
  $('cubemap').addEventListener('change', (e) => e.target.value && (e.target.value !== page.SITE.room || change('moon', 'off')) &&
    switchCubeMap(e.target.value).then(showReferenceView, (error) => fail(error.message)));
  // Bring your own: the pickers, and files dropped anywhere on the page (a folder only by a person:
  // a page cannot make a folder drop).
  const useChosen = (files) => files.length && useFiles(files).catch((error) => fail(error.message));
  for (const id of ['environment-files', 'environment-folder'])
    $(id).addEventListener('change', (e) => (useChosen([...e.target.files]), e.target.value = ''));
  hooks.dropped = (transfer) => environment().then(({droppedFiles}) => droppedFiles(transfer)).then(useChosen)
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
    if (e.altKey || e.ctrlKey || e.metaKey || typing(e.target)) return;
    if (e.key >= '1' && e.key <= String(PARTS.length - 1)) setPart(Number(e.key));
  });
  // The keys that move the camera: core/viewer.hpp's ViewerKey, as in the desktop window.
  const KEYS = {ArrowLeft: VIEWER_KEY.ORBIT_LEFT, ArrowRight: VIEWER_KEY.ORBIT_RIGHT, ArrowUp: VIEWER_KEY.ORBIT_UP,
                ArrowDown: VIEWER_KEY.ORBIT_DOWN, '+': VIEWER_KEY.ZOOM_IN, '=': VIEWER_KEY.ZOOM_IN, '-': VIEWER_KEY.ZOOM_OUT};
  canvas.addEventListener('keydown', (e) => {
    const key = KEYS[e.key];
    if (typeof key !== 'number') return;
    W.envmap_key(key);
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
    if (pointers.size === 1) W.envmap_drag(e.clientX - last.x, e.clientY - last.y, canvas.clientHeight);
    pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
    if (pointers.size === 2) {
      const now = spread();
      if (lastSpread > 0 && now > 0) W.envmap_zoom(lastSpread / now);
      lastSpread = now;
    }
  });
  const release = (e) => pointers.delete(e.pointerId);
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    W.envmap_zoom_steps(-e.deltaY / (e.deltaMode === 1 ? 3 : 100));  // a notch: 3 lines or 100 pixels
  }, {passive: false});
}

// Context loss, from the moment the context exists (it can go while the faces download): stop
// drawing and ask for the context back; when it comes back, C++ makes every GL object again from

// The WebGL2 / WebGPU switch, shown only once an adapter has been found (navigator.gpu exists in
// browsers where requestAdapter then fails). It opens this address with the other backend. Beside
// it, "Side by side" (side-by-side=on): WebGPU's picture beside WebGL2's (web/side-by-side.js).
function showBackendSwitch() {
  const offer = async () => page.gpu() || (navigator.gpu && await navigator.gpu.requestAdapter().catch(() => null));
  const asked = call('envmap_get', 'side-by-side') === 'on';
  setTimeout(() => offer().then((found) => {
    if (!found) {
      if (asked) showNote('side-by-side=on: this browser found no WebGPU adapter, so only WebGL2 draws.');
      return;
    }
    for (const link of document.querySelectorAll('#backend a')) {
      const query = new URLSearchParams(location.search);
      query.set('backend', link.dataset.backend);
      link.href = `?${query}`;
      link.toggleAttribute('aria-current', link.dataset.backend === BACKEND);
    }
    $('backend').append(' · ', sideBySideSwitch(asked));
    $('backend').hidden = false;
  }), 0);
}
// On WebGL2 a switch; on WebGPU a link to the same view on WebGL2, side by side (WebGL2 draws on
// the page's canvas).
function sideBySideSwitch(on) {
  const query = new URLSearchParams(location.search);
  if (BACKEND === 'webgpu') {
    if (on) showNote('side-by-side=on draws WebGL2 on the page\'s canvas and WebGPU beside it: follow "Side by side" under the picture.');
    query.set('backend', 'webgl2');
    query.set('side-by-side', 'on');
    return Object.assign(document.createElement('a'), {href: `?${query}`, textContent: 'Side by side', id: 'side-by-side-link'});
  }
  const label = document.createElement('label'), box = Object.assign(document.createElement('input'), {type: 'checkbox', id: 'side-by-side'});
  label.append(box, ' Side by side');
  let running = null;
  const set = async (wanted) => {
    box.checked = wanted;
    query.set('side-by-side', wanted ? 'on' : 'off');
    history.replaceState(null, '', `?${query}`);
    if (!wanted) return running?.then((side) => side?.stop()), running = null;
    running ??= import('./side-by-side.js')
      .then(({startSideBySide}) => startSideBySide({...page, renderView: (width, height) => renderView(width, height, 0)}))
      .catch((error) => (showNote(`Side by side: ${error.message}`), box.checked = false, running = null));
  };
  box.addEventListener('change', () => set(box.checked));
  if (on) set(true);
  return label;
}
// A line in the page's alert over the picture ('' hides it).
const showNote = (text) => Object.assign($('alert'), {textContent: text, hidden: !text});

// The prefilter's shader, for roughness above 0 (the first frame fetched it only if it was glossy),
// and the shader files as they are, comments and all, for the listings: the GLSL and, beside it,
// the WGSL of the WebGPU twin (the one WebGPU compiled, if it did).
async function fetchSources() {
  const {SITE: {prefilter, wgsl}, fetchText} = page;
  if (BACKEND === 'webgl2' && !page.prefilterGiven) fetchText(prefilter).then(({path, text}) => page.invoke('envmap_prefilter', path, text));
  const listings = await Promise.all([page.wholeShaders().catch(() => []),  // web/main.js has them already
                                      page.gpuShader() ?? fetchText(wgsl).catch(() => null)]);
  showSources(listings.flat().filter(Boolean));
}

// The moon of the section on near things: beside the mirror, in its reflection from the page's eye
// (1.6, 0.9, 2.2); its orbit passes the eye's 0.67 away at the closest.
const MOON = '2.4,0.3,0.4,0.45';
// What each choice of faces a frame costs in this browser: the frame without a moon, then with it
// at 1, 2, 3 and 6 faces a frame, each the median of 15 frames drawn and waited for (the animation
// paused meanwhile; the view as it was afterwards).
async function measureMoon() {
  const button = $('measure-moon'), out = $('moon-cost'), animating = W.envmap_animating();
  button.disabled = true;
  W.envmap_set_animate(0);
  try {
    await showMoon();
    const time = async () => {
      const times = [];
      for (let i = 0; i < 15; ++i) {
        const t0 = performance.now();
        await window.envmap.drawNow();
        times.push(performance.now() - t0);
      }
      return times.sort((a, b) => a - b)[7];
    };
    const rows = [];
    for (const faces of [1, 2, 3, 6]) {
      out.textContent = `Measuring ${faces} face${faces > 1 ? 's' : ''} a frame…`;
      change('dynamic-faces-per-frame', faces);
      rows.push(`${faces}: ${(await time()).toFixed(1)} ms`);
    }
    change('moon', 'off');
    const none = await time();
    out.textContent = `A frame here, the median of 15: without the moon ${none.toFixed(1)} ms; with it, by faces ` +
                      `a frame, ${rows.join(', ')}.`;
  } finally {
    change('moon', MOON);
    change('dynamic-faces-per-frame', $('moon-faces').value);
    W.envmap_set_animate(animating);
    button.disabled = false;
    showReferenceView();
  }
}
// The moon in the mirror of part 3, in the sky (the moon needs a cube map at infinity), its faces a
// frame as the menu says.
async function showMoon() {
  if ($('cubemap').value === page.SITE.room) {
    $('cubemap').value = page.SITE.cubemap;
    await switchCubeMap(page.SITE.cubemap).catch((error) => fail(error.message));
  }
  setPart(3);
  change('room', 'off');
  change('moon', MOON);
  change('dynamic-faces-per-frame', $('moon-faces').value);
  showReferenceView();
}

// For tests, benches and bug reports (web/main.js's window.envmap), of the shell's `W`, `gl` and
// `gpu` (web/webgpu.js's page, or null): draws the current frame and resolves once the GPU is done.
export async function drawNow({W, gl, gpu}) {
  if (gpu) return gpu.drawNow();
  W.envmap_snapshot(0) && gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

// The current frame, read back from GL or WebGPU, as a PNG data URL (null before it can be drawn).
// A still: every face of the moon's dynamic map is drawn for it.
export async function snapshot({W, gl, gpu}) {
  if (gpu) {
    const pixels = await gpu.snapshot();
    return pixels && pictureUrl(pixels);
  }
  if (!W.envmap_snapshot(1)) return null;
  const width = W.envmap_width(), height = W.envmap_height(), row = width * 4;
  const read = new Uint8Array(row * height);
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

export async function start(shell) {
  // The look of what this module (and web/check.js) makes: web/later.css, before any of it is made.
  document.head.append(Object.assign(document.createElement('link'), {rel: 'stylesheet', href: 'later.css'}));
  await addPartSix();
  page = shell;
  ({W, call, fail, offerWebGL2, environment, hooks, BACKEND, canvas} = shell);
  const cubemap = shell.cubemap, select = $('cubemap');
  select.add(new Option('A room (box projected)', shell.SITE.room));
  if (![...select.options].some((o) => o.value === cubemap)) select.add(new Option(cubemap, cubemap));
  select.value = cubemap;
  setPart(W.envmap_part());
  setSubdivisions(W.envmap_subdivisions());
  showSurface();
  showTone();
  $('animate').checked = !!W.envmap_animating();
  wireControls();
  wireCheck();
  wireDownload();
  showReferenceView();
  hooks.environment = showEnvironment;
  if (shell.kept().faces) showEnvironment(shell.kept().faces);
  // Six decoded faces ({url, width, height, hdr, pixels}, as web/environment.js gives them) as the
  // environment, as a dropped file would be: bench/lighting.mjs times part 6's set-up with it.
  window.envmap.useFaces = (faces) => switchCubeMap(async () => faces);
  showBackendSwitch();
  fetchSources().catch((error) => console.error(`envmap: ${error.message}`));
  body.dataset.controls = 'ready';
}
