// Gimbal's service worker: the page keeps working with no network (a lecture
// hall's Wi-Fi) after one visit, and a new version is used as soon as the
// network brings it.
//
// Network first: every same-origin GET goes to the network, and what comes
// back is kept in the cache; only when the network fails is the kept copy
// served. So a visit never shows an old version while the host is reachable,
// and the cache only ever answers offline. The page also sends the URLs it
// loaded before this worker controlled it (its first visit), to be kept too.

const CACHE = 'gimbal';

self.addEventListener('install', () => self.skipWaiting());

self.addEventListener('message', (event) => {
  const urls = event.data?.keep;
  if (!Array.isArray(urls)) return;
  const own = new Set(urls.filter((url) => typeof url === 'string' && new URL(url).origin === self.location.origin));
  // One by one: `addAll` keeps nothing if any one fails.
  event.waitUntil(caches.open(CACHE).then((cache) => Promise.allSettled([...own].map((url) => cache.add(url)))));
});

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    fetch(request)
      .then((response) => {
        if (response.ok) {
          const copy = response.clone();
          event.waitUntil(caches.open(CACHE).then((cache) => cache.put(request, copy)));
        }
        return response;
      })
      .catch(async () => {
        // `index.html?embed` and `embed.html#…` are the same files.
        const kept = await caches.match(request, { ignoreSearch: true });
        if (kept) return kept;
        if (request.mode === 'navigate') {
          const page = await caches.match(new URL('index.html', self.registration.scope));
          if (page) return page;
        }
        return Response.error();
      }),
  );
});
