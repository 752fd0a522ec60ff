// The shader editor of the course page: CodeMirror 6 (npm, bundled into the site's editor.js at
// build time by web/bundle-editor.mjs), loaded only when a reader presses "Edit". It knows nothing
// of WebGL, WebGPU or the wasm: controls.js gives it the text (GLSL or WGSL) and a function that
// builds it, and it shows where the build failed.
import {EditorView, minimalSetup} from 'codemirror';
import {cpp} from '@codemirror/lang-cpp';
import {bracketMatching, indentOnInput} from '@codemirror/language';
import {EditorState, StateEffect, StateField} from '@codemirror/state';
import {Decoration, GutterMarker, gutter, highlightActiveLine, highlightActiveLineGutter, lineNumbers} from '@codemirror/view';

import {heatKey} from './check.js';

// The lines the compiler's log blames, each with its message and column (0 where the log gives
// none): GLSL's "ERROR: 0:23: 'x' : undeclared identifier" (ANGLE, Mesa) and "0(23) : error" (other
// drivers), WGSL's "shaders/envmap.wgsl:23:14: message" (web/webgpu.js, from getCompilationInfo).
// Line numbers are those of the file as shown: the GL renderer adds its #define after #version
// together with a #line directive.
export function errorLines(log) {
  const lines = new Map();
  for (const row of log.split('\n')) {
    const wgsl = /^[^\s:]+\.wgsl:(\d+):(\d+): (.*)/.exec(row);
    const found = wgsl || /(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)/.exec(row) ||
                  /\d+\((\d+)\)\s*:\s*(?:error|warning)\s*\w*:?\s*(.*)/i.exec(row);
    const line = Number(found?.[1]);
    if (found && !lines.has(line)) lines.set(line, {message: (wgsl ? found[3] : found[2]).trim(), column: wgsl ? Number(found[2]) : 0});
  }
  return lines;
}

// Loops a shader may not leave: a `while`, a `do` (GLSL), a `loop` (WGSL), or a `for` whose
// condition does not compare the loop variable with a number (64, 64u, 64.0). A loop that never
// ends can hang the browser's GPU process.
export function unboundedLoops(text) {
  const found = [];
  text.split('\n').forEach((line, i) => {
    const code = line.replace(/\/\/.*$/, '');
    if (/\b(while|do|loop)\b/.test(code)) found.push(i + 1);
    const loop = /\bfor\s*\(([^;]*);([^;]*);/.exec(code);
    if (loop && !/^\s*\w+\s*(<|<=|>|>=|!=)\s*[-+]?\d+(\.\d*)?[uif]?\s*$/.test(loop[2])) found.push(i + 1);
  });
  return found;
}

// The line where a syntax error's cause usually is: the last line of code before `line`, where a
// missing ';' leaves the compiler to complain on the next one. Blank lines, comments, preprocessor
// lines and the blocks of other parts than `part` (between their markers: the compiler never saw
// another MODE's lines) are skipped.
export function lineBefore(text, line, part) {
  const lines = text.split('\n');
  for (let i = line - 2; i >= 0; --i) {
    const other = /^\s*\/\/ end of part (\d)$/.exec(lines[i]);
    if (other && other[1] !== String(part)) {
      const begin = new RegExp(`^\\s*// part ${other[1]}:`);
      while (i > 0 && !begin.test(lines[i])) --i;
      continue;
    }
    const code = lines[i].replace(/\/\/.*$/, '').trim();
    if (code && !code.startsWith('#')) return i + 1;
  }
  return 0;
}

// The lines of part `part`'s blocks in a shader: between its "// part N: ..." and "// end of part N"
// markers (the shaders' own; the listings mark the same lines).
export function partLines(text, part) {
  const lines = [];
  let inside = false;
  text.split('\n').forEach((line, i) => {
    if (new RegExp(`^\\s*// part ${part}:`).test(line)) inside = true;
    if (inside) lines.push(i + 1);
    if (new RegExp(`^\\s*// end of part ${part}$`).test(line)) inside = false;
  });
  return lines;
}

const setErrors = StateEffect.define();
class ErrorMarker extends GutterMarker {
  constructor(message) {
    super();
    this.message = message;
  }
  toDOM() {
    const mark = document.createElement('span');
    mark.className = 'cm-error-marker';
    mark.textContent = '●';
    mark.title = this.message;
    return mark;
  }
}
// The failing lines: a marker in the gutter (the message as its tooltip) and the line tinted.
const errorsField = StateField.define({
  create: () => new Map(),
  update(value, transaction) {
    for (const effect of transaction.effects) if (effect.is(setErrors)) value = effect.value;
    return transaction.docChanged && !transaction.effects.length ? new Map() : value;
  },
  provide: (field) => EditorView.decorations.from(field, (errors) => {
    return (view) => {
      const ranges = [];
      for (const [line, {column}] of [...errors].sort(([a], [b]) => a - b)) {
        if (line < 1 || line > view.state.doc.lines) continue;
        const {from, to} = view.state.doc.line(line);
        ranges.push(Decoration.line({class: 'cm-error-line'}).range(from));
        // The column the compiler names (WGSL's): the character there underlined.
        if (column >= 1 && from + column - 1 < to) ranges.push(Decoration.mark({class: 'cm-error-at'}).range(from + column - 1, from + column));
      }
      return Decoration.set(ranges, true);
    };
  }),
});
const errorGutter = gutter({
  class: 'cm-error-gutter',
  lineMarker(view, line) {
    const errors = view.state.field(errorsField);
    const number = view.state.doc.lineAt(line.from).number;
    return errors.has(number) ? new ErrorMarker(errors.get(number).message) : null;
  },
  lineMarkerChange: (update) => update.transactions.some((t) => t.effects.some((e) => e.is(setErrors))),
});

// The part's own lines, tinted as the listing marks them.
const partField = StateField.define({
  create: () => [],
  update: (value) => value,
  provide: (field) => EditorView.decorations.from(field, (lines) => (view) =>
    Decoration.set(lines.filter((line) => line <= view.state.doc.lines)
      .map((line) => Decoration.line({class: 'cm-part-line'}).range(view.state.doc.line(line).from)))),
});

// An editor in `parent` with `text`; onEdit(text) after each change, debounced by `delay` ms, and
// onPending() at once. `marked`: the lines to tint (the part's own), the first of them scrolled to.
export function createEditor(parent, text, onEdit, onPending, delay = 400, marked = []) {
  let timer = 0;
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: text,
      extensions: [
        // What an editor for a student needs: line numbers, undo, colouring, brackets; no completion.
        minimalSetup, lineNumbers(), highlightActiveLine(), highlightActiveLineGutter(), bracketMatching(),
        indentOnInput(), cpp(), errorsField, errorGutter, partField.init(() => marked),
        EditorView.updateListener.of((update) => {
          if (!update.docChanged) return;
          onPending();
          clearTimeout(timer);
          timer = setTimeout(() => onEdit(view.state.doc.toString()), delay);
        }),
      ],
    }),
  });
  if (marked.length) view.dispatch({effects: EditorView.scrollIntoView(view.state.doc.line(marked[0]).from, {y: 'start', yMargin: 40})});
  return {
    view,
    text: () => view.state.doc.toString(),
    setText(next) {
      view.dispatch({changes: {from: 0, to: view.state.doc.length, insert: next}});
    },
    // Marks the lines of a driver's log (a Map from errorLines), scrolls the first of them into
    // sight (the editor shows 70% of the window's height; the error may be further down), and
    // returns how many it marked.
    showErrors(errors) {
      const lines = [...errors.keys()].filter((line) => line >= 1 && line <= view.state.doc.lines);
      const first = lines.length ? view.state.doc.line(Math.min(...lines)).from : null;
      view.dispatch({effects: first === null ? setErrors.of(errors)
                                             : [setErrors.of(errors), EditorView.scrollIntoView(first, {y: 'center'})]});
      return errors.size;
    },
    destroy: () => view.destroy(),
  };
}

// The editor's own look, added to the page with the editor (style.css stays what the first frame needs).
const STYLE = `
.editor { margin: 6px 0 0; border: 1px solid var(--line); border-radius: 8px; overflow: hidden; background: var(--card); }
.editor-bar { display: flex; flex-wrap: wrap; gap: 6px; padding: 6px; border-bottom: 1px solid var(--line); }
.editor-status, .editor-warning { margin: 0; padding: 4px 10px; font-size: 0.88rem; color: var(--muted); }
.editor-progress { margin: 0; padding: 6px 10px 0; font-size: 0.93rem; font-weight: 600; }
.editor-status.error, .editor-warning { color: #b3261e; }
.editor-host .cm-editor { max-height: 70vh; font-size: 0.85rem; }
.editor-host .cm-scroller { font-family: ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; }
.editor-compare { display: flex; gap: 10px; align-items: center; padding: 6px 10px; border-bottom: 1px solid var(--line); }
.editor-compare[hidden] { display: none; }
.editor-compare canvas { width: 128px; height: auto; border-radius: 4px; }
.editor-compare p { margin: 0; font-size: 0.88rem; }
.cm-error-line { background: rgba(220, 40, 30, 0.14); }
.cm-error-at { text-decoration: underline wavy #d93025; text-decoration-skip-ink: none; }
.cm-part-line { background: var(--accent-soft); }
/* While a shader is edited on a narrow screen the picture is far above the editor: a small copy of
   it stays in the corner (the canvas itself, so it shows every build). */
@media (max-width: 959px) {
  body.editing .stage { position: fixed; right: 10px; bottom: 10px; width: min(40vw, 220px); z-index: 10;
    box-shadow: 0 4px 18px rgb(0 0 0 / 35%); border: 2px solid var(--card); }
  body.editing .stage #view { width: 100% !important; height: auto !important; }
}
.cm-error-gutter .cm-gutterElement { padding: 0 2px; color: #d93025; cursor: help; }
`;
let styled = false;
function addStyle() {
  if (styled) return;
  styled = true;
  document.head.append(Object.assign(document.createElement('style'), {textContent: STYLE}));
}

// Turns one part's fragment-shader listing into an editor with a toolbar. `page` is main.js's side:
//   page.build(text) -> '' or the compiler's log, or a promise of it (the last good program keeps drawing on an error)
//   page.reset()     -> back to the file's own program
//   page.alert(text) -> the page's alert over the picture ('' hides it)
//   page.store(text) -> keeps the edits in this browser (null forgets them)
//   page.compare()   -> a promise of {line, heat: ImageData, hint, matches} of this view against the reference
//                       (where it differs, the line names the likely mistake and `hint` says where to look), or {error}
// `text` is what the editor starts with (the file, or the stored edits the reader asked back);
// `part` the part whose lines it opens at, tinted. `lab`: "Try it yourself", a starting shader whose
// every build is checked against the reference at once (✔ or ✘, the likely mistake and where to
// look); page.checked(matches) records the result (null: none yet) and gives the progress line.
export function openEditor({listing, path, original, text, page, part, lab = false}) {
  addStyle();
  document.body.classList.add('editing');
  const box = document.createElement('div');
  box.className = 'editor';
  const bar = document.createElement('div');
  bar.className = 'editor-bar';
  const button = (label, onClick) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.addEventListener('click', onClick);
    bar.append(b);
    return b;
  };
  const status = document.createElement('p');
  status.className = 'editor-status';
  status.setAttribute('role', 'status');
  const warning = document.createElement('p');
  warning.className = 'editor-warning';
  warning.hidden = true;
  const host = document.createElement('div');
  host.className = 'editor-host';

  const wgsl = path.endsWith('.wgsl');
  let building = 0;
  const build = async (source) => {
    page.store(source === original ? null : source);
    const loops = unboundedLoops(source);
    warning.hidden = !loops.length;
    warning.textContent = loops.length ? `Line ${loops.join(', ')}: a loop without a constant bound. A loop that ` +
      `never ends can freeze this tab; give it a fixed number of steps (${wgsl ? 'for (var k = 0u; k < 64u; k++)' : 'for (int k = 0; k < 64; ++k)'}).` : '';
    const mine = ++building;
    const log = await page.build(source);
    if (mine !== building) return false;  // a newer edit's build has started
    const errors = errorLines(log);
    const marked = editor.showErrors(errors);
    // A syntax error is often the line before's: a missing ';' is reported where the next line starts.
    const [first, {message} = {}] = [...errors][0] ?? [];
    const before = first && /syntax error|expected ';'/i.test(message) ? lineBefore(source, first, part) : 0;
    const at = (line) => (errors.get(line).column ? `${line}:${errors.get(line).column}` : line);
    status.textContent = log ? `Not built${marked ? ` (line ${[...errors.keys()].map(at).join(', ')})` : ''}: ` +
      (before ? `the cause may be on line ${before}, the last line of code before it (a missing ; shows on the next line). ` : '') +
      'The last program that built keeps drawing.' : 'Built: the picture shows your program.';
    status.className = log ? 'editor-status error' : 'editor-status';
    built = !log;
    if (!built) result.hidden = true;  // a comparison of the last program that built is stale
    page.alert(log);
    afterBuild();
    return !log;
  };
  let built = true, afterBuild = () => {};
  const editor = createEditor(host, text, build, () => {
    status.textContent = 'Editing…';
    status.className = 'editor-status';
    result.hidden = true;  // the comparison was of the text before this edit
  }, 400, partLines(original, part));
  button('Reset', () => {
    editor.setText(original);
    page.store(null);
    editor.showErrors(new Map());
    if (lab) return build(original);  // the starting shader again
    page.reset();
    page.alert('');
    built = true;
    result.hidden = true;
    status.textContent = 'Back to the original file.';
    status.className = 'editor-status';
  });
  button('Download', () => {
    const link = document.createElement('a');
    link.href = URL.createObjectURL(new Blob([editor.text()], {type: 'text/plain'}));
    link.download = path.split('/').pop();
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  });
  const result = document.createElement('div');
  result.className = 'editor-compare';
  result.hidden = true;
  const heat = document.createElement('canvas');
  const line = document.createElement('p');
  const words = document.createElement('div');
  words.append(line, heatKey());
  result.append(heat, words);
  // The comparison with the reference; in the lab, the checkpoint after every build: ✔ or ✘.
  let comparing = 0;
  const compare = async () => {
    result.hidden = false;
    if (!built) {  // not the last program that built, in silence: the reader's text is what they see
      heat.hidden = true;
      line.textContent = 'Not compared: your program does not build. Fix the marked line first ' +
        '(the picture still shows the last program that built).';
      return;
    }
    const mine = ++comparing;
    line.textContent = 'Comparing…';
    const {error, heat: picture, line: text, hint, matches} = await page.compare().catch((failure) => ({error: failure.message}));
    if (mine !== comparing) return;  // a newer build's checkpoint is on its way
    line.textContent = error || (lab ? `${matches ? '✔' : '✘'} ${text}` : text);
    if (hint && !error) line.append(document.createElement('br'), `Where to look: ${hint}`);
    heat.hidden = !!error;
    if (error) return;
    if (lab) progress.textContent = page.checked(matches);
    heat.width = picture.width;
    heat.height = picture.height;
    heat.getContext('2d').putImageData(picture, 0, 0);
  };
  button(lab ? 'Check now' : 'Compare with the reference', compare);
  const progress = document.createElement('p');
  progress.className = 'editor-progress';
  progress.hidden = !lab;
  if (lab) progress.textContent = page.checked(null);
  afterBuild = () => lab && built && compare();
  box.append(bar, progress, warning, status, result, host);
  listing.replaceWith(box);
  if (lab || text !== original) build(text);  // the lab draws the student's program from the start
  return editor;
}
