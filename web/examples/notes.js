// The Euler figure of the notes, mounted here and driven by the buttons
// under it through the embedding API.
import { mount } from '../gimbal-embed.js';

const figure = document.getElementById('euler-figure');
const shown = document.getElementById('euler-state');
const view = await mount(figure, {
  state: 'lesson=euler&convention=ZYX&rotation=euler:ZYX:30,45,20',
  controls: 'compact',
});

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
