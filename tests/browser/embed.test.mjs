// Gimbal inside other pages, in Debian's Chromium: the example notes page
// (lazy start, one wasm download), the module's API, a page on another
// origin, the iframe's message protocol, bad state from an attribute, a
// fragment and a message, and every page under a strict
// Content-Security-Policy.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { MODES } from './chromium.mjs';
import { artifacts, differingShare, dist, embedFrames, openUrl, screenshot, settle, share } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

/// The policy the README gives for pages that host Gimbal.
export const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; "
  + "img-src 'self' data:; connect-src 'self'; worker-src 'self'; frame-src 'self'; object-src 'none'; base-uri 'none'";

/// A draw of `match-ghost` from the native build's committed ones.
const matchGhost = JSON.parse(readFileSync(
  new URL('../../crates/gimbal_math/tests/conformance/exercise_seeds.json', import.meta.url), 'utf8'))
  .find((draw) => draw.id === 'match-ghost' && draw.seed === 3);

let gimbal;
before(async () => {
  gimbal = await serveDirectory(dist);
});
after(async () => {
  await gimbal.close();
});

/// The status of the embed on the element `selector` (`viewOf(…).status()`),
/// read through the page's own copy of the module at `moduleUrl`.
function statusOf(page, selector, moduleUrl = '/gimbal-embed.js') {
  return page.evaluate(async ([sel, url]) => {
    const { viewOf } = await import(url);
    return viewOf(document.querySelector(sel))?.status() ?? null;
  }, [selector, moduleUrl]);
}

/// Waits until the embed on `selector` has drawn a frame.
async function waitForEmbed(page, selector, moduleUrl) {
  const deadline = Date.now() + 90_000;
  for (;;) {
    const status = await statusOf(page, selector, moduleUrl);
    if (status?.frames > 0) return status;
    assert.ok(Date.now() < deadline, `the embed ${selector} did not draw: ${JSON.stringify(status)}`);
    await page.waitForTimeout(200);
  }
}

/// Strong colour: the object, its ghosts, the axes (not the grey grid and
/// background, nor black text).
const isColourful = (r, g, b) => Math.max(r, g, b) - Math.min(r, g, b) > 60;

/// The share of strong colour in the element's box.
async function colourIn(page, selector, name) {
  const box = await page.locator(selector).boundingBox();
  const png = await screenshot(page, name);
  const region = {
    x: Math.max(0, Math.round(box.x)),
    y: Math.max(0, Math.round(box.y)),
    width: Math.min(png.width - Math.round(box.x), Math.round(box.width)),
    height: Math.min(png.height - Math.round(box.y), Math.round(box.height)),
  };
  return share(png, isColourful, region);
}

/// Counts the requests for a wasm bundle.
function countWasm(page) {
  const fetched = [];
  page.on('request', (request) => {
    if (request.url().endsWith('.wasm')) fetched.push(request.url());
  });
  return fetched;
}

for (const mode of Object.keys(MODES)) {
  describe(`notes page with four embeds, ${mode}`, () => {
    let session;
    let wasm;
    before(async () => {
      session = await openUrl(mode, `${gimbal.url}/examples/notes.html`, { width: 1280, height: 800 }, async (page) => {
        wasm = countWasm(page);
      });
      await waitForEmbed(session.page, '[data-gimbal*="lesson=affine"]');
      await waitForEmbed(session.page, '#euler-figure');
    });
    after(async () => {
      await session?.close();
    });

    test('the embed below the fold starts only when scrolled to, and one wasm serves all', async () => {
      const { page } = session;
      assert.equal((await statusOf(page, '#below-the-fold')).started, false, 'started before it was near the view');
      await page.locator('#below-the-fold').scrollIntoViewIfNeeded();
      const status = await waitForEmbed(page, '#below-the-fold');
      assert.equal(status.backend, MODES[mode].backend);
      await settle(page, embedFrames());
      const colour = await colourIn(page, '#below-the-fold', `notes-below-the-fold-${mode}`);
      assert.ok(colour > 0.01, `the scrolled-to figure is ${(100 * colour).toFixed(2)}% colour`);
      // Every figure of the page, from one download of one bundle.
      assert.equal(wasm.length, 1, `wasm fetched: ${wasm.join(', ')}`);
      for (const selector of ['[data-gimbal*="lesson=affine"]', '#euler-figure', '[data-gimbal*="lesson=rodrigues"]', '#below-the-fold']) {
        assert.equal((await statusOf(page, selector))?.issues, 0, `${selector} reports a problem with its state`);
      }
      assert.deepEqual(session.errors, []);
    });

    test('saveImage() downloads a PNG of the asked size, transparent if asked', async () => {
      const { page } = session;
      const [download] = await Promise.all([
        // Generous: beside cargo test and two other suites on two cores, a
        // frame of four SwiftShader embeds can take seconds.
        page.waitForEvent('download', { timeout: 180_000 }),
        page.evaluate(async () => {
          const { viewOf } = await import('/gimbal-embed.js');
          await viewOf(document.getElementById('euler-figure')).saveImage({ width: 640, height: 400, transparent: true });
        }),
      ]);
      assert.equal(download.suggestedFilename(), 'gimbal-euler.png');
      const png = PNG.sync.read(readFileSync(await download.path()));
      assert.equal(png.width, 640);
      assert.equal(png.height, 400);
      assert.equal(png.data[3], 0, 'the corner is clear');
      let opaque = 0;
      for (let i = 3; i < png.data.length; i += 4) if (png.data[i] === 255) opaque++;
      assert.ok(opaque > 640 * 400 * 0.01, `only ${opaque} opaque pixels: the object is missing`);
      writeFileSync(join(artifacts, `notes-saved-image-${mode}.png`), PNG.sync.write(png));
    });

    test('the buttons drive the Euler figure through the API', async () => {
      const { page } = session;
      await page.locator('#euler-figure').scrollIntoViewIfNeeded();
      await settle(page, embedFrames());
      const before = await screenshot(page, `notes-euler-before-${mode}`);
      await page.getByRole('button', { name: 'θ = 90° (gimbal lock)' }).click();
      await page.waitForFunction(() => document.getElementById('euler-state').textContent.includes('30,90,20'));
      await settle(page, embedFrames());
      const after = await screenshot(page, `notes-euler-locked-${mode}`);
      assert.ok(differingShare(before, after) > 0.005, 'the figure did not change');
    });
  });
}

describe('the notes page on a phone and on a projector, webgpu', () => {
  for (const [name, viewport] of [['phone', { width: 390, height: 844 }], ['projector', { width: 1920, height: 1080 }]]) {
    test(`${name} ${viewport.width}×${viewport.height}: the figures fit the column and draw`, async () => {
      const session = await openUrl('webgpu', `${gimbal.url}/examples/notes.html`, viewport);
      try {
        const { page } = session;
        await page.locator('#euler-figure').scrollIntoViewIfNeeded();
        await waitForEmbed(page, '#euler-figure');
        await settle(page, embedFrames());
        const box = await page.locator('#euler-figure').boundingBox();
        assert.ok(box.x >= 0 && box.x + box.width <= viewport.width, `the figure overflows: ${JSON.stringify(box)}`);
        assert.ok(box.height >= 240, `the figure is ${box.height} px tall`);
        assert.ok(await colourIn(page, '#euler-figure', `notes-${name}`) > 0.01, 'the figure is not drawn');
        assert.deepEqual(session.errors, []);
      } finally {
        await session.close();
      }
    });
  }
});

describe('the module API, webgpu', () => {
  let session;
  before(async () => {
    session = await openUrl('webgpu', `${gimbal.url}/examples/notes.html`, { width: 1280, height: 800 });
    await waitForEmbed(session.page, '#euler-figure');
  });
  after(async () => {
    await session?.close();
  });

  /// The Euler figure's handle, as `window.view` in the page.
  const exposeView = (page) => page.evaluate(async () => {
    const { viewOf } = await import('/gimbal-embed.js');
    window.view = viewOf(document.getElementById('euler-figure'));
  });

  test('set then get gives the state back, every key written', async () => {
    await exposeView(session.page);
    const got = await session.page.evaluate(async () => {
      await window.view.set('lesson=euler&rotation=euler:ZYX:10,20,30');
      return window.view.get();
    });
    assert.match(got, /^lesson=euler&rotation=euler:ZYX:10,20,30&convention=ZYX&cam=/);
  });

  test('a bad state is refused, shown in the embed, and the view kept', async () => {
    const { page } = session;
    await exposeView(page);
    const result = await page.evaluate(async () => {
      const before = window.view.get();
      try {
        await window.view.set('lesson=euler&decimals=99');
        return { refused: false };
      } catch (error) {
        return { refused: true, message: error.message, kept: window.view.get() === before };
      }
    });
    assert.ok(result.refused, 'the bad state was taken');
    assert.match(result.message, /decimals/);
    assert.ok(result.kept, 'the view changed');
    await page.waitForFunction(() => window.view.status().issues === 1);
    await page.locator('#euler-figure').scrollIntoViewIfNeeded();
    await settle(page, embedFrames());
    await screenshot(page, 'embed-refused-state');
  });

  test('a drag in the embed sends a change event with the new link', async () => {
    const { page } = session;
    await exposeView(page);
    await page.evaluate(() => {
      window.__changes = [];
      window.view.on('change', (state) => window.__changes.push(state));
    });
    const before = await page.evaluate(() => window.view.get());
    await page.locator('#euler-figure').scrollIntoViewIfNeeded();
    const box = await page.locator('#euler-figure').boundingBox();
    const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let step = 1; step <= 8; step++) await page.mouse.move(x + 15 * step, y + 4 * step);
    await page.mouse.up();
    await page.waitForFunction(() => window.__changes.length > 0);
    const [changes, now] = await page.evaluate(() => [window.__changes, window.view.get()]);
    assert.equal(changes.at(-1), now);
    const cam = (link) => new URLSearchParams(link).get('cam');
    assert.notEqual(cam(now), cam(before), 'the camera did not move');
  });

  test('destroy() stops the embed and empties its box', async () => {
    const left = await session.page.evaluate(() => {
      window.view.destroy();
      return document.getElementById('euler-figure').childElementCount;
    });
    assert.equal(left, 0);
    assert.deepEqual(session.errors, []);
  });
});

describe('notes on another origin, webgpu', () => {
  let notes;
  let folder;
  before(async () => {
    folder = mkdtempSync(join(tmpdir(), 'gimbal-notes-'));
    const module = `${gimbal.url}/gimbal-embed.js`;
    const page = (body) => `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body>${body}
      <script type="module" src="${module}"></script></body></html>`;
    writeFileSync(join(folder, 'cross.html'), page(
      '<div id="fig" data-gimbal="lesson=rodrigues" style="width: 480px; height: 320px"></div>',
    ));
    writeFileSync(join(folder, 'bad.html'), page(
      '<div id="fig" data-gimbal="lesson=nowhere&amp;rotation=euler:ZYX:10,20,30" style="width: 480px; height: 320px"></div>',
    ));
    // Two iframes: one lets this page drive it, one does not.
    const frames = (origin) => `<iframe id="allowed" src="${gimbal.url}/embed.html?origins=${encodeURIComponent(origin)}#lesson=euler" width="480" height="320"></iframe>
      <iframe id="other" src="${gimbal.url}/embed.html#lesson=euler" width="480" height="320"></iframe>`;
    writeFileSync(join(folder, 'frames.js'), `
      window.__messages = [];
      window.addEventListener('message', (event) => window.__messages.push({ origin: event.origin, ...event.data }));
      window.send = (id, message) => document.getElementById(id).contentWindow.postMessage(message, '${gimbal.url}');`);
    notes = await serveDirectory(folder, { host: 'localhost' });
    writeFileSync(join(folder, 'frames.html'), `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body>
      ${frames(notes.url)}<script src="frames.js"></script></body></html>`);
    // An exercise in a frame that lets this page hear its answers.
    const exercise = `${gimbal.url}/embed.html?origins=${encodeURIComponent(notes.url)}#lesson=quat&rotation=${matchGhost.answer}&exercise=match-ghost&seed=${matchGhost.seed}`;
    writeFileSync(join(folder, 'exercise.html'), `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body style="margin: 0">
      <iframe id="allowed" src="${exercise}" width="720" height="540" style="border: 0"></iframe><script src="frames.js"></script></body></html>`);
  });
  after(async () => {
    await notes?.close();
    rmSync(folder, { recursive: true, force: true });
  });

  test('the module mounts from another origin and finds its wasm beside itself', async () => {
    const session = await openUrl('webgpu', `${notes.url}/cross.html`, { width: 640, height: 480 });
    try {
      const status = await waitForEmbed(session.page, '#fig', `${gimbal.url}/gimbal-embed.js`);
      assert.equal(status.issues, 0);
      await settle(session.page, embedFrames(`${gimbal.url}/gimbal-embed.js`));
      assert.ok(await colourIn(session.page, '#fig', 'embed-cross-origin') > 0.01, 'the object is not drawn');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });

  test('a bad state in the attribute is reported in the embed, which still runs', async () => {
    const session = await openUrl('webgpu', `${notes.url}/bad.html`, { width: 640, height: 480 });
    try {
      const status = await waitForEmbed(session.page, '#fig', `${gimbal.url}/gimbal-embed.js`);
      assert.equal(status.issues, 1, 'the unknown lesson is reported');
      await screenshot(session.page, 'embed-bad-attribute');
    } finally {
      await session.close();
    }
  });

  test('the iframe answers messages from an allowed origin and ignores the others', async () => {
    const session = await openUrl('webgpu', `${notes.url}/frames.html`, { width: 1000, height: 400 });
    const { page } = session;
    try {
      await page.waitForFunction(() => window.__messages.some((m) => m.type === 'gimbal:ready'), null, { timeout: 90_000 });
      const ready = await page.evaluate(() => window.__messages.filter((m) => m.type === 'gimbal:ready'));
      assert.equal(ready.length, 1, 'only the frame that allows this page tells it');
      assert.equal(ready[0].origin, gimbal.url);

      await page.evaluate(() => window.send('allowed', { type: 'gimbal:set', id: 1, state: 'lesson=euler&rotation=euler:ZYX:0,90,0' }));
      await page.waitForFunction(() => window.__messages.some((m) => m.id === 1));
      const done = await page.evaluate(() => window.__messages.find((m) => m.id === 1));
      assert.equal(done.ok, true, done.error);
      assert.match(done.state, /rotation=euler:ZYX:0,90,0/);
      await page.evaluate(() => window.send('allowed', { type: 'gimbal:get', id: 2 }));
      await page.waitForFunction(() => window.__messages.some((m) => m.id === 2));
      assert.equal((await page.evaluate(() => window.__messages.find((m) => m.id === 2))).state, done.state);

      // A bad state by message: refused, said why, and shown in the embed.
      await page.evaluate(() => window.send('allowed', { type: 'gimbal:set', id: 3, state: 'lesson=euler&unit=furlongs' }));
      await page.waitForFunction(() => window.__messages.some((m) => m.id === 3));
      const refused = await page.evaluate(() => window.__messages.find((m) => m.id === 3));
      assert.equal(refused.ok, false);
      assert.match(refused.error, /unit/);
      const allowedFrame = page.frameLocator('#allowed');
      assert.ok(allowedFrame, 'the frame is there');
      const frame = page.frames().find((f) => f.url().includes('origins='));
      await frame.waitForFunction(() => window.__gimbal?.linkIssues === 1);

      // The frame that did not allow this origin ignores it.
      const other = page.frames().find((f) => f.url().startsWith(`${gimbal.url}/embed.html#`));
      await other.waitForFunction(() => (window.__gimbal?.frames ?? 0) > 0, null, { timeout: 90_000 });
      await page.evaluate(() => window.send('other', { type: 'gimbal:set', id: 4, state: 'lesson=quat' }));
      await page.waitForTimeout(1500);
      assert.equal(await page.evaluate(() => window.__messages.some((m) => m.id === 4)), false, 'a reply went out');
      assert.equal(await other.evaluate(() => window.__gimbal.lesson), 'euler', 'the message was obeyed');
      await screenshot(page, 'embed-frames-messages');
    } finally {
      await session.close();
    }
  });

  test('a frame tells its page each judged answer, which the module reports as an answer event', async () => {
    const session = await openUrl('webgpu', `${notes.url}/exercise.html`, { width: 800, height: 600 });
    const { page } = session;
    try {
      await page.waitForFunction(() => window.__messages.some((m) => m.type === 'gimbal:ready'), null, { timeout: 90_000 });
      const frame = page.frames().find((f) => f.url().includes('exercise=match-ghost'));
      // The module's own event, heard inside the frame.
      await frame.evaluate(async () => {
        const { mounted } = await import('/gimbal-embed.js');
        window.__answers = [];
        mounted()[0].on('answer', (answer) => window.__answers.push(answer));
      });
      // Check, clicked where the frame drew it once the frame has settled:
      // on a slow machine the exercise's window still grows over its first
      // frames, and a button read too early has moved by the click.
      const check = async () => {
        await frame.waitForFunction(() => window.__gimbal?.exercise?.check);
        await settle(frame);
        const [x, y, width, height] = await frame.evaluate(() => window.__gimbal.exercise.check);
        const box = await page.locator('#allowed').boundingBox();
        await page.mouse.move(box.x + x + width / 2, box.y + y + height / 2);
        await page.mouse.click(box.x + x + width / 2, box.y + y + height / 2);
      };
      await check();
      await page.waitForFunction(() => window.__messages.some((m) => m.type === 'gimbal:answer'), null, { timeout: 60_000 });
      const right = await page.evaluate(() => window.__messages.find((m) => m.type === 'gimbal:answer'));
      assert.equal(right.origin, gimbal.url);
      assert.deepEqual(
        [right.exercise, right.seed, right.correct, right.diagnosis, right.attempts, right.link],
        ['match-ghost', matchGhost.seed, true, null, 1, `exercise=match-ghost&seed=${matchGhost.seed}`],
      );
      assert.equal(right.url, `${gimbal.url}/index.html#exercise=match-ghost&seed=${matchGhost.seed}`);
      assert.match(right.answer, /^axis:/);
      // Turned the other way: wrong, and diagnosed; the attempts go on.
      const inverse = matchGhost.answer.replace(/,([^,]+)$/, (_, angle) => `,${-Number(angle)}`);
      await page.evaluate((state) => window.send('allowed', { type: 'gimbal:set', id: 5, state }),
        `lesson=quat&rotation=${inverse}&exercise=match-ghost&seed=${matchGhost.seed}`);
      await page.waitForFunction(() => window.__messages.some((m) => m.id === 5));
      await check();
      await page.waitForFunction(() => window.__messages.filter((m) => m.type === 'gimbal:answer').length === 2, null, { timeout: 60_000 });
      const wrong = await page.evaluate(() => window.__messages.filter((m) => m.type === 'gimbal:answer')[1]);
      assert.deepEqual([wrong.correct, wrong.diagnosis, wrong.attempts], [false, 'inverse', 2]);
      const heard = await frame.evaluate(() => window.__answers.map((a) => [a.correct, a.diagnosis, a.attempts]));
      assert.deepEqual(heard, [[true, null, 1], [false, 'inverse', 2]]);
      await screenshot(page, 'embed-exercise-answered');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});

describe('a bad fragment in embed.html, webgpu', () => {
  test('is reported in the frame, which still draws', async () => {
    const session = await openUrl('webgpu', `${gimbal.url}/embed.html#lesson=euler&decimals=-1`, { width: 480, height: 320 });
    try {
      await session.page.waitForFunction(() => (window.__gimbal?.frames ?? 0) > 0, null, { timeout: 90_000 });
      assert.equal(await session.page.evaluate(() => window.__gimbal.linkIssues), 1);
      await settle(session.page);
      await screenshot(session.page, 'embed-bad-fragment');
    } finally {
      await session.close();
    }
  });
});

describe('under the README\'s Content-Security-Policy, webgpu', () => {
  let strict;
  before(async () => {
    strict = await serveDirectory(dist, { headers: { 'Content-Security-Policy': CSP } });
  });
  after(async () => {
    await strict?.close();
  });

  for (const [path, selector] of [['/', null], ['/examples/notes.html', '#euler-figure'], ['/embed.html#lesson=quat', null]]) {
    test(`${path} runs with no violation`, async () => {
      const session = await openUrl('webgpu', `${strict.url}${path}`, { width: 1280, height: 800 }, (page) => page.addInitScript(() => {
        window.__violations = [];
        document.addEventListener('securitypolicyviolation', (event) => {
          window.__violations.push(`${event.violatedDirective}: ${event.blockedURI}`);
        });
      }));
      const { page } = session;
      try {
        if (selector) await waitForEmbed(page, selector);
        else await page.waitForFunction(() => (window.__gimbal?.frames ?? 0) > 0, null, { timeout: 90_000 });
        await settle(page, selector ? embedFrames() : undefined);
        assert.deepEqual(await page.evaluate(() => window.__violations), []);
        assert.deepEqual(session.errors, []);
        const png = await screenshot(page, `csp-${path.replace(/[^a-z]+/g, '-')}`);
        assert.ok(share(png, isColourful) > 0.003, 'nothing drawn');
      } finally {
        await session.close();
      }
    });
  }
});
