// Copies a page file into the site without its comments (the sources in web/ keep them): JS
// through acorn's parser (Debian's, which emscripten uses too), so that strings and regular
// expressions are never touched; CSS with its one comment syntax. Blank lines go as well.
//   node web/strip-comments.mjs IN OUT
import {createRequire} from 'node:module';
import {readFileSync, writeFileSync} from 'node:fs';

const [input, output] = process.argv.slice(2);
let text = readFileSync(input, 'utf8');
if (input.endsWith('.js')) {
  const require = createRequire(import.meta.url);
  const acorn = require(process.env.ENVMAP_ACORN || '/usr/share/nodejs/acorn');
  const comments = [];
  acorn.parse(text, {ecmaVersion: 2022, sourceType: 'script', onComment: (block, body, start, end) => comments.push([start, end])});
  for (const [start, end] of comments.reverse()) text = text.slice(0, start) + text.slice(end);
} else if (input.endsWith('.css')) {
  text = text.replace(/\/\*[\s\S]*?\*\//g, '');
}
text = text.split('\n').map((line) => line.trimEnd()).filter((line) => line !== '').join('\n') + '\n';
writeFileSync(output, text);
