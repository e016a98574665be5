// The DOM mirror of one Gimbal canvas, for screen readers and the keyboard:
// each node of the app's accessibility tree (AccessKit's, as egui builds it)
// becomes a transparent element over the canvas, where the widget is drawn,
// with its role, name, value and state; buttons, checkboxes, sliders and
// number fields are real <button>s and <input>s, so that the browser's own
// Tab order, keys and assistive technology work on them, and what they do
// goes back to the app as AccessKit actions. The wasm sends only what changed
// each frame (`crates/gimbal_app/src/access/mirror.rs` writes the JSON), and
// only elements that changed are touched. The 3D view is an image whose text
// alternative is announced, politely and not during a drag, when it changes.
// Loaded by `access.js` when a reader asks for it.

const STYLE = `
.gimbal-mirror { position: absolute; overflow: hidden; pointer-events: none; }
.gimbal-mirror * { position: absolute; box-sizing: border-box; margin: 0; padding: 0;
  border: 0; background: transparent; color: transparent; caret-color: transparent;
  font: 1px/1 sans-serif; appearance: none; -webkit-appearance: none; overflow: hidden;
  white-space: nowrap; pointer-events: none; }
.gimbal-mirror [data-k="group"] { position: static; }
.gimbal-mirror :focus { outline: none; }
.gimbal-mirror :focus-visible { outline: 3px solid #ffbf47; outline-offset: 1px;
  box-shadow: 0 0 0 5px #1b1c20; border-radius: 3px; }
.gimbal-mirror-live { position: absolute; width: 1px; height: 1px; overflow: hidden;
  clip-path: inset(50%); white-space: nowrap; }
`;

let styled = false;

/// The mirror's style, once per page, as a constructed sheet (a page's
/// content security policy may refuse <style> elements, not these).
function addStyle() {
  if (styled) return;
  styled = true;
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(STYLE);
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
}

/// How long the view's text must stay the same before it is announced, and
/// the least time between two announcements: a drag changes it every frame.
const SETTLE_MS = 700;
const LEAST_GAP_MS = 1500;

/// The elements each kind of node becomes.
const MAKE = {
  button: () => Object.assign(document.createElement('button'), { type: 'button' }),
  check: () => Object.assign(document.createElement('input'), { type: 'checkbox' }),
  radio: () => Object.assign(document.createElement('input'), { type: 'radio' }),
  range: () => Object.assign(document.createElement('input'), { type: 'range' }),
  spin: () => Object.assign(document.createElement('input'), { type: 'text', inputMode: 'decimal' }),
  text: () => Object.assign(document.createElement('input'), { type: 'text' }),
  view: () => document.createElement('div'),
  static: () => document.createElement('span'),
  group: () => document.createElement('div'),
};

/// The number a reader typed into a field that shows `12.5°` or `12,5°`.
export function typedNumber(text) {
  const cleaned = String(text).replace(/\u2212/g, '-').replace(/[^0-9.,+\-eE]/g, '').replace(',', '.');
  const value = Number.parseFloat(cleaned);
  return Number.isFinite(value) ? value : null;
}

export class Mirror {
  /// Mirrors the app on `canvas` (started by `glue`, the wasm's module),
  /// in a region named `label`; with `descriptionOnly`, the 3D views' text
  /// alternatives alone (a figure without controls).
  constructor({ canvas, glue, label, descriptionOnly = false }) {
    addStyle();
    this.canvas = canvas;
    this.descriptionOnly = descriptionOnly;
    this.elements = new Map();
    this.nodes = new Map();
    this.ppp = 1;
    this.root = document.createElement('div');
    this.root.className = 'gimbal-mirror';
    this.root.setAttribute('role', 'region');
    this.root.setAttribute('aria-label', label);
    this.live = document.createElement('div');
    this.live.className = 'gimbal-mirror-live';
    this.live.setAttribute('role', 'status');
    this.live.setAttribute('aria-live', 'polite');
    this.root.append(this.live);
    canvas.after(this.root);
    this.announced = { text: '', at: 0, timer: 0 };
    this.root.addEventListener('focusin', () => this.access?.focus_inside(true));
    this.root.addEventListener('focusout', (event) => {
      if (!this.root.contains(event.relatedTarget)) this.access?.focus_inside(false);
    });
    this.resized = new ResizeObserver(() => this.placeAll());
    this.resized.observe(canvas);
    this.access = glue.Access.attach(canvas.id, (json) => this.apply(JSON.parse(json)));
  }

  /// Stops mirroring and removes the elements.
  destroy() {
    this.resized.disconnect();
    clearTimeout(this.announced.timer);
    this.access?.detach();
    this.access?.free();
    this.access = null;
    this.root.remove();
  }

  /// CSS pixels per egui point: the app's points are the canvas's pixels
  /// over `ppp`, and the canvas's pixels are scaled to its layout size.
  scale() {
    const pixels = this.canvas.width || 1;
    return (this.ppp * this.canvas.clientWidth) / pixels;
  }

  /// One frame's changes (see the Rust module for the members).
  apply(changes) {
    const rescaled = changes.ppp !== this.ppp;
    this.ppp = changes.ppp;
    for (const node of changes.nodes) this.upsert(node);
    for (const id of changes.gone) this.remove(id);
    const rootElement = this.elements.get(changes.root);
    if (rootElement && rootElement.parentElement !== this.root) this.root.prepend(rootElement);
    for (const node of changes.nodes) this.arrange(node);
    if (rescaled) this.placeAll();
    this.follow(changes.focus);
  }

  upsert(node) {
    const old = this.elements.get(node.id);
    let element = old;
    if (!element || element.dataset.k !== node.k) {
      element = MAKE[node.k]?.() ?? MAKE.group();
      element.dataset.k = node.k;
      element.dataset.id = node.id;
      this.listen(element, node.k);
      if (old) {
        element.append(...old.children);
        old.replaceWith(element);
      }
      this.elements.set(node.id, element);
    }
    const before = this.nodes.get(node.id);
    this.nodes.set(node.id, node);
    this.describe(element, node, before);
    this.place(element, node);
  }

  remove(id) {
    this.elements.get(id)?.remove();
    this.elements.delete(id);
    this.nodes.delete(id);
  }

  /// `node`'s children in its element, in reading order (moved only where
  /// the order differs, so that focus stays).
  arrange(node) {
    const parent = this.elements.get(node.id);
    if (!parent || !node.c) return;
    const wanted = node.c.map((id) => this.elements.get(id)).filter(Boolean)
      .filter((child) => !this.descriptionOnly || child.dataset.k === 'view' || child.dataset.k === 'group');
    let at = parent.firstElementChild;
    for (const child of wanted) {
      if (child !== at) parent.insertBefore(child, at);
      else at = at.nextElementSibling;
    }
    for (let extra = at; extra; ) {
      const next = extra.nextElementSibling;
      if (!wanted.includes(extra) && parent !== this.root) extra.remove();
      extra = next;
    }
  }

  /// Sets what differs between `node` and `element`'s attributes.
  describe(element, node, before) {
    const set = (name, value) => {
      if (value === undefined || value === null || value === '') {
        if (element.hasAttribute(name)) element.removeAttribute(name);
      } else if (element.getAttribute(name) !== String(value)) {
        element.setAttribute(name, String(value));
      }
    };
    const kind = node.k;
    set('role', node.r);
    const named = kind === 'static' ? null : node.n;
    set('aria-label', named);
    set('aria-description', node.desc);
    set('aria-disabled', node.d ? 'true' : null);
    // A combo box must say whether it is open (ARIA requires it).
    const expanded = node.e ?? (node.r === 'combobox' ? false : undefined);
    set('aria-expanded', expanded === undefined ? null : expanded);
    set('aria-level', node.lvl);
    const focusable = (node.a ?? '').includes('f');
    if (kind === 'view' || (kind === 'group' && focusable)) set('tabindex', focusable ? '0' : null);
    if (kind === 'static') {
      const text = node.v ?? node.n ?? '';
      if (element.textContent !== text) element.textContent = text;
    } else if (kind === 'button') {
      const text = node.r === 'combobox' ? node.v ?? '' : '';
      if (element.textContent !== text) element.textContent = text;
      if (node.r === 'tab') set('aria-selected', node.t === 'true' ? 'true' : node.t ? 'false' : null);
      else set('aria-pressed', node.t === undefined ? null : node.t);
    } else if (kind === 'check' || kind === 'radio') {
      element.checked = node.t === 'true';
      if (kind === 'check') element.indeterminate = node.t === 'mixed';
    } else if (kind === 'range') {
      set('min', node.min);
      set('max', node.max);
      set('step', node.step ?? 'any');
      if (node.num !== undefined && element.valueAsNumber !== node.num) element.value = String(node.num);
      set('aria-valuetext', node.v);
    } else if (kind === 'spin') {
      set('aria-valuenow', node.num);
      set('aria-valuemin', node.min);
      set('aria-valuemax', node.max);
      set('aria-valuetext', node.v);
      if (!element.dataset.typing && element.value !== (node.v ?? '')) element.value = node.v ?? '';
    } else if (kind === 'text') {
      if (!element.dataset.typing && element.value !== (node.v ?? '')) element.value = node.v ?? '';
    } else if (kind === 'view' && node.n !== before?.n) {
      this.announce(node.n ?? '');
    }
  }

  place(element, node) {
    if (element.dataset.k === 'group' || !node.b) return;
    const s = this.scale();
    const [x, y, w, h] = node.b;
    Object.assign(element.style, {
      left: `${x * s}px`, top: `${y * s}px`, width: `${w * s}px`, height: `${h * s}px`,
    });
  }

  /// The root over the canvas, and every element at its place (the canvas
  /// was resized or the app's scale changed).
  placeAll() {
    const c = this.canvas;
    Object.assign(this.root.style, {
      left: `${c.offsetLeft}px`, top: `${c.offsetTop}px`,
      width: `${c.offsetWidth}px`, height: `${c.offsetHeight}px`,
    });
    for (const [id, element] of this.elements) {
      const node = this.nodes.get(id);
      if (node) this.place(element, node);
    }
  }

  /// Moves the page's focus to the app's focused node, when the page's focus
  /// is in the mirror already (a click on the canvas keeps it there).
  follow(focusId) {
    // Only a move of egui's own (a dialog opened, a lesson switched): the
    // page's fields take the page's focus without egui's, and the focus the
    // page asked for comes back a frame or more later, when the reader may
    // have gone on with Tab.
    const moved = focusId !== this.appFocus;
    this.appFocus = focusId;
    const echo = focusId === this.askedFocus;
    if (!moved || echo || !focusId || !this.root.contains(document.activeElement)) return;
    const element = this.elements.get(focusId);
    if (element && element !== document.activeElement && element.tabIndex >= 0) {
      element.focus({ preventScroll: true });
    }
  }

  /// The first element a reader reaches with Tab.
  first() {
    return [...this.root.querySelectorAll('button, input, [tabindex="0"]')]
      .find((element) => element.getAttribute('aria-disabled') !== 'true') ?? null;
  }

  /// Sends an action of the element's node to the app.
  send(element, action, text = undefined, number = undefined) {
    if (action === 'focus') this.askedFocus = element.dataset.id;
    this.access?.action(element.dataset.id, action, text, number);
  }

  listen(element, kind) {
    const id = () => element.dataset.id;
    // A control reached with Tab is scrolled into view in its panel (which
    // has no scroll bar here: egui's has no name, value or action).
    element.addEventListener('focus', () => this.send(element, 'scroll'));
    // egui's focus follows the page's, so that it draws it too; not into a
    // number or text field, which egui would turn into its own text editor
    // (taking the page's focus for its keyboard): the page's field edits.
    if (kind !== 'spin' && kind !== 'text') {
      element.addEventListener('focus', () => {
        if ((this.nodes.get(id())?.a ?? '').includes('f')) this.send(element, 'focus');
      });
    }
    if (kind === 'button' || kind === 'check' || kind === 'radio') {
      element.addEventListener('click', (event) => {
        // The app decides the new state; the next frame shows it.
        event.preventDefault();
        if (element.getAttribute('aria-disabled') !== 'true') this.send(element, 'click');
      });
    }
    if (kind === 'range' || kind === 'spin') {
      element.addEventListener('keydown', (event) => {
        const step = { ArrowUp: 'increment', ArrowRight: 'increment', ArrowDown: 'decrement', ArrowLeft: 'decrement' }[event.key];
        if (kind === 'spin' && (event.key === 'ArrowLeft' || event.key === 'ArrowRight')) return;
        if (step) {
          event.preventDefault();
          this.send(element, step);
        }
      });
    }
    if (kind === 'range') {
      // A screen reader's swipe sets the value itself.
      element.addEventListener('input', () => this.send(element, 'set', undefined, element.valueAsNumber));
    }
    if (kind === 'spin') {
      const commit = () => {
        delete element.dataset.typing;
        const value = typedNumber(element.value);
        if (value !== null) this.send(element, 'set', undefined, value);
      };
      element.addEventListener('input', () => { element.dataset.typing = '1'; });
      element.addEventListener('change', commit);
      element.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') commit();
      });
      element.addEventListener('blur', () => { delete element.dataset.typing; });
    }
    if (kind === 'text') {
      element.addEventListener('input', () => {
        element.dataset.typing = '1';
        this.send(element, 'set', element.value);
      });
      element.addEventListener('blur', () => { delete element.dataset.typing; });
    }
    if (kind === 'view') {
      element.addEventListener('keydown', (event) => {
        if (!event.key.startsWith('Arrow')) return;
        event.preventDefault();
        this.send(element, 'key', event.key, event.shiftKey ? 1 : 0);
      });
    }
  }

  /// Says the view's new text once it settles, at most every LEAST_GAP_MS.
  announce(text) {
    const state = this.announced;
    clearTimeout(state.timer);
    state.timer = setTimeout(() => {
      const wait = state.at + LEAST_GAP_MS - performance.now();
      const say = () => {
        if (text === state.text) return;
        state.text = text;
        state.at = performance.now();
        this.live.textContent = text;
      };
      if (wait > 0) state.timer = setTimeout(say, wait);
      else say();
    }, SETTLE_MS);
  }
}
