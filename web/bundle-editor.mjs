// Bundles a page module with what it imports from node_modules into one minified ES module for the
// site: the shader editor (web/editor.js and CodeMirror 6), loaded only when a reader presses
// "Edit", and the faces' download (web/download.js and fflate), loaded only when asked for.
//   node web/bundle-editor.mjs OUT.js [ENTRY.js]   (ENTRY: editor.js unless given)
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const [out, entry = 'editor.js'] = process.argv.slice(2);
if (!out) {
  console.error('usage: node web/bundle-editor.mjs OUT.js [ENTRY.js]');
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
  entryPoints: [path.join(here, entry)], bundle: true, minify: true, format: 'esm', target: 'es2020',
  outfile: out, legalComments: 'none', logLevel: 'warning',
  external: ['./constants.js'],  // the site's, written at build time: imported as it is
});
