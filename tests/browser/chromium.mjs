// Debian's Chromium, headless, in either graphics path: WebGPU (SwiftShader,
// --enable-unsafe-webgpu) or WebGL2 (WebGPU removed from the page, so the
// loader takes the fallback bundle). Shared by the tests and the benchmark.

import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

export const chromiumPath = process.env.GIMBAL_CHROMIUM ?? '/usr/bin/chromium';

const BASE_FLAGS = [
  '--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--use-angle=swiftshader',
];

export const MODES = {
  webgpu: {
    backend: 'WebGPU',
    // These make SwiftShader's WebGPU canvas show up in screenshots too.
    flags: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader'],
    initScript: null,
  },
  webgl2: {
    backend: 'WebGL2',
    flags: [],
    // Force the fallback: a browser without WebGPU.
    initScript: () => { delete Navigator.prototype.gpu; },
  },
};

/// A browser in `mode` with no profile on disk: each of its contexts
/// (`browser.newContext`) starts as a fresh profile does, with nothing
/// cached or stored, and many contexts share one browser's start.
export function launchBrowser(mode) {
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: [...BASE_FLAGS, ...MODES[mode].flags],
  });
}

/// A browser on a fresh profile (so nothing is cached) in `mode`, its first
/// page, and the profile's folder (which every process of this browser
/// names). `close()` ends the browser and removes the profile.
export async function launch(mode, viewport, options = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'gimbal-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: [...BASE_FLAGS, ...MODES[mode].flags],
    viewport,
    ...options,
  });
  const page = context.pages()[0] ?? await context.newPage();
  if (MODES[mode].initScript) await page.addInitScript(MODES[mode].initScript);
  const close = async () => {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  };
  return { context, page, profile, close };
}
