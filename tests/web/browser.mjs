// Headless Chromium for the browser tests and screenshots: Debian's /usr/bin/chromium driven by
// playwright-core, WebGL2 through SwiftShader, and nothing reaching out to the network.
import {chromium} from 'playwright-core';

export const CHROMIUM = process.env.ENVMAP_CHROMIUM || '/usr/bin/chromium';

export const FLAGS = [
  '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
  '--no-first-run',
];

// WebGPU on SwiftShader's Vulkan (checked in headless Chromium 156): without the two swiftshader
// flags there is no adapter. The default launch has no WebGPU adapter, which the tests use too.
export const WEBGPU_FLAGS = ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader',
                             '--use-webgpu-adapter=swiftshader'];

// playwright gives every launch a fresh, temporary profile (user data dir).
export function launch({webgpu = false} = {}) {
  return chromium.launch({executablePath: CHROMIUM, headless: true, args: webgpu ? [...FLAGS, ...WEBGPU_FLAGS] : FLAGS});
}
