// What the browser tests share: pages in fresh browser contexts, the first frame,
// screenshots and what is in them, and waiting for the app to settle.

import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before } from 'node:test';
import { PNG } from 'pngjs';
import { launchBrowser, MODES } from './chromium.mjs';
import { serveDirectory } from './static_server.mjs';

export const dist = process.env.GIMBAL_DIST ?? new URL('../../dist', import.meta.url).pathname;
export const artifacts = process.env.GIMBAL_ARTIFACTS ?? new URL('../artifacts/browser', import.meta.url).pathname;
mkdirSync(artifacts, { recursive: true });

/// The browsers that `openUrl` opens its pages in, one per mode, each
/// started with the first page in its mode (or again, should it have
/// crashed) and closed after the test file's last test. A page and its
/// first frame on a browser of its own cost 4.2 CPU-seconds here, in a new
/// context of a running one 2.1; a context is a fresh profile in all that
/// a page sees (cache, storage, service workers, permissions).
const browsers = new Map();

async function browserFor(mode) {
  const running = await browsers.get(mode)?.catch(() => null);
  if (running?.isConnected()) return running;
  const starting = launchBrowser(mode);
  browsers.set(mode, starting);
  return starting;
}

// Under node's test runner (which sets NODE_TEST_CONTEXT in a test file's
// process), the file's last hook closes them. Scripts outside the runner
// (the benchmarks, the soak) launch browsers of their own.
if (process.env.NODE_TEST_CONTEXT) {
  after(async () => {
    const closing = [...browsers.values()].map(async (browser) => (await browser).close());
    browsers.clear();
    await Promise.allSettled(closing);
  });
}

/// A page at `url` in a fresh browser context (a profile of its own, so
/// nothing is cached or stored), with its console errors collected.
/// `prepare(page)` runs before navigation (init scripts, routes); `options`
/// go to the context (a `locale`, for one). `close()` ends the context.
export async function openUrl(mode, url, viewport, prepare = async () => {}, options = {}) {
  const context = await (await browserFor(mode)).newContext({ viewport, hasTouch: true, ...options });
  if (MODES[mode].initScript) await context.addInitScript(MODES[mode].initScript);
  const page = await context.newPage();
  const errors = errorsOf(page);
  await prepare(page);
  const navigationStart = Date.now();
  await page.goto(url);
  return { page, errors, navigationStart, close: () => context.close() };
}

/// The built page (`dist`), served from before the calling test file's
/// first test until after its last: `url` is where, `open(mode, path,
/// viewport, prepare, options)` is `openUrl` of `path` on it.
export function servedDuringSuite() {
  let server;
  const served = {
    get url() { return server.url; },
    open: (mode, path, viewport, prepare, options) => openUrl(mode, `${server.url}${path}`, viewport, prepare, options),
  };
  before(async () => {
    server = await serveDirectory(dist);
  });
  after(() => server.close());
  return served;
}

/// A new page at `url` in the browser of `browser` (from `launch`), with
/// its console errors collected: a fresh document, without a browser's
/// start (its HTTP cache keeps the wasm).
export async function openInBrowser(browser, mode, url) {
  const page = await browser.context.newPage();
  if (MODES[mode].initScript) await page.addInitScript(MODES[mode].initScript);
  const errors = errorsOf(page);
  await page.goto(url);
  return { page, errors, close: () => page.close() };
}

/// The console errors, uncaught exceptions and failed responses of `page`, as they come.
function errorsOf(page) {
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`${message.text()} (${message.location().url})`);
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('response', (response) => {
    if (response.status() >= 400) errors.push(`HTTP ${response.status()} for ${response.url()}`);
  });
  return errors;
}

/// `location.hash` without `#`.
export const hashOf = (page) => page.evaluate(() => window.location.hash.replace(/^#/, ''));

/// Opens `link` in a new 1280×800 page of `server` (`servedDuringSuite`) and checks that it draws `expected`
/// (a screenshot taken where the link came from) and keeps the link as it is.
export async function assertLinkReopens(server, mode, link, expected, name) {
  const session = await server.open(mode, `/#${link}`, { width: 1280, height: 800 });
  try {
    await waitForFirstFrame(session.page);
    await session.page.mouse.move(2, 790);
    await settle(session.page);
    const reopened = await screenshot(session.page, name);
    const changed = differingShare(expected, reopened);
    assert.ok(changed < 0.002, `${(100 * changed).toFixed(3)}% of the pixels differ`);
    assert.equal(await hashOf(session.page), link);
  } finally {
    await session.close();
  }
}

/// Waits for the app's first frame; fails with the page's own error message if it shows one.
export async function waitForFirstFrame(page) {
  await page.waitForFunction(
    () => (window.__gimbal?.frames ?? 0) > 0 || window.__gimbalError !== undefined,
    null,
    { timeout: 90_000 },
  );
  const error = await page.evaluate(() => window.__gimbalError);
  assert.equal(error, undefined, `the page reported: ${error}`);
  return page.evaluate(() => window.__gimbal);
}

export async function screenshot(page, name) {
  const buffer = await page.screenshot();
  writeFileSync(join(artifacts, `${name}.png`), buffer);
  return PNG.sync.read(buffer);
}

/// `png` cut to `box` (CSS pixels; a screenshot at `dpr` pixels each).
export function crop(png, box, dpr = 1) {
  const [x, y, width, height] = [box.x, box.y, box.width, box.height].map((v) => Math.round(v * dpr));
  const out = new PNG({ width, height });
  PNG.bitblt(png, out, x, y, width, height, 0, 0);
  return out;
}

/// Fraction of pixels in `region` (default: all) for which `predicate(r, g, b)` holds.
export function share(png, predicate, region = { x: 0, y: 0, width: png.width, height: png.height }) {
  let hits = 0;
  for (let y = region.y; y < region.y + region.height; y++) {
    for (let x = region.x; x < region.x + region.width; x++) {
      const i = (y * png.width + x) * 4;
      if (predicate(png.data[i], png.data[i + 1], png.data[i + 2])) hits++;
    }
  }
  return hits / (region.width * region.height);
}

/// Mean position of the pixels for which `predicate(r, g, b)` holds.
export function centroid(png, predicate) {
  let [sx, sy, n] = [0, 0, 0];
  for (let y = 0; y < png.height; y++) {
    for (let x = 0; x < png.width; x++) {
      const i = (y * png.width + x) * 4;
      if (predicate(png.data[i], png.data[i + 1], png.data[i + 2])) {
        sx += x;
        sy += y;
        n++;
      }
    }
  }
  return { x: sx / n, y: sy / n };
}

// The lit amber front of the F, and the red of the x axes.
export const isAmber = (r, g, b) => r > 120 && g > 70 && b < 90 && r > g && g > b + 40;
export const isRed = (r, g, b) => r > 150 && g < 90 && b < 90;

export function differingShare(a, b) {
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(
      Math.abs(a.data[i] - b.data[i]),
      Math.abs(a.data[i + 1] - b.data[i + 1]),
      Math.abs(a.data[i + 2] - b.data[i + 2]),
    );
    if (d > 24) differing++;
  }
  return differing / (a.width * a.height);
}

/// The frames the page's app has drawn.
const appFrames = (page) => page.evaluate(() => window.__gimbal.frames);

/// The frames all of a page's embeds have drawn, through its module at `moduleUrl`.
export const embedFrames = (moduleUrl = '/gimbal-embed.js') => (page) => page.evaluate(async (url) => {
  const { mounted } = await import(url);
  return mounted().reduce((sum, view) => sum + view.status().frames, 0);
}, moduleUrl);

/// Frames the app (or, with `frames` = `embedFrames(…)`, the embeds) draws
/// in `ms` of doing nothing.
export async function framesWhileIdle(page, ms, frames = appFrames) {
  const start = await frames(page);
  await page.waitForTimeout(ms);
  return await frames(page) - start;
}

/// Waits until the app (or the embeds) stopped drawing (animations and hover settle).
export async function settle(page, frames = appFrames) {
  for (let i = 0; i < 20; i++) {
    if (await framesWhileIdle(page, 300, frames) === 0) return;
  }
}


/// Waits until `predicate(arg)`, run in `page` (or a frame), holds; it may
/// be async (Playwright's `waitForFunction` takes a promise for true).
export async function waitUntil(page, predicate, arg, { timeout = 90_000, what = 'the page' } = {}) {
  const deadline = Date.now() + timeout;
  for (;;) {
    if (await page.evaluate(predicate, arg)) return;
    assert.ok(Date.now() < deadline, `timed out waiting for ${what}`);
    await page.waitForTimeout(100);
  }
}
