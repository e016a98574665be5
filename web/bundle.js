// Which of Gimbal's two bundles a browser can run, and how to load one.
// Shared by the lab's page (`loader.js`) and the embeds (`gimbal-embed.js`).
//
// Two bundles from one source: `webgpu/` (WebGPU only, built with wasm SIMD,
// the smaller) when the browser gives a WebGPU adapter and runs SIMD, else
// the top one, which also carries the WebGL2 fallback and needs no SIMD.
// `navigator.gpu` alone is not enough: Chromium can offer it and still have
// no adapter. Every URL is relative to this file, not to the page, so that
// notes on another host can load Gimbal from where it is.

/// A `gimbal:NAME` mark on the page's performance timeline.
export const mark = (name) => performance.mark(`gimbal:${name}`);

export function describe(error) {
  if (error instanceof Error) return error.message;
  return String(error);
}

export function hasWebGl2() {
  try {
    return document.createElement('canvas').getContext('webgl2') !== null;
  } catch {
    return false;
  }
}

// The smallest module with a SIMD instruction (i8x16.popcnt of a splat).
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11,
]);

/// Whether the WebGPU bundle is worth trying: `navigator.gpu` and SIMD.
export function mayRunWebGpu() {
  return 'gpu' in navigator && WebAssembly.validate(SIMD_PROBE);
}

export async function webGpuAdapter() {
  try {
    return (await navigator.gpu.requestAdapter()) !== null;
  } catch {
    return false;
  }
}

/// `webgpu/` or the top folder, as a URL beside this file.
export function bundleFolder(bundle) {
  return new URL(bundle === 'webgpu' ? './webgpu/' : './', import.meta.url);
}

/// A bundle that the server is still building (`cargo xtask serve` serves
/// the page as soon as the WebGPU bundle is ready and builds the other
/// after it): its files answer 503 until they are there.
export class BundlePending extends Error {
  constructor(bundle, retryAfterSeconds) {
    super(`the ${bundle} bundle is still being built`);
    this.retryAfterMs = 1000 * retryAfterSeconds;
  }
}

/// Starts downloading and compiling a bundle's wasm (streaming, when the
/// server says application/wasm) and, once the wasm's answer is in,
/// importing its JS glue, without waiting. The glue waits for that answer
/// so that a bundle still being built (503, `BundlePending`) is never
/// imported, since a browser keeps a failed import of a module for good;
/// the glue is small and arrives while the wasm streams.
export function preload(bundle) {
  const dir = bundleFolder(bundle);
  const controller = new AbortController();
  const response = fetch(new URL('gimbal_bg.wasm', dir), { signal: controller.signal })
    .then((answer) => {
      if (answer.status === 503) throw new BundlePending(bundle, Number(answer.headers.get('Retry-After')) || 2);
      if (!answer.ok) throw new Error(`HTTP ${answer.status} for ${answer.url}`);
      return answer;
    });
  const glue = response.then(() => import(new URL('gimbal.js', dir).href));
  const module = response.then((answer) => {
    mark('wasm-fetch-started');
    const streamable = answer.headers.get('Content-Type')?.startsWith('application/wasm');
    if (streamable) return WebAssembly.compileStreaming(answer);
    console.warn('Gimbal: the server sends the wasm without `Content-Type: application/wasm`, so it cannot be compiled while it downloads.');
    return answer.arrayBuffer().then((bytes) => WebAssembly.compile(bytes));
  });
  // A bundle dropped half-way must not report an error later.
  glue.catch(() => {});
  module.catch(() => {});
  return { bundle, glue, module, abort: () => controller.abort() };
}

/// A preloaded bundle, instantiated; while the server is still building it,
/// `waiting()` is called once and the download is tried again.
export async function instantiateWhenBuilt(loading, waiting) {
  for (let told = false; ; told = true) {
    try {
      return await instantiate(loading);
    } catch (error) {
      if (!(error instanceof BundlePending)) throw error;
      if (!told) waiting();
      await new Promise((done) => setTimeout(done, error.retryAfterMs));
      loading = preload(loading.bundle);
    }
  }
}

/// The glue of a preloaded bundle, its wasm instantiated.
export async function instantiate(loading) {
  const glue = await loading.glue;
  mark('glue-loaded');
  await glue.default({ module_or_path: await loading.module });
  mark('wasm-ready');
  return glue;
}

/// Calls `then(message)` once if the app panics. The bundle aborts on a
/// panic, so every view of its wasm instance has stopped for good; its
/// panic hook tells the page first (`gimbal:panic`, `web/panic.rs`).
export function onPanic(then) {
  window.addEventListener('gimbal:panic', (event) => then(String(event.detail ?? '')), { once: true });
}

/// What a view that stopped shows in its place: why, the link of the view
/// it showed (`link`, opened anew by a click), and a button that reloads.
export function stoppedNotice(words, why, link) {
  const notice = document.createElement('div');
  notice.setAttribute('role', 'alert');
  notice.className = 'gimbal-stopped';
  const text = document.createElement('p');
  text.textContent = words.crashed(why);
  const actions = document.createElement('p');
  const kept = document.createElement('a');
  kept.href = link;
  kept.textContent = words.keptView;
  const reload = document.createElement('button');
  reload.type = 'button';
  reload.textContent = words.reload;
  reload.addEventListener('click', () => window.location.reload());
  actions.append(kept, ' ', reload);
  notice.append(text, actions);
  return notice;
}
