// The Euler figure of the notes, a `data-gimbal` box that gimbal-embed.js
// mounted as it loaded, driven by the buttons under it through the
// embedding API. (`mount(element, { state, poster, … })` mounts a box
// from a script.)
import { viewOf } from '../gimbal-embed.js';

const shown = document.getElementById('euler-state');
const view = viewOf(document.getElementById('euler-figure'));

/// The pitch of a link's `euler:ZYX:ψ,θ,φ` rotation, for the caption.
function describe(state) {
  const rotation = new URLSearchParams(state).get('rotation') ?? '';
  return rotation.startsWith('euler:') ? `rotation ${rotation}` : '';
}

shown.textContent = describe(view.get());
view.on('change', (state) => {
  shown.textContent = describe(state);
});

for (const button of document.querySelectorAll('[data-pitch]')) {
  button.addEventListener('click', async () => {
    const state = `lesson=euler&convention=ZYX&rotation=euler:ZYX:30,${button.dataset.pitch},20`;
    try {
      await view.set(state);
      shown.textContent = describe(view.get());
    } catch (error) {
      shown.textContent = error.message;
    }
  });
}
