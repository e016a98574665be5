// Figures on slides, in Debian's Chromium: a reveal.js 6 deck (npm
// `reveal.js`) scales its 960 × 700 slides to the window with a transform,
// larger at 1600 × 1000 (1.37) and smaller at 800 × 600 (0.8), and a page
// may enlarge a column with CSS `zoom`. An 800 × 480 figure must draw in
// the device pixels it covers on screen, and a click where its folded
// controls are seen must open them; in an `embed.html` iframe on a slide
// the click must land too.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { crop, differingShare, dist, openUrl, screenshot, waitUntil } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const reveal = new URL('./node_modules/reveal.js/dist/', import.meta.url).pathname;

const DECK = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Deck</title>
<link rel="icon" href="/favicon.svg" type="image/svg+xml"><link rel="stylesheet" href="/reveal/reveal.css"></head><body>
<div class="reveal"><div class="slides">
  <section><h3>A figure on a slide</h3>
    <div id="fig" data-gimbal="lesson=matrix" style="width: 800px; height: 480px; margin: 0 auto"></div></section>
  <section><iframe id="frame" src="/embed.html#lesson=matrix" width="800" height="480"></iframe></section>
</div></div>
<script type="module" src="/gimbal-embed.js"></script>
<script type="module" src="/deck.js"></script></body></html>`;

const DECK_JS = `import Reveal from '/reveal/reveal.mjs';
const deck = new Reveal({ width: 960, height: 700, hash: false, transition: 'none', controls: false, progress: false });
await deck.initialize();
window.__deck = deck;`;

/// A page whose column is enlarged by CSS `zoom`, as some decks scale.
const ZOOMED = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Zoomed</title>
<link rel="icon" href="/favicon.svg" type="image/svg+xml"></head><body style="margin: 0">
  <div id="column" style="zoom: 1.5; width: 820px; padding: 10px">
    <div id="fig" data-gimbal="lesson=matrix" style="width: 800px; height: 480px"></div></div>
<script type="module" src="/gimbal-embed.js"></script></body></html>`;

let server;
before(async () => {
  server = await serveDirectory(dist, {
    files: {
      '/zoomed.html': ZOOMED,
      '/deck.html': DECK,
      '/deck.js': DECK_JS,
      '/reveal/reveal.css': readFileSync(`${reveal}reveal.css`),
      '/reveal/reveal.mjs': readFileSync(`${reveal}reveal.mjs`),
    },
  });
});
after(async () => {
  await server.close();
});

/// Clicks where the folded controls' pill of an 800 × 480 view in `box`
/// is seen (about 60 × 22 px in from its lower-left corner, scaled), and
/// returns the share of the view that changed (the open panel's text: the
/// panel is nearly the view's grey).
async function clickThePill(page, box, name) {
  const scale = box.width / 800;
  const before = crop(await screenshot(page, `${name}-before`), box);
  await page.mouse.click(box.x + 60 * scale, box.y + box.height - 22 * scale);
  await page.waitForTimeout(1000);
  const after = crop(await screenshot(page, `${name}-after`), box);
  return differingShare(before, after);
}

/// The figure `#fig` of `path`, shown `scale` times its size, is drawn in
/// the device pixels it covers and opens its controls where they are seen;
/// then `more(page)`, on the same page.
async function figureFits(path, width, height, scale, more = async () => {}) {
  const session = await openUrl('webgpu', `${server.url}${path}`, { width, height });
  const { page, errors } = session;
  try {
    await waitUntil(page, async () => {
      const { viewOf } = await import('/gimbal-embed.js');
      return viewOf(document.querySelector('#fig'))?.status().frames > 1;
    });
    await page.waitForTimeout(500);
    const canvas = await page.evaluate(() => {
      const element = document.querySelector('#fig canvas');
      const seen = element.getBoundingClientRect();
      return { pixels: [element.width, element.height], seen: [seen.width, seen.height], dpr: devicePixelRatio };
    });
    assert.ok(Math.abs(canvas.seen[0] / 800 - scale) < 0.02, `the page scales the figure by ${canvas.seen[0] / 800}`);
    for (const i of [0, 1]) {
      assert.ok(Math.abs(canvas.pixels[i] - canvas.seen[i] * canvas.dpr) <= 1,
        `canvas ${canvas.pixels} for ${canvas.seen} seen`);
    }
    const box = await page.locator('#fig').boundingBox();
    const changed = await clickThePill(page, box, `slides${path.replace(/\W+/g, '-')}${width}x${height}`);
    assert.ok(changed > 0.04, `the controls opened (${(changed * 100).toFixed(1)} % changed)`);
    await more(page);
    assert.deepEqual(errors, []);
  } finally {
    await session.close();
  }
}

/// On the deck's second slide, an `embed.html` iframe's folded controls
/// open from a click where they are seen.
async function iframeTakesTheClick(page) {
  const [width, height] = [page.viewportSize().width, page.viewportSize().height];
  await page.evaluate(() => window.__deck.slide(1));
  const frame = page.frames().find((f) => f.url().includes('/embed.html'));
  await frame.waitForFunction(() => (window.__gimbal?.frames ?? 0) > 1, null, { timeout: 90_000 });
  await page.waitForTimeout(500);
  const box = await page.locator('#frame').boundingBox();
  const changed = await clickThePill(page, box, `slides-iframe-${width}x${height}`);
  assert.ok(changed > 0.04, `the iframe's controls opened (${(changed * 100).toFixed(1)} % changed)`);
}

describe('a page enlarged by CSS zoom 1.5, webgpu', () => {
  test('the figure draws in the pixels it covers and opens its controls where they are seen', () => figureFits('/zoomed.html', 1400, 900, 1.5));
});

for (const [width, height, scale] of [[1600, 1000, 1.37], [800, 600, 0.8]]) {
  describe(`a reveal.js deck at ${width} × ${height} (scale ${scale}), webgpu`, () => {
    test('the figure draws in the pixels it covers and opens its controls where they are seen, '
      + 'and an embed.html iframe on a slide takes the click where it is seen',
    () => figureFits('/deck.html', width, height, scale, iframeTakesTheClick));
  });
}
