// Headless Chromium for the browser tests and screenshots: Debian's /usr/bin/chromium driven by
// playwright-core, WebGL2 through SwiftShader, and nothing reaching out to the network.
import {chromium} from 'playwright-core';

export const CHROMIUM = process.env.ENVMAP_CHROMIUM || '/usr/bin/chromium';

export const FLAGS = [
  '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
  '--no-first-run',
];

// playwright gives every launch a fresh, temporary profile (user data dir).
export function launch() {
  return chromium.launch({executablePath: CHROMIUM, headless: true, args: FLAGS});
}
