// Gimbal inside any page: lecture notes, a course site, an LMS.
//
//   import { mount } from 'https://your.host/gimbal/gimbal-embed.js';
//   const view = await mount(element, { state: 'lesson=euler&rotation=…', controls: 'compact' });
//   await view.set('lesson=euler&rotation=euler:ZYX:0,90,0');  // rejects a bad state, with why
//   view.get();                                                // the link of what is shown
//   view.on('change', (state) => …);                           // after a drag in the embed
//   view.on('answer', (answer) => …);  // an exercise's answer judged: { exercise, seed, answer,
//                                      //   correct, diagnosis, attempts, link, url }
//   await view.saveImage({ width: 1600, height: 1000, transparent: true }); // a PNG download
//   view.destroy();
//
// Or with no script of one's own (and under a strict Content-Security-Policy):
//   <div data-gimbal="lesson=euler" data-controls="compact" style="height: 400px"></div>
//   <script type="module" src="https://your.host/gimbal/gimbal-embed.js"></script>
//
// Every embed of a page runs in one wasm instance, downloaded and compiled
// once; on WebGPU they share one device. An embed starts only when it comes
// near the viewport, draws nothing while out of view, and `destroy()` frees
// what it holds on the GPU. Everything is found beside this file
// (`import.meta.url`), so the page may be on another host, which must then
// send `Access-Control-Allow-Origin` (the hosting README says how).

import { describe, hasWebGl2, instantiate, mayRunWebGpu, preload, webGpuAdapter } from './bundle.js';
import { languageOf, wordsIn } from './words.js';

/// `controls` values: the whole lab, the view with the lesson's controls
/// folded into a corner, or the view alone.
const CONTROLS = ['full', 'compact', 'none'];

/// An embed starts when it comes this close to the viewport.
const START_MARGIN = '200px';

/// Where `index.html` is, for "Open in Gimbal".
const APP_FOLDER = new URL('./', import.meta.url).href;

let glue = null;

/// The page's one Gimbal wasm, loaded on the first embed's start.
function gimbalWasm() {
  glue ??= (async () => {
    const webGpu = mayRunWebGpu() && await webGpuAdapter();
    if (!webGpu && !hasWebGl2()) {
      throw new Error(wordsIn(languageOf()).noGpu);
    }
    return instantiate(preload(webGpu ? 'webgpu' : 'webgl2'));
  })();
  return glue;
}

// Embeds start one at a time, so that the second finds the first's device.
let starting = Promise.resolve();

const views = new Map();

/// Starts or stops what each observed box shows as it nears or leaves the viewport.
const observer = new IntersectionObserver((entries) => {
  for (const entry of entries) views.get(entry.target)?.seen(entry.isIntersecting);
}, { rootMargin: START_MARGIN });

/// The handle of the embed mounted on `element`, if any.
export function viewOf(element) {
  return views.get(element)?.handle;
}

/// The handles of every embed mounted on the page and not destroyed.
export function mounted() {
  return [...views.values()].map((view) => view.handle);
}

/// Mounts Gimbal on `element` (a box with a size; 320 × 240 or more reads
/// well): `state` is a link (`lesson=…&…`), `controls` one of `full`,
/// `compact` (the default) and `none`. `lazy: false` starts it at once.
/// Resolves with the handle at once; the view starts when it is near the
/// viewport. A bad `controls` rejects; a bad state is shown in the embed.
/// (`page`: the embed is the whole page, `embed.html`.)
export async function mount(element, { state = '', controls = 'compact', lazy = true, page = false } = {}) {
  if (!(element instanceof HTMLElement)) throw new TypeError('Gimbal.mount needs an element to draw in');
  if (!CONTROLS.includes(controls)) {
    throw new RangeError(`Gimbal.mount: controls is \`${controls}\`, not one of ${CONTROLS.map((c) => `\`${c}\``).join(', ')}`);
  }
  if (typeof state !== 'string') throw new TypeError('Gimbal.mount: state is a link, a string such as "lesson=euler"');
  if (views.has(element)) throw new Error('Gimbal.mount: this element already shows a Gimbal view; destroy() it first');
  const view = new View(element, state, controls, page && !lazy);
  views.set(element, view);
  if (lazy) observer.observe(element);
  else view.seen(true);
  return view.handle;
}

class View {
  constructor(element, state, controls, page) {
    this.element = element;
    this.state = state;
    this.controls = controls;
    this.page = page;
    this.embed = null;
    this.started = null;
    this.listeners = new Set();
    this.answerListeners = new Set();
    this.visible = false;
    this.destroyed = false;
    prepareBox(element, !page, state);
    this.handle = Object.freeze({
      set: (next) => this.set(next),
      get: () => this.get(),
      on: (event, listener) => this.on(event, listener),
      off: (event, listener) => (event === 'answer' ? this.answerListeners : this.listeners).delete(listener),
      destroy: () => this.destroy(),
      saveImage: (options) => this.saveImage(options),
      // Whether it has started, frames drawn, the backend, problems shown.
      status: () => ({
        started: this.embed !== null,
        frames: this.embed?.frames() ?? 0,
        backend: this.embed?.backend() ?? 'none',
        issues: this.embed?.issues() ?? 0,
      }),
      // Resolves once the view runs, starting it if it has not.
      ready: () => this.start(),
      element,
    });
  }

  seen(visible) {
    this.visible = visible;
    if (visible) this.start().catch(() => {});
    this.embed?.set_visible(visible);
  }

  /// Starts the embed once; resolves when it runs.
  start() {
    this.started ??= (starting = starting.then(() => this.mountNow(), () => this.mountNow()));
    return this.started;
  }

  async mountNow() {
    if (this.destroyed) return;
    try {
      const { Embed } = await gimbalWasm();
      const canvas = document.createElement('canvas');
      canvas.setAttribute('aria-label', 'Gimbal');
      // Orbit and pinch belong to the view, not to scrolling the page.
      Object.assign(canvas.style, { display: 'block', width: '100%', height: '100%', touchAction: 'none' });
      this.element.replaceChildren(canvas);
      const onChange = (link) => queueMicrotask(() => this.changed(link));
      const onAnswer = (answer) => queueMicrotask(() => this.answered(answer));
      const embed = await Embed.mount(canvas, this.state, this.controls, APP_FOLDER, this.page, onChange, onAnswer);
      if (this.destroyed) {
        // destroy() came while it started.
        embed.destroy();
        return;
      }
      this.embed = embed;
      this.embed.set_visible(this.visible);
    } catch (error) {
      const message = wordsIn(languageOf(this.state)).embedFailed(describe(error));
      showProblem(this.element, message);
      if (this.page) {
        document.getElementById('gimbal-loading')?.remove();
        window.__gimbalError = message;
      }
      throw error;
    }
  }

  changed(link) {
    this.state = link;
    for (const listener of this.listeners) {
      try {
        listener(link);
      } catch (error) {
        console.error('Gimbal: a change listener failed', error);
      }
    }
  }

  /// An exercise's answer was judged: each `answer` listener hears of it,
  /// with the address that opens the exercise (`url`, an xAPI object id).
  answered(answer) {
    const event = Object.freeze({ ...answer, url: new URL(`index.html#${answer.link}`, APP_FOLDER).href });
    for (const listener of this.answerListeners) {
      try {
        listener(event);
      } catch (error) {
        console.error('Gimbal: an answer listener failed', error);
      }
    }
  }

  /// Shows `next` if every key of it is sound; else rejects with what is
  /// wrong (and the embed, once started, shows it too).
  async set(next) {
    if (typeof next !== 'string') throw new TypeError('Gimbal: set() takes a link, a string such as "lesson=euler"');
    if (this.embed) {
      this.embed.set(next);
    } else {
      // Not started yet: checked now, shown when it starts.
      const { check_state: check } = await gimbalWasm();
      this.state = check(next);
      if (this.embed) this.embed.set(next);
    }
  }

  get() {
    return this.embed ? this.embed.get() : this.state;
  }

  /// Downloads the views as a PNG (starting the embed if it has not).
  async saveImage({ width = 1600, height = 1000, transparent = false, name } = {}) {
    await this.start();
    const lesson = new URLSearchParams(this.get()).get('lesson') ?? 'figure';
    this.embed.save_image(width, height, transparent, name ?? `gimbal-${lesson}.png`);
  }

  on(event, listener) {
    const listeners = { change: this.listeners, answer: this.answerListeners }[event];
    if (!listeners) throw new RangeError(`Gimbal: no \`${event}\` event; there are \`change\` and \`answer\``);
    listeners.add(listener);
    return () => listeners.delete(listener);
  }

  destroy() {
    this.destroyed = true;
    observer.unobserve(this.element);
    views.delete(this.element);
    this.listeners.clear();
    this.answerListeners.clear();
    if (this.embed) {
      this.embed.destroy();
      this.embed = null;
    }
    this.element.replaceChildren();
  }
}

/// The box the view fills, with a height if the page gave it none, and
/// (`waits`) a word on why it is empty, in the language of its `state`.
function prepareBox(element, waits, state) {
  if (getComputedStyle(element).position === 'static') element.style.position = 'relative';
  if (element.clientHeight === 0) element.style.height = '400px';
  element.style.overflow = 'hidden';
  if (!waits) return;
  const waiting = document.createElement('p');
  waiting.textContent = wordsIn(languageOf(state)).waiting;
  Object.assign(waiting.style, { margin: '0', padding: '1em', font: '14px system-ui, sans-serif', opacity: '0.7' });
  element.replaceChildren(waiting);
}

/// A message in place of the view.
function showProblem(element, message) {
  const box = document.createElement('p');
  box.setAttribute('role', 'alert');
  box.textContent = message;
  Object.assign(box.style, { margin: '0', padding: '1em', font: '14px system-ui, sans-serif', color: '#b00020' });
  element.replaceChildren(box);
}

/// Every `[data-gimbal]` box of the page, mounted with its attributes.
function mountMarked() {
  for (const element of document.querySelectorAll('[data-gimbal]')) {
    if (views.has(element)) continue;
    const controls = element.dataset.controls ?? 'compact';
    mount(element, { state: element.dataset.gimbal, controls }).catch((error) => showProblem(element, describe(error)));
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', mountMarked);
else mountMarked();

export default { mount, mounted, viewOf };
