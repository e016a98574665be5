// Loads Gimbal's wasm and starts it on the page's canvas, or says clearly why
// it cannot. The app removes #gimbal-loading after its first frame.
//
// Two bundles from one source: `webgpu/` (WebGPU only, the smaller) when the
// browser gives a WebGPU adapter, else the top one, which also carries the
// WebGL2 fallback. `navigator.gpu` alone is not enough: Chromium can offer
// it and still have no adapter.

// Where the first frame's time goes: `gimbal:*` marks on the page's
// performance timeline (loader → adapter-checked → glue-loaded → wasm-ready
// here; device-ready → app-ready → first-frame from the app).
const mark = (name) => performance.mark(`gimbal:${name}`);
mark('loader');

const canvas = document.getElementById('gimbal-canvas');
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

async function webGpuAdapterAvailable() {
  if (!('gpu' in navigator)) return false;
  try {
    return (await navigator.gpu.requestAdapter()) !== null;
  } catch {
    return false;
  }
}

async function main() {
  if (typeof WebAssembly !== 'object') {
    fail('This browser cannot run WebAssembly, which Gimbal is written in. Try a current Chrome, Edge, Firefox or Safari.');
    return;
  }
  const webGpu = await webGpuAdapterAvailable();
  mark('adapter-checked');
  if (!webGpu && !hasWebGl2()) {
    fail('Gimbal draws in 3D with WebGPU or WebGL2, and this browser offers neither. Turn on hardware acceleration, or try a current Chrome, Edge, Firefox or Safari.');
    return;
  }
  const bundle = webGpu ? 'webgpu' : 'webgl2';
  window.__gimbalBundle = bundle;
  let start;
  try {
    const glue = await import(bundle === 'webgpu' ? './webgpu/gimbal.js' : './gimbal.js');
    mark('glue-loaded');
    // Fetches, compiles (streaming, as the server says application/wasm) and
    // instantiates the wasm.
    await glue.default();
    mark('wasm-ready');
    start = glue.start;
  } catch (error) {
    fail(`The Gimbal program could not be loaded (${describe(error)}). Check the connection and reload the page.`);
    return;
  }
  try {
    await start(canvas, embed);
  } catch (error) {
    fail(`Gimbal could not start its 3D view: ${describe(error)}. If hardware acceleration is off, turn it on and reload.`);
  }
}

main();
