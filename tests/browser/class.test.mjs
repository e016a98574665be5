// Class mode over a real Mosquitto (started here on free ports, with the
// shipped access control): student pages follow a teacher, explore and
// rejoin, a late one catches up, a question reaches them, a restarted broker
// brings them up to date (the teacher an MQTT client speaking the documented
// protocol, as a slide deck would); a teacher's own page opens a room, leads
// student pages and tallies their typed answers; and the broker's access
// control holds.

import assert from 'node:assert/strict';
import { after, before, describe, it } from 'node:test';
import mqtt from 'mqtt';
import { startBroker } from './broker.mjs';
import { launch } from './chromium.mjs';
import { dist, screenshot, waitForFirstFrame } from './helpers.mjs';
import { serveDirectory } from './static_server.mjs';

const ROOM = 'K7Q2XZ';
const topic = (rest) => `gimbal/v1/${ROOM}/${rest}`;

let broker;
let server;
before(async () => {
  broker = await startBroker();
  server = await serveDirectory(dist, { files: { '/class.json': JSON.stringify({ broker: broker.ws }) } });
});
after(async () => {
  await server?.close();
  await broker?.close();
});

const teacherLogin = () => ({ username: 'teacher', password: broker.password, clientId: `t${Math.random().toString(36).slice(2, 10)}` });

/// Publishes the teacher's view, retained, as the app does.
async function teach(client, state) {
  await client.publishAsync(topic('state'), state, { qos: 1, retain: true });
}

/// A screenshot of one of the browser's tabs: brought to the front first,
/// since a tab behind the others draws no frames to capture.
async function tabShot(page, name) {
  await page.bringToFront();
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
  return screenshot(page, name);
}

const hashOf = (page) => page.evaluate(() => decodeURIComponent(window.location.hash));
const classOf = (page) => page.evaluate(() => window.__gimbal?.class);

async function waitFor(page, predicate, arg, timeout = 20_000) {
  await page.waitForFunction(predicate, arg, { timeout, polling: 20 });
}

/// A student's page in the room, following once the teacher's view came.
async function studentPage(context) {
  const page = await context.newPage();
  await page.goto(`${server.url}/index.html#room=${ROOM}`);
  await waitForFirstFrame(page);
  return page;
}

describe('class mode: students follow the teacher over Mosquitto', () => {
  let browser;
  let teacher;
  const students = [];
  before(async () => {
    teacher = await mqtt.connectAsync(broker.tcp, teacherLogin());
    await teach(teacher, 'lesson=euler&rotation=euler:ZYX:30,20,10');
    browser = await launch('webgpu', { width: 900, height: 600 });
    for (let i = 0; i < 3; i++) students.push(await studentPage(browser.context));
  });
  after(async () => {
    await teacher?.endAsync();
    await browser?.close();
  });

  // The one-second goal for a change to reach every student is measured by
  // `cargo xtask bench class` (300 students, p50 and p99), not asserted here:
  // three tabs rendering on a 2-core runner's software GPU took 1.1 s once.
  it('shows the teacher\'s view on every student, and each change as it is made', async () => {
    for (const page of students) {
      await waitFor(page, () => window.__gimbal?.class === 'following');
      assert.match(await hashOf(page), /rotation=euler:ZYX:30,20,10/);
      assert.equal(await page.evaluate(() => window.__gimbal.lesson), 'euler');
    }
    const sent = Date.now();
    await teach(teacher, 'lesson=quat&rotation=axis:0,0,1,45');
    await Promise.all(students.map((page) => waitFor(page, () => window.location.hash.includes('axis:0,0,1,45'), null, 5_000)));
    console.log(`# the last of ${students.length} students showed the change after ${Date.now() - sent} ms`);
    await tabShot(students[0], 'class-student-following');
  });

  it('stops following a student who explores, until they rejoin', async () => {
    const [explorer, other] = students;
    const view = await explorer.evaluate(() => window.__gimbal.viewports[0]);
    const [x, y] = [view[0] + view[2] / 2, view[1] + view[3] / 2];
    await explorer.mouse.move(x, y);
    await explorer.mouse.down();
    await explorer.mouse.move(x + 80, y + 30, { steps: 6 });
    await explorer.mouse.up();
    await waitFor(explorer, () => window.__gimbal?.class === 'exploring');
    await teach(teacher, 'lesson=quat&rotation=axis:1,0,0,60');
    await waitFor(other, () => window.location.hash.includes('axis:1,0,0,60'));
    await new Promise((resolve) => setTimeout(resolve, 500));
    assert.doesNotMatch(await hashOf(explorer), /axis:1,0,0,60/);
    await tabShot(explorer, 'class-student-exploring');
    const back = await explorer.evaluate(() => window.__gimbal.classRejoin);
    assert.ok(back, 'the badge offers the way back');
    await explorer.mouse.click(back[0] + back[2] / 2, back[1] + back[3] / 2);
    await waitFor(explorer, () => window.__gimbal?.class === 'following' && window.location.hash.includes('axis:1,0,0,60'));
  });

  it('gives a student late to the room the current view at once', async () => {
    const late = await studentPage(browser.context);
    await waitFor(late, () => window.location.hash.includes('axis:1,0,0,60'), null, 5_000);
    assert.equal(await classOf(late), 'following');
    await late.close();
  });

  it('opens the exercise asked of the class on every phone, exploring or not', async () => {
    const ask = { round: 1, exercise: 'euler-angles', seed: 4711, each: false, reveal: false };
    await teacher.publishAsync(topic('ask'), JSON.stringify(ask), { qos: 1, retain: true });
    for (const page of students) {
      await waitFor(page, () => window.__gimbal?.exercise?.id === 'euler-angles' && window.__gimbal.exercise.seed === 4711);
    }
    await tabShot(students[1], 'class-student-asked');
    await teacher.publishAsync(topic('ask'), '', { qos: 1, retain: true });
    for (const page of students) await waitFor(page, () => window.__gimbal?.exercise === null);
  });

  it('refuses an oversized or malformed state, keeping the view', async () => {
    const [page] = students;
    const before = await hashOf(page);
    await teach(teacher, `lesson=quat&decimals=99`);
    await waitFor(page, () => window.__gimbal?.linkIssues > 0);
    await teach(teacher, `lesson=matrix&x=${'a'.repeat(5000)}`);
    await new Promise((resolve) => setTimeout(resolve, 500));
    assert.equal(await hashOf(page), before);
    const frames = await page.evaluate(() => window.__gimbal.frames);
    await teach(teacher, 'lesson=quat&rotation=axis:1,0,0,60');
    await waitFor(page, (n) => window.__gimbal.frames > n, frames);
  });

  it('reconnects students after the broker restarts, and catches them up', async () => {
    // This teacher leaves for good (a client left reconnecting would keep the
    // test's process alive); a new one publishes once the broker is back.
    await teacher.endAsync(true);
    await broker.stop();
    try {
      for (const page of students) await waitFor(page, () => window.__gimbal?.class === 'reconnecting');
      await tabShot(students[2], 'class-student-reconnecting');
    } finally {
      // Back whatever happened: the suites after this one need it.
      await broker.start();
    }
    // The broker kept nothing: the teacher publishes again once back.
    teacher = await mqtt.connectAsync(broker.tcp, teacherLogin());
    await teach(teacher, 'lesson=rodrigues&rotation=axis:0,1,0,30');
    for (const page of students) {
      await waitFor(page, () => window.__gimbal?.class === 'following' && window.location.hash.includes('axis:0,1,0,30'), null, 40_000);
    }
  });
});

/// Clicks the middle of `rect` ([x, y, width, height], CSS pixels).
const clickRect = (page, [x, y, w, h]) => page.mouse.click(x + w / 2, y + h / 2);
/// Waits for two more frames: a popup just opened takes no click in its
/// first frame.
async function twoFrames(page) {
  const frames = await page.evaluate(() => window.__gimbal.frames);
  await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 100)));
  await page.waitForFunction((n) => window.__gimbal.frames >= n + 2 || document.hidden, frames, { timeout: 5_000 }).catch(() => {});
}
/// The teacher's window as the page's probe tells it.
const teacherProbe = (page) => page.evaluate(() => window.__gimbal?.classTeacher);
const camOf = (hash) => /cam=([^&]*)/.exec(hash)?.[1];

describe('class mode: a teacher\'s page leads student pages', () => {
  let teacherBrowser;
  let studentBrowser;
  before(async () => {
    teacherBrowser = await launch('webgpu', { width: 1280, height: 800 });
    studentBrowser = await launch('webgpu', { width: 900, height: 600 });
  });
  after(async () => {
    await teacherBrowser?.close();
    await studentBrowser?.close();
  });

  it('opens a room, follows the teacher on every student, and tallies the answers typed', async () => {
    const teacher = teacherBrowser.page;
    await teacher.goto(`${server.url}/index.html#lesson=euler&theme=light`);
    await waitForFirstFrame(teacher);
    // Share → Teach a class…, the password, Enter.
    await clickRect(teacher, await teacher.evaluate(() => window.__gimbal.share));
    await waitFor(teacher, () => window.__gimbal?.classTeacher?.teach);
    await twoFrames(teacher);
    await clickRect(teacher, (await teacherProbe(teacher)).teach);
    await waitFor(teacher, () => window.__gimbal?.classTeacher?.password);
    await twoFrames(teacher);
    await clickRect(teacher, (await teacherProbe(teacher)).password);
    await teacher.keyboard.insertText(broker.password);
    await teacher.keyboard.press('Enter');
    await waitFor(teacher, () => window.__gimbal?.class === 'teaching');
    const { room } = await teacherProbe(teacher);
    assert.match(room, /^[A-HJ-NP-Z2-9]{6}$/);
    await waitFor(teacher, () => window.__gimbal.classTeacher.qr === true);
    await tabShot(teacher, 'class-teacher-room');
    assert.doesNotMatch(await hashOf(teacher), /room=|password/, 'the link carries no room and no password');

    const students = [];
    for (let i = 0; i < 3; i++) {
      const page = await studentBrowser.context.newPage();
      await page.goto(`${server.url}/index.html#room=${room}`);
      await waitForFirstFrame(page);
      students.push(page);
    }
    await waitFor(teacher, () => window.__gimbal.classTeacher.students === 3);
    for (const page of students) {
      await waitFor(page, () => window.__gimbal?.class === 'following' && window.__gimbal.lesson === 'euler');
    }

    // The teacher turns the camera: every student sees the same view.
    const view = await teacher.evaluate(() => window.__gimbal.viewports[0]);
    // Low in the view, clear of the teacher's window, which sits at the left.
    const [x, y] = [view[0] + view[2] - 200, view[1] + view[3] - 120];
    await teacher.mouse.move(x, y);
    await teacher.mouse.down();
    await teacher.mouse.move(x - 90, y - 30, { steps: 8 });
    await teacher.mouse.up();
    // The view the drag ended on, once the link has stopped changing.
    let cam = null;
    for (let last = undefined; cam !== last; ) {
      last = cam;
      await new Promise((resolve) => setTimeout(resolve, 300));
      cam = camOf(await hashOf(teacher));
    }
    assert.notEqual(cam, '-55,22,6.6', 'the drag turned the camera');
    for (const page of students) {
      await waitFor(page, (c) => decodeURIComponent(window.location.hash).includes(`cam=${c}`), cam, 5_000);
    }

    // Ask the class the lesson's first exercise; two answer right, one not.
    await clickRect(teacher, (await teacherProbe(teacher)).ask);
    for (const page of students) {
      await waitFor(page, () => window.__gimbal?.exercise?.id === 'euler-angles' && window.__gimbal.exercise.field);
    }
    for (const [i, page] of students.entries()) {
      await page.bringToFront();
      const exercise = await page.evaluate(() => window.__gimbal.exercise);
      await clickRect(page, exercise.field);
      await page.keyboard.insertText(i < 2 ? exercise.answer : '1, 2, 3');
      await page.keyboard.press('Enter');
      await waitFor(page, () => window.__gimbal.answers === 1);
    }
    await waitFor(teacher, () => window.__gimbal.classTeacher.answered === 3);
    const tally = await teacherProbe(teacher);
    assert.equal(tally.correct, 2);
    await tabShot(teacher, 'class-teacher-cloud');
  });
});

describe('class mode: the broker\'s access control', () => {
  const clients = [];
  const connect = async (options = {}) => {
    const client = await mqtt.connectAsync(broker.tcp, { protocolVersion: 5, reconnectPeriod: 0, ...options });
    clients.push(client);
    return client;
  };
  /// Messages `client` receives on `filter` over `ms`.
  async function heard(client, filter, act, ms = 600) {
    const got = [];
    client.on('message', (t, payload) => got.push([t, payload.toString()]));
    await client.subscribeAsync(filter, { qos: 1 });
    await act();
    await new Promise((resolve) => setTimeout(resolve, ms));
    return got;
  }
  after(async () => {
    for (const client of clients) await client.endAsync(true);
  });

  it('lets no student publish the state: no view changes, the teacher hears nothing', async () => {
    const teacher = await connect(teacherLogin());
    await teacher.publishAsync(topic('state'), 'lesson=euler', { qos: 1, retain: true });
    const student = await connect({ clientId: 'sWATCHER' });
    const forger = await connect({ clientId: 'sFORGER' });
    const got = await heard(student, topic('state'), async () => {
      await forger.publishAsync(topic('state'), 'lesson=quat', { qos: 1, retain: true }).catch(() => {});
    });
    // The retained state is the teacher's, as it was.
    assert.deepEqual(got, [[topic('state'), 'lesson=euler']]);
  });

  it('refuses an answer on another student\'s topic', async () => {
    const teacher = await connect(teacherLogin());
    const forger = await connect({ clientId: 'sFORGER2' });
    const answer = JSON.stringify({ round: 1, exercise: 'euler-angles', seed: 1, answer: '1, 2, 3', correct: true, diagnosis: null });
    let refused = null;
    const got = await heard(teacher, topic('answers/+'), async () => {
      const packet = await forger.publishAsync(topic('answers/sVICTIM'), answer, { qos: 1 }).catch((error) => ({ error }));
      refused = packet?.reasonCode ?? packet?.error?.code;
      await forger.publishAsync(topic('answers/sFORGER2'), answer, { qos: 1 });
    });
    assert.equal(refused, 135, 'MQTT 5: not authorized');
    assert.deepEqual(got.map(([t]) => t), [topic('answers/sFORGER2')]);
  });

  it('delivers nothing to a student who subscribes to every answer', async () => {
    const snoop = await connect({ clientId: 'sSNOOP' });
    const honest = await connect({ clientId: 'sHONEST' });
    const got = await heard(snoop, topic('answers/#'), async () => {
      await honest.publishAsync(topic('answers/sHONEST'), '{}', { qos: 1 });
    });
    assert.deepEqual(got, []);
  });

  it('passes no packet over 8 KiB', async () => {
    const teacher = await connect(teacherLogin());
    // MQTT 3.1.1: the client sends it, and the broker drops the connection.
    const student = await connect({ clientId: 'sBIG', protocolVersion: 4 });
    const got = await heard(teacher, topic('answers/+'), async () => {
      student.publish(topic('answers/sBIG'), 'x'.repeat(9000), { qos: 1 }, () => {});
    });
    assert.deepEqual(got, []);
  });
});
