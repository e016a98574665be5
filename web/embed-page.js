// `embed.html`: one Gimbal view filling an iframe, for pages that cannot
// run modules. Its state is the fragment (`embed.html#lesson=…`), and the
// page around it may drive it with messages:
//
//   frame.contentWindow.postMessage({ type: 'gimbal:set', state: 'lesson=…', id: 1 }, gimbalOrigin);
//     → { type: 'gimbal:result', id: 1, ok: true, state } or { …, ok: false, error }
//   frame.contentWindow.postMessage({ type: 'gimbal:get', id: 2 }, gimbalOrigin);
//     → { type: 'gimbal:state', id: 2, state }
//   and, unasked: { type: 'gimbal:ready', state } once it runs, and
//   { type: 'gimbal:change', state } after each change made in the view, and
//   { type: 'gimbal:answer', exercise, seed, answer, correct, diagnosis, attempts, link, url }
//   after each answer to an exercise is judged.
//
// Messages are taken only from the embedding page, and only from its own
// origin or one listed in `?origins=` (`embed.html?origins=https://lms.example#…`);
// others are ignored. Replies and news go only to those origins.

import { mount } from './gimbal-embed.js';

const params = new URLSearchParams(window.location.search);
const allowed = new Set([window.location.origin, ...origins(params.get('origins') ?? '')]);
const fragment = () => window.location.hash.slice(1);

/// The well-formed origins of a list (`https://a.example, https://b.example`).
function origins(list) {
  return list.split(/[\s,]+/).filter((origin) => {
    try {
      return new URL(origin).origin === origin;
    } catch {
      return false;
    }
  });
}

/// `message` to the embedding page, in each allowed origin it may have.
function tell(message) {
  if (window.parent === window) return;
  for (const origin of allowed) window.parent.postMessage(message, origin);
}

const view = await mount(document.getElementById('gimbal-embed'), {
  state: fragment(),
  controls: params.get('controls') ?? 'compact',
  lazy: false,
  page: true,
});

view.on('change', (state) => {
  history.replaceState(null, '', `#${state}`);
  tell({ type: 'gimbal:change', state });
});

view.on('answer', (answer) => tell({ type: 'gimbal:answer', ...answer }));

// A new fragment (the host changed the frame's `src` after the `#`): set,
// or refused with why, as a message's state is.
window.addEventListener('hashchange', () => view.ready().then(() => view.set(fragment())).catch(() => {}));

window.addEventListener('message', async (event) => {
  if (event.source !== window.parent || !allowed.has(event.origin)) return;
  const { data } = event;
  if (typeof data !== 'object' || data === null || typeof data.type !== 'string') return;
  const reply = (message) => event.source.postMessage({ id: data.id, ...message }, event.origin);
  if (data.type === 'gimbal:get') {
    reply({ type: 'gimbal:state', state: view.get() });
  } else if (data.type === 'gimbal:set') {
    try {
      await view.set(typeof data.state === 'string' ? data.state : String(data.state));
      reply({ type: 'gimbal:result', ok: true, state: view.get() });
    } catch (error) {
      reply({ type: 'gimbal:result', ok: false, error: error.message });
    }
  }
});

await view.ready();
tell({ type: 'gimbal:ready', state: view.get() });
