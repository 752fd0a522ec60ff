// Splits the page's wasm in two with Binaryen's wasm-split: envmap.wasm keeps what the first frame
// runs, and envmap-later.wasm takes the functions listed in web/later-functions.txt (those that
// no first frame of the page ran; `node bench/floor.mjs --write` makes the list again). web/main.js
// loads the second module after the first frame, or the moment a moved function is first called.
// Neither output keeps the functions' names (the input has them, from --profiling-funcs).
//   node web/split.mjs WASM-SPLIT IN.wasm LIST OUT.wasm LATER.wasm
import {spawnSync} from 'node:child_process';
import {mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const [wasmSplit, input, listFile, first, later] = process.argv.slice(2);
if (!later) {
  console.error('usage: node web/split.mjs WASM-SPLIT IN.wasm LIST OUT.wasm LATER.wasm');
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
} finally {
  rmSync(scratch, {recursive: true, force: true});
}
