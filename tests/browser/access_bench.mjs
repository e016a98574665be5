// What the accessibility mirror costs a frame: the lab's Euler lesson
// dragged for 150 pointer moves, with the mirror off (as a page starts) and
// on (`a11y=1`), in headless Chromium on SwiftShader WebGPU. A benchmark
// (`cargo xtask bench` runs it), never a test: it prints numbers and
// asserts nothing about them.
//
//   node access_bench.mjs [--runs 3] DIST

import { launch } from './chromium.mjs';
import { waitUntil } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const args = process.argv.slice(2);
let runs = 3;
let dist = null;
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--runs') runs = Number(args[++i]);
  else dist = args[i];
}
if (!dist || !(runs >= 1)) {
  console.error('usage: node access_bench.mjs [--runs N] DIST');
  process.exit(2);
}

const MOVES = 150;

/// Milliseconds per frame while the view is dragged, and the mirror's
/// element count, on a fresh browser.
async function dragged(url, mirrored) {
  const { page, close } = await launch('webgpu', { width: 1400, height: 900 });
  try {
    await page.goto(url);
    await waitUntil(page, () => (window.__gimbal?.frames ?? 0) > 0, undefined, { what: 'the first frame' });
    if (mirrored) {
      await waitUntil(page, () => document.querySelector('.gimbal-mirror [role="img"]'), undefined, { what: 'the mirror' });
    }
    const view = await page.evaluate(() => {
      const [x, y, width, height] = window.__gimbal.viewports[0];
      return { x: x + width / 2, y: y + height / 2 };
    });
    await page.mouse.move(view.x, view.y);
    await page.mouse.down();
    const frames0 = await page.evaluate(() => window.__gimbal.frames);
    const t0 = Date.now();
    for (let i = 0; i < MOVES; i++) {
      await page.mouse.move(view.x + 120 * Math.sin(i / 10), view.y + 40 * Math.cos(i / 13));
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
    }
    const ms = Date.now() - t0;
    await page.mouse.up();
    const frames = (await page.evaluate(() => window.__gimbal.frames)) - frames0;
    const elements = await page.evaluate(() => document.querySelectorAll('.gimbal-mirror *').length);
    return { perFrame: ms / Math.max(frames, 1), elements };
  } finally {
    await close();
  }
}

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

const server = await serveDirectory(dist);
try {
  const results = {};
  for (const [name, fragment, mirrored] of [['mirror off', '#lesson=euler', false], ['mirror on', '#lesson=euler&a11y=1', true]]) {
    const samples = [];
    let elements = 0;
    for (let run = 0; run < runs; run++) {
      const sample = await dragged(`${server.url}/${fragment}`, mirrored);
      samples.push(sample.perFrame);
      elements = sample.elements;
    }
    results[name] = median(samples);
    console.log(`${name.padEnd(12)} ${results[name].toFixed(1).padStart(7)} ms a frame (median of ${runs}), ${elements} mirror elements`);
  }
  console.log(`mirror on / off: ${(results['mirror on'] / results['mirror off']).toFixed(2)}×`);
} finally {
  await server.close();
}
