// The interpolation lesson (both graphics paths) and the exercises
// (the wasm draws each as the native build does) in Debian's Chromium. Run
// by `cargo xtask test` (GIMBAL_DIST, GIMBAL_ARTIFACTS).

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { MODES } from './chromium.mjs';
import {
  assertLinkReopens, differingShare, framesWhileIdle, hashOf, screenshot, servedDuringSuite, settle, waitForFirstFrame,
} from './helpers.mjs';

/// The built page, served while this file's tests run; `server.open(mode, path, …)`
/// opens a page of it in a fresh browser context.
const server = servedDuringSuite();

for (const mode of Object.keys(MODES)) {
  describe(`interpolation lesson, ${mode}`, () => {
    const base = 'lesson=interp&theme=dark&method=mlerp,slerp&ghosts=12';

    test('t=0.2 and t=0.8 draw different pictures, and idle while paused draws nothing', async () => {
      const pictures = [];
      for (const t of ['0.2', '0.8']) {
        const session = await server.open(mode, `/#${base}&t=${t}`, { width: 1280, height: 800 });
        try {
          await waitForFirstFrame(session.page);
          await settle(session.page);
          const probe = await session.page.evaluate(() => window.__gimbal);
          assert.equal(probe.linkIssues, 0);
          assert.equal(probe.viewports.length, 2, 'one view per method');
          pictures.push(await screenshot(session.page, `${mode}-interp-t${t}`));
          assert.equal(await framesWhileIdle(session.page, 1500), 0, 'paused, nothing is drawn');
          assert.deepEqual(session.errors, []);
        } finally {
          await session.close();
        }
      }
      const changed = differingShare(pictures[0], pictures[1]);
      assert.ok(changed > 0.005, `only ${(100 * changed).toFixed(3)}% of the pixels differ`);
    });

    test('dragging the handle sets the key, and the link reproduces the view', async () => {
      const link0 = `${base}&overlay=1`;
      const first = await server.open(mode, `/#${link0}`, { width: 1280, height: 800 });
      let link;
      let dragged;
      try {
        await waitForFirstFrame(first.page);
        await settle(first.page);
        const [[hx, hy]] = await first.page.evaluate(() => window.__gimbal.handles);
        await first.page.mouse.move(hx, hy);
        await first.page.mouse.down();
        await first.page.mouse.move(hx - 70, hy - 50, { steps: 10 });
        await first.page.mouse.up();
        await first.page.mouse.move(2, 790);
        await settle(first.page);
        link = await hashOf(first.page);
        assert.match(link, /to=euler:ZYX:/, 'the dragged key is in the link');
        assert.match(link, /cam=-55,22,6.6&/, 'the drag turned the key, not the camera');
        dragged = await screenshot(first.page, `${mode}-interp-dragged`);
        assert.deepEqual(first.errors, []);
      } finally {
        await first.close();
      }
      await assertLinkReopens(server, mode, link, dragged, `${mode}-interp-reopened`);
    });
  });
}


/// The exercises' committed native draws: id, seed, given data, answer.
const nativeDraws = JSON.parse(readFileSync(
  new URL('../../crates/gimbal_math/tests/conformance/exercise_seeds.json', import.meta.url), 'utf8'));

/// `name=value&…` of a draw's given data, as the probe writes it.
const givenText = (draw) => Object.entries(draw.given).map(([name, value]) => `${name}=${value}`).join('&');

describe('exercises, webgpu', () => {
  test('the wasm draws every exercise as the native build does', async () => {
    const session = await server.open('webgpu', '/#lesson=matrix', { width: 1280, height: 800 });
    try {
      await waitForFirstFrame(session.page);
      // Two seeds of each exercise, opened as a pasted link would be.
      const draws = nativeDraws.filter((draw) => draw.seed === 0 || draw.seed === 7);
      assert.equal(draws.length, 40);
      for (const draw of draws) {
        await session.page.evaluate((link) => { window.location.hash = link; }, `exercise=${draw.id}&seed=${draw.seed}`);
        await session.page.waitForFunction(
          ([id, seed]) => window.__gimbal.exercise?.id === id && window.__gimbal.exercise.seed === seed,
          [draw.id, draw.seed],
        );
        const shown = await session.page.evaluate(() => window.__gimbal.exercise);
        assert.equal(shown.given, givenText(draw), `${draw.id} ${draw.seed}: the given data`);
        assert.equal(shown.answer, draw.answer, `${draw.id} ${draw.seed}: the answer`);
      }
      await settle(session.page);
      await screenshot(session.page, 'exercise-last-drawn');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });

  test('an exercise link opens its lesson, and a seed left out is drawn and written', async () => {
    const session = await server.open('webgpu', '/#exercise=quat-of&theme=light', { width: 390, height: 844 });
    try {
      await waitForFirstFrame(session.page);
      await settle(session.page);
      const probe = await session.page.evaluate(() => window.__gimbal);
      assert.equal(probe.lesson, 'quat');
      assert.equal(probe.linkIssues, 0);
      assert.ok(probe.exercise.seed > 0, 'a seed was drawn');
      assert.match(await hashOf(session.page), new RegExp(`exercise=quat-of&seed=${probe.exercise.seed}`));
      assert.ok(probe.exercise.check, 'the Check button is in sight on a phone');
      await screenshot(session.page, 'exercise-phone-link');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });

  test('a bad exercise or seed in a link gets the banner', async () => {
    const session = await server.open('webgpu', '/#lesson=euler&exercise=euler-angle&seed=x', { width: 1280, height: 800 });
    try {
      await waitForFirstFrame(session.page);
      await settle(session.page);
      const probe = await session.page.evaluate(() => window.__gimbal);
      assert.equal(probe.linkIssues, 2);
      assert.equal(probe.exercise, null);
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});
