// A static file server on 127.0.0.1 (a secure context, so WebGPU is offered)
// at a free port, for the browser tests. Like `cargo xtask serve` and the
// static hosts the README names, it sends `Access-Control-Allow-Origin: *`,
// so that notes on another origin can load Gimbal's module and wasm.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.webmanifest': 'application/manifest+json',
};

/// Serves `root` at `prefix` (default the top: `/course/gimbal` serves it
/// from a sub-path, as a university's web space would), on `host`, with
/// `headers` added to every answer (a Content-Security-Policy), and `files`
/// served in place of the folder's (`{ '/class.json': text }`). With
/// `precompressed`, a file's `.br` copy (`cargo xtask dist` writes them)
/// is sent to a browser that takes brotli, as a static host sends it.
export async function serveDirectory(root, { prefix = '', host = '127.0.0.1', headers = {}, files = {}, precompressed = false } = {}) {
  const server = createServer(async (request, response) => {
    const full = decodeURIComponent(new URL(request.url, 'http://127.0.0.1').pathname);
    if (Object.hasOwn(files, full)) {
      response.writeHead(200, { 'Content-Type': TYPES[extname(full)] ?? 'application/json', 'Cache-Control': 'no-store' });
      response.end(files[full]);
      return;
    }
    if (!full.startsWith(`${prefix}/`)) {
      response.writeHead(404).end();
      return;
    }
    const path = full.slice(prefix.length);
    const relative = normalize(path.endsWith('/') ? `${path}index.html` : path);
    if (relative.includes('..')) {
      response.writeHead(404).end();
      return;
    }
    try {
      let body;
      const encoding = {};
      if (precompressed && /\bbr\b/.test(request.headers['accept-encoding'] ?? '')) {
        body = await readFile(join(root, `${relative}.br`)).catch(() => null);
        if (body) encoding['Content-Encoding'] = 'br';
      }
      body ??= await readFile(join(root, relative));
      response.writeHead(200, {
        ...encoding,
        'Content-Type': TYPES[extname(relative)] ?? 'application/octet-stream',
        'Cache-Control': 'no-store',
        'Access-Control-Allow-Origin': '*',
        ...headers,
      });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address();
  return {
    // `localhost` and `127.0.0.1` are two origins on the one loopback address.
    url: `http://${host}:${port}`,
    close: () => new Promise((resolve) => {
      server.close(resolve);
      // Keep-alive connections too: after close() the host is unreachable.
      server.closeAllConnections();
    }),
  };
}
