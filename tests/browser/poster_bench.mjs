// What posters buy a page of notes, over cold loads in headless Chromium
// from a local server and on throttled networks (a lecture hall's Wi-Fi): a benchmark (`cargo
// xtask bench` runs it), never a test: it prints numbers and asserts
// nothing about them.
//
//   node poster_bench.mjs [--runs 5] DIST PAGES
//
// DIST is `cargo xtask dist`'s folder (served with its brotli copies, as a
// static host sends them); PAGES holds the pages `cargo xtask bench`
// writes: `six.html` (six figures), `six-posters.html` (the same with the
// posters of `gimbal posters`), `six-touch.html` (posters, started on
// interaction). Printed: the median time from navigation until all six
// boxes show their figure (a poster, or the live view), with posters and
// without; the wasm bytes fetched before the first touch when the figures
// start on interaction; and what a browser with `navigator.gpu` but no
// adapter pays for the lab's early WebGPU download, against one without
// `navigator.gpu`.

import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { launch, launchBrowser } from './chromium.mjs';
import { waitUntil } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const args = process.argv.slice(2);
let runs = 5;
const folders = [];
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--runs') runs = Number(args[++i]);
  else folders.push(args[i]);
}
if (folders.length !== 2 || !(runs >= 1)) {
  console.error('usage: node poster_bench.mjs [--runs N] DIST PAGES');
  process.exit(2);
}
const [dist, pagesDir] = folders;

/// The networks: none in the way (a local server), a good Wi-Fi, and a
/// lecture hall's crowded one (or a phone's 3G): bits a second down (a
/// half of it up), round trip in ms.
const NETWORKS = [
  { words: 'an unthrottled local server', conditions: null },
  { words: '10 Mbit/s, 40 ms', conditions: network(10e6, 40) },
  { words: '2 Mbit/s, 150 ms', conditions: network(2e6, 150) },
];

function network(bitsPerSecond, latency) {
  return { offline: false, latency, downloadThroughput: bitsPerSecond / 8, uploadThroughput: bitsPerSecond / 16 };
}

/// Every file under `dir`, as `/bench/…` for the server.
function benchFiles(dir) {
  const files = {};
  const walk = (at) => {
    for (const name of readdirSync(at)) {
      const path = join(at, name);
      if (statSync(path).isDirectory()) walk(path);
      else files[`/bench/${relative(dir, path)}`] = readFileSync(path);
    }
  };
  walk(dir);
  return files;
}

const ONE_WORD = '<!doctype html><html lang="en"><title>One word</title><p>One</p></html>';
const server = await serveDirectory(dist, {
  files: { ...benchFiles(pagesDir), '/bench/one-word.html': ONE_WORD },
  precompressed: true,
});

/// A page on the throttled network, with the wasm bytes it fetches
/// counted: in a browser started for it (cold), or in a fresh context of
/// `open`, a browser already running (as a reader's is), nothing cached.
async function coldPage(conditions, initScript = null, open = null) {
  const session = open ? await freshContext(open) : await launch('webgpu', { width: 1280, height: 800 });
  const cdp = await session.context.newCDPSession(session.page);
  await cdp.send('Network.enable');
  if (conditions) await cdp.send('Network.emulateNetworkConditions', conditions);
  const wasm = { requests: 0, bytes: new Map() };
  const urls = new Map();
  cdp.on('Network.requestWillBeSent', ({ requestId, request }) => {
    if (request.url.endsWith('.wasm')) {
      wasm.requests++;
      urls.set(requestId, request.url);
    }
  });
  cdp.on('Network.dataReceived', ({ requestId, encodedDataLength }) => {
    const url = urls.get(requestId);
    if (url) wasm.bytes.set(url, (wasm.bytes.get(url) ?? 0) + encodedDataLength);
  });
  if (initScript) await session.page.addInitScript(initScript);
  return { ...session, wasm };
}

/// Records on `window.__allShown` when every `[data-gimbal]` box shows its
/// figure: its poster decoded, or its live view drawn. From the first
/// animation frame on, as the page is parsed. The module is asked about
/// boxes without a poster shown only once it has loaded by itself: a tick
/// that waited for its import would see a poster that showed meanwhile
/// only when the module had arrived, and time the module, not the poster.
function watchBoxes() {
  const posterShown = (box) => {
    const poster = box.querySelector(':scope > .gimbal-poster');
    const image = poster?.matches('img') ? poster : poster?.querySelector('img');
    return image?.complete === true && image.naturalWidth > 0;
  };
  let embed = null;
  const tick = () => {
    const boxes = [...document.querySelectorAll('[data-gimbal]')];
    const waiting = boxes.filter((box) => !posterShown(box));
    let shown = boxes.length - waiting.length;
    if (waiting.length > 0 && document.readyState !== 'loading' && embed === null) {
      embed = {};
      import('/gimbal-embed.js').then((module) => { embed = module; });
    }
    if (embed?.viewOf) shown += waiting.filter((box) => (embed.viewOf(box)?.status().frames ?? 0) > 0).length;
    if (document.readyState !== 'loading' && boxes.length > 0 && shown === boxes.length) {
      window.__allShown = performance.now();
    } else {
      requestAnimationFrame(tick);
    }
  };
  requestAnimationFrame(tick);
}

/// A fresh context (no cache, no storage) of the running browser `open`.
async function freshContext(open) {
  const context = await open.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  return { context, page, close: () => context.close() };
}

/// A browser already running that has shown a page, as a reader's has.
async function runningBrowser() {
  const open = await launchBrowser('webgpu');
  const first = await freshContext(open);
  await first.page.goto(`${server.url}/bench/six.html`);
  await first.page.waitForTimeout(2000);
  await first.close();
  return open;
}

/// One load of `page` with nothing cached: milliseconds from navigation
/// until all six show, in a browser started for it or in `open`.
async function timeToAllShown(page, conditions, open = null) {
  const session = await coldPage(conditions, watchBoxes, open);
  try {
    await session.page.goto(`${server.url}/bench/${page}`);
    await session.page.waitForFunction(() => window.__allShown !== undefined, null, { timeout: 180_000 });
    return await session.page.evaluate(() => window.__allShown);
  } finally {
    await session.close();
  }
}

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
};

// A browser started for each load pays its own first paint (about 0.6 s
// for any page, even one word) on top of the page's; a reader's browser
// is already running. Both are measured, nothing cached in either, and
// the first paint's share is printed: no page shows sooner than that.
{
  const times = [];
  for (let run = 0; run < runs; run++) {
    const session = await launch('webgpu', { width: 1280, height: 800 });
    try {
      await session.page.addInitScript(() => requestAnimationFrame(() => { window.__firstFrame = performance.now(); }));
      await session.page.goto(`${server.url}/bench/one-word.html`);
      await session.page.waitForFunction(() => window.__firstFrame !== undefined);
      times.push(await session.page.evaluate(() => window.__firstFrame));
    } finally {
      await session.close();
    }
  }
  console.log(`\nfirst frame of a one-word page in a browser started for it, unthrottled: ${median(times).toFixed(0)} ms (${times.map((t) => t.toFixed(0)).join(', ')})`);
}
const open = await runningBrowser();
for (const { words, conditions } of NETWORKS) {
  for (const [browser, started] of [['a browser started for each load', null], ['a browser already running', open]]) {
    console.log(`\nposters: six figures of a notes page on ${words}, ${browser}, nothing cached, median of ${runs}`);
    const times = { 'six.html': [], 'six-posters.html': [] };
    for (let run = 0; run < runs; run++) {
      for (const page of Object.keys(times)) times[page].push(await timeToAllShown(page, conditions, started));
    }
    const without = median(times['six.html']);
    const withPosters = median(times['six-posters.html']);
    const list = (page) => times[page].map((t) => t.toFixed(0)).join(', ');
    console.log(`  all six shown, no posters        ${without.toFixed(0).padStart(7)} ms   (${list('six.html')})`);
    console.log(`  all six shown, with posters      ${withPosters.toFixed(0).padStart(7)} ms   (${list('six-posters.html')})`);
    console.log(`  with / without                   ${(withPosters / without).toFixed(3).padStart(7)} ×   (goal: at most 0.2 ×)`);
  }
}
await open.close();
const slow = NETWORKS[NETWORKS.length - 1];

// Started on interaction: nothing of the wasm before the first touch.
{
  const session = await coldPage(slow.conditions, watchBoxes);
  try {
    await session.page.goto(`${server.url}/bench/six-touch.html`);
    await session.page.waitForFunction(() => window.__allShown !== undefined, null, { timeout: 180_000 });
    await session.page.waitForTimeout(3000);
    const before = [...session.wasm.bytes.values()].reduce((a, b) => a + b, 0);
    const requestsBefore = session.wasm.requests;
    const touched = Date.now();
    await session.page.click('[data-gimbal]');
    await waitUntil(session.page, async () => {
      const { viewOf } = await import('/gimbal-embed.js');
      return (viewOf(document.querySelector('[data-gimbal]'))?.status().frames ?? 0) > 0;
    }, null, { timeout: 180_000, what: 'the touched figure' });
    const live = Date.now() - touched;
    console.log(`\nstart: 'interaction' (${slow.words}): before the first touch ${requestsBefore} wasm requests, ${before} bytes; the touched figure live ${live} ms after it`);
  } finally {
    await session.close();
  }
}

// The lab's page where `navigator.gpu` has no adapter: its early WebGPU
// download is aborted once the adapter request says no.
{
  const noAdapter = () => {
    if (navigator.gpu) navigator.gpu.requestAdapter = async () => null;
  };
  const noGpu = () => { delete Navigator.prototype.gpu; };
  const firstFrame = async (init) => {
    const session = await coldPage(slow.conditions, init);
    try {
      await session.page.goto(`${server.url}/`);
      await session.page.waitForFunction(() => (window.__gimbal?.frames ?? 0) > 0, null, { timeout: 180_000 });
      const ms = await session.page.evaluate(() => window.__gimbal.firstFrameMs ?? performance.now());
      const webgpu = [...session.wasm.bytes].filter(([url]) => url.includes('/webgpu/')).reduce((sum, [, n]) => sum + n, 0);
      return { ms, webgpu };
    } finally {
      await session.close();
    }
  };
  const rows = { noAdapter: [], noGpu: [] };
  for (let run = 0; run < runs; run++) {
    rows.noAdapter.push(await firstFrame(noAdapter));
    rows.noGpu.push(await firstFrame(noGpu));
  }
  const ms = (list) => median(list.map((r) => r.ms));
  const bytes = (list) => median(list.map((r) => r.webgpu));
  console.log(`\nWebGL2 in a browser with navigator.gpu but no adapter (the lab's page, ${slow.words}, median of ${runs}):`);
  console.log(`  first frame, gpu without adapter ${ms(rows.noAdapter).toFixed(0).padStart(7)} ms, WebGPU wasm bytes fetched before the abort: ${bytes(rows.noAdapter)}`);
  console.log(`  first frame, no navigator.gpu    ${ms(rows.noGpu).toFixed(0).padStart(7)} ms, WebGPU wasm bytes fetched: ${bytes(rows.noGpu)}`);
}

await server.close();
