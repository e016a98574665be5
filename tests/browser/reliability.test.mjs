// When Gimbal itself fails, or the GPU goes away, in Debian's Chromium: a
// panic (forced by the bundle's test hook) replaces the frozen canvas with a
// notice that says what happened, keeps the view's link and reloads, in the
// lab's page and in every embed's box, whose host page hears an `error`
// event; a WebGPU device destroyed under the lab or the embeds, and a
// WebGL2 context lost and restored under the lab or an embed, and the view
// draws again, as it was.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { differingShare, dist, openUrl, screenshot, settle, waitForFirstFrame, waitUntil } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

let server;
before(async () => {
  server = await serveDirectory(dist, {
    files: {
      '/two-figures.html': `<!doctype html><meta charset="utf-8"><title>Two figures</title>
<div id="a" style="width: 480px; height: 300px"></div>
<div id="b" style="width: 480px; height: 300px"></div>
<script type="module">
  import { mount } from './gimbal-embed.js';
  window.heard = [];
  for (const [id, state] of [['a', 'lesson=quat&rotation=axis:0,0,1,45'], ['b', 'lesson=euler']]) {
    const view = await mount(document.getElementById(id), { state, controls: 'none', lazy: false });
    view.on('error', (event) => window.heard.push({ id, ...event }));
  }
</script>`,
    },
  });
});
after(async () => {
  await server?.close();
});

/// Asks the page's bundle (the one the page loaded: same URL, same module)
/// to panic in its next frame, and makes one: the pointer moves over the
/// view (an idle app draws none).
async function forcePanic(page, bundleOf = () => window.__gimbalBundle) {
  await page.evaluate(async (bundle) => {
    const glue = await import(bundle === 'webgl2' ? './gimbal.js' : './webgpu/gimbal.js');
    glue.panic_in_next_frame_for_tests();
  }, await page.evaluate(bundleOf));
  await page.mouse.move(300, 200);
  await page.mouse.move(320, 210);
}

describe('a panic in the lab page', () => {
  let session;
  after(async () => {
    await session?.close();
  });

  test('is a notice in the page\'s language with the view\'s link and a reload that brings the view back', async () => {
    const link = 'lesson=euler&rotation=euler:ZYX:30,20,10&lang=de';
    session = await openUrl('webgpu', `${server.url}/#${link}`, { width: 1000, height: 640 });
    const { page } = session;
    await waitForFirstFrame(page);
    // The link as the app wrote it back into the address bar.
    const shown = await page.evaluate(() => decodeURIComponent(window.location.hash));
    assert.match(shown, /rotation=euler:ZYX:30,20,10/);
    await forcePanic(page);
    await waitUntil(page, () => window.__gimbalPanic !== undefined, null, { what: 'the panic notice' });
    const notice = await page.evaluate(() => {
      const box = document.getElementById('gimbal-error');
      return {
        shown: !box.hidden,
        title: box.querySelector('h1').textContent,
        text: box.querySelector('[role=alert] p, .gimbal-stopped p')?.textContent,
        link: box.querySelector('a')?.href,
        reload: box.querySelector('button')?.textContent,
        canvasHidden: document.getElementById('gimbal-canvas').hidden,
      };
    });
    await screenshot(page, 'panic-lab-de');
    assert.equal(notice.shown, true);
    assert.equal(notice.canvasHidden, true, 'the frozen canvas is gone');
    assert.equal(notice.title, 'Gimbal wurde angehalten');
    assert.match(notice.text, /interne[nm] Fehler.*a panic asked for by a test/);
    assert.equal(decodeURIComponent(new URL(notice.link).hash), shown);
    assert.equal(notice.reload, 'Neu laden');
    await page.click('#gimbal-error button');
    await waitForFirstFrame(page);
    const after = await page.evaluate(() => ({ lesson: window.__gimbal.lesson, hash: decodeURIComponent(window.location.hash) }));
    assert.equal(after.lesson, 'euler');
    assert.equal(after.hash, shown);
  });
});

describe('a panic in a page of embeds', () => {
  let session;
  after(async () => {
    await session?.close();
  });

  test('shows in every embed\'s box, and the host page hears an error event from each', async () => {
    session = await openUrl('webgpu', `${server.url}/two-figures.html`, { width: 1000, height: 700 });
    const { page } = session;
    await waitUntil(page, async () => {
      const { mounted } = await import('./gimbal-embed.js');
      return mounted().length === 2 && mounted().every((view) => view.status().frames > 0);
    }, null, { what: 'both figures drawn' });
    await forcePanic(page, async () => {
      const { mounted } = await import('./gimbal-embed.js');
      return mounted()[0].status().backend === 'WebGPU' ? 'webgpu' : 'webgl2';
    });
    await waitUntil(page, () => window.heard.length === 2, null, { what: 'two error events' });
    const seen = await page.evaluate(async () => {
      const { mounted } = await import('./gimbal-embed.js');
      return {
        heard: window.heard,
        stopped: mounted().map((view) => view.status().stopped),
        boxes: ['a', 'b'].map((id) => ({
          canvas: document.querySelector(`#${id} canvas`) !== null,
          text: document.querySelector(`#${id} [role=alert]`)?.textContent ?? '',
          link: document.querySelector(`#${id} a`)?.href ?? '',
        })),
      };
    });
    await screenshot(page, 'panic-embeds');
    assert.deepEqual(seen.stopped, [true, true]);
    for (const [i, id] of ['a', 'b'].entries()) {
      const box = seen.boxes[i];
      assert.equal(box.canvas, false, `#${id}: the frozen canvas is gone`);
      assert.match(box.text, /internal error \(a panic asked for by a test/, `#${id}`);
      assert.match(box.text, /Reload/, `#${id}`);
      assert.ok(box.link.includes('/index.html#lesson='), `#${id}: ${box.link}`);
    }
    const byId = Object.fromEntries(seen.heard.map((event) => [event.id, event]));
    assert.match(byId.a.link, /rotation=axis(:|%3A)0,0,1,45|lesson=quat/);
    assert.match(byId.b.message, /a panic asked for by a test/);
  });
});

/// Keeps every WebGPU device the page asks for in `window.__devices`, so
/// that a test can destroy one as a driver reset would lose it.
const keepDevices = (page) => page.addInitScript(() => {
  window.__devices = [];
  if (!('GPUAdapter' in window)) return;
  const request = GPUAdapter.prototype.requestDevice;
  GPUAdapter.prototype.requestDevice = async function requestDevice(...args) {
    const device = await request.apply(this, args);
    window.__devices.push(device);
    return device;
  };
});

/// Whether the page, its toast taken away, shows what `before` showed
/// (within a hundredth of its pixels).
async function redrawnAsBefore(page, before) {
  await page.evaluate(() => document.querySelectorAll('.gimbal-toast').forEach((toast) => toast.remove()));
  await settle(page);
  const now = await screenshot(page, 'gpu-redrawn');
  const changed = differingShare(before, now);
  if (changed >= 0.01) console.log(`# ${(100 * changed).toFixed(2)} % of the pixels differ after the restart`);
  return changed < 0.01;
}

/// Waits for the lab's `count`th restart to draw, and returns what it shows.
async function afterRestart(page, count) {
  await waitUntil(page, (n) => window.__gimbalRestarts?.length === n && (window.__gimbal?.frames ?? 0) > 2, count, { what: `restart ${count}` });
  return page.evaluate(() => ({
    backend: window.__gimbal.backend,
    lesson: window.__gimbal.lesson,
    hash: decodeURIComponent(window.location.hash),
    toast: [...document.querySelectorAll('.gimbal-toast')].at(-1)?.textContent ?? '',
    canvases: document.querySelectorAll('canvas').length,
  }));
}

describe('a lost GPU under the lab page', () => {
  let session;
  after(async () => {
    await session?.close();
  });

  test('WebGPU\'s device destroyed: a new device draws the same view, and new links; without an adapter, WebGL2 does', async () => {
    session = await openUrl('webgpu', `${server.url}/#lesson=quat&rotation=axis:0,0,1,45`, { width: 1000, height: 640 }, keepDevices);
    const { page, errors } = session;
    await waitForFirstFrame(page);
    await settle(page);
    const shown = await page.evaluate(() => decodeURIComponent(window.location.hash));
    const before = await screenshot(page, 'gpu-lost-webgpu-before');
    await page.evaluate(() => window.__devices.at(-1).destroy());
    const again = await afterRestart(page, 1);
    assert.deepEqual([again.backend, again.lesson, again.hash, again.canvases], ['WebGPU', 'quat', shown, 1]);
    assert.match(again.toast, /started drawing again/);
    await screenshot(page, 'gpu-lost-webgpu-again');
    assert.ok(await redrawnAsBefore(page, before), 'the view is drawn again as it was');
    // A link opened after the loss is drawn (it was not, frozen).
    await page.evaluate(() => { window.location.hash = '#lesson=euler'; });
    await waitUntil(page, () => window.__gimbal.lesson === 'euler', null, { what: 'the new link' });

    // The browser gives no adapter any more: the WebGL2 bundle takes over.
    const view = await page.evaluate(() => decodeURIComponent(window.location.hash));
    await page.evaluate(() => {
      navigator.gpu.requestAdapter = async () => null;
      window.__devices.at(-1).destroy();
    });
    const fallen = await afterRestart(page, 2);
    assert.deepEqual([fallen.backend, fallen.lesson, fallen.hash], ['WebGL2', 'euler', view]);
    assert.match(fallen.toast, /WebGL2/);
    await screenshot(page, 'gpu-lost-fell-back-to-webgl2');
    for (const error of errors) console.log(`# console, with the device lost: ${error}`);
  });

  test('a WebGL2 context lost and restored: the view draws again, as it was', async () => {
    await session?.close();
    session = await openUrl('webgl2', `${server.url}/#lesson=matrix&rotation=axis:1,0,0,30`, { width: 1000, height: 640 });
    const { page } = session;
    await waitForFirstFrame(page);
    await settle(page);
    const shown = await page.evaluate(() => decodeURIComponent(window.location.hash));
    const before = await screenshot(page, 'webgl2-context-before');
    await page.evaluate(() => {
      const ext = document.getElementById('gimbal-canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
      ext.loseContext();
      setTimeout(() => ext.restoreContext(), 300);
    });
    const again = await afterRestart(page, 1);
    assert.deepEqual([again.backend, again.lesson, again.hash], ['WebGL2', 'matrix', shown]);
    await screenshot(page, 'webgl2-context-restored');
    assert.ok(await redrawnAsBefore(page, before), 'the view is drawn again as it was');
  });
});

describe('a lost WebGL2 context under an embed', () => {
  let session;
  after(async () => {
    await session?.close();
  });

  test('the figure whose context was lost and restored starts again, the other draws on', async () => {
    session = await openUrl('webgl2', `${server.url}/two-figures.html`, { width: 1000, height: 700 });
    const { page } = session;
    const statuses = () => page.evaluate(async () => (await import('./gimbal-embed.js')).mounted().map((v) => v.status()));
    await waitUntil(page, async () => {
      const { mounted } = await import('./gimbal-embed.js');
      return mounted().length === 2 && mounted().every((v) => v.status().frames > 2);
    }, null, { what: 'both figures drawn' });
    const links = () => page.evaluate(async () => (await import('./gimbal-embed.js')).mounted().map((v) => v.get()));
    const before = await links();
    await page.evaluate(() => {
      const ext = document.querySelector('#a canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
      ext.loseContext();
      setTimeout(() => ext.restoreContext(), 300);
    });
    await waitUntil(page, async () => {
      const { mounted } = await import('./gimbal-embed.js');
      const [a, b] = mounted().map((v) => v.status());
      return a.restarts === 1 && a.frames > 2 && b.restarts === 0;
    }, null, { what: 'the first figure restarted' });
    assert.deepEqual(await links(), before);
    assert.deepEqual((await statuses()).map((s) => s.backend), ['WebGL2', 'WebGL2']);
    const said = await page.evaluate(() => document.querySelector('#a .gimbal-toast')?.textContent);
    assert.match(said, /started drawing again/);
    await screenshot(page, 'webgl2-embed-context-restored');
  });
});

describe('a lost WebGPU device under embeds', () => {
  let session;
  after(async () => {
    await session?.close();
  });

  test('every figure on the shared device starts again, at its view; without an adapter, on WebGL2', async () => {
    session = await openUrl('webgpu', `${server.url}/two-figures.html`, { width: 1000, height: 700 }, keepDevices);
    const { page } = session;
    const drawn = (restarts) => waitUntil(page, async (n) => {
      const { mounted } = await import('./gimbal-embed.js');
      return mounted().length === 2 && mounted().every((v) => v.status().restarts === n && v.status().frames > 2);
    }, restarts, { what: `both figures drawn after ${restarts} restarts` });
    await drawn(0);
    const links = () => page.evaluate(async () => (await import('./gimbal-embed.js')).mounted().map((v) => v.get()));
    const before = await links();
    assert.equal(await page.evaluate(() => window.__devices.length), 1, 'the figures share one device');
    await page.evaluate(() => window.__devices[0].destroy());
    await drawn(1);
    assert.deepEqual(await links(), before);
    const backends = await page.evaluate(async () => (await import('./gimbal-embed.js')).mounted().map((v) => v.status().backend));
    assert.deepEqual(backends, ['WebGPU', 'WebGPU']);
    const said = await page.evaluate(() => [...document.querySelectorAll('.gimbal-toast')].map((t) => t.textContent));
    assert.equal(said.length, 2);
    for (const text of said) assert.match(text, /started drawing again/);
    await screenshot(page, 'gpu-lost-embeds-again');

    // No adapter any more: the page's figures move to the WebGL2 wasm.
    await page.evaluate(() => {
      navigator.gpu.requestAdapter = async () => null;
      window.__devices.at(-1).destroy();
    });
    await drawn(2);
    assert.deepEqual(await links(), before);
    const fallen = await page.evaluate(async () => (await import('./gimbal-embed.js')).mounted().map((v) => v.status().backend));
    assert.deepEqual(fallen, ['WebGL2', 'WebGL2']);
    const told = await page.evaluate(() => [...document.querySelectorAll('.gimbal-toast')].map((t) => t.textContent));
    for (const text of told) assert.match(text, /WebGL2/);
    await screenshot(page, 'gpu-lost-embeds-fell-back-to-webgl2');
  });
});

describe('a page opened while `cargo xtask serve` still builds the WebGL2 bundle', () => {
  let session;
  after(async () => {
    await session?.close();
  });

  test('says so in the page\'s language, and draws once the bundle is there', async () => {
    // As `serve` answers until the bundle is built: 503 and Retry-After.
    let refused = 0;
    const building = async (page) => page.route('**/gimbal_bg.wasm', (route) => {
      if (new URL(route.request().url()).pathname !== '/gimbal_bg.wasm' || refused >= 2) return route.continue();
      refused++;
      return route.fulfill({ status: 503, headers: { 'Retry-After': '1' }, body: 'being built' });
    });
    session = await openUrl('webgl2', `${server.url}/#lang=de`, { width: 900, height: 560 }, building);
    const { page, errors } = session;
    await waitUntil(page, () => window.__gimbalWaitedForBundle !== undefined, null, { what: 'the wait for the bundle' });
    const told = await page.evaluate(() => document.querySelector('#gimbal-loading p')?.textContent);
    assert.match(told, /WebGL2.*noch gebaut/);
    const status = await waitForFirstFrame(page);
    assert.equal(status.backend, 'WebGL2');
    assert.equal(refused, 2, 'the page asked again after each 503');
    assert.equal(await page.evaluate(() => window.__gimbalWaitedForBundle), 'webgl2');
    // The 503s are the only errors: the glue was never imported before the wasm was there.
    assert.deepEqual(errors.filter((e) => !e.includes('503')), []);
  });
});
