// End-to-end tests of the built web page (dist/) in Debian's Chromium, in
// both graphics paths: WebGPU (SwiftShader, --enable-unsafe-webgpu) and WebGL2
// (WebGPU removed from the page, so wgpu must fall back).
//
// Run by `cargo xtask test`, which builds the bundle and sets GIMBAL_DIST
// (the bundle) and GIMBAL_ARTIFACTS (where screenshots go).

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, MODES } from './chromium.mjs';
import {
  centroid, differingShare, dist, framesWhileIdle, isAmber, isRed, screenshot, servedDuringSuite, settle, share, waitForFirstFrame,
} from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

/// The built page, served while this file's tests run; `server.open(mode, path, …)`
/// opens a page of it in a fresh browser context.
const server = servedDuringSuite();

for (const mode of Object.keys(MODES)) {
  describe(`main page, ${mode}`, () => {
    let session;
    let info;
    before(async () => {
      session = await server.open(mode, '/', { width: 1000, height: 640 });
      info = await waitForFirstFrame(session.page);
      const firstFrameS = (info.firstFrameMs / 1000).toFixed(2);
      console.log(`# ${mode}: backend ${info.backend}, first frame ${firstFrameS} s after navigation`);
      // Where the time went: the loader's and the app's marks, each step's share.
      const marks = await session.page.evaluate(() => performance.getEntriesByType('mark')
        .filter((m) => m.name.startsWith('gimbal:'))
        .map((m) => [m.name.slice('gimbal:'.length), m.startTime]));
      let previous = 0;
      const steps = marks.map(([name, at]) => {
        const step = `${name} +${Math.round(at - previous)} ms`;
        previous = at;
        return step;
      });
      console.log(`# ${mode}: ${steps.join(', ')}`);
      for (const name of ['loader', 'wasm-fetch-started', 'gpu-checked', 'glue-loaded', 'wasm-ready', 'device-ready', 'app-ready', 'first-frame']) {
        assert.ok(marks.some(([n]) => n === name), `the timeline lacks gimbal:${name}`);
      }
    });
    after(async () => {
      await session?.close();
    });

    test('uses the expected graphics backend and bundle', async () => {
      assert.equal(info.backend, MODES[mode].backend);
      const bundle = await session.page.evaluate(() => window.__gimbalBundle);
      assert.equal(bundle, mode, 'WebGPU loads the WebGPU-only bundle, the fallback the other');
    });

    test('shows the object and the axes', async () => {
      await settle(session.page);
      const png = await screenshot(session.page, `${mode}-main`);
      // The viewport is right of the side panel.
      const viewport = { x: 400, y: 0, width: png.width - 400, height: png.height };
      const amber = share(png, isAmber, viewport);
      const red = share(png, isRed, viewport);
      assert.ok(amber > 0.01, `the F covers only ${(100 * amber).toFixed(2)}% of the viewport`);
      assert.ok(red > 0.001, `the x axes cover only ${(100 * red).toFixed(3)}% of the viewport`);
    });

    test('moving a slider changes the picture', async () => {
      const { page } = session;
      await page.evaluate(() => { window.location.hash = 'lesson=euler'; });
      await page.waitForFunction(() => window.__gimbal.lesson === 'euler');
      await settle(page);
      const before = await screenshot(page, `${mode}-before-slider`);
      const framesBefore = await page.evaluate(() => window.__gimbal.frames);
      // Drag the z slider's handle from the middle of its rail (0°) to the left.
      const [x, y, width, height] = (await page.evaluate(() => window.__gimbal.sliders))[2];
      assert.ok(width > 0 && height > 0, 'the z slider is on screen');
      const middle = { x: x + width / 2, y: y + height / 2 };
      await page.mouse.move(middle.x, middle.y);
      await page.mouse.down();
      await page.mouse.move(middle.x - 60, middle.y, { steps: 8 });
      await page.mouse.up();
      await page.mouse.move(5, 620); // off the widgets, so hover effects end
      await settle(page);
      const after = await screenshot(page, `${mode}-after-slider`);
      const framesAfter = await page.evaluate(() => window.__gimbal.frames);
      assert.ok(framesAfter > framesBefore, 'the drag drew new frames');
      const changed = differingShare(before, after);
      assert.ok(changed > 0.01, `only ${(100 * changed).toFixed(2)}% of the picture changed`);
    });

    test('draws no frames while idle', async () => {
      await settle(session.page);
      assert.equal(await framesWhileIdle(session.page, 2000), 0);
    });

    test('logs no console errors', () => {
      assert.deepEqual(session.errors, []);
    });
  });
}

describe('phones and tablets (touch, pixel ratio 1), webgpu', () => {
  const screens = [
    { name: 'phone-portrait', width: 390, height: 844, layout: 'stacked' },
    { name: 'phone-landscape', width: 844, height: 390, layout: 'narrow' },
    { name: 'tablet-portrait', width: 768, height: 1024, layout: 'stacked' },
    { name: 'tablet-landscape', width: 1024, height: 768, layout: 'narrow' },
  ];
  /// The viewport's share of the screen, and that no band of it is left black.
  async function checkLayout(page, screen, name) {
    await settle(page);
    const probe = await page.evaluate(() => window.__gimbal);
    assert.equal(probe.layout, screen.layout, `${name}: layout`);
    const [x, y, width, height] = probe.viewports[0];
    const share3d = (width * height) / (screen.width * screen.height);
    assert.ok(share3d >= 0.45, `${name}: the viewport has only ${(100 * share3d).toFixed(0)}% of the screen`);
    if (screen.layout === 'stacked') {
      assert.ok(height >= screen.height * 0.49, `${name}: the viewport is ${height} of ${screen.height} tall`);
    }
    const png = await screenshot(page, `touch-${name}`);
    assert.equal(png.width, screen.width);
    const black = share(png, (r, g, b) => r < 8 && g < 8 && b < 8);
    assert.ok(black < 0.02, `${name}: ${(100 * black).toFixed(1)}% of the page is black`);
    const amber = share(png, isAmber, { x: Math.round(x), y: Math.round(y), width: Math.round(width), height: Math.round(height) });
    assert.ok(amber > 0.002, `${name}: no object in the viewport`);
  }

  for (const screen of screens) {
    test(`${screen.name} ${screen.width}×${screen.height}`, async () => {
      const session = await server.open('webgpu', '/#theme=light', { width: screen.width, height: screen.height });
      try {
        await waitForFirstFrame(session.page);
        await checkLayout(session.page, screen, screen.name);
        assert.deepEqual(session.errors, []);
      } finally {
        await session.close();
      }
    });
  }

  test('turning a phone re-lays out the page', async () => {
    const [portrait, landscape] = screens;
    const session = await server.open('webgpu', '/#theme=light', { width: portrait.width, height: portrait.height });
    try {
      await waitForFirstFrame(session.page);
      await checkLayout(session.page, portrait, 'before-turn');
      await session.page.setViewportSize({ width: landscape.width, height: landscape.height });
      await checkLayout(session.page, landscape, 'after-turn');
      await session.page.setViewportSize({ width: portrait.width, height: portrait.height });
      await checkLayout(session.page, portrait, 'turned-back');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});

describe('presentation mode on a 1920×1080 projector, webgpu', () => {
  test('the viewport keeps at least half the window', async () => {
    const session = await server.open('webgpu', '/#lesson=euler&present=1&theme=dark', { width: 1920, height: 1080 });
    try {
      await waitForFirstFrame(session.page);
      await settle(session.page);
      const probe = await session.page.evaluate(() => window.__gimbal);
      assert.equal(probe.layout, 'narrow');
      const area = probe.viewports.reduce((sum, [, , w, h]) => sum + w * h, 0);
      assert.ok(area >= 0.5 * 1920 * 1080, `the viewport has ${(100 * area / (1920 * 1080)).toFixed(0)}% of the window`);
      await screenshot(session.page, 'present-1920x1080');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});

describe('offline, from a sub-path, webgpu', () => {
  test('after one visit the page opens with no network', async () => {
    const sub = await serveDirectory(dist, { prefix: '/course/gimbal' });
    const { page, close } = await launch('webgpu', { width: 1000, height: 640 });
    const errors = [];
    page.on('pageerror', (error) => errors.push(String(error)));
    try {
      await page.goto(`${sub.url}/course/gimbal/#lesson=quat&theme=dark`);
      await waitForFirstFrame(page);
      // The service worker is registered beside the page, and keeps what it loaded.
      await page.waitForFunction(() => window.__gimbalOffline === true, null, { timeout: 30_000 });
      // (Polled from here: waitForFunction does not wait for a promise.)
      const wasmKept = () => page.evaluate(async () => {
        const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'));
        return wasm !== undefined && (await caches.match(wasm.name)) !== undefined;
      });
      for (let i = 0; i < 120 && !(await wasmKept()); i++) {
        await new Promise((resolve) => setTimeout(resolve, 250));
      }
      assert.ok(await wasmKept(), 'the wasm is kept for offline use');
      const scope = await page.evaluate(async () => (await navigator.serviceWorker.ready).scope);
      assert.match(scope, /\/course\/gimbal\/$/);
      const kept = await page.evaluate(async () => (await (await caches.open('gimbal')).keys()).map((r) => r.url));
      assert.ok(kept.length >= 6, `only ${kept.length} files kept: ${kept.join(', ')}`);
      // The host goes away (the lecture hall's Wi-Fi).
      await sub.close();
      await page.reload();
      const probe = await waitForFirstFrame(page);
      assert.equal(probe.lesson, 'quat');
      assert.ok(await page.evaluate(() => navigator.serviceWorker.controller !== null), 'served by the worker');
      await settle(page);
      const png = await screenshot(page, 'offline-reload');
      const amber = share(png, isAmber);
      assert.ok(amber > 0.005, `the F covers only ${(100 * amber).toFixed(2)}% of the page`);
      assert.deepEqual(errors, []);
    } finally {
      await close();
      await sub.close();
    }
  });

  test('a new upload is used on the next visit, and becomes the offline copy', async () => {
    const copy = mkdtempSync(join(tmpdir(), 'gimbal-upload-'));
    cpSync(dist, copy, { recursive: true });
    const host = await serveDirectory(copy);
    const { page, close } = await launch('webgpu', { width: 800, height: 500 });
    try {
      await page.goto(`${host.url}/#lesson=euler`);
      await waitForFirstFrame(page);
      await page.waitForFunction(() => window.__gimbalOffline === true, null, { timeout: 30_000 });
      const keptPage = () => page.evaluate(async () => (await caches.match(window.location.href.split('#')[0]))?.text());
      for (let i = 0; i < 120 && (await keptPage()) === undefined; i++) {
        await new Promise((resolve) => setTimeout(resolve, 250));
      }
      assert.match(await keptPage(), /<title>Gimbal · 3D rotations lab<\/title>/);
      // The teacher uploads a new version.
      const index = join(copy, 'index.html');
      writeFileSync(index, readFileSync(index, 'utf8').replace(/<title>[^<]*<\/title>/, '<title>Gimbal, new version</title>'));
      await page.reload();
      await waitForFirstFrame(page);
      assert.equal(await page.title(), 'Gimbal, new version', 'the old copy was served');
      assert.match(await keptPage(), /Gimbal, new version/, 'the offline copy is still the old one');
    } finally {
      await close();
      await host.close();
      rmSync(copy, { recursive: true, force: true });
    }
  });
});

describe('embed page at 400×300, webgpu', () => {
  let session;
  before(async () => {
    session = await server.open('webgpu', '/embed.html', { width: 400, height: 300 });
    await waitForFirstFrame(session.page);
  });
  after(async () => {
    await session?.close();
  });

  test('fills the frame with the viewport and shows the object', async () => {
    await settle(session.page);
    const png = await screenshot(session.page, 'embed-400x300');
    assert.equal(png.width, 400);
    assert.equal(png.height, 300);
    const amber = share(png, isAmber);
    assert.ok(amber > 0.01, `the F covers only ${(100 * amber).toFixed(2)}% of the frame`);
    // No side panel: the object sits in the middle of the frame.
    const { x } = centroid(png, isAmber);
    assert.ok(Math.abs(x - png.width / 2) < png.width * 0.15, `the F is off centre, at x = ${x.toFixed(0)}`);
  });

  test('a touch drag orbits the view', async () => {
    const { page } = session;
    await settle(page);
    const before = await screenshot(page, 'embed-before-touch');
    const cdp = await page.context().newCDPSession(page);
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });
    await touch('touchStart', [{ x: 200, y: 200 }]);
    for (let step = 1; step <= 10; step++) {
      await touch('touchMove', [{ x: 200 + 12 * step, y: 200 }]);
    }
    await touch('touchEnd', []);
    await settle(page);
    const after = await screenshot(page, 'embed-after-touch');
    const changed = differingShare(before, after);
    assert.ok(changed > 0.01, `only ${(100 * changed).toFixed(2)}% of the picture changed`);
  });

  test('draws no frames while idle and logs no errors', async () => {
    await settle(session.page);
    assert.equal(await framesWhileIdle(session.page, 2000), 0);
    assert.deepEqual(session.errors, []);
  });
});

describe('failures are explained, not blank', () => {
  async function errorText(page) {
    await page.waitForFunction(() => window.__gimbalError !== undefined, null, { timeout: 60_000 });
    const box = page.locator('#gimbal-error');
    assert.ok(await box.isVisible(), 'the error box is shown');
    return box.innerText();
  }

  test('a browser with neither WebGPU nor WebGL2 gets a message', async () => {
    const session = await server.open('webgl2', '/', { width: 640, height: 400 }, (page) => page.addInitScript(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' || type === 'webgl' ? null : getContext.call(this, type, ...rest);
      };
    }));
    try {
      const text = await errorText(session.page);
      assert.match(text, /WebGPU or WebGL2/);
      await screenshot(session.page, 'no-graphics-message');
    } finally {
      await session.close();
    }
  });

  test('a wasm that fails to load gets a message', async () => {
    const session = await server.open('webgpu', '/', { width: 640, height: 400 }, (page) =>
      page.route('**/gimbal_bg.wasm', (route) => route.fulfill({ status: 404, body: 'missing' })));
    try {
      const text = await errorText(session.page);
      assert.match(text, /could not be loaded/);
      assert.equal(await session.page.locator('#gimbal-loading').count(), 0, 'the spinner is gone');
    } finally {
      await session.close();
    }
  });
});

describe('the loader picks the bundle the browser can run', () => {
  // What Chromium does where WebGPU is offered but no GPU qualifies: at once
  // (the WebGPU download stops), or late (the WebGPU bundle has started and
  // failed, and the fallback needs a new canvas).
  for (const [when, delayMs] of [['at once', 0], ['after the WebGPU bundle started', 1500]]) {
    test(`navigator.gpu without an adapter (${when}) falls back to the WebGL2 bundle`, async () => {
      const session = await server.open('webgl2', '/', { width: 800, height: 500 }, (page) => page.addInitScript((delay) => {
        const noAdapter = () => new Promise((resolve) => setTimeout(() => resolve(null), delay));
        Object.defineProperty(Navigator.prototype, 'gpu', {
          configurable: true,
          get: () => ({ requestAdapter: noAdapter, getPreferredCanvasFormat: () => 'bgra8unorm' }),
        });
      }, delayMs));
      try {
        const info = await waitForFirstFrame(session.page);
        assert.equal(info.backend, 'WebGL2');
        assert.equal(await session.page.evaluate(() => window.__gimbalBundle), 'webgl2');
        assert.equal(await session.page.locator('canvas').count(), 1, 'one canvas on the page');
        await settle(session.page);
        const png = await screenshot(session.page, `no-adapter-fallback-${delayMs}`);
        assert.ok(share(png, isAmber) > 0.005, 'the object is drawn');
      } finally {
        await session.close();
      }
    });
  }
});

describe('the reader\'s language', () => {
  /// The page in a browser whose language is `locale`, with `prepare` run
  /// before it loads: which language the app and the page speak.
  async function spoken(locale, path, name, prepare) {
    const session = await server.open('webgpu', path, { width: 1280, height: 800 }, prepare, { locale });
    try {
      await waitForFirstFrame(session.page);
      await settle(session.page);
      const probe = await session.page.evaluate(() => window.__gimbal);
      const page = await session.page.evaluate(() => document.documentElement.lang);
      await screenshot(session.page, name);
      assert.deepEqual(session.errors, []);
      return { app: probe.lang, page };
    } finally {
      await session.close();
    }
  }

  test('a German browser opens the lab in German, with no lang key', async () => {
    assert.deepEqual(await spoken('de-DE', '/#lesson=euler&theme=light', 'lang-de-browser'), { app: 'de', page: 'de' });
  });

  test('lang=en wins over a German browser, lang=de over an English one', async () => {
    assert.deepEqual(await spoken('de-DE', '/#lesson=euler&theme=light&lang=en', 'lang-en-link'), { app: 'en', page: 'en' });
    assert.deepEqual(await spoken('en-US', '/#lesson=quat&theme=light&lang=de', 'lang-de-link'), { app: 'de', page: 'de' });
  });

  test('the language chosen in Settings on an earlier visit is kept', async () => {
    const chosen = (page) => page.addInitScript(() => window.localStorage.setItem('gimbal-lang', 'de'));
    assert.deepEqual(await spoken('en-US', '/#lesson=matrix&theme=light', 'lang-de-kept', chosen), { app: 'de', page: 'de' });
  });
});
