// The first frame of a page that is being served: `cargo xtask bench start`
// runs it once the page answers, and reads the time (ms since the epoch)
// the page's first frame was drawn. A benchmark's probe, never a test.
//
//   node start_bench.mjs URL MODE     (MODE: webgpu or webgl2)

import { launch } from './chromium.mjs';

const [url, mode = 'webgpu'] = process.argv.slice(2);
if (!url) {
  console.error('usage: node start_bench.mjs URL [webgpu|webgl2]');
  process.exit(2);
}
const { page, close } = await launch(mode, { width: 1280, height: 800 });
try {
  await page.goto(url);
  await page.waitForFunction(
    () => (window.__gimbal?.frames ?? 0) > 0 || window.__gimbalError !== undefined,
    null,
    { timeout: 600_000, polling: 50 },
  );
  const error = await page.evaluate(() => window.__gimbalError);
  if (error !== undefined) throw new Error(`the page reported: ${error}`);
  console.log(JSON.stringify({ firstFrameAtMs: Date.now() }));
} finally {
  await close();
}
