// Runs the browser tests (page.test.mjs, budget.test.mjs) with node's test runner, after checking what they need:
// the built page, playwright-core and Chromium. Without them it says what is missing and exits 77,
// which ctest reports as skipped; with ENVMAP_REQUIRE_WEB=1 (scripts/test) that is a failure.
import {spawnSync} from 'node:child_process';
import {existsSync} from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..', '..');
const site = process.env.ENVMAP_WEB_SITE || path.join(root, 'build', 'web', 'site');
const chromium = process.env.ENVMAP_CHROMIUM || '/usr/bin/chromium';
// ctest sets these; run by hand (npm test), the native preset's build is used.
process.env.ENVMAP_RENDER_EXE ||= path.join(root, 'build', 'native', 'bin', 'envmap-render');
process.env.ENVMAP_WEB_TOOL ||= path.join(root, 'build', 'native', 'tests', 'tools', 'envmap-web-tool');

const missing = [];
if (!existsSync(path.join(site, 'index.html')) || !existsSync(path.join(site, 'envmap.wasm')))
  missing.push(`the course page in ${site} (cmake --preset web && cmake --build --preset web)`);
if (!existsSync(path.join(root, 'node_modules', 'playwright-core')))
  missing.push('playwright-core (npm ci, in the repository root)');
if (!existsSync(chromium)) missing.push(`${chromium} (scripts/setup installs chromium)`);
for (const name of ['ENVMAP_RENDER_EXE', 'ENVMAP_WEB_TOOL'])
  if (!process.env[name] || !existsSync(process.env[name])) missing.push(`${name} ${process.env[name]} (cmake --build --preset native)`);

if (missing.length) {
  console.log(`web browser tests: missing ${missing.join('; ')}`);
  process.exit(process.env.ENVMAP_REQUIRE_WEB === '1' ? 1 : 77);
}
const tests = ['page.test.mjs', 'budget.test.mjs'].map((name) => path.join(here, name));
const result = spawnSync(process.execPath, ['--test', '--test-concurrency=1', ...tests],
                         {stdio: 'inherit', env: {...process.env, ENVMAP_WEB_SITE: site}});
process.exit(result.status ?? 1);
