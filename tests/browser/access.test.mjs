// Access without sight or pointer: the lab and its figures driven only
// through the accessibility tree (Playwright's role locators on the DOM
// mirror of web/mirror.js), Chromium's own accessibility tree read over CDP,
// the Tab order with its visible focus, and axe-core's rules on the lab, an
// embed page and the notes page.

import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { MODES } from './chromium.mjs';
import { crop, dist, openUrl, screenshot, share, waitForFirstFrame, waitUntil } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const require = createRequire(import.meta.url);
const AXE = readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');

/// gimbal_math's own answer, from the `gimbal` binary `cargo test` built.
function gimbalConvert(spec) {
  const binary = new URL('../../target/debug/gimbal', import.meta.url).pathname;
  assert.ok(existsSync(binary), `${binary} is built by cargo test`);
  return JSON.parse(execFileSync(binary, ['convert', spec], { encoding: 'utf8' }));
}

let server;
before(async () => {
  server = await serveDirectory(dist);
});
after(async () => {
  await server.close();
});

/// Reaches the mirror as a keyboard user does: Tab to the offer, Tab on.
async function tabIntoMirror(page) {
  await page.keyboard.press('Tab');
  await waitUntil(page, () => document.activeElement?.className === 'gimbal-access-start', undefined,
    { what: 'the offer of access to be focused' });
  await page.keyboard.press('Tab');
  await waitUntil(page, () => document.querySelector('.gimbal-mirror')?.contains(document.activeElement),
    undefined, { what: 'the focus to be in the mirror' });
}

/// The number of the mirror's spinbutton `name`.
async function numberOf(page, name) {
  return Number(await page.getByRole('spinbutton', { name, exact: true }).getAttribute('aria-valuenow'));
}

for (const mode of Object.keys(MODES)) {
  describe(`the lab through its accessibility tree, ${mode}`, () => {
    let session;
    before(async () => {
      // Wide enough for the representations beside the lesson (from 1680 points).
      session = await openUrl(mode, `${server.url}/`, { width: 1800, height: 1000 });
      await waitForFirstFrame(session.page);
    });
    after(async () => {
      await session?.close();
    });

    test('Euler lesson, θ₂ = 90 typed, the matrix read back, the gimbal lock named', async () => {
      const { page } = session;
      await tabIntoMirror(page);
      await page.getByRole('button', { name: /Euler angles$/ }).press('Enter');
      const theta2 = page.getByRole('spinbutton', { name: /^θ₂ about/ });
      await theta2.waitFor({ timeout: 30_000 });
      await theta2.press('Control+A');
      await theta2.pressSequentially('90');
      await theta2.press('Enter');
      await waitUntil(page, () => document.querySelector('.gimbal-mirror [role="img"]')
        ?.getAttribute('aria-label')?.includes('θ₂ = 90°'), undefined, { what: 'θ₂ to be 90°' });
      // The slider, drawn before the field, shows it from the next frame.
      await waitUntil(page, () => [...document.querySelectorAll('.gimbal-mirror input[type="range"]')]
        .some((e) => e.getAttribute('aria-label').startsWith('θ₂ about') && e.value === '90'), undefined,
      { what: 'the θ₂ slider to read 90' });
      assert.equal(await page.getByRole('slider', { name: /^θ₂ about/ }).inputValue(), '90');

      const expected = gimbalConvert('euler:ZYX:0,90,0').matrix;
      for (let r = 0; r < 3; r++) {
        for (let c = 0; c < 3; c++) {
          const shown = await numberOf(page, `Matrix R (3 × 3) r${r + 1}${c + 1}`);
          assert.ok(Math.abs(shown - expected[r][c]) < 5e-5, `r${r + 1}${c + 1}: ${shown} vs ${expected[r][c]}`);
        }
      }
      const view = page.getByRole('img', { name: /^3D view/ });
      assert.match(await view.getAttribute('aria-label'), /θ₂ = 90°: gimbal lock/);

      await page.getByRole('button', { name: /^Gimbal lock: θ₂ = 90/ }).press('Enter');
      const warning = page.getByText(/the outer and inner rings lie in one plane/);
      await warning.waitFor({ timeout: 30_000 });
      assert.match(await warning.textContent(), /θ₁ and θ₃ both turn about the axis/);
      // The view's text was said in the live region once it settled.
      await waitUntil(page, () => document.querySelector('.gimbal-mirror-live')?.textContent.includes('gimbal lock'),
        undefined, { what: 'the live region to announce the lock' });
      assert.deepEqual(session.errors, []);
    });
  });
}

describe('Chromium\'s accessibility tree of the lab, webgpu', () => {
  let session;
  before(async () => {
    session = await openUrl('webgpu', `${server.url}/#lesson=euler&a11y=1`, { width: 1800, height: 1000 });
    await waitForFirstFrame(session.page);
    await session.page.locator('.gimbal-mirror [role="img"]').waitFor({ timeout: 30_000 });
  });
  after(async () => {
    await session?.close();
  });

  async function axTree(page) {
    const cdp = await page.context().newCDPSession(page);
    const { nodes } = await cdp.send('Accessibility.getFullAXTree');
    await cdp.detach();
    return nodes.filter((n) => !n.ignored);
  }

  test('every control has a name, and the view\'s changes with the rotation', async () => {
    const { page } = session;
    const nodes = await axTree(page);
    const controls = nodes.filter((n) => ['button', 'slider', 'spinbutton', 'textbox', 'checkbox', 'radio', 'combobox', 'image', 'img']
      .includes(n.role?.value));
    assert.ok(controls.length > 30, `${controls.length} controls`);
    const unnamed = controls.filter((n) => !n.name?.value?.trim());
    assert.deepEqual(unnamed.map((n) => `${n.role.value} ${n.backendDOMNodeId}`), []);
    // The matrix is a table: a row of column headers, then rows that each
    // begin with their header.
    const table = nodes.find((n) => n.role?.value === 'table' && n.name?.value === 'Matrix R (3 × 3)');
    assert.ok(table, 'the matrix R is a table');
    const byId = new Map(nodes.map((n) => [n.nodeId, n]));
    const rows = (table.childIds ?? []).map((id) => byId.get(id)).filter((n) => n?.role?.value === 'row');
    assert.equal(rows.length, 4);
    const roles = (row) => (row.childIds ?? []).map((id) => byId.get(id)?.role?.value);
    assert.deepEqual(roles(rows[0]).slice(1), ['columnheader', 'columnheader', 'columnheader']);
    assert.deepEqual(roles(rows[2]), ['rowheader', 'cell', 'cell', 'cell']);
    assert.equal(byId.get(rows[2].childIds[0]).name?.value, 'row 2');
    const view = () => axTree(page).then((all) => all.find((n) => n.role?.value === 'image' && n.name?.value.startsWith('3D view')));
    const before = (await view())?.name.value;
    assert.ok(before, 'the 3D view is in the tree');
    await page.evaluate(() => { window.location.hash = 'lesson=euler&rotation=euler:ZYX:30,20,10&a11y=1'; });
    await waitUntil(page, (old) => document.querySelector('.gimbal-mirror [role="img"]')?.getAttribute('aria-label') !== old,
      before, { what: 'the view\'s text to change' });
    const after = (await view())?.name.value;
    assert.notEqual(after, before);
    assert.match(after, /θ₁ = 30°, θ₂ = 20°, θ₃ = 10°/);
  });
});

describe('Tab through the lab, webgpu', () => {
  test('every control is reached once, in the mirror\'s order, with its focus drawn', async () => {
    const session = await openUrl('webgpu', `${server.url}/#lesson=matrix`, { width: 1400, height: 900 });
    try {
      const { page } = session;
      await waitForFirstFrame(page);
      await tabIntoMirror(page);
      const focusable = await page.evaluate(() => [...document.querySelectorAll('.gimbal-mirror button, .gimbal-mirror input, .gimbal-mirror [tabindex="0"]')]
        .map((e) => e.dataset.id));
      const reached = [await page.evaluate(() => document.activeElement.dataset.id)];
      for (let i = 1; i < focusable.length; i++) {
        await page.keyboard.press('Tab');
        reached.push(await page.evaluate(() => document.activeElement?.dataset?.id ?? null));
      }
      assert.deepEqual(reached, focusable, 'Tab follows the mirror, which follows the tree');
      // Focus is drawn: the ring's amber around the focused control (back on
      // the lesson bar, away from the view's amber letter).
      for (let i = 0; i < reached.length - 1; i++) await page.keyboard.press('Shift+Tab');
      await waitUntil(page, () => document.activeElement?.getAttribute('aria-label') === '1 Affine transforms',
        undefined, { what: 'Shift+Tab back to the first control' });
      const box = await page.evaluate(() => {
        const r = document.activeElement.getBoundingClientRect();
        const x = Math.max(0, r.x - 6);
        const y = Math.max(0, r.y - 6);
        return {
          x, y, width: Math.min(innerWidth, r.right + 6) - x, height: Math.min(innerHeight, r.bottom + 6) - y,
        };
      });
      const shot = await screenshot(page, 'access-focus');
      const ring = (r, g, b) => r > 230 && g > 170 && g < 210 && b < 100;
      const around = crop(shot, box);
      assert.ok(share(around, ring) > 0.05, `the focus ring is drawn (${share(around, ring)})`);
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});

/// axe-core's violations at levels A and AA on `page`.
async function axe(page) {
  await page.evaluate(AXE);
  return page.evaluate(async () => {
    const results = await window.axe.run(document, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'] },
    });
    return results.violations.map((v) => ({ id: v.id, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5) }));
  });
}

describe('axe-core, webgpu', () => {
  for (const [what, path, ready] of [
    ['the lab', '/#lesson=euler&a11y=1', '.gimbal-mirror [role="img"]'],
    ['an embed page', '/embed.html#lesson=quat&a11y=1', '.gimbal-mirror [role="img"]'],
    // Once a figure runs, its offer of access is there.
    ['the notes page', '/examples/notes.html', '.gimbal-access-start'],
  ]) {
    test(`${what}: no violations at levels A and AA`, async () => {
      const session = await openUrl('webgpu', `${server.url}${path}`, { width: 1280, height: 800 });
      try {
        await session.page.locator(ready).first().waitFor({ timeout: 90_000 });
        const violations = await axe(session.page);
        assert.deepEqual(violations, []);
      } finally {
        await session.close();
      }
    });
  }
});

describe('axe-core after interaction, webgpu', () => {
  // The lock's warning makes the lesson's notes overflow: a scroll bar
  // appears, which the mirror must not show as a control without a name.
  for (const [lang, viewport, about, halfTurn] of [
    ['en', { width: 1280, height: 800 }, /^θ₂ about/, '180° apart'],
    ['de', { width: 390, height: 844 }, /^θ₂ um/, '180° auseinander'],
  ]) {
    test(`${lang}, ${viewport.width}×${viewport.height}: θ₂ = 90 typed, then the half-turn preset`, async () => {
      const session = await openUrl('webgpu', `${server.url}/#lang=${lang}&lesson=euler&a11y=1`, viewport);
      try {
        const { page } = session;
        await waitForFirstFrame(page);
        const theta2 = page.getByRole('spinbutton', { name: about });
        await theta2.waitFor({ timeout: 30_000 });
        await theta2.press('Control+A');
        await theta2.pressSequentially('90');
        await theta2.press('Enter');
        await waitUntil(page, () => /θ₂ = 90°/.test(document.querySelector('.gimbal-mirror [role="img"]')
          ?.getAttribute('aria-label') ?? ''), undefined, { what: 'θ₂ to be 90°' });
        assert.deepEqual(await axe(page), [], 'at gimbal lock');

        await page.evaluate(() => { window.location.hash = window.location.hash.replace('lesson=euler', 'lesson=interp'); });
        const preset = page.getByRole('button', { name: halfTurn, exact: true });
        await preset.waitFor({ timeout: 30_000 });
        await preset.press('Enter');
        await waitUntil(page, () => decodeURIComponent(window.location.hash).includes('to=axis:0,0,1,180'),
          undefined, { what: 'the preset to reach the link' });
        assert.deepEqual(await axe(page), [], 'after the preset');
        assert.deepEqual(session.errors, []);
      } finally {
        await session.close();
      }
    });
  }
});

describe('a figure in the notes through its accessibility tree, webgpu', () => {
  test('the Euler figure: its region, θ₂ typed, the lock named', async () => {
    const session = await openUrl('webgpu', `${server.url}/examples/notes.html`, { width: 1280, height: 800 });
    try {
      const { page } = session;
      const region = page.getByRole('region', { name: 'A Gimbal figure: Euler angles' });
      const figure = page.locator('#euler-figure');
      await figure.scrollIntoViewIfNeeded();
      const offer = figure.locator('.gimbal-access-start');
      await offer.waitFor({ state: 'attached', timeout: 90_000 });
      // Its offer of access takes the focus as any control does; Tab goes on into the figure.
      await offer.focus();
      await page.keyboard.press('Tab');
      await region.waitFor({ timeout: 30_000 });
      // The figure's controls are folded into its "▶ Euler angles" pill.
      await region.getByRole('button', { name: /Euler angles/ }).press('Enter');
      const theta2 = region.getByRole('spinbutton', { name: /^θ₂ about/ });
      await theta2.press('Control+A');
      await theta2.pressSequentially('90');
      await theta2.press('Enter');
      await waitUntil(page, () => document.querySelector('#euler-figure .gimbal-mirror [role="img"]')
        ?.getAttribute('aria-label')?.includes('θ₂ = 90°: gimbal lock'), undefined, { what: 'the lock' });
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});

describe('a figure without controls, webgpu', () => {
  test('its mirror is the view\'s description alone', async () => {
    const url = `${server.url}/embed.html?controls=none#lesson=quat&rotation=axis:0,0,1,90&a11y=1`;
    const session = await openUrl('webgpu', url, { width: 640, height: 400 });
    try {
      const region = session.page.getByRole('region', { name: /^A Gimbal figure: Quaternions/ });
      const view = region.getByRole('img', { name: /^3D view/ });
      await view.waitFor({ timeout: 90_000 });
      assert.match(await view.getAttribute('aria-label'), /turned 90° about \(0, 0, 1\)/);
      assert.equal(await region.getByRole('button').count(), 0, 'no controls');
      assert.equal(await region.locator('input').count(), 0, 'no fields');
      assert.deepEqual(session.errors, []);
    } finally {
      await session.close();
    }
  });
});

describe('the mirror on a phone in German and on a projector, webgpu', () => {
  for (const [what, fragment, viewport, said] of [
    ['a phone, German', 'lang=de&lesson=euler&rotation=euler:ZYX:0,90,0&a11y=1', { width: 390, height: 844 },
      /^3D-Ansicht: das Objekt um 90° gedreht, um die Achse \(0; 1; 0\).*kardanische Blockade$/],
    ['a projector, presenting', 'present=1&lesson=euler&rotation=euler:ZYX:0,90,0&a11y=1', { width: 1920, height: 1080 },
      /^3D view: the object turned 90° about \(0, 1, 0\).*θ₂ = 90°: gimbal lock$/],
  ]) {
    test(`${what}: the view's text in the page's language, placed where the view is drawn`, async () => {
      const session = await openUrl('webgpu', `${server.url}/#${fragment}`, viewport);
      try {
        const { page } = session;
        await waitForFirstFrame(page);
        const view = page.locator('.gimbal-mirror [role="img"]').first();
        await view.waitFor({ timeout: 30_000 });
        await waitUntil(page, (pattern) => new RegExp(pattern).test(
          document.querySelector('.gimbal-mirror [role="img"]')?.getAttribute('aria-label') ?? '',
        ), said.source, { what: 'the view\'s text' });
        const [placed, drawn] = await page.evaluate(() => {
          const r = document.querySelector('.gimbal-mirror [role="img"]').getBoundingClientRect();
          return [[r.x, r.y, r.width, r.height], window.__gimbal.viewports[0]];
        });
        for (let i = 0; i < 4; i++) {
          assert.ok(Math.abs(placed[i] - drawn[i]) < 2, `the view's element ${placed} over the view ${drawn}`);
        }
        // Every control lies on the screen (a phone's panel scrolls: in sight vertically or not, never
        // off to the side).
        const outside = await page.evaluate((width) => [...document.querySelectorAll('.gimbal-mirror button, .gimbal-mirror input')]
          .map((e) => [e.getAttribute('aria-label'), e.getBoundingClientRect()])
          .filter(([, r]) => r.width > 0 && (r.left < -1 || r.right > width + 1))
          .map(([name]) => name), viewport.width);
        assert.deepEqual(outside, []);
        assert.deepEqual(session.errors, []);
      } finally {
        await session.close();
      }
    });
  }
});
