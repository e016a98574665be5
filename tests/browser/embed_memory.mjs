// What embeds cost a notes page, in headless Chromium (WebGPU on
// SwiftShader): bytes fetched, the JS heap, and the memory of all the
// browser's processes (proportional set size, GPU process included), for 1
// and for 10 figures, through `gimbal-embed.js` and, as before it, through
// one `embed.html` iframe each. Run by `cargo xtask bench`:
//
//   node embed_memory.mjs DIST
//
// Each count runs in a browser of its own, once every figure has drawn and
// the page has gone idle.

import { readdirSync, readFileSync } from 'node:fs';
import { launch } from './chromium.mjs';
import { embedFrames, settle } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const dist = process.argv[2];
if (!dist) {
  console.error('usage: node embed_memory.mjs DIST');
  process.exit(2);
}

const STATES = ['lesson=euler', 'lesson=rodrigues', 'lesson=affine&reversed=1', 'lesson=interp', 'lesson=quat'];
const BOX = 'width: 300px; height: 225px; display: inline-block; margin: 4px';

/// A page of `count` figures, all in view, as module embeds or iframes.
function page(count, kind) {
  const figures = Array.from({ length: count }, (_, i) => {
    const state = STATES[i % STATES.length].replace(/&/g, '&amp;');
    return kind === 'module'
      ? `<div data-gimbal="${state}" style="${BOX}"></div>`
      : `<iframe src="../embed.html#${state}" style="${BOX}; border: 0"></iframe>`;
  }).join('\n');
  const module = kind === 'module' ? '<script type="module" src="../gimbal-embed.js"></script>' : '';
  return `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head>
    <body style="margin: 0">${figures}${module}</body></html>`;
}

/// The proportional set size, in bytes, of the processes whose command
/// line names `profile`: the renderers (the page, and wasm memory), the GPU
/// process (where WebGPU's buffers and textures live), and the rest (the
/// browser, its utilities).
function browserPss(profile) {
  const pss = { renderer: 0, gpu: 0, other: 0 };
  for (const pid of readdirSync('/proc').filter((name) => /^\d+$/.test(name))) {
    try {
      const cmdline = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
      if (!cmdline.includes(profile)) continue;
      const rollup = readFileSync(`/proc/${pid}/smaps_rollup`, 'utf8');
      const bytes = Number(/^Pss:\s+(\d+) kB/m.exec(rollup)?.[1] ?? 0) * 1024;
      const kind = cmdline.includes('--type=renderer') ? 'renderer' : cmdline.includes('--type=gpu-process') ? 'gpu' : 'other';
      pss[kind] += bytes;
    } catch {
      // A process that ended meanwhile.
    }
  }
  return { ...pss, total: pss.renderer + pss.gpu + pss.other };
}

/// Waits until every figure of the page has drawn, then until all are idle.
async function waitForFigures(page, count, kind) {
  const deadline = Date.now() + 180_000;
  for (;;) {
    const drawn = kind === 'module'
      ? await page.evaluate(async () => {
        const { mounted } = await import('/gimbal-embed.js');
        return mounted().filter((view) => view.status().frames > 0).length;
      })
      : (await Promise.all(page.frames().slice(1).map((frame) => frame.evaluate(() => (window.__gimbal?.frames ?? 0) > 0).catch(() => false))))
        .filter(Boolean).length;
    if (drawn === count) break;
    if (Date.now() > deadline) throw new Error(`only ${drawn} of ${count} ${kind} figures drew`);
    await page.waitForTimeout(250);
  }
  if (kind === 'module') await settle(page, embedFrames());
  else await page.waitForTimeout(2000);
}

async function measure(server, count, kind) {
  const { page: tab, context, profile, close } = await launch('webgpu', { width: 1600, height: 1000 });
  try {
    // The page, as if it sat in a folder beside Gimbal's files.
    await tab.route('**/bench/figures.html', (route) => route.fulfill({ contentType: 'text/html', body: page(count, kind) }));
    const wasm = [];
    let bytes = 0;
    tab.on('requestfinished', async (request) => {
      if (request.url().endsWith('.wasm')) wasm.push(request.url());
      const sizes = await request.sizes().catch(() => null);
      bytes += sizes ? sizes.responseBodySize + sizes.responseHeadersSize : 0;
    });
    await tab.goto(`${server.url}/bench/figures.html`);
    await waitForFigures(tab, count, kind);
    const cdp = await context.newCDPSession(tab);
    await cdp.send('HeapProfiler.collectGarbage');
    // The page's isolate, which same-origin iframes share.
    const { usedSize: heap } = await cdp.send('Runtime.getHeapUsage');
    return { count, kind, wasm: wasm.length, bytes, heap, pss: browserPss(profile) };
  } finally {
    await close();
  }
}

const server = await serveDirectory(dist);
const mb = (bytes) => (bytes / 1e6).toFixed(1);
try {
  const rows = [];
  for (const kind of ['module', 'iframe']) {
    for (const count of [1, 10]) rows.push(await measure(server, count, kind));
  }
  console.log('\nembeds on one page (WebGPU, SwiftShader; MB; memory is the proportional set size):');
  console.log('route    figures  wasm fetches  fetched  JS heap  renderers  GPU process  other    all');
  for (const row of rows) {
    const cells = [row.bytes, row.heap, row.pss.renderer, row.pss.gpu, row.pss.other, row.pss.total].map(mb);
    console.log(`${row.kind.padEnd(8)} ${String(row.count).padStart(7)} ${String(row.wasm).padStart(13)} `
      + `${cells[0].padStart(8)} ${cells[1].padStart(8)} ${cells[2].padStart(10)} ${cells[3].padStart(12)} `
      + `${cells[4].padStart(6)} ${cells[5].padStart(6)}`);
  }
  for (const kind of ['module', 'iframe']) {
    const [one, ten] = rows.filter((row) => row.kind === kind);
    const ratio = (a, b) => (b / a).toFixed(2);
    console.log(`${kind}: 10 figures cost ${ratio(one.pss.total, ten.pss.total)}× the memory of 1 `
      + `(renderers ${ratio(one.pss.renderer, ten.pss.renderer)}×, GPU process ${ratio(one.pss.gpu, ten.pss.gpu)}×), `
      + `${ratio(one.heap, ten.heap)}× the JS heap, ${ratio(one.bytes, ten.bytes)}× the bytes`);
  }
} finally {
  await server.close();
}
