// Copies a page file into the site without its comments (the sources in web/ keep them): JS
// through acorn's parser (Debian's, which emscripten uses too), so that strings and regular
// expressions are never touched; CSS with its one comment syntax. Blank lines and indentation go
// as well, except inside a JS template literal that spans lines.
//   node web/strip-comments.mjs IN OUT
import {createRequire} from 'node:module';
import {readFileSync, writeFileSync} from 'node:fs';

const [input, output] = process.argv.slice(2);
let text = readFileSync(input, 'utf8');
let keep = () => false;  // whether the line starting at this offset must keep its indentation
if (input.endsWith('.js')) {
  const require = createRequire(import.meta.url);
  const acorn = require(process.env.ENVMAP_ACORN || '/usr/share/nodejs/acorn');
  const comments = [];
  // An ES module (a line that starts with import or export) or a classic script.
  const sourceType = /^(import|export) /m.test(text) ? 'module' : 'script';
  acorn.parse(text, {ecmaVersion: 2022, sourceType, onComment: (block, body, start, end) => comments.push([start, end])});
  for (const [start, end] of comments.reverse()) text = text.slice(0, start) + text.slice(end);
  const templates = [];
  for (const token of acorn.tokenizer(text, {ecmaVersion: 2022, sourceType})) {
    if (token.type.label === 'template' && token.value.includes('\n')) templates.push([token.start, token.end]);
  }
  keep = (offset) => templates.some(([start, end]) => offset > start && offset <= end);
} else if (input.endsWith('.css')) {
  // No comments, and no spaces where CSS never needs them: around braces, after ; , and the : of
  // a declaration (a space before a ":" can be a descendant selector, so it stays).
  text = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\s*([{};,])\s*/g, '$1').replace(/:\s+/g, ':').replace(/;}/g, '}');
}
let offset = 0;
text = text.split('\n').map((line) => {
  const kept = keep(offset) ? line.trimEnd() : line.trim();
  offset += line.length + 1;
  return kept;
}).filter((line) => line !== '').join('\n') + '\n';
writeFileSync(output, text);
