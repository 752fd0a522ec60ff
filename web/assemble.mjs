// Puts one page file into the site, as small as it can go and still be read (web/ keeps the
// sources as they are):
//   js    minified by esbuild (npm ci; pinned in package-lock.json): names, comments and spaces go,
//         strings and messages stay as written;
//   css   minified by esbuild;
//   glsl  the first frame's copy of a shader (shaders/first/): comments and indentation out, every
//         line kept, so that the driver's line numbers are the file's (the listings show the file);
//   html  index.html with the core's constants (src/web/site_constants.cpp's JSON) written in.
//   node web/assemble.mjs KIND IN OUT [CONSTANTS.json]
import {readFileSync, writeFileSync} from 'node:fs';
import {createRequire} from 'node:module';

const [kind, input, output, constants] = process.argv.slice(2);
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

let result;
if (kind === 'js' || kind === 'css') {
  result = esbuild().transformSync(source, {loader: kind, minify: true, legalComments: 'none', sourcefile: input}).code;
} else if (kind === 'glsl') {
  result = stripGlsl(source);
} else if (kind === 'html') {
  const json = readFileSync(constants, 'utf8').trim();
  JSON.parse(json);  // fails the build on a malformed one
  if (!source.includes('@CORE_CONSTANTS@')) throw new Error(`${input}: no @CORE_CONSTANTS@ to fill in`);
  result = source.replace('@CORE_CONSTANTS@', json);
} else {
  console.error(`web/assemble.mjs: unknown kind ${kind} (js, css, glsl or html)`);
  process.exit(2);
}
writeFileSync(output, result);
