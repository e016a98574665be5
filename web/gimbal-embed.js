// Gimbal inside any page: lecture notes, a course site, an LMS.
//
//   import { mount } from 'https://your.host/gimbal/gimbal-embed.js';
//   const view = await mount(element, { state: 'lesson=euler&rotation=…', controls: 'compact',
//                                       poster: 'notes.posters/euler.png', start: 'visible' });
//   await view.set('lesson=euler&rotation=euler:ZYX:0,90,0');  // rejects a bad state, with why
//   view.get();                                                // the link of what is shown
//   view.on('change', (state) => …);                           // after a drag in the embed
//   view.on('answer', (answer) => …);  // an exercise's answer judged: { exercise, seed, answer,
//                                      //   correct, diagnosis, attempts, link, url }
//   view.on('error', ({ message, link }) => …);  // Gimbal stopped (a bug): the box says so
//   await view.saveImage({ width: 1600, height: 1000, transparent: true }); // a PNG download
//   view.destroy();
//
// Or with no script of one's own (and under a strict Content-Security-Policy):
//   <div data-gimbal="lesson=euler" data-controls="compact" data-start="interaction"
//        style="width: 640px; height: 400px"><img class="gimbal-poster" src="notes.posters/euler.png" …></div>
//   <script type="module" src="https://your.host/gimbal/gimbal-embed.js"></script>
//
// Every embed of a page runs in one wasm instance, downloaded and compiled
// once; on WebGPU they share one device. An embed starts only when it comes
// near the viewport (`start: 'visible'`), or only when the reader touches,
// clicks or focuses it (`start: 'interaction'`: no wasm is fetched before);
// it draws nothing while out of view, and `destroy()` frees what it holds
// on the GPU. A poster (`gimbal posters` writes it into the box, where the
// browser fetches it before any script runs; a `data-poster` or `poster:`
// works too) shows the figure until its first frame, and on paper if it
// never started; a live figure prints what it shows. Everything is found beside this file
// (`import.meta.url`), so the page may be on another host, which must then
// send `Access-Control-Allow-Origin` (the hosting README says how).

import {
  describe, hasWebGl2, instantiateWhenBuilt, mayRunWebGpu, onPanic, preload, stoppedNotice, webGpuAdapter,
} from './bundle.js';
import {
  PRINT_SCALE, adoptPoster, afterFirstFrame, clearHint, onFirstInteraction, postersInSight, printStills, showHint,
  showPoster, writtenPoster,
} from './poster.js';
import { languageOf, wordsIn } from './words.js';
import { accessAsked, offerAccess } from './access.js';

/// `controls` values: the whole lab, the view with the lesson's controls
/// folded into a corner, or the view alone.
const CONTROLS = ['full', 'compact', 'none'];

/// `start` values: near the viewport, or at the reader's first touch.
const STARTS = ['visible', 'interaction'];

/// An embed starts when it comes this close to the viewport.
const START_PX = 200;
const START_MARGIN = `${START_PX}px`;

/// The longest the wasm waits for the posters in sight to arrive.
const POSTERS_FIRST_MS = 2000;

/// Where `index.html` is, for "Open in Gimbal".
const APP_FOLDER = new URL('./', import.meta.url).href;

/// The address of the lab at the view of `link`.
const labAt = (link) => new URL(`index.html#${link}`, APP_FOLDER).href;

let glue = null;

/// Whether the page's wasm is the WebGL2 one because WebGPU's device was
/// lost and no new adapter came.
let webGl2Only = false;

/// The page's one Gimbal wasm, loaded on the first embed's start.
function gimbalWasm() {
  glue ??= (async () => {
    await postersInSight(START_PX, POSTERS_FIRST_MS);
    const webGpu = !webGl2Only && mayRunWebGpu() && await webGpuAdapter();
    if (!webGpu && !hasWebGl2()) {
      throw new Error(wordsIn(languageOf()).noGpu);
    }
    // The boxes keep showing their posters while `cargo xtask serve` still
    // builds the WebGL2 bundle.
    return instantiateWhenBuilt(preload(webGpu ? 'webgpu' : 'webgl2'), () => {
      console.info('Gimbal: this version is still being built; it loads as soon as it is there.');
    });
  })();
  return glue;
}

// Embeds start one at a time, so that the second finds the first's device.
let starting = Promise.resolve();

const views = new Map();

/// What the wasm said as it panicked, once it has: every embed of the page
/// runs in its one instance, which has stopped, so each box says so.
let panicked = null;
onPanic((why) => {
  panicked = why;
  for (const view of views.values()) view.stopped(why);
});

// WebGPU's device is lost (gimbal_app's `web/gpu_loss.rs`): every view on
// it (they share it; each hears of it) starts again on a new one, or on
// WebGL2 when the browser gives no adapter any more (a second wasm
// instance, loaded once, the first one's views gone).
window.addEventListener('gimbal:gpu-lost', async (event) => {
  const lost = [...views.values()].filter((view) => view.canvas?.id === event.detail?.canvas);
  if (lost.length === 0) return;
  const adapter = webGl2Only || await webGpuAdapter();
  if (!adapter && !webGl2Only) {
    webGl2Only = true;
    glue = null;
  }
  for (const view of lost) view.recover();
});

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
/// `compact` (the default) and `none`; `poster` an image shown until the
/// first frame (if none is given: the poster written in the box by `gimbal
/// posters`, else its `data-poster`), `posterDark` the one for a reader who
/// prefers dark (`data-poster-dark`); `start` is
/// `visible` (the default: when it nears the viewport) or `interaction`
/// (at the first touch, click or focus). `lazy: false` starts it at once.
/// Resolves with the handle at once. A bad `controls` or `start` rejects;
/// a bad state is shown in the embed.
/// (`page`: the embed is the whole page, `embed.html`.)
export async function mount(element, {
  state = '', controls = 'compact', poster, posterDark, start = 'visible', lazy = true, page = false,
} = {}) {
  if (!(element instanceof HTMLElement)) throw new TypeError('Gimbal.mount needs an element to draw in');
  if (!CONTROLS.includes(controls)) {
    throw new RangeError(`Gimbal.mount: controls is \`${controls}\`, not one of ${CONTROLS.map((c) => `\`${c}\``).join(', ')}`);
  }
  if (!STARTS.includes(start)) {
    throw new RangeError(`Gimbal.mount: start is \`${start}\`, not one of ${STARTS.map((s) => `\`${s}\``).join(', ')}`);
  }
  if (typeof state !== 'string') throw new TypeError('Gimbal.mount: state is a link, a string such as "lesson=euler"');
  for (const url of [poster, posterDark]) {
    if (url !== undefined && typeof url !== 'string') throw new TypeError('Gimbal.mount: a poster is the URL of an image');
  }
  if (views.has(element)) throw new Error('Gimbal.mount: this element already shows a Gimbal view; destroy() it first');
  const onInteraction = start === 'interaction' && lazy;
  // The poster in the box, which the page's own `<picture>` chose for the
  // reader's theme; else the one of the theme the figure will show: a dark
  // one where the reader prefers dark and the page has one (the figure's
  // link did not set its theme).
  const written = poster === undefined && posterDark === undefined ? writtenPoster(element) : null;
  poster ??= element.dataset.poster;
  posterDark ??= element.dataset.posterDark;
  const prefersDark = matchMedia('(prefers-color-scheme: dark)').matches;
  const shown = written ?? ((prefersDark && posterDark) || poster || null);
  const view = new View(element, state, controls, page && !lazy, shown, onInteraction);
  views.set(element, view);
  if (onInteraction) onFirstInteraction(element, () => view.touched());
  else if (lazy) observer.observe(element);
  else view.seen(true);
  return view.handle;
}

class View {
  /// `poster`: a URL, a [`writtenPoster`], or null.
  constructor(element, state, controls, page, poster, onInteraction) {
    this.element = element;
    this.state = state;
    this.controls = controls;
    this.page = page;
    // What prints if the view never started: the poster's image.
    this.posterImage = null;
    this.poster = null;
    this.hint = null;
    this.canvas = null;
    this.embed = null;
    this.started = null;
    this.listeners = new Set();
    this.answerListeners = new Set();
    this.errorListeners = new Set();
    this.visible = false;
    this.destroyed = false;
    const words = wordsIn(languageOf(state));
    // A written poster leaves the page's flow first, so that the box is
    // measured without it (and keeps the poster's height if it has none).
    if (typeof poster === 'object' && poster !== null) {
      this.poster = adoptPoster(poster);
      this.posterImage = poster.image;
    }
    const height = Number(this.posterImage?.getAttribute('height')) || 400;
    prepareBox(element, !page && !poster, onInteraction ? words.waitingTouch : words.waiting, height);
    if (typeof poster === 'string') {
      this.poster = showPoster(element, poster, element.getAttribute('aria-label') ?? words.figure);
      this.posterImage = this.poster;
    }
    // Without a poster, the words in the box say how it starts.
    if (onInteraction) this.hint = showHint(element, poster ? words.interactive : null, words.startFigure);
    this.handle = Object.freeze({
      set: (next) => this.set(next),
      get: () => this.get(),
      on: (event, listener) => this.on(event, listener),
      off: (event, listener) => this.listenersOf(event)?.delete(listener),
      destroy: () => this.destroy(),
      saveImage: (options) => this.saveImage(options),
      // Whether it has started, frames drawn, the backend, problems shown,
      // and whether its poster still shows.
      status: () => ({
        started: this.embed !== null,
        poster: this.poster !== null,
        frames: this.embed?.frames() ?? 0,
        backend: this.embed?.backend() ?? 'none',
        issues: this.embed?.issues() ?? 0,
        stopped: this.crashed === true,
        restarts: this.restarts ?? 0,
        // How many stills for print it has kept (one each time it settled).
        stills: this.embed?.stills() ?? 0,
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
    this.watchFit();
  }

  /// Keeps the canvas fitted while the view is in sight.
  watchFit() {
    clearInterval(this.fitCheck);
    this.fitCheck = undefined;
    if (!this.visible || !this.fit) return;
    this.fit();
    this.fitCheck = setInterval(this.fit, FIT_CHECK_MS);
  }

  /// The reader touched a figure that starts on interaction: from now on
  /// it starts and stops with the viewport as any other.
  touched() {
    if (this.destroyed) return;
    clearHint(this.element, this.hint);
    this.hint = null;
    observer.observe(this.element);
    this.seen(true);
  }

  /// Starts the embed once; resolves when it runs.
  start() {
    this.started ??= (starting = starting.then(() => this.mountNow(), () => this.mountNow()));
    return this.started;
  }

  async mountNow() {
    if (this.destroyed) return;
    if (panicked !== null) {
      this.stopped(panicked);
      return;
    }
    try {
      const glue = await gimbalWasm();
      const { Embed } = glue;
      const canvas = document.createElement('canvas');
      canvas.setAttribute('aria-label', 'Gimbal');
      // Orbit and pinch belong to the view, not to scrolling the page.
      Object.assign(canvas.style, { display: 'block', width: '100%', height: '100%', touchAction: 'none' });
      // The poster stays over the canvas until the first frame is on screen.
      this.element.replaceChildren(...[canvas, this.poster, this.hint?.hint].filter(Boolean));
      this.canvas = canvas;
      // A lost WebGL2 context: the view starts again once the browser
      // restores it (which it does only if asked, by `preventDefault`).
      canvas.addEventListener('webglcontextlost', (event) => event.preventDefault());
      canvas.addEventListener('webglcontextrestored', () => {
        if (this.canvas === canvas) this.recover();
      });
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
      const words = wordsIn(languageOf(this.state));
      this.access = offerAccess({
        canvas,
        glue,
        label: `${words.figure}: ${embed.lesson_title()}`,
        words,
        descriptionOnly: this.controls === 'none',
        now: accessAsked(this.state),
      });
      // The canvas's pixels are sized here, not by eframe's observer alone,
      // which sees neither zoom nor transforms (and skips a resize while
      // its runner is busy); this one runs after it.
      this.fit = () => fitCanvas(canvas, embed);
      this.resized = new ResizeObserver(this.fit);
      this.resized.observe(canvas);
      this.watchFit();
      if (this.poster) {
        afterFirstFrame(() => this.embed === null || this.embed.frames() > 0, () => {
          this.poster?.remove();
          this.poster = null;
        });
      }
    } catch (error) {
      // A panic while it started: its notice is shown already.
      if (panicked !== null) return;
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
    tell(this.listeners, link, 'a change');
  }

  /// An exercise's answer was judged: each `answer` listener hears of it,
  /// with the address that opens the exercise (`url`, an xAPI object id).
  answered(answer) {
    const event = Object.freeze({ ...answer, url: labAt(answer.link) });
    tell(this.answerListeners, event, 'an answer');
  }

  /// Shows `next` if every key of it is sound; else rejects with what is
  /// wrong (and the embed, once started, shows it too).
  async set(next) {
    if (typeof next !== 'string') throw new TypeError('Gimbal: set() takes a link, a string such as "lesson=euler"');
    if (panicked !== null) throw new Error(wordsIn(languageOf(this.state)).crashed(panicked));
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

  /// Lets go of the running view: its access offer, its fitting, its
  /// canvas, and its runner (stopped first if `stopRunner`).
  release(stopRunner) {
    this.access?.off();
    this.access = null;
    this.resized?.disconnect();
    this.fit = null;
    this.watchFit();
    if (stopRunner) this.embed?.destroy();
    this.embed = null;
    this.canvas = null;
  }

  /// The GPU was lost under the view: it starts again on a fresh canvas,
  /// at the view it showed, and says so in its box for a while.
  recover() {
    if (this.destroyed || this.crashed || !this.embed) return;
    const wasOnWebGpu = this.embed.backend() === 'WebGPU';
    // The old runner stops (in the old wasm, if the page moved to WebGL2).
    this.release(true);
    this.started = null;
    this.start().then(() => {
      const words = wordsIn(languageOf(this.state));
      this.restarts = (this.restarts ?? 0) + 1;
      // The page's wasm is the WebGL2 one now if this loss moved it there.
      say(this.element, wasOnWebGpu && webGl2Only ? words.gpuFallback : words.gpuBack);
    }, () => {});
  }

  /// Gimbal stopped (the wasm panicked): the box says why, keeps the
  /// view's link and offers a reload; each `error` listener hears of it.
  stopped(why) {
    if (this.destroyed || this.crashed) return;
    this.crashed = true;
    const words = wordsIn(languageOf(this.state));
    const link = labAt(this.state);
    const notice = stoppedNotice(words, why, link);
    Object.assign(notice.style, { margin: '0', padding: '1em', font: '14px system-ui, sans-serif', color: '#b00020' });
    // The wasm has aborted: its runner cannot be called to stop.
    this.release(false);
    this.element.replaceChildren(notice);
    if (this.page) window.__gimbalError = words.crashed(why);
    const event = Object.freeze({ message: why, link: this.state });
    tell(this.errorListeners, event, 'an error');
  }

  listenersOf(event) {
    return { change: this.listeners, answer: this.answerListeners, error: this.errorListeners }[event];
  }

  on(event, listener) {
    const listeners = this.listenersOf(event);
    if (!listeners) throw new RangeError(`Gimbal: no \`${event}\` event; there are \`change\`, \`answer\` and \`error\``);
    listeners.add(listener);
    return () => listeners.delete(listener);
  }

  destroy() {
    this.destroyed = true;
    observer.unobserve(this.element);
    views.delete(this.element);
    this.listeners.clear();
    this.answerListeners.clear();
    this.errorListeners.clear();
    this.release(true);
    this.poster = null;
    clearHint(this.element, this.hint);
    this.element.replaceChildren();
  }
}

/// The box the view fills, with a height if the page gave it none
/// (`fallbackHeight` CSS pixels), and (`waits`) a word on why it is empty: `why`.
function prepareBox(element, waits, why, fallbackHeight) {
  if (getComputedStyle(element).position === 'static') element.style.position = 'relative';
  // A box given no height (a hidden one, on a slide not shown yet, has
  // its own in its style, which stays).
  const { height } = getComputedStyle(element);
  if (element.clientHeight === 0 && (height === 'auto' || height === '0px')) element.style.height = `${fallbackHeight}px`;
  element.style.overflow = 'hidden';
  if (!waits) return;
  const waiting = document.createElement('p');
  waiting.textContent = why;
  Object.assign(waiting.style, { margin: '0', padding: '1em', font: '14px system-ui, sans-serif', opacity: '0.7' });
  element.replaceChildren(waiting);
}

/// Sizes `canvas`'s pixels to what the screen shows of it and tells the
/// embed how much larger that is than its layout: a slide deck (reveal.js)
/// scales its slides with CSS `zoom` or a `transform`, which eframe, sizing
/// the canvas from its layout, sees neither of; the view would be blurry
/// and the pointer would land where the unscaled view would be.
function fitCanvas(canvas, embed) {
  const [width, height] = [canvas.offsetWidth, canvas.offsetHeight];
  if (width === 0 || height === 0) return;
  const seen = canvas.getBoundingClientRect();
  const scale = seen.width / width;
  if (!(scale > 0) || !Number.isFinite(scale)) return;
  const pixels = [Math.round(seen.width * devicePixelRatio), Math.round(seen.height * devicePixelRatio)];
  if (canvas.width !== pixels[0]) canvas.width = pixels[0];
  if (canvas.height !== pixels[1]) canvas.height = pixels[1];
  embed.set_visual_scale(scale);
  // For print, a still at the box's size, drawn whenever the view settles.
  embed.keep_stills(Math.round(width * PRINT_SCALE), Math.round(height * PRINT_SCALE));
}

/// How often a view in sight checks that its canvas still fits: a deck
/// scales its slides when it starts and on its own events, which neither
/// a resize nor a ResizeObserver reports.
const FIT_CHECK_MS = 500;

// A deck rescales its slides when the window changes size: measured once
// every resize handler (the deck's own) has run.
window.addEventListener('resize', () => requestAnimationFrame(() => {
  for (const view of views.values()) view.fit?.();
}));

/// A message in place of the view.
function showProblem(element, message) {
  const box = document.createElement('p');
  box.setAttribute('role', 'alert');
  box.textContent = message;
  Object.assign(box.style, { margin: '0', padding: '1em', font: '14px system-ui, sans-serif', color: '#b00020' });
  element.replaceChildren(box);
}

/// Calls each of `listeners` with `event`; one that throws is logged, and
/// the others still hear it.
function tell(listeners, event, which) {
  for (const listener of listeners) {
    try {
      listener(event);
    } catch (error) {
      console.error(`Gimbal: ${which} listener failed`, error);
    }
  }
}

/// A short message at the foot of `element`, gone after a while.
function say(element, text) {
  element.querySelector('.gimbal-toast')?.remove();
  const toast = document.createElement('p');
  toast.className = 'gimbal-toast';
  toast.setAttribute('role', 'status');
  toast.textContent = text;
  Object.assign(toast.style, {
    position: 'absolute', left: '0.5em', right: '0.5em', bottom: '0.5em', margin: '0', padding: '0.4em 0.7em',
    borderRadius: '0.3em', background: 'rgba(30, 30, 30, 0.9)', color: '#fff', font: '13px system-ui, sans-serif',
  });
  element.append(toast);
  setTimeout(() => toast.remove(), 8000);
}

/// Every `[data-gimbal]` box of the page, mounted with its attributes.
function mountMarked() {
  for (const element of document.querySelectorAll('[data-gimbal]')) {
    if (views.has(element)) continue;
    const { controls = 'compact', start = 'visible' } = element.dataset;
    mount(element, { state: element.dataset.gimbal, controls, start }).catch((error) => showProblem(element, describe(error)));
  }
}

// On paper, each live figure prints what it shows (a canvas prints blank).
printStills(() => [...views.values()].filter((view) => !view.crashed).map((view) => {
  const words = wordsIn(languageOf(view.state));
  return {
    element: view.element,
    canvas: view.canvas,
    still: view.embed?.still() ?? null,
    poster: view.posterImage?.currentSrc || view.posterImage?.src || null,
    line: words.printedLink(view.element.getAttribute('aria-label') || words.figure, labAt(view.state)),
  };
}));

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', mountMarked);
else mountMarked();

export default { mount, mounted, viewOf };
