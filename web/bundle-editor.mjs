// Bundles the page's shader editor (web/editor.js and CodeMirror 6 from node_modules) into one
// minified ES module for the site. The page loads it only when a reader presses "Edit".
//   node web/bundle-editor.mjs OUT.js
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const out = process.argv[2];
if (!out) {
  console.error('usage: node web/bundle-editor.mjs OUT.js');
  process.exit(2);
}
let esbuild;
try {
  esbuild = await import('esbuild');
} catch {
  console.error('web/bundle-editor.mjs: esbuild is not installed: run `npm ci` in the project folder ' +
                '(scripts/run and scripts/test do it)');
  process.exit(1);
}
const here = path.dirname(fileURLToPath(import.meta.url));
await esbuild.build({
  entryPoints: [path.join(here, 'editor.js')], bundle: true, minify: true, format: 'esm', target: 'es2020',
  outfile: out, legalComments: 'none', logLevel: 'warning',
});
