// Puts one page file into the site, as small as it can go and still be read (web/ keeps the
// sources as they are):
//   js    minified by esbuild (npm ci; pinned in package-lock.json): names, comments and spaces go,
//         strings and messages stay as written; given NAMES (split.mjs's names.json), the wasm's
//         imports and exports get their short names (web/names.mjs);
//   css   minified by esbuild;
//   glsl  the first frame's copy of a shader (shaders/first/): comments and indentation out, every
//         line kept, so that the driver's line numbers are the file's (the listings show the file);
//         given MODES (a file that lists MODE values, from site_constants --first-modes PART), only
//         the code of those MODEs of envmap.frag stays (shaders/first/PART/: a part's first frame);
//         further shaders after MODES go into the same file after the first, each from its own
//         #version line (shaders/first/PART/envmap.glsl: both stages in one file, one request and one
//         gzip stream; web/main.js cuts it at the second #version);
//   html  index.html with the core's constants (src/web/site_constants.cpp's JSON) written in.
//   node web/assemble.mjs KIND IN OUT [CONSTANTS.json | MODES [IN...] | NAMES.json]
import {mkdirSync, readFileSync, writeFileSync} from 'node:fs';
import {createRequire} from 'node:module';
import path from 'node:path';

import {readNames, renameScript} from './names.mjs';

const [kind, input, output, constants, ...more] = process.argv.slice(2);
const source = readFileSync(input, 'utf8');

function esbuild() {
  try {
    return createRequire(import.meta.url)('esbuild');
  } catch {
    console.error(`web/assemble.mjs: ${input}: esbuild is not installed: run \`npm ci\` in the project folder ` +
                  '(scripts/run and scripts/test do it)');
    process.exit(1);
  }
}

// Comments out of GLSL, the line count kept: a block comment leaves its newlines behind.
function stripGlsl(text) {
  const out = text.replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (comment) => comment.replace(/[^\n]/g, ''));
  return out.split('\n').map((line) => line.trim().replace(/\s+/g, ' ')).join('\n').replace(/\n+$/, '\n');
}

// The lines inside the branches of `#if MODE == MODE_X` blocks (and their #elif and #else) that none
// of `modes` takes blanked, the line count kept. The directives of the branches that stay stay: each
// program is built with one MODE, and the driver still picks its branch (the first of them an #if);
// a block none of whose branches stays goes whole, and so do the MODE_X names no directive tests
// any more, the #error for a MODE left undefined (the renderer defines it for every program) and
// the box room's code (#ifdef ROOM: a frame with --room builds from the files themselves).
// Other conditions stay as they are; one that names MODE in any other way fails the build.
function keepModes(text, modes, file) {
  const lines = keepBranches(text, modes, file);
  for (const {branches} of lines.blocks) {
    const kept = branches.filter((branch) => branch.on);
    const unconditional = kept.length === 1 && kept[0].word === 'else';  // every mode here takes it
    for (const branch of branches) if (!branch.on || unconditional) lines[branch.at] = '';
    if (kept.length && !unconditional) lines[kept[0].at] = lines[kept[0].at].replace(/^#elif\b/, '#if');
    else lines[branches.end] = '';
  }
  const room = lines.findIndex((line) => line === '#ifdef ROOM');
  for (let at = room; at >= 0 && at < lines.length; at = lines.indexOf('#ifdef ROOM', at + 1)) {
    const end = lines.indexOf('#endif', at);
    for (let k = at; k <= end; ++k) lines[k] = '';
  }
  const tested = new Set(lines.filter((line) => /^#(el)?if\b/.test(line)).flatMap((line) => line.match(/MODE_\w+/g) ?? []));
  return lines.map((line) => {
    const define = /^#define (MODE_\w+) /.exec(line);
    return line.startsWith('#error MODE') || (define && !tested.has(define[1])) ? '' : line;
  }).join('\n');
}
function keepBranches(text, modes, file) {
  const values = new Map([...text.matchAll(/^#define (MODE_\w+) (\d+)$/gm)].map(([, name, value]) => [name, Number(value)]));
  const open = [];  // per #if: {mode: whether it is a MODE test, on: this branch kept, named: the MODEs tested so far}
  const on = () => open.every((block) => block.on);
  // The MODE values a condition "MODE == MODE_X" (or "MODE == MODE_X || MODE == MODE_Y ...") takes.
  const test = (condition, line) => {
    const names = condition.trim().split(/\s*\|\|\s*/).map((term) => /^MODE == (MODE_\w+)$/.exec(term)?.[1]);
    if (!names.every((name) => values.has(name))) {
      if (/\bMODE\b/.test(condition)) throw new Error(`${file}:${line}: #if on MODE other than "MODE == MODE_X": ${condition}`);
      return null;
    }
    return names.map((name) => values.get(name));
  };
  const blocks = [];  // the MODE tests: the lines of their directives, and whether a branch stays
  const lines = text.split('\n').map((line, i) => {
    const directive = /^#(if|ifdef|ifndef|elif|else|endif)\b(.*)$/.exec(line);
    if (!directive) return on() ? line : '';
    const [, word, rest] = directive;
    if (word === 'if' || word === 'ifdef' || word === 'ifndef') {
      const tested = word === 'if' ? test(rest, i + 1) : null;
      const shown = on();
      const block = tested === null ? {mode: false, on: true} : {mode: true, on: modes.some((m) => tested.includes(m)), named: tested};
      if (block.mode) blocks.push(block), block.branches = [{word, at: i, on: block.on}];
      open.push(block);
      return shown ? line : '';
    }
    const block = open[open.length - 1];
    if (!block) throw new Error(`${file}:${i + 1}: #${word} without #if`);
    const around = open.slice(0, -1).every((b) => b.on);  // the directive stays where the blocks around it do
    if (!block.mode) {
      if (word === 'endif') open.pop();
      else if (word === 'elif' && test(rest, i + 1) !== null) throw new Error(`${file}:${i + 1}: #elif on MODE after another test`);
      return around ? line : '';
    }
    if (word === 'endif') {
      open.pop();
      block.branches.end = i;
      return around ? line : '';
    }
    if (word === 'else') block.on = modes.some((mode) => !block.named.includes(mode));
    else {
      const tested = test(rest, i + 1);
      if (tested === null) throw new Error(`${file}:${i + 1}: #elif of a MODE test on something else: ${rest}`);
      block.on = modes.some((m) => tested.includes(m) && !block.named.includes(m));
      block.named.push(...tested);
    }
    block.branches.push({word, at: i, on: block.on});
    return around ? line : '';
  });
  lines.blocks = blocks;
  return lines;
}

let result;
if (kind === 'js' || kind === 'css') {
  const text = kind === 'js' && constants ? renameScript(source, readNames(constants)) : source;
  result = esbuild().transformSync(text, {loader: kind, minify: true, legalComments: 'none', sourcefile: input}).code;
} else if (kind === 'glsl') {
  const modes = constants && readFileSync(constants, 'utf8').trim().split(/\s+/).slice(1).map(Number);
  const copy = (file) => {
    const text = stripGlsl(readFileSync(file, 'utf8'));
    return modes ? keepModes(text, modes, file) : text;
  };
  result = [input, ...more].map(copy).join('');
} else if (kind === 'html') {
  const json = readFileSync(constants, 'utf8').trim();
  JSON.parse(json);  // fails the build on a malformed one
  if (!source.includes('@CORE_CONSTANTS@')) throw new Error(`${input}: no @CORE_CONSTANTS@ to fill in`);
  result = source.replace('@CORE_CONSTANTS@', json);
} else {
  console.error(`web/assemble.mjs: unknown kind ${kind} (js, css, glsl or html)`);
  process.exit(2);
}
mkdirSync(path.dirname(output), {recursive: true});
writeFileSync(output, result);
