// A whole lecture without a reload: a scripted student in headless Chromium
// (SwiftShader WebGPU) goes through the lessons in the lecture's order, drags
// each view, plays the Euler sequence and the interpolation, and opens and
// answers exercises, round after round for N minutes. After a warm-up round,
// and then each minute, it samples the JS heap (after a garbage
// collection), the wasm's memory and the GPU process's resident memory.
// It prints the curve and each one's growth after the first minute (the goal
// over 30 minutes: under 10 %), and fails on a console error, on an action
// that did not take, and, over 10 minutes or more, on growth past the goal.
// `cargo xtask soak --minutes N` runs it; `cargo xtask test` runs a minute.
//
//   node soak.mjs --minutes N [--json FILE] DIST

import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { launch } from './chromium.mjs';
import { waitUntil } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const args = process.argv.slice(2);
let minutes = 1;
let json = null;
let dist = null;
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--minutes') minutes = Number(args[++i]);
  else if (args[i] === '--json') json = args[++i];
  else dist = args[i];
}
if (!dist || !(minutes > 0)) {
  console.error('usage: node soak.mjs --minutes N [--json FILE] DIST');
  process.exit(2);
}

const GOAL = 0.10;
const LESSONS = ['affine', 'matrix', 'euler', 'rodrigues', 'quat', 'interp', 'view'];
const EXERCISES = ['quat-of', 'euler-angles', 'affine-point', 'interp-slerp'];

/// Resident memory (bytes) of this browser's GPU process: the process whose
/// command line names the profile and `--type=gpu-process`.
function gpuProcessBytes(profile) {
  for (const pid of readdirSync('/proc').filter((name) => /^\d+$/.test(name))) {
    let cmdline;
    try {
      cmdline = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
    } catch {
      continue;
    }
    if (!cmdline.includes(profile) || !cmdline.includes('--type=gpu-process')) continue;
    const status = readFileSync(`/proc/${pid}/status`, 'utf8');
    const kb = Number(/VmRSS:\s+(\d+)/.exec(status)?.[1] ?? 0);
    return kb * 1024;
  }
  return 0;
}

const server = await serveDirectory(dist);
const { page, profile, close, context } = await launch('webgpu', { width: 1280, height: 800 });
const cdp = await context.newCDPSession(page);
const errors = [];
page.on('console', (message) => {
  if (message.type() === 'error') errors.push(message.text());
});
page.on('pageerror', (error) => errors.push(String(error)));

async function sample(minute) {
  await cdp.send('HeapProfiler.collectGarbage');
  const heap = await cdp.send('Runtime.getHeapUsage');
  const wasm = await page.evaluate(() => window.__gimbal?.wasmBytes ?? 0);
  return { minute, jsHeap: heap.usedSize, wasm, gpuProcess: gpuProcessBytes(profile) };
}

/// `[x, y, width, height]` of the mirror's element named `name`, or null.
const rectOf = (name) => page.evaluate((label) => {
  const element = [...document.querySelectorAll('.gimbal-mirror [aria-label], .gimbal-mirror button')]
    .find((e) => (e.getAttribute('aria-label') ?? e.textContent).trim() === label);
  if (!element) return null;
  const r = element.getBoundingClientRect();
  return [r.x, r.y, r.width, r.height];
}, name);

async function click(name) {
  await waitUntil(page, (label) => [...document.querySelectorAll('.gimbal-mirror [aria-label], .gimbal-mirror button')]
    .some((e) => (e.getAttribute('aria-label') ?? e.textContent).trim() === label), name, { what: `the control “${name}”`, timeout: 20_000 });
  const [x, y, width, height] = await rectOf(name);
  await page.mouse.click(x + width / 2, y + height / 2);
}

async function open(link) {
  await page.evaluate((hash) => { window.location.hash = hash; }, `${link}&a11y=1`);
}

async function drag() {
  const [x, y, width, height] = await page.evaluate(() => window.__gimbal.viewports[0]);
  const [cx, cy] = [x + width / 2, y + height / 2];
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++) await page.mouse.move(cx + 8 * i, cy + 3 * i);
  await page.mouse.up();
}

/// One round of the lecture; `round` varies the exercises' seeds.
async function round(n) {
  for (const lesson of LESSONS) {
    await open(`lesson=${lesson}`);
    await waitUntil(page, (l) => window.__gimbal?.lesson === l, lesson, { what: `the ${lesson} lesson`, timeout: 20_000 });
    await drag();
    if (lesson === 'euler') {
      await click('Play the sequence');
      await page.waitForTimeout(2500);
    }
    if (lesson === 'interp') {
      await click('Play');
      await page.waitForTimeout(2500);
      await click('Pause');
    }
  }
  const id = EXERCISES[n % EXERCISES.length];
  await open(`exercise=${id}&seed=${n + 1}`);
  await waitUntil(page, (e) => window.__gimbal?.exercise?.id === e, id, { what: `the exercise ${id}`, timeout: 20_000 });
  await waitUntil(page, () => window.__gimbal.exercise.field, null, { what: 'the answer field', timeout: 20_000 });
  const { field, answer } = await page.evaluate(() => window.__gimbal.exercise);
  const answered = await page.evaluate(() => window.__gimbal.answers);
  await page.mouse.click(field[0] + field[2] / 2, field[1] + field[3] / 2);
  await page.keyboard.insertText(answer);
  await page.keyboard.press('Enter');
  await waitUntil(page, (before) => window.__gimbal.answers > before, answered, { what: 'the answer judged', timeout: 20_000 });
}

let failed = null;
const samples = [];
let rounds = 0;
try {
  await page.goto(`${server.url}/#lesson=affine&a11y=1`);
  await waitUntil(page, () => (window.__gimbal?.frames ?? 0) > 0, null, { what: 'the first frame' });
  await round(rounds++);
  samples.push(await sample(0));
  const start = Date.now();
  let next = 1;
  while (next <= minutes) {
    await round(rounds++);
    if (Date.now() - start >= next * 60_000) {
      samples.push(await sample(next));
      console.log(`soak: minute ${next} of ${minutes}, ${rounds} rounds`);
      next += 1;
    }
  }
} catch (error) {
  failed = String(error?.message ?? error);
} finally {
  await close();
  await server.close();
}

const mb = (bytes) => (bytes / 1e6).toFixed(1);
console.log('\n| minute | JS heap (MB) | wasm memory (MB) | GPU process (MB) |');
console.log('|---:|---:|---:|---:|');
for (const s of samples) console.log(`| ${s.minute} | ${mb(s.jsHeap)} | ${mb(s.wasm)} | ${mb(s.gpuProcess)} |`);
// Growth after the first minute: from the minute-1 sample (the warm-up's
// for a one-minute run) to the last.
const base = samples.find((s) => s.minute === 1 && samples.length > 2) ?? samples[0];
const last = samples.at(-1);
const growth = {};
for (const key of ['jsHeap', 'wasm', 'gpuProcess']) {
  growth[key] = base && last && base[key] > 0 ? (last[key] - base[key]) / base[key] : 0;
}
console.log(`\nsoak: ${rounds} rounds in ${minutes} min; growth from minute ${base?.minute ?? 0} to ${last?.minute ?? 0}: `
  + `JS heap ${(100 * growth.jsHeap).toFixed(1)} %, wasm ${(100 * growth.wasm).toFixed(1)} %, GPU process ${(100 * growth.gpuProcess).toFixed(1)} % (goal: under ${100 * GOAL} %)`);
console.log(`soak: ${errors.length} console errors`);
for (const error of errors.slice(0, 10)) console.log(`  ${error}`);
if (json) writeFileSync(json, JSON.stringify({ minutes, rounds, samples, growth, errors }, null, 2));

const overGoal = minutes >= 10 && Object.values(growth).some((g) => g >= GOAL);
if (failed) console.log(`soak: FAILED: ${failed}`);
if (overGoal) console.log('soak: FAILED: memory grew past the goal');
process.exit(failed || errors.length > 0 || overGoal ? 1 : 0);
