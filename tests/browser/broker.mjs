// A Mosquitto of the tests' own, on free ports, with the access control and
// configuration the project ships (web/broker/): what `cargo xtask serve
// --class` starts. The xtask installs Debian's `mosquitto`; the tests start it.

import { spawn, execFileSync } from 'node:child_process';
import { chownSync, copyFileSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer, connect as tcpConnect } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const brokerDir = new URL('../../web/broker/', import.meta.url).pathname;
const program = (name) => ['/usr/sbin', '/usr/bin'].map((d) => `${d}/${name}`).find(existsSync) ?? name;

async function freePort() {
  const server = createServer();
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address();
  await new Promise((resolve) => server.close(resolve));
  return port;
}

async function listening(port, timeoutMs = 10_000) {
  const started = Date.now();
  for (;;) {
    const ok = await new Promise((resolve) => {
      const socket = tcpConnect(port, '127.0.0.1', () => { socket.end(); resolve(true); });
      socket.on('error', () => resolve(false));
    });
    if (ok) return;
    if (Date.now() - started > timeoutMs) throw new Error(`mosquitto did not listen on ${port}`);
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
}

/// Starts a broker: { ws (its WebSocket URL), tcp (mqtt://…), password,
/// pid(), stop(), start() (again, on the same ports), close() }.
export async function startBroker() {
  const dir = mkdtempSync(join(tmpdir(), 'gimbal-broker-'));
  const password = `pw-${Math.random().toString(36).slice(2, 12)}`;
  const passwd = join(dir, 'passwd');
  execFileSync(program('mosquitto_passwd'), ['-c', '-b', passwd, 'teacher', password]);
  // Started as root, Mosquitto reads its files as the user `mosquitto`.
  if (process.getuid?.() === 0) {
    const uid = Number(execFileSync('id', ['-u', 'mosquitto']).toString().trim());
    chownSync(passwd, uid, 0);
    chownSync(dir, uid, 0);
  }
  // The access control is copied beside the password file: the broker's
  // user may not reach the checkout (a clone under a private temporary folder).
  const acl = join(dir, 'acl');
  copyFileSync(join(brokerDir, 'acl'), acl);
  const [tcpPort, wsPort] = [await freePort(), await freePort()];
  const config = readFileSync(join(brokerDir, 'mosquitto.conf.template'), 'utf8')
    .replaceAll('@DIR@', dir)
    .replaceAll('@ACL@', acl)
    .replaceAll('@TCP_PORT@', String(tcpPort))
    .replaceAll('@WS_PORT@', String(wsPort))
    .replaceAll('@WS_HOST@', '127.0.0.1');
  const configFile = join(dir, 'mosquitto.conf');
  writeFileSync(configFile, config);
  let child = null;
  const broker = {
    ws: `ws://127.0.0.1:${wsPort}`,
    tcp: `mqtt://127.0.0.1:${tcpPort}`,
    password,
    /// The broker's process id (for its CPU time).
    pid: () => child?.pid,
    async start() {
      child = spawn(program('mosquitto'), ['-c', configFile], { stdio: ['ignore', 'inherit', 'inherit'] });
      await listening(wsPort);
      await listening(tcpPort);
    },
    async stop() {
      if (!child) return;
      const exited = new Promise((resolve) => child.once('exit', resolve));
      child.kill('SIGTERM');
      await exited;
      child = null;
    },
    async close() {
      await broker.stop();
      rmSync(dir, { recursive: true, force: true });
    },
  };
  await broker.start();
  return broker;
}
