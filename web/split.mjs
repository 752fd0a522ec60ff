// Splits the page's wasm in two with Binaryen's wasm-split: envmap.wasm keeps what the first frame
// runs, and envmap-later.wasm takes the functions listed in web/later-functions.txt (those that
// no first frame of the page ran; `node bench/floor.mjs --write` makes the list again). web/main.js
// loads the second module after the first frame, or the moment a moved function is first called.
// Neither output keeps the functions' names (the input has them, from --profiling-funcs).
//
// wasm-split leaves all of the data (every string) in the first module. So after it, the text
// that only the second module's functions use (most of the messages) moves there too
// (moveLaterText): zeros in envmap.wasm, and an active data segment of envmap-later.wasm that
// writes the same bytes at the same addresses when it is instantiated, before any of its
// functions can run.
//
// wasm-split has envmap-later.wasm call envmap.wasm's functions through exports, which cost the
// first frame. Instead it gets copies of its own of the small ones (copyIntoLater), imports those
// that envmap.wasm imports from the glue from the glue too, and calls the rest by their places in
// the table (callsThroughTable). And envmap.wasm's data becomes one segment (oneDataSegment).
//
// Last, both modules' imports and exports get the short names of web/names.mjs, and NAMES.json
// keeps the table, for the scripts (web/assemble.mjs) and bench/floor.mjs.
//   node web/split.mjs WASM-SPLIT IN.wasm LIST OUT.wasm LATER.wasm NAMES.json
import {execFileSync, spawnSync} from 'node:child_process';
import {mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import {exportsOf, importsOf, nameBytes, pageNames, renameModule, sections, uleb, ulebBytes} from './names.mjs';

const [wasmSplit, input, listFile, first, later, namesFile] = process.argv.slice(2);
if (!namesFile) {
  console.error('usage: node web/split.mjs WASM-SPLIT IN.wasm LIST OUT.wasm LATER.wasm NAMES.json');
  process.exit(2);
}
// One name per line, as the names section writes it (wasm-split's escapes: \28 for "(");
// lines starting with # are comments.
const names = readFileSync(listFile, 'utf8').split('\n').filter((line) => line && !line.startsWith('#'));
const scratch = mkdtempSync(path.join(os.tmpdir(), 'envmap-split-'));
try {
  const list = path.join(scratch, 'later.txt');
  writeFileSync(list, names.join('\n') + '\n');
  const run = spawnSync(wasmSplit, ['--enable-mutable-globals', input, `--split-funcs=@${list}`, '-o1', first, '-o2', later],
                        {encoding: 'utf8'});
  if (run.status !== 0) {
    console.error(`web/split.mjs: ${wasmSplit} failed (${run.error?.message ?? `exit ${run.status}`}):\n${run.stderr}`);
    process.exit(1);
  }
  // wasm-split warns of each listed name that the module does not have.
  const missing = (`${run.stdout}${run.stderr}`.match(/does not exist/g) || []).length;
  // A function renamed or gone since the list was made stays in the first module: the page works,
  // and tests/web/budget.test.mjs counts the bytes.
  if (missing)
    console.log(`web/split.mjs: ${missing} of the ${names.length} names in ${path.basename(listFile)} are not in ` +
                `${path.basename(input)}; they stay in ${path.basename(first)} (node bench/floor.mjs --write lists them again)`);
  const moved = moveLaterText(path.join(path.dirname(wasmSplit), 'wasm-dis'), input, first, later);
  const copied = copyIntoLater(path.dirname(wasmSplit), first, later);
  const slots = callsThroughTable(input, first, later);
  oneDataSegment(first);
  if (process.env.ENVMAP_SPLIT_VERBOSE) {
    console.log(`web/split.mjs: ${moved} bytes of text moved to ${path.basename(later)}; ${copied} functions ` +
                `copied into it; ${slots} of ${path.basename(first)}'s functions put in the table for it`);
  }
  const short = pageNames(readFileSync(first));
  for (const file of [first, later]) writeFileSync(file, renameModule(readFileSync(file), short));
  writeFileSync(namesFile, JSON.stringify(short, null, 1) + '\n');
} finally {
  rmSync(scratch, {recursive: true, force: true});
}

function sleb32(bytes, at) {
  let value = 0, shift = 0, byte;
  do {
    byte = bytes[at++];
    value |= (byte & 0x7f) << shift;
    shift += 7;
  } while (byte & 0x80);
  if (shift < 32 && byte & 0x40) value |= -1 << shift;
  return [value, at];
}
function slebBytes(value) {
  const out = [];
  for (;;) {
    const byte = value & 0x7f;
    value >>= 7;
    if ((value === 0 && !(byte & 0x40)) || (value === -1 && byte & 0x40)) return out.push(byte), out;
    out.push(byte | 0x80);
  }
}

// A module with the bodies of some of its sections replaced ({id: bytes}).
function withSections(bytes, bodies) {
  const parts = [bytes.subarray(0, 8)];
  for (const {id, header, start, end} of sections(bytes)) {
    if (!bodies[id]) parts.push(bytes.subarray(header, end));
    else parts.push(Buffer.from([id, ...ulebBytes(bodies[id].length)]), Buffer.from(bodies[id]));
  }
  return Buffer.concat(parts);
}
// A table's or memory's limits at `at`: [min, max or undefined, at after them].
function limits(bytes, at) {
  const flags = bytes[at++];
  let min, max;
  [min, at] = uleb(bytes, at);
  if (flags & 1) [max, at] = uleb(bytes, at);
  return [min, max, at];
}
function limitsBytes(min, max) {
  return max === undefined ? [0, ...ulebBytes(min)] : [1, ...ulebBytes(min), ...ulebBytes(max)];
}

// The top-level forms of a module's text (wasm-dis's): each "(...)" inside "(module ...)".
function topForms(text) {
  const forms = [];
  let depth = 0, start = -1;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (c === '"') {
      for (++i; text[i] !== '"'; ++i) if (text[i] === '\\') ++i;
    } else if (c === ';' && text[i + 1] === ';') {
      while (i < text.length && text[i] !== '\n') ++i;
    } else if (c === '(') {
      if (depth++ === 1) start = i;
    } else if (c === ')' && --depth === 1) {
      forms.push(text.slice(start, i + 1));
    }
  }
  return forms;
}

// The functions of envmap.wasm that envmap-later.wasm calls get a copy of their own in
// envmap-later.wasm, where they then need no slot in the table (callsThroughTable: 1.6 B of the
// first frame's gzip each), if they are small: the function and all that it calls in envmap.wasm,
// together, at most `limit` characters of wasm-dis's text. A copy is the same code on the same
// memory, stack pointer and table, so it does what the first module's function does (its static
// data is in the memory they share). Edited as wasm-dis's text and put back together by wasm-as,
// both Binaryen's. Returns how many functions were given a copy.
// Measured as this was written (envmap.wasm's gzip; envmap-later.wasm's size): no copies 19,545 B, 170 slots;
// limit 1000: 19,420 B, 104 slots; 2000: 19,389 B, 86; 4000: 19,354 B, 68; 8000: 19,303 B, 42 slots,
// envmap-later.wasm 55.0 -> 61.7 KB; 20000: 19,297 B, 38 slots, 63.8 KB.
function copyIntoLater(binaryen, firstFile, laterFile, limit = 8000) {
  const tool = (name, args) => execFileSync(path.join(binaryen, name), ['--enable-mutable-globals', ...args],
                                            {encoding: 'utf8', maxBuffer: 1 << 28});
  const first = topForms(tool('wasm-dis', [firstFile])), later = topForms(tool('wasm-dis', [laterFile]));
  const nameOf = (form) => /^\((?:func|type|global) (\$[^\s()]+)/.exec(form)?.[1];
  const functions = new Map(first.filter((f) => f.startsWith('(func ')).map((f) => [nameOf(f), f]));
  const imported = new Map();  // the first module's imported functions: name -> [module, field, signature]
  for (const form of first) {
    const m = /^\(import "([^"]*)" "([^"]*)" \(func (\$[^\s()]+)(.*)\)\)$/s.exec(form);
    if (m) imported.set(m[3], [m[1], m[2], m[4]]);
  }
  const exportedAs = new Map();  // "func a" / "global global" -> the first module's name
  for (const form of first) {
    const m = /^\(export "([^"]*)" \((func|global) (\$[^\s()]+)\)\)$/.exec(form);
    if (m) exportedAs.set(`${m[2]} ${m[1]}`, m[3]);
  }
  const types = new Map(first.filter((f) => f.startsWith('(type ')).map((f) => [nameOf(f), f]));
  // What envmap-later.wasm has: its imports of the first module's functions and globals, of the
  // glue's functions, and its types.
  const fromFirst = [], globals = new Map(), glue = new Map();
  for (const form of later) {
    const m = /^\(import "([^"]*)" "([^"]*)" \((func|global) (\$[^\s()]+)/.exec(form);
    if (!m) continue;
    if (m[1] === 'primary' && m[3] === 'func') fromFirst.push({form, name: m[4], target: exportedAs.get(`func ${m[2]}`)});
    else if (m[1] === 'primary') globals.set(exportedAs.get(`global ${m[2]}`), m[4]);
    else glue.set(`${m[1]} ${m[2]}`, m[4]);
  }
  const laterTypes = new Set(later.filter((f) => f.startsWith('(type ')).map(nameOf));
  // The one table: the first module's, and the second's import of it.
  const table = /^\(table (\$[^\s()]+)/.exec(first.find((f) => f.startsWith('(table ')))[1];
  const laterTable = /\(table (\$[^\s()]+)/.exec(later.find((f) => /^\(import [^(]*\(table /.test(f)))[1];
  const callees = (name) => [...functions.get(name).matchAll(/\(call (\$[^\s()]+)/g)].map((m) => m[1]);
  // The functions of the first module that `name` calls, and they call, and so on, with it.
  const reach = (name) => {
    const seen = new Set([name]);
    for (const todo = [name]; todo.length;)
      for (const callee of callees(todo.pop())) if (functions.has(callee) && !seen.has(callee)) seen.add(callee), todo.push(callee);
    return seen;
  };
  // A function can be copied if all it reaches is small, uses no global that the second module
  // does not import (only the stack pointer, in practice), none of the data by segment, and calls
  // none of wasm-split's placeholders (a call into the second module itself, by the glue).
  // Returns what it reaches, or null.
  const copyable = (name) => {
    if (!functions.has(name)) return null;
    const all = [...reach(name)];
    const text = all.map((f) => functions.get(f)).join('');
    const fits = text.length <= limit && !/\((memory\.init|data\.drop|ref\.func|table\.)/.test(text) &&
      [...text.matchAll(/\(global\.[gs]et (\$[^\s()]+)/g)].every((m) => globals.has(m[1])) &&
      all.flatMap(callees).every((callee) => functions.has(callee) || imported.get(callee)?.[0] !== 'placeholder');
    return fits ? all : null;
  };
  const copies = new Set();
  const replaced = new Map();  // the second module's import -> its copy's name
  for (const {name, target} of fromFirst) {
    const all = copyable(target);
    if (!all) continue;
    for (const f of all) copies.add(f);
    replaced.set(name, `$copy${target}`);
  }
  if (!replaced.size) return 0;
  // The copies, with their calls of each other, of the glue and of the stack pointer renamed.
  const added = [];
  const glueName = (callee) => {
    const [module, field, signature] = imported.get(callee);
    const key = `${module} ${field}`;
    if (!glue.has(key)) {
      glue.set(key, `$copy${callee}`);
      added.push(`(import "${module}" "${field}" (func $copy${callee}${signature}))`);
    }
    return glue.get(key);
  };
  for (const f of copies) {
    const text = functions.get(f)
      .replace(/^\(func (\$[^\s()]+)/, (_, own) => `(func $copy${own}`)
      .replace(/\(call (\$[^\s()]+)/g, (_, callee) => `(call ${functions.has(callee) ? `$copy${callee}` : glueName(callee)}`)
      .replace(/\(global\.([gs]et) (\$[^\s()]+)/g, (_, op, global) => `(global.${op} ${globals.get(global)}`)
      .replaceAll(`(call_indirect ${table} `, `(call_indirect ${laterTable} `);
    for (const [, type] of text.matchAll(/\(type (\$[^\s()]+)\)/g)) {
      if (!laterTypes.has(type)) laterTypes.add(type), added.unshift(types.get(type));
    }
    added.push(text);
  }
  // The second module: without the imports that have copies, every use of them renamed.
  const kept = later.filter((form) => !fromFirst.some((i) => i.form === form && replaced.has(i.name)));
  const rename = (text) => text.replace(/\$fimport\$\d+(?=[\s()])/g, (name) => replaced.get(name) ?? name);
  const kind = (forms, word) => forms.filter((f) => f.startsWith(`(${word} `));
  const rest = kept.filter((f) => !f.startsWith('(type ') && !f.startsWith('(import '));
  const forms = [...kind(kept, 'type'), ...kind(added, 'type'), ...kind(kept, 'import'), ...kind(added, 'import'),
                 ...rest.map(rename), ...kind(added, 'func')];
  const text = `(module\n${forms.join('\n')}\n)\n`;
  const scratch = `${laterFile}.wat`;
  writeFileSync(scratch, text);
  try {
    tool('wasm-as', [scratch, '-o', laterFile]);
  } finally {
    rmSync(scratch, {force: true});
  }
  return replaced.size;
}

// wasm-split's second module calls the first module's functions through exports that it adds to
// the first (a, b, ...): 208 of them, 0.6 KB of the first frame's gzip, their indices being all
// but incompressible. Those that copyIntoLater left (the large ones) the first module puts in its
// table instead (two bytes each, after the functions of emscripten's element segment), and the
// second imports each one from the glue's `slot` by its place in the table: web/main.js hands it
// table.get(place), which is the first module's function itself, so a call stays a direct call
// from wasm to wasm. The exports that the input had (the page's, the C library's) stay; the others
// go. Returns the number of slots added.
function callsThroughTable(inputFile, firstFile, laterFile) {
  const first = readFileSync(firstFile), later = readFileSync(laterFile);
  const own = new Set(exportsOf(readFileSync(inputFile)).map((e) => e.name));
  const exported = new Map(exportsOf(first).map((e) => [e.name, e]));
  const at = (bytes, id) => sections(bytes).find((s) => s.id === id);
  // The first module's one table, and the functions its element segments (active, at a constant
  // offset, as emscripten writes them) put there.
  const table = at(first, 4);
  if (uleb(first, table.start)[0] !== 1 || first[table.start + 1] !== 0x70) throw new Error(`${firstFile}: not one funcref table`);
  const [min, max] = limits(first, table.start + 2);
  const slotOf = new Map();
  const elements = at(first, 9);
  let [segments, p] = uleb(first, elements.start);
  let last;  // the last segment: {begin (its first byte), offset, count, indices (their bytes)}
  for (let n = segments; n; --n) {
    const begin = p;
    if (first[p] !== 0 || first[p + 1] !== 0x41) throw new Error(`${firstFile}: an element segment of a kind split.mjs does not read`);
    let offset, count, index;
    [offset, p] = sleb32(first, p + 2);
    [count, p] = uleb(first, p + 1);  // after the offset's `end`
    const start = p;
    for (let i = 0; i < count; ++i) {
      [index, p] = uleb(first, p);
      if (!slotOf.has(index)) slotOf.set(index, offset + i);
    }
    last = {begin, offset, count, indices: first.subarray(start, p)};
  }
  const entries = importsOf(later);
  // A function that the first module imports itself (from the glue: a GL call, Math_cos) the
  // second module imports from the glue too, by the same name: no slot.
  const functionImports = importsOf(first).filter((i) => i.kind === 0);  // by function index
  for (const entry of entries) {
    const glue = entry.module === 'primary' && entry.kind === 0 && functionImports[exported.get(entry.field).index];
    if (glue) Object.assign(entry, {module: glue.module, field: glue.field});
  }
  // The second module's other imports of functions from "primary": each to its function's slot, a
  // new one (in the order of the functions) if it has none. Its import of the table gets the
  // table's new limits.
  const calls = entries.filter((e) => e.module === 'primary' && e.kind === 0);
  const added = [...new Set(calls.map((e) => exported.get(e.field).index).filter((i) => !slotOf.has(i)))].sort((a, b) => a - b);
  added.forEach((index, i) => slotOf.set(index, min + i));
  for (const entry of calls) entry.slot = slotOf.get(exported.get(entry.field).index);
  const grown = [min + added.length, max === undefined ? undefined : max + added.length];
  const importBody = [...ulebBytes(entries.length)];
  for (const {module, field, kind, rest, slot: place} of entries) {
    if (place !== undefined) importBody.push(...nameBytes('slot'), ...nameBytes(String(place)), ...rest);
    else if (kind === 1) importBody.push(...nameBytes(module), ...nameBytes(field), 1, 0x70, ...limitsBytes(...grown));
    else importBody.push(...nameBytes(module), ...nameBytes(field), ...rest);
  }
  // The first module: without the exports only the second module used, its table grown, and the
  // new slots' functions after the last segment's, in that segment where it ends at the table's
  // end (as emscripten's one segment does), else in one of their own.
  const kept = exportsOf(first).filter((e) => e.kind !== 0 || own.has(e.name));
  const extend = last && last.offset + last.count === min;
  const [offset, held, previous] = extend ? [last.offset, last.count, last.indices] : [min, 0, []];
  const tail = [0, 0x41, ...slebBytes(offset), 0x0b, ...ulebBytes(held + added.length), ...previous, ...added.flatMap(ulebBytes)];
  const before = first.subarray(uleb(first, elements.start)[1], extend ? last.begin : elements.end);
  writeFileSync(firstFile, withSections(first, {
    4: [1, 0x70, ...limitsBytes(...grown)],
    7: [...ulebBytes(kept.length), ...kept.flatMap((e) => [...e.bytes])],
    9: [...ulebBytes(segments + (extend ? 0 : 1)), ...before, ...tail],
  }));
  writeFileSync(laterFile, withSections(later, {2: importBody}));
  return added.length;
}

// envmap.wasm's data as one segment: its first segment's address to its last one's end, the gaps
// between them zero. The linker leaves dozens of segments (wherever it found a run of zeros), each
// with a header of its own: 116 B of the first frame's gzip. Memory is zero where no segment
// writes, and nothing runs before the segments are written, so the zeros change nothing.
function oneDataSegment(file) {
  const bytes = readFileSync(file);
  const segments = dataSegments(bytes);
  if (!segments || sections(bytes).some((section) => section.id === 12)) return;  // a data count: passive segments
  const low = Math.min(...segments.map((s) => s.address));
  const memory = Buffer.alloc(Math.max(...segments.map((s) => s.address + s.length)) - low);
  for (const {address, at, length} of segments) bytes.copy(memory, address - low, at, at + length);
  const body = [...ulebBytes(1), 0, 0x41, ...slebBytes(low), 0x0b, ...ulebBytes(memory.length)];
  writeFileSync(file, withSections(bytes, {11: Buffer.concat([Buffer.from(body), memory])}));
}

// A module's data segments, {address, at (where its bytes are), length} each; null if it has none,
// or one that is not active at a constant address (the only kind emscripten writes here).
function dataSegments(bytes) {
  const data = sections(bytes).find((section) => section.id === 11);
  if (!data) return null;
  const segments = [];
  let [count, at] = uleb(bytes, data.start);
  for (; count; --count) {
    if (bytes[at] !== 0 || bytes[at + 1] !== 0x41) return null;
    let address, length;
    [address, at] = sleb32(bytes, at + 2);
    if (bytes[at++] !== 0x0b) return null;
    [length, at] = uleb(bytes, at);
    segments.push({address, at, length});
    at += length;
  }
  return segments;
}

// [source, length] of each copy in wasm-dis's text (of a module with its names) whose source and
// length are constants: memory.copy, and calls of the C library's memcpy and memmove.
function constantCopies(text) {
  const copies = [];
  for (const {index: at} of text.matchAll(/\((memory\.copy|call \$(__memcpy|memcpy|memmove))\s/g)) {
    const operands = [];  // the three operands' texts, by balanced parentheses
    for (let i = at + 1, depth = 0, start = -1; i < text.length && operands.length < 3; ++i) {
      if (text[i] === '(') {
        if (depth++ === 0) start = i;
      } else if (text[i] === ')') {
        if (--depth === 0) operands.push(text.slice(start, i + 1));
        if (depth < 0) break;
      }
    }
    const constant = (operand) => /^\(i32\.const (-?\d+)\)$/.exec(operand ?? '')?.[1];
    const [source, length] = [constant(operands[1]), constant(operands[2])];
    if (source !== undefined && length !== undefined) copies.push([Number(source) >>> 0, Number(length)]);
  }
  return copies;
}

// The text of envmap.wasm's data that nothing in envmap.wasm can reach, into envmap-later.wasm.
// What the first module can reach: every address its code names (i32.const, the halves of an
// i64.const, a load's or store's offset, read from wasm-dis's text), every aligned word of its
// data (pointers in tables) and every byte a memory.copy from a constant address copies. A string is a run of at least four printable characters that starts
// after a 0 byte and ends in one; the linker shares tails ("part" is the end of "no such part"),
// so each string moves up to the first byte the first module can reach, and the rest stays.
// Returns the number of bytes moved.
function moveLaterText(wasmDis, namedFile, firstFile, laterFile) {
  const first = readFileSync(firstFile), later = readFileSync(laterFile);
  const segments = dataSegments(first);
  if (!segments) return 0;
  const reached = new Set();
  const text = execFileSync(wasmDis, ['--enable-mutable-globals', firstFile], {encoding: 'utf8', maxBuffer: 1 << 28});
  for (const [, value] of text.matchAll(/i32\.const (-?\d+)/g)) reached.add(Number(value) >>> 0);
  for (const [, value] of text.matchAll(/offset=(\d+)/g)) reached.add(Number(value));
  for (const [, value] of text.matchAll(/i64\.const (-?\d+)/g)) {
    const bits = BigInt.asUintN(64, BigInt(value));
    reached.add(Number(bits & 0xffffffffn)).add(Number(bits >> 32n));
  }
  for (const {address, at, length} of segments)
    for (let i = (4 - address % 4) % 4; i + 4 <= length; i += 4) reached.add(first.readUInt32LE(at + i));
  // A copy from a constant address reaches every byte it copies (a struct's default, say): found
  // by name in the module before the split (the same data at the same addresses), in either half.
  const named = execFileSync(wasmDis, ['--enable-mutable-globals', namedFile], {encoding: 'utf8', maxBuffer: 1 << 28});
  for (const [source, length] of constantCopies(named))
    for (let i = 0; i < length; ++i) reached.add(source + i);
  const printable = (byte) => (byte >= 0x20 && byte < 0x7f) || byte === 0x0a || byte === 0x09;
  const moves = [];  // {address, bytes}
  for (const {address, at, length} of segments) {
    for (let i = 0; i < length;) {
      let end = i;
      while (end < length && printable(first[at + end])) ++end;
      const string = end - i >= 4 && end < length && first[at + end] === 0 && (i === 0 || first[at + i - 1] === 0);
      if (string) {
        let cut = i;
        while (cut < end && !reached.has(address + cut)) ++cut;
        if (cut > i) {
          moves.push({address: address + i, bytes: Buffer.from(first.subarray(at + i, at + cut))});
          first.fill(0, at + i, at + cut);
        }
      }
      i = Math.max(end, i) + 1;
    }
  }
  if (!moves.length) return 0;
  // envmap-later.wasm gets a data section (it has none), after its code section, for memory 0
  // (the memory it imports from envmap.wasm).
  const laterSections = sections(later);
  if (laterSections.some((section) => section.id === 11 || section.id === 12)) throw new Error(`${laterFile} has data already`);
  const code = laterSections.find((section) => section.id === 10);
  const body = [...ulebBytes(moves.length)];
  for (const {address, bytes} of moves) body.push(0, 0x41, ...slebBytes(address), 0x0b, ...ulebBytes(bytes.length), ...bytes);
  const section = Buffer.from([11, ...ulebBytes(body.length), ...body]);
  writeFileSync(laterFile, Buffer.concat([later.subarray(0, code.end), section, later.subarray(code.end)]));
  writeFileSync(firstFile, first);
  return moves.reduce((sum, move) => sum + move.bytes.length, 0);
}
