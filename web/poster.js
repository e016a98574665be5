// What an embed's box shows before its figure runs, and on paper: the
// poster (`data-poster`, `poster:`), an image of the figure made by
// `gimbal posters`, laid over the box as `<video poster>` is; the hint
// that a figure started on interaction is live; and, for print, a still
// of each live figure in place of its canvas, which would print blank.
// Styles are set through the CSSOM, which a strict style-src allows.

/// Lays `url` over `element` at its size, framed as the live figure is
/// (both fill the box), described by `label`; returns the image.
export function showPoster(element, url, label) {
  const image = document.createElement('img');
  image.src = url;
  image.alt = label;
  image.decoding = 'async';
  // Before the wasm, which waits for the posters in sight (`postersInSight`).
  image.fetchPriority = 'high';
  image.className = 'gimbal-poster';
  element.append(image);
  layOver(image, image);
  return image;
}

/// The poster `gimbal posters` wrote first in `element` (an
/// `img.gimbal-poster`, or a `picture.gimbal-poster` holding the dark one
/// too), which the browser fetched as it read the page: `{ poster, image }`
/// (the element, and the `<img>` that shows), or null.
export function writtenPoster(element) {
  const poster = element.querySelector(':scope > .gimbal-poster');
  const image = poster?.matches('img') ? poster : poster?.querySelector(':scope > img');
  return image ? { poster, image } : null;
}

/// Lays a [`writtenPoster`] over its box as [`showPoster`] lays one, out of
/// the page's flow (where it kept the box's place until now); returns its
/// element.
export function adoptPoster({ poster, image }) {
  layOver(poster, image);
  return poster;
}

/// Styles `poster` (an image, or a picture and its `image`) to fill its box
/// above the canvas. Through the CSSOM, which a strict style-src allows.
function layOver(poster, image) {
  image.draggable = false;
  Object.assign(poster.style, {
    position: 'absolute', inset: '0', width: '100%', height: '100%', display: 'block', zIndex: '1', userSelect: 'none',
  });
  Object.assign(image.style, {
    width: '100%', height: '100%', display: 'block', objectFit: 'cover', objectPosition: 'center',
  });
}

/// The `<img>` of each poster of the page, written or shown.
function posterImages() {
  return [...document.querySelectorAll('.gimbal-poster')]
    .map((poster) => (poster.matches('img') ? poster : poster.querySelector(':scope > img')))
    .filter(Boolean);
}

/// A "live figure" chip over a box that starts on interaction, saying
/// `text`; the box itself becomes the button that starts it, named by its
/// own label and `action`. Returns what [`clearHint`] undoes.
export function showHint(element, text, action) {
  const hint = document.createElement('span');
  if (!text) hint.hidden = true;
  hint.className = 'gimbal-hint';
  hint.textContent = text;
  hint.setAttribute('aria-hidden', 'true');
  Object.assign(hint.style, {
    position: 'absolute', top: '8px', right: '8px', zIndex: '2', padding: '4px 10px',
    borderRadius: '999px', font: '600 13px/1.4 system-ui, sans-serif', color: '#fff',
    background: 'rgba(20, 20, 24, 0.78)', pointerEvents: 'none',
  });
  element.append(hint);
  const label = element.getAttribute('aria-label');
  element.tabIndex = 0;
  element.setAttribute('role', 'button');
  element.setAttribute('aria-label', label ? `${label}: ${action}` : action);
  element.style.cursor = 'pointer';
  return { hint, label };
}

/// Calls `start` once, at the first touch, click, key or focus on `element`.
export function onFirstInteraction(element, start) {
  const events = ['pointerdown', 'focusin', 'keydown'];
  const once = () => {
    for (const event of events) element.removeEventListener(event, once, true);
    start();
  };
  for (const event of events) element.addEventListener(event, once, true);
}

/// Undoes [`showHint`]: the live figure takes the keys itself.
export function clearHint(element, shown) {
  if (!shown) return;
  shown.hint.remove();
  element.removeAttribute('role');
  if (shown.label) element.setAttribute('aria-label', shown.label);
  else element.removeAttribute('aria-label');
  element.removeAttribute('tabindex');
  element.style.cursor = '';
}

/// Resolves once the posters of the boxes in or near the window have
/// arrived (or after `most` ms): the wasm's download, which would share the
/// network with them, waits for what the reader sees first.
export function postersInSight(margin, most) {
  const near = posterImages().filter((image) => {
    const box = image.getBoundingClientRect();
    return box.bottom > -margin && box.top < innerHeight + margin && !image.complete;
  });
  if (near.length === 0) return Promise.resolve();
  const loaded = near.map((image) => new Promise((resolve) => {
    image.addEventListener('load', resolve, { once: true });
    image.addEventListener('error', resolve, { once: true });
  }));
  return Promise.race([Promise.all(loaded), new Promise((resolve) => setTimeout(resolve, most))]);
}

/// Calls `done` once the canvas has shown what was drawn for frame one:
/// eframe draws in an animation frame, which the next one follows on screen.
export function afterFirstFrame(hasDrawn, done) {
  let shown = 0;
  const tick = () => {
    if (hasDrawn()) shown += 1;
    if (shown >= 2) done();
    else requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

/// Pixels a CSS pixel of the still each live view keeps for print (paper
/// has more dots than a screen).
export const PRINT_SCALE = 2;

/// For print: each live view's canvas gives way to a still of what it
/// shows now (a canvas prints blank), until the print is over. `views`
/// yields `{ element, canvas, still, poster, line }`: `still` the one the
/// renderer keeps of the settled views (`Embed.still()`); a canvas that
/// reads back is the next choice, then the `poster`. A view never started
/// prints its poster, which is in its box already, or without one `line`:
/// what it shows and its link, in words.
export function printStills(views) {
  const added = [];
  window.addEventListener('beforeprint', () => {
    for (const { element, canvas, still, poster, line } of views()) {
      if (!canvas) {
        if (poster) continue;
        const words = document.createElement('p');
        words.className = 'gimbal-print';
        words.textContent = line;
        Object.assign(words.style, {
          position: 'absolute', inset: '0', margin: '0', padding: '1em', zIndex: '3',
          font: '14px/1.4 system-ui, sans-serif', overflowWrap: 'anywhere', background: '#fff', color: '#000',
        });
        // What the box says on screen ("starts when you scroll here") is
        // not for paper: hidden under the line while it prints.
        const hidden = [...element.children].filter((child) => child.style.visibility !== 'hidden');
        for (const child of hidden) child.style.visibility = 'hidden';
        element.append(words);
        added.push({ node: words, hidden });
        continue;
      }
      const shown = still ?? stillOf(canvas) ?? poster;
      if (!shown) continue;
      const image = document.createElement('img');
      image.src = shown;
      image.alt = '';
      image.className = 'gimbal-print';
      Object.assign(image.style, {
        position: 'absolute', inset: '0', width: '100%', height: '100%', objectFit: 'cover', zIndex: '3',
      });
      element.append(image);
      canvas.style.visibility = 'hidden';
      added.push({ node: image, canvas });
    }
  });
  window.addEventListener('afterprint', () => {
    for (const { node, canvas, hidden = [] } of added.splice(0)) {
      node.remove();
      if (canvas) canvas.style.visibility = '';
      for (const child of hidden) child.style.visibility = '';
    }
  });
}

/// A PNG of what `canvas` shows, or none when it reads back empty.
function stillOf(canvas) {
  try {
    if (canvas.width === 0 || canvas.height === 0 || isBlank(canvas)) return null;
    return canvas.toDataURL('image/png');
  } catch {
    return null;
  }
}

/// Whether a canvas reads back as nothing: a few pixels across its middle
/// all transparent (a cleared WebGL2 drawing buffer).
function isBlank(canvas) {
  const probe = document.createElement('canvas');
  probe.width = 16;
  probe.height = 16;
  const context = probe.getContext('2d', { willReadFrequently: true });
  context.drawImage(canvas, 0, 0, 16, 16);
  const { data } = context.getImageData(0, 0, 16, 16);
  for (let i = 3; i < data.length; i += 4) if (data[i] !== 0) return false;
  return true;
}
