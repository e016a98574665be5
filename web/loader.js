// Loads Gimbal's wasm and starts it on the page's canvas, or says clearly why
// it cannot. The app removes #gimbal-loading after its first frame.
//
// Two bundles from one source: `webgpu/` (WebGPU only, built with wasm SIMD,
// the smaller) when the browser gives a WebGPU adapter and runs SIMD, else
// the top one, which also carries the WebGL2 fallback and needs no SIMD.
// `navigator.gpu` alone is not enough: Chromium can offer it and still have
// no adapter.

// Where the first frame's time goes: `gimbal:*` marks on the page's
// performance timeline (loader → wasm-fetch-started → gpu-checked (the
// WebGPU adapter or the WebGL2 context) → glue-loaded → wasm-ready here; device-ready → app-ready → first-frame from
// the app).
const mark = (name) => performance.mark(`gimbal:${name}`);
mark('loader');

let canvas = document.getElementById('gimbal-canvas');
const embed = document.documentElement.dataset.embed === 'true'
  || new URLSearchParams(window.location.search).has('embed');

function fail(message) {
  document.getElementById('gimbal-loading')?.remove();
  const box = document.getElementById('gimbal-error');
  document.getElementById('gimbal-error-text').textContent = message;
  box.hidden = false;
  canvas.hidden = true;
  window.__gimbalError = message;
}

function describe(error) {
  if (error instanceof Error) return error.message;
  return String(error);
}

// A panic in the app (an abort, with panic = "abort") surfaces as an error event.
window.addEventListener('error', (event) => {
  fail(`Gimbal stopped because of an internal error: ${describe(event.error ?? event.message)}. Reload the page to start again.`);
});

function hasWebGl2() {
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

async function webGpuAdapter() {
  try {
    return (await navigator.gpu.requestAdapter()) !== null;
  } catch {
    return false;
  }
}

/// Starts importing a bundle's JS glue and downloading and compiling its
/// wasm (streaming, when the server says application/wasm), without waiting.
function preload(bundle) {
  const dir = bundle === 'webgpu' ? './webgpu/' : './';
  const controller = new AbortController();
  const glue = import(`${dir}gimbal.js`);
  const module = fetch(new URL(`${dir}gimbal_bg.wasm`, import.meta.url), { signal: controller.signal })
    .then((response) => {
      if (!response.ok) throw new Error(`HTTP ${response.status} for ${response.url}`);
      mark('wasm-fetch-started');
      const streamable = response.headers.get('Content-Type')?.startsWith('application/wasm');
      if (streamable) return WebAssembly.compileStreaming(response);
      console.warn('Gimbal: the server sends the wasm without `Content-Type: application/wasm`, so it cannot be compiled while it downloads.');
      return response.arrayBuffer().then((bytes) => WebAssembly.compile(bytes));
    });
  // A bundle dropped half-way must not report an error later.
  glue.catch(() => {});
  module.catch(() => {});
  return { bundle, glue, module, abort: () => controller.abort() };
}

/// Runs a preloaded bundle on `target`: `{ ok: true }`, or which part failed.
async function attempt(loading, target) {
  let start;
  try {
    const glue = await loading.glue;
    mark('glue-loaded');
    await glue.default({ module_or_path: await loading.module });
    mark('wasm-ready');
    start = glue.start;
  } catch (error) {
    return { loadError: error };
  }
  window.__gimbalBundle = loading.bundle;
  try {
    await start(target, embed);
    return { ok: true };
  } catch (error) {
    return { startError: error };
  }
}

/// A new canvas in place of the old one: a canvas keeps the first kind of
/// context it gave out, so the WebGL2 fallback cannot reuse a WebGPU one.
function freshCanvas() {
  const fresh = canvas.cloneNode(false);
  canvas.replaceWith(fresh);
  canvas = fresh;
  return fresh;
}

async function main() {
  if (typeof WebAssembly !== 'object') {
    fail('This browser cannot run WebAssembly, which Gimbal is written in. Try a current Chrome, Edge, Firefox or Safari.');
    return;
  }
  if ('gpu' in navigator && WebAssembly.validate(SIMD_PROBE)) {
    // On a cold start the GPU process takes longer to start than the bundle
    // takes to arrive, so both go at once: this adapter request starts the
    // GPU process (the app's own request then finds it running), and its
    // answer says whether the fallback is needed.
    const adapter = webGpuAdapter().then((ok) => {
      mark('gpu-checked');
      return ok;
    });
    const loading = preload('webgpu');
    // Chromium can offer `navigator.gpu` and still have no adapter: then the
    // download of a bundle that cannot run stops as soon as that is known.
    adapter.then((ok) => ok || loading.abort());
    const outcome = await attempt(loading, canvas);
    if (outcome.ok || await adapter) {
      report(outcome);
      return;
    }
    freshCanvas();
  }
  // The same for WebGL2: the check creates a context, which starts the GPU
  // process; it blocks this thread while the bundle downloads and compiles.
  const loading = preload('webgl2');
  const webGl2 = hasWebGl2();
  mark('gpu-checked');
  if (!webGl2) {
    loading.abort();
    fail('Gimbal draws in 3D with WebGPU or WebGL2, and this browser offers neither. Turn on hardware acceleration, or try a current Chrome, Edge, Firefox or Safari.');
    return;
  }
  report(await attempt(loading, canvas));
}

/// Calls `then` once the app has drawn its first frame (its `gimbal:first-frame` mark).
function afterFirstFrame(then) {
  const observer = new PerformanceObserver((list) => {
    if (list.getEntriesByName('gimbal:first-frame').length > 0) {
      observer.disconnect();
      then();
    }
  });
  observer.observe({ type: 'mark', buffered: true });
}

/// Registers the service worker after the first frame (it must not compete
/// with it), and hands it what this page loaded, so that the next visit
/// works offline. Beside the page, so it serves any sub-path it is in.
function keepForOffline() {
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
  navigator.serviceWorker.register(new URL('sw.js', import.meta.url))
    .then(() => navigator.serviceWorker.ready)
    .then((registration) => {
      // Not the other bundle, whose download may have started and stopped.
      const other = window.__gimbalBundle === 'webgpu' ? './' : './webgpu/';
      const unused = ['gimbal.js', 'gimbal_bg.wasm'].map((file) => new URL(`${other}${file}`, import.meta.url).href);
      const loaded = performance.getEntriesByType('resource')
        .map((entry) => entry.name)
        .filter((url) => !unused.includes(url));
      const keep = [window.location.href.split('#')[0], ...loaded];
      registration.active?.postMessage({ keep });
      window.__gimbalOffline = true;
    })
    .catch((error) => console.warn(`Gimbal: no offline copy (${describe(error)})`));
}

/// Shows why the app did not start, if it did not.
function report(outcome) {
  if (outcome.ok) {
    afterFirstFrame(keepForOffline);
  } else if (outcome.loadError) {
    fail(`The Gimbal program could not be loaded (${describe(outcome.loadError)}). Check the connection and reload the page.`);
  } else if (outcome.startError) {
    fail(`Gimbal could not start its 3D view: ${describe(outcome.startError)}. If hardware acceleration is off, turn it on and reload.`);
  }
}

main();
