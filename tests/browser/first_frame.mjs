// Where the first frame's time goes, over cold loads in headless Chromium:
// the median of each step for each bundle and graphics path, side by side.
// A benchmark (`cargo xtask bench` runs it), never a test: it prints numbers
// and asserts nothing about them.
//
//   node first_frame.mjs [--runs 5] NAME=DIST_DIR [NAME=DIST_DIR …]
//
// Every load is cold: a new browser on a new profile, so nothing is cached.
// The loads are interleaved across builds and graphics paths.
// Times are milliseconds after navigation start. Builds without the
// `gimbal:*` marks (older ones) still report the wasm fetch and the first
// frame, which every build publishes as `window.__gimbal.firstFrameMs`.

import { launch, MODES } from './chromium.mjs';
import { serveDirectory } from './static_server.mjs';

const args = process.argv.slice(2);
let runs = 5;
const builds = [];
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--runs') runs = Number(args[++i]);
  else {
    const [name, dir] = args[i].split('=');
    if (!dir) throw new Error(`expected NAME=DIST_DIR, got ${args[i]}`);
    builds.push({ name, dir });
  }
}
if (builds.length === 0 || !(runs >= 1)) {
  console.error('usage: node first_frame.mjs [--runs N] NAME=DIST_DIR …');
  process.exit(2);
}

// The events of a load in the order the page starts them; some overlap (the
// loader downloads the bundle while the GPU process starts).
const STEPS = [
  ['loader', 'loader.js runs'],
  ['wasm-fetch-started', 'wasm response starts'],
  ['wasm-fetched', 'wasm downloaded'],
  ['gpu-checked', 'WebGPU adapter or WebGL2 checked'],
  ['glue-loaded', 'JS glue imported'],
  ['wasm-ready', 'wasm compiled, instantiated'],
  ['device-ready', 'wgpu adapter and device'],
  ['app-ready', 'app set up (pipelines, fonts)'],
  ['first-frame', 'first frame drawn'],
];

/// One cold load: every step's time after navigation start.
async function load(url, mode) {
  const { page, close } = await launch(mode, { width: 1280, height: 800 });
  try {
    await page.goto(url);
    await page.waitForFunction(
      () => typeof window.__gimbal?.firstFrameMs === 'number' || window.__gimbalError !== undefined,
      null,
      { timeout: 120_000 },
    );
    return await page.evaluate(() => {
      if (window.__gimbalError !== undefined) throw new Error(window.__gimbalError);
      const at = {};
      for (const m of performance.getEntriesByType('mark')) {
        if (m.name.startsWith('gimbal:')) at[m.name.slice('gimbal:'.length)] = m.startTime;
      }
      const wasm = performance.getEntriesByType('resource').find((r) => r.name.endsWith('.wasm'));
      if (wasm) at['wasm-fetched'] = wasm.responseEnd;
      at['first-frame'] = window.__gimbal.firstFrameMs;
      at.bundle = window.__gimbalBundle ?? 'one';
      return at;
    });
  } finally {
    await close();
  }
}

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

// Interleaved (run 1 of every build and path, then run 2, …), so that a
// slow minute of the machine weighs on every column alike.
const servers = await Promise.all(builds.map(({ dir }) => serveDirectory(dir)));
const columns = builds.flatMap(({ name }, b) => Object.keys(MODES).map((mode) => (
  { title: `${name} ${mode}`, url: `${servers[b].url}/`, mode, loads: [] })));
try {
  for (let i = 0; i < runs; i++) {
    for (const column of columns) column.loads.push(await load(column.url, column.mode));
  }
} finally {
  await Promise.all(servers.map((server) => server.close()));
}
for (const column of columns) column.bundle = column.loads[0].bundle;

const width = 32;
const cell = (text) => String(text).padStart(16);
console.log(`first frame, median of ${runs} cold loads (ms after navigation start)`);
console.log(''.padEnd(width) + columns.map((c) => cell(c.title)).join(''));
console.log('bundle loaded'.padEnd(width) + columns.map((c) => cell(c.bundle)).join(''));
for (const [key, label] of STEPS) {
  const row = columns.map(({ loads }) => loads.every((at) => typeof at[key] === 'number')
    ? cell(median(loads.map((at) => at[key])).toFixed(0))
    : cell('–'));
  console.log(label.padEnd(width) + row.join(''));
}
if (builds.length > 1) {
  const modes = Object.keys(MODES).length;
  const totals = columns.map(({ loads }) => median(loads.map((at) => at['first-frame'])));
  const ratios = totals.map((t, i) => t / totals[i % modes]);
  console.log(`first frame / ${builds[0].name}'s`.padEnd(width) + ratios.map((r) => cell(r.toFixed(2))).join(''));
}
