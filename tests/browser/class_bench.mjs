// `cargo xtask bench class`: a lecture hall on one Mosquitto. 300 students
// (MQTT over WebSocket, as the page connects) follow a teacher who publishes
// 30 states a second for 10 s; every student must get every state. Then each
// student sends one answer within 10 s, and the teacher must count all of
// them. Prints p50/p99/max latency from publish to receipt and the broker's
// CPU. All clients run in this one Node process (its event loop is part of
// the latency measured); numbers to compare, never asserted.

import mqtt from 'mqtt';
import { readFileSync } from 'node:fs';
import { startBroker } from './broker.mjs';

const STUDENTS = Number(process.env.GIMBAL_BENCH_STUDENTS ?? 300);
const RATE = 30;
const SECONDS = 10;
const ROOM = 'BENCH2';
const topic = (rest) => `gimbal/v1/${ROOM}/${rest}`;

/// CPU seconds (user + system) of process `pid` so far.
function cpuSeconds(pid) {
  const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return (Number(fields[11]) + Number(fields[12])) / 100; // clock ticks, USER_HZ = 100
}

const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];

const broker = await startBroker();
try {
  const teacher = await mqtt.connectAsync(broker.tcp, { username: 'teacher', password: broker.password, clientId: 'tBENCH' });
  const sent = new Map();
  const latencies = [];
  const received = new Array(STUDENTS).fill(0);
  const connectStart = Date.now();
  const students = await Promise.all(Array.from({ length: STUDENTS }, async (_, i) => {
    const clientId = `s${String(i).padStart(6, '0')}`;
    const client = await mqtt.connectAsync(broker.ws, {
      clientId,
      will: { topic: topic(`presence/${clientId}`), payload: '', qos: 1, retain: true },
      reconnectPeriod: 0,
    });
    client.on('message', (_topic, payload) => {
      const text = payload.toString();
      const seq = Number(/axis:0,0,1,(\d+)/.exec(text)?.[1]);
      if (!sent.has(seq)) return;
      latencies.push(performance.now() - sent.get(seq));
      received[i] += 1;
    });
    await client.subscribeAsync([topic('state'), topic('ask'), topic('back')], { qos: 1 });
    return { client, clientId };
  }));
  console.log(`${STUDENTS} students connected over WebSocket in ${Date.now() - connectStart} ms`);

  const cpuBefore = cpuSeconds(broker.pid());
  const wallBefore = performance.now();
  const states = RATE * SECONDS;
  for (let seq = 1; seq <= states; seq++) {
    const state = `lesson=euler&rotation=axis:0,0,1,${seq}&convention=ZYX&cam=-55,22,6.6&unit=deg&decimals=4`;
    sent.set(seq, performance.now());
    teacher.publish(topic('state'), state, { qos: 1, retain: true });
    await new Promise((resolve) => setTimeout(resolve, 1000 / RATE));
  }
  // Let the last ones arrive.
  const deadline = Date.now() + 10_000;
  while (received.some((n) => n < states) && Date.now() < deadline) {
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  const wall = (performance.now() - wallBefore) / 1000;
  const cpu = cpuSeconds(broker.pid()) - cpuBefore;
  const complete = received.filter((n) => n === states).length;
  latencies.sort((a, b) => a - b);
  console.log(`states: ${states} published at ${RATE}/s; ${complete} of ${STUDENTS} students got every one (${latencies.length} of ${states * STUDENTS} deliveries)`);
  console.log(`latency publish → receipt: p50 ${quantile(latencies, 0.5).toFixed(1)} ms, p99 ${quantile(latencies, 0.99).toFixed(1)} ms, max ${latencies.at(-1).toFixed(1)} ms`);
  console.log(`broker CPU while teaching: ${cpu.toFixed(2)} s in ${wall.toFixed(1)} s (${(100 * cpu / wall).toFixed(0)}% of one core)`);

  // Answers: each student once, spread over 10 s; the teacher counts them.
  const answers = new Set();
  teacher.on('message', (t) => {
    if (t.startsWith(topic('answers/'))) answers.add(t);
  });
  await teacher.subscribeAsync(topic('answers/+'), { qos: 1 });
  const answerStart = performance.now();
  const answerCpu = cpuSeconds(broker.pid());
  await Promise.all(students.map(({ client, clientId }) => new Promise((resolve) => {
    setTimeout(() => {
      const answer = JSON.stringify({ round: 1, exercise: 'euler-angles', seed: 4711, answer: '30, 20, 10', correct: true, diagnosis: null });
      client.publish(topic(`answers/${clientId}`), answer, { qos: 1 }, resolve);
    }, Math.random() * SECONDS * 1000);
  })));
  const answerDeadline = Date.now() + 5_000;
  while (answers.size < STUDENTS && Date.now() < answerDeadline) {
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
  const answerWall = (performance.now() - answerStart) / 1000;
  console.log(`answers: ${answers.size} of ${STUDENTS} counted by the teacher within ${answerWall.toFixed(1)} s; broker CPU ${(cpuSeconds(broker.pid()) - answerCpu).toFixed(2)} s`);
  await Promise.all(students.map(({ client }) => client.endAsync(true)));
  await teacher.endAsync(true);
} finally {
  await broker.close();
}
