// Class mode's connection in the browser: mqtt.js (a maintained MQTT
// client) and lean-qr (the room's QR code), both in vendor/, loaded only
// when a room is joined or opened, so that no other visitor downloads them.
// The app (`src/web/class.rs`) adds it to the page as a module script and
// speaks to it through `window.gimbalClass`'s `connect` and `qr`; the
// protocol itself is the app's (`src/class/`).

import mqtt from './vendor/mqtt.esm.js';
import { correction, generate } from './vendor/lean-qr.js';

// Reconnection waits this long at first, then twice as long each time.
const FIRST_RETRY_MS = 500;
const LAST_RETRY_MS = 15000;
// MQTT 3.1.1's "bad user name or password" and "not authorized".
const REFUSED_LOGIN = new Set([4, 5, 134, 135]);

/// Connects to `url` as `login` ({ clientId, username, password, will:
/// [topic, payload] | null, subscriptions: [topic] }); tells `onStatus(kind,
/// detail)` (connected, reconnecting, bad-password, refused) and
/// `onMessage(topic, bytes, retained)`. Returns { publish, end }.
export function connect(url, login, onStatus, onMessage) {
  const options = {
    clientId: login.clientId,
    clean: true,
    keepalive: 20,
    connectTimeout: 5000,
    reconnectPeriod: FIRST_RETRY_MS,
    // Subscriptions are made anew on each connection (below).
    resubscribe: false,
    // What is published while the connection is down waits and goes out on reconnecting.
    queueQoSZero: true,
  };
  if (login.username) {
    options.username = login.username;
    options.password = login.password ?? '';
  }
  if (login.will) {
    options.will = { topic: login.will[0], payload: login.will[1], qos: 1, retain: true };
  }
  let client;
  try {
    client = mqtt.connect(url, options);
  } catch (error) {
    onStatus('refused', String(error?.message ?? error));
    return { publish() {}, end() {} };
  }
  let wait = FIRST_RETRY_MS;
  client.on('connect', () => {
    wait = FIRST_RETRY_MS;
    client.options.reconnectPeriod = wait;
    client.subscribe(login.subscriptions, { qos: 1 }, (error) => {
      if (error) onStatus('refused', String(error.message ?? error));
      else onStatus('connected', '');
    });
  });
  client.on('reconnect', () => {
    // mqtt.js waits a fixed period; this doubles it, up to a ceiling.
    wait = Math.min(wait * 2, LAST_RETRY_MS);
    client.options.reconnectPeriod = wait;
    onStatus('reconnecting', '');
  });
  client.on('offline', () => onStatus('reconnecting', ''));
  client.on('error', (error) => {
    if (REFUSED_LOGIN.has(error?.code)) {
      client.end(true);
      onStatus('bad-password', String(error.message ?? ''));
    }
  });
  client.on('message', (topic, payload, packet) => {
    onMessage(topic, new Uint8Array(payload), Boolean(packet?.retain));
  });
  return {
    publish(topic, payload, retain) {
      client.publish(topic, payload, { qos: 1, retain });
    },
    end() {
      client.end();
    },
  };
}

/// The QR code of `text` at error correction level M or better:
/// { size, modules } with `modules[y * size + x]` 1 for dark.
export function qr(text) {
  const code = generate(text, { minCorrectionLevel: correction.M });
  const modules = new Uint8Array(code.size * code.size);
  for (let y = 0; y < code.size; y++) {
    for (let x = 0; x < code.size; x++) modules[y * code.size + x] = code.get(x, y) ? 1 : 0;
  }
  return { size: code.size, modules };
}

window.gimbalClass = { connect, qr };
