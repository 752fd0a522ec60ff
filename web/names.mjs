// Short names for the page's wasm and its glue. envmap.wasm and web/*.js speak through names: the
// exports the page calls (envmap_frame, envmap_face, ...), the imports the glue gives it (glBindBuffer,
// envmap_upload_image, ...) and the import modules (placeholder, wasi_snapshot_preview1). Each name
// is in the first frame's code twice, once in the module and once in the script, and they were
// 1.0 KB of its gzip. So the build gives each a short name in both: split.mjs in the modules, and
// assemble.mjs in the scripts, both from one table (names.json, made by split.mjs), and web/ keeps
// the names as they are written. A name that only one side has keeps its long name, and a call of
// it fails as it would have anyway. Math_* stays: main.js makes those names as it runs.
//
//   pageNames(first)          the table {long: short} for the first module (a Buffer)
//   renameModule(bytes, map)  a module with its imports' modules and fields and its exports renamed
//   renameScript(text, map)   a script with every name of the table, as a whole word, renamed
// and the module reading it shares with split.mjs and tests/web/budget.test.mjs: sections, uleb,
// ulebBytes, nameBytes, importsOf, exportsOf.
import {readFileSync} from 'node:fs';

export function uleb(bytes, at) {
  let value = 0, shift = 0, byte;
  do {
    byte = bytes[at++];
    value += (byte & 0x7f) * 2 ** shift;
    shift += 7;
  } while (byte & 0x80);
  return [value, at];
}
export function ulebBytes(value) {
  const out = [];
  do {
    let byte = value & 0x7f;
    value = Math.floor(value / 128);
    if (value) byte |= 0x80;
    out.push(byte);
  } while (value);
  return out;
}
// [name, at after it] of the length-prefixed name at `at`.
function name(bytes, at) {
  const [length, start] = uleb(bytes, at);
  return [bytes.toString('utf8', start, start + length), start + length];
}
export const nameBytes = (text) => {
  const bytes = Buffer.from(text, 'utf8');
  return [...ulebBytes(bytes.length), ...bytes];
};
// The end of an import's description (after its kind byte at `at`).
function importEnd(bytes, at) {
  const kind = bytes[at++];
  const limits = (p) => {
    const [flags, q] = uleb(bytes, p);
    let [, r] = uleb(bytes, q);
    if (flags & 1) [, r] = uleb(bytes, r);
    return r;
  };
  if (kind === 0) return uleb(bytes, at)[1];  // a function: its type
  if (kind === 1) return limits(at + 1);  // a table: its element type, limits
  if (kind === 2) return limits(at);  // a memory
  if (kind === 3) return at + 2;  // a global: its type, mutability
  throw new Error(`an import of kind ${kind}`);
}

// {id, header (where the section begins), start (of its contents), end} of each section of a module.
export function sections(bytes) {
  const list = [];
  for (let at = 8; at < bytes.length;) {
    const [size, start] = uleb(bytes, at + 1);
    list.push({id: bytes[at], header: at, start, end: start + size});
    at = start + size;
  }
  return list;
}
// The entries of a module's import section: {module, field, kind, rest (the kind and the rest of
// its description, as bytes)}.
export function importsOf(bytes) {
  const section = sections(bytes).find((s) => s.id === 2);
  const list = [];
  if (!section) return list;
  let [count, at] = uleb(bytes, section.start);
  for (; count; --count) {
    let module, field;
    [module, at] = name(bytes, at);
    [field, at] = name(bytes, at);
    const end = importEnd(bytes, at);
    list.push({module, field, kind: bytes[at], rest: bytes.subarray(at, end)});
    at = end;
  }
  return list;
}
// The entries of a module's export section: {name, kind, index, bytes}.
export function exportsOf(bytes) {
  const section = sections(bytes).find((s) => s.id === 7);
  const list = [];
  if (!section) return list;
  let [count, at] = uleb(bytes, section.start);
  for (; count; --count) {
    const begin = at;
    let exported, index;
    [exported, at] = name(bytes, at);
    const kind = bytes[at++];
    [index, at] = uleb(bytes, at);
    list.push({name: exported, kind, index, bytes: bytes.subarray(begin, at)});
  }
  return list;
}

// Short names in order: a..z, A..Z, then two letters, skipping `taken` (the module's other exports,
// such as wasm-split's own a, b, ...) and JavaScript's two-letter keywords.
function* shortNames(taken) {
  const letters = 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ';
  const skip = new Set([...taken, 'do', 'if', 'in']);
  for (const a of letters) if (!skip.has(a)) yield a;
  for (const a of letters)
    for (const b of letters) if (!skip.has(a + b)) yield a + b;
}

export function pageNames(first) {
  const imports = importsOf(first), exports = exportsOf(first).map((e) => e.name);
  const long = new Set();
  for (const {module, field} of imports) {
    if (module !== 'env' && module !== 'placeholder') long.add(module);
    if (module === 'env' && !field.startsWith('Math_')) long.add(field);
    if (module === 'wasi_snapshot_preview1') long.add(field);
  }
  long.add('placeholder');
  for (const exported of exports) if (exported.startsWith('envmap_')) long.add(exported);
  const next = shortNames(exports.filter((exported) => !long.has(exported)));
  return Object.fromEntries([...long].sort().map((n) => [n, next.next().value]));
}

export function renameModule(bytes, map) {
  const parts = [];
  let last = 0;
  const renamed = (text) => nameBytes(map[text] ?? text);
  for (const {id, header, start, end} of sections(bytes)) {
    if (id !== 2 && id !== 7) continue;
    let [count, at] = uleb(bytes, start);
    const body = [...ulebBytes(count)];
    for (; count; --count) {
      let text;
      [text, at] = name(bytes, at);
      body.push(...renamed(text));
      if (id === 2) {
        [text, at] = name(bytes, at);
        body.push(...renamed(text));
      }
      const next = id === 2 ? importEnd(bytes, at) : uleb(bytes, at + 1)[1];
      body.push(...bytes.subarray(at, next));
      at = next;
    }
    parts.push(bytes.subarray(last, header), Buffer.from([id, ...ulebBytes(body.length), ...body]));
    last = end;
  }
  parts.push(bytes.subarray(last));
  return Buffer.concat(parts);
}

export function renameScript(text, map) {
  const long = Object.keys(map);
  return long.length ? text.replace(new RegExp(`\\b(${long.join('|')})\\b`, 'g'), (word) => map[word]) : text;
}

export const readNames = (file) => JSON.parse(readFileSync(file, 'utf8'));
