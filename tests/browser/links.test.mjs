// Links in Debian's Chromium, in both graphics paths: every lesson opens
// from a link and draws, a view's link reopens the same picture, a bad link
// is explained. Run by `cargo xtask test` (GIMBAL_DIST, GIMBAL_ARTIFACTS).

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { launch, MODES } from './chromium.mjs';
import {
  assertLinkReopens, hashOf, isAmber, openInBrowser, screenshot, servedDuringSuite, settle, share, waitForFirstFrame,
} from './helpers.mjs';

/// The built page, served while this file's tests run; `server.open(mode, path, …)`
/// opens a page of it in a fresh browser context.
const server = servedDuringSuite();

for (const mode of Object.keys(MODES)) {
  describe(`links, ${mode}`, () => {
    // One browser for the seven lessons, each opened in a page of its own.
    let browser;
    before(async () => {
      browser = await launch(mode, { width: 1280, height: 800 }, { hasTouch: true });
    });
    after(async () => {
      await browser?.close();
    });
    for (const lesson of ['affine', 'matrix', 'euler', 'rodrigues', 'quat', 'interp', 'view']) {
      test(`lesson ${lesson} opens from a link and draws`, async () => {
        // The affine lesson draws its own stack, here a turn that shows the F's front.
        const own = lesson === 'affine' ? '&stack=rotz:30' : '';
        const link = `lesson=${lesson}&rotation=euler:ZYX:30,0,0&theme=dark${own}`;
        const session = await openInBrowser(browser, mode, `${server.url}/#${link}`);
        try {
          const info = await waitForFirstFrame(session.page);
          await settle(session.page);
          const probe = await session.page.evaluate(() => window.__gimbal);
          assert.equal(probe.lesson, lesson);
          assert.equal(probe.linkIssues, 0);
          assert.equal(info.backend, MODES[mode].backend);
          const png = await screenshot(session.page, `${mode}-link-${lesson}`);
          // The view the F fills most (interpolation shows one per method,
          // tiled: a wide, short one holds it smaller).
          const amber = Math.max(...probe.viewports.map(([x, y, width, height]) =>
            share(png, isAmber, { x: Math.round(x), y: Math.round(y), width: Math.round(width), height: Math.round(height) })));
          assert.ok(amber > 0.005, `the F covers only ${(100 * amber).toFixed(2)}% of the viewport`);
          assert.match(await hashOf(session.page), /rotation=euler:ZYX:30,0,0/);
          assert.deepEqual(session.errors, []);
        } finally {
          await session.close();
        }
      });
    }

    test('an orbit drag changes the link, and the link reopens the same picture', async () => {
      const first = await server.open(mode, '/#lesson=euler&theme=light', { width: 1280, height: 800 });
      let link;
      let dragged;
      try {
        await waitForFirstFrame(first.page);
        await settle(first.page);
        const before = await hashOf(first.page);
        const [x, y, width, height] = (await first.page.evaluate(() => window.__gimbal.viewports))[0];
        const centre = { x: x + width / 2, y: y + height / 2 };
        await first.page.mouse.move(centre.x, centre.y);
        await first.page.mouse.down();
        await first.page.mouse.move(centre.x + 90, centre.y + 40, { steps: 10 });
        await first.page.mouse.up();
        await first.page.mouse.move(2, 790);
        await settle(first.page);
        link = await hashOf(first.page);
        assert.notEqual(link, before, 'the camera is in the link');
        assert.match(link, /cam=/);
        dragged = await screenshot(first.page, `${mode}-link-dragged`);
        assert.deepEqual(first.errors, []);
      } finally {
        await first.close();
      }
      await assertLinkReopens(server, mode, link, dragged, `${mode}-link-reopened`);
    });

    test('a bad link shows the banner and the page keeps working', async () => {
      const session = await server.open(mode, '/#lesson=euler&rotation=quat:0,0,0,0&zoom=9', { width: 1280, height: 800 });
      try {
        await waitForFirstFrame(session.page);
        await settle(session.page);
        const probe = await session.page.evaluate(() => window.__gimbal);
        assert.equal(probe.linkIssues, 2);
        assert.equal(probe.lesson, 'euler', 'the good key applied');
        await screenshot(session.page, `${mode}-bad-link`);
        // A good link pasted afterwards still opens.
        await session.page.evaluate(() => { window.location.hash = 'lesson=matrix'; });
        await session.page.waitForFunction(() => window.__gimbal.lesson === 'matrix' && window.__gimbal.linkIssues === 0);
        assert.deepEqual(session.errors, []);
      } finally {
        await session.close();
      }
    });
  });
}
