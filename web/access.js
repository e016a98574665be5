// Access for screen readers and the keyboard, offered on every Gimbal
// canvas: a button before the canvas, hidden until the keyboard reaches it
// (the first Tab on the page or on the canvas does) and read first by a
// screen reader, turns on the canvas's DOM mirror (`mirror.js`, loaded only
// then). A link with
// `a11y=1` turns it on at once. Until then egui builds no accessibility tree
// and the page carries none of it.

const START_STYLE = {
  position: 'absolute', zIndex: '2', left: '8px', top: '8px', padding: '8px 12px',
  font: '600 15px/1.3 system-ui, sans-serif', color: '#1b1c20', background: '#ffbf47',
  border: '2px solid #1b1c20', borderRadius: '6px', cursor: 'pointer',
};
// Out of sight but in the accessibility tree and the Tab order.
const HIDDEN_STYLE = { clipPath: 'inset(50%)', width: '1px', height: '1px', overflow: 'hidden', padding: '0', border: '0' };

/// Whether the link `state` (a fragment, `#` or not) asks for access at once.
export function accessAsked(state = '') {
  return String(state).replace(/^#/, '').split('&').includes('a11y=1');
}

/// eframe's text agent, the hidden <input> beside the canvas that takes
/// typed text for egui's own fields: named for what it is, and out of the
/// Tab order, where it would be an unseen stop (eframe focuses it itself
/// when an egui field edits; the mirror's fields take typing of their own).
function nameTextAgent(canvas, words) {
  const agent = [...(canvas.parentElement?.children ?? [])]
    .find((element) => element.tagName === 'INPUT' && !element.closest('.gimbal-mirror'));
  if (!agent) return;
  agent.setAttribute('aria-label', words.textAgent);
  agent.tabIndex = -1;
}

/// Offers the mirror for the app running on `canvas`, started by `glue`:
/// `label` names the region (the lab, or an embed's lesson), `words` are the
/// page's (`words.js`), `descriptionOnly` mirrors the 3D view alone, `now`
/// turns it on at once. Returns `{ on(): Promise<Mirror>, off() }`.
export function offerAccess({ canvas, glue, label, words, descriptionOnly = false, now = false }) {
  let mirror = null;
  let starting = null;
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'gimbal-access-start';
  button.textContent = words.accessOn;
  const hide = () => Object.assign(button.style, START_STYLE, HIDDEN_STYLE);
  const show = () => {
    Object.assign(button.style, START_STYLE);
    for (const key of Object.keys(HIDDEN_STYLE)) button.style[key] = START_STYLE[key] ?? '';
  };
  hide();
  canvas.before(button);
  nameTextAgent(canvas, words);

  const on = () => {
    starting ??= import('./mirror.js').then(({ Mirror }) => {
      mirror = new Mirror({ canvas, glue, label, descriptionOnly });
      return mirror;
    });
    return starting;
  };
  button.addEventListener('focus', show);
  button.addEventListener('blur', hide);
  const start = async () => {
    const started = await on();
    button.remove();
    // The reader goes on where the button was: the first control.
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    started.first()?.focus();
  };
  button.addEventListener('click', start);
  button.addEventListener('keydown', (event) => {
    // A keyboard user who Tabs on wants the controls, not the button.
    if (event.key === 'Tab' && !event.shiftKey) {
      event.preventDefault();
      start();
    }
  });
  // The canvas takes Tab for egui's own focus, which no reader sees: the
  // first Tab on it shows the offer instead, and once the mirror is on, Tab
  // goes into the mirror. Seen first, before eframe's own listeners.
  const onKey = (event) => {
    if (event.key !== 'Tab' || document.activeElement !== canvas) return;
    event.preventDefault();
    event.stopImmediatePropagation();
    if (mirror) mirror.first()?.focus();
    else if (button.isConnected) button.focus();
  };
  window.addEventListener('keydown', onKey, true);
  if (now) on().then(() => button.remove());
  return {
    on,
    off() {
      window.removeEventListener('keydown', onKey, true);
      mirror?.destroy();
      mirror = null;
      starting = null;
      button.remove();
    },
  };
}
