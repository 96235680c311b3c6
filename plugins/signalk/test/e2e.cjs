// End-to-end: the signalk plugin against a real signalk-server (installed by e2e.sh).
//  1. output: a bounded default-graph run with the signalk output node writes to the server;
//     the server's REST API must then hold every confirmed track of the last scan as a vessel
//     with the recorded position, COG and SOG, and the own ship / SB-MPC status under self.
//  2. input: the test puts own-ship navigation into the server with a delta; a graph with the
//     signalk input node records NavState; the recording must hold the same values.
//  3. errors: a refused connection is reported with the URL, and the run still ends normally.
'use strict';
const { spawn, spawnSync } = require('child_process');
const fs = require('fs');
const net = require('net');
const os = require('os');
const path = require('path');

const BIN = process.env.PELORUS_BIN;
const SRC = process.env.PELORUS_SOURCE_DIR;
const NPM = process.env.SIGNALK_NPM_DIR;
const serverDir = path.join(NPM, 'node_modules', 'signalk-server');
const WebSocket = require(require.resolve('ws', { paths: [serverDir] }));

let failures = 0;
function check(cond, what) {
  if (!cond) {
    failures++;
    console.error('FAIL: ' + what);
  }
}
function near(a, b, tol, what) {
  const ok = typeof a === 'number' && Math.abs(a - b) <= tol;
  check(ok, `${what}: got ${a}, want ${b} (tolerance ${tol})`);
  return ok;
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// The NMEA edge's conversion (libs/nmea/include/pelorus/nmea/geo.hpp), written out again here
// so that the test checks the plugin against an independent statement of the formula.
function frame(lat0, lon0) {
  const a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f), deg = Math.PI / 180;
  const s = Math.sin(lat0 * deg), w = Math.sqrt(1 - e2 * s * s);
  const rn = (a * (1 - e2)) / (w * w * w), re = a / w, c = Math.cos(lat0 * deg);
  return {
    toLatLon: (n, e) => [lat0 + n / rn / deg, lon0 + e / (re * c) / deg],
    toNed: (lat, lon) => [(lat - lat0) * deg * rn, (lon - lon0) * deg * re * c],
  };
}
const wrap2pi = (x) => ((x % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
function fnv1a32(s) {
  let h = 2166136261;
  for (const ch of Buffer.from(s)) h = Math.imul(h ^ ch, 16777619) >>> 0;
  return h >>> 0;
}
function trackUuid(id, ns) {
  const hex = (v, n) => v.toString(16).padStart(n, '0');
  const big = BigInt(id);
  return `urn:mrn:signalk:uuid:${hex(ns, 8)}-${hex(Number((big >> 48n) & 0xffffn), 4)}-4000-8000-` +
    hex(Number(big & 0xffffffffffffn), 12);
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => {
      const p = s.address().port;
      s.close(() => resolve(p));
    });
    s.on('error', reject);
  });
}

async function getJson(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`GET ${url}: HTTP ${r.status}`);
  return r.json();
}

function pelorus(args, what) {
  const r = spawnSync('nice', ['-n', '10', BIN, ...args], { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) {
    console.error(r.stdout, r.stderr);
    throw new Error(`${what}: pelorus ${args.join(' ')} exited ${r.status}`);
  }
  return r;
}
function exportTopic(rec, topic) {
  const r = pelorus(['export', rec, '--topic', topic, '--format', 'jsonl'], 'export');
  return r.stdout.split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
}

async function main() {
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'pelorus-signalk-'));
  const cfg = path.join(work, 'signalk-config');
  fs.mkdirSync(cfg);
  // A throwaway server configuration: no security (no security.json), no other listeners.
  fs.writeFileSync(path.join(cfg, 'settings.json'), JSON.stringify({
    interfaces: { appstore: false, plugins: false, webapps: false, tcp: false, 'nmea-tcp': false },
    ssl: false, mdns: false, pipedProviders: [],
  }));
  fs.writeFileSync(path.join(cfg, 'package.json'), JSON.stringify({ name: 'e2e', dependencies: {} }));
  const port = await freePort();
  const base = `http://127.0.0.1:${port}`;
  const serverLog = fs.openSync(path.join(work, 'server.log'), 'w');
  const server = spawn(process.execPath, [path.join(serverDir, 'bin', 'signalk-server'), '-c', cfg], {
    env: { ...process.env, PORT: String(port), SIGNALK_NODE_CONFIG_DIR: cfg },
    stdio: ['ignore', serverLog, serverLog],
  });
  const stopServer = () => { try { server.kill('SIGTERM'); } catch (e) { /* gone */ } };
  process.on('exit', stopServer);
  try {
    let hello = null;
    for (let i = 0; i < 120 && !hello; i++) {
      try { hello = await getJson(`${base}/signalk`); } catch (e) { await sleep(500); }
    }
    if (!hello) throw new Error('signalk-server did not come up; log: ' + path.join(work, 'server.log'));
    console.log(`signalk-server ${hello.server.version} on port ${port}`);

    // ---- 1. output
    const rec = path.join(work, 'out.mcap');
    const url = `ws://127.0.0.1:${port}/signalk/v1/stream?subscribe=none`;
    const t0 = Date.now();
    const run = pelorus(['run', path.join(SRC, 'configs', 'signalk.yaml'), '--duration', '200',
      '--record', rec, '--set', `vars.signalk_url=${url}`], 'output run');
    const wall = (Date.now() - t0) / 1000;
    const summary = (run.stderr + run.stdout).split('\n').find((l) => l.includes('queued'));
    console.log(`output run (200 s simulated, ${wall.toFixed(1)} s wall): ${summary}`);
    check(summary && / 0 failures/.test(summary), 'the output node connected without failures');
    const tracks = exportTopic(rec, '/tracker/tracks');
    const navs = exportTopic(rec, '/sim/nav');
    const colavs = exportTopic(rec, '/colav/colav');
    check(tracks.length > 0 && navs.length > 0 && colavs.length > 0, 'the recording has tracks, nav, colav');
    const f = frame(63.46, 10.37);
    const ns = fnv1a32('pelorus');
    const vessels = await getJson(`${base}/signalk/v1/api/vessels`);
    const confirmedIds = new Set();
    for (const m of tracks) for (const t of m.tracks) if (t.status === 1) confirmedIds.add(String(t.id));
    check(confirmedIds.size > 0, 'the run confirmed at least one track');
    for (const id of confirmedIds) check(vessels[trackUuid(id, ns)], `track ${id} is a vessel on the server`);
    // The last scan's confirmed tracks carry the values the server must hold now.
    const last = tracks[tracks.length - 1];
    let checked = 0;
    for (const t of last.tracks) {
      if (t.status !== 1) continue;
      const v = vessels[trackUuid(t.id, ns)];
      if (!v) continue;
      const [lat, lon] = f.toLatLon(t.state[0], t.state[1]);
      near(v.navigation.position.value.latitude, lat, 1e-9, `track ${t.id} latitude`);
      near(v.navigation.position.value.longitude, lon, 1e-9, `track ${t.id} longitude`);
      near(v.navigation.courseOverGroundTrue.value, wrap2pi(Math.atan2(t.state[3], t.state[2])), 1e-9,
        `track ${t.id} COG`);
      near(v.navigation.speedOverGround.value, Math.hypot(t.state[2], t.state[3]), 1e-9, `track ${t.id} SOG`);
      check(v.pelorus && v.pelorus.track.status.value === 'tracking', `track ${t.id} status`);
      near(v.pelorus.track.existence.value, t.existence, 1e-12, `track ${t.id} existence`);
      check(v.navigation.closestApproach && typeof v.navigation.closestApproach.value.distance === 'number',
        `track ${t.id} CPA`);
      check(v.name === `Radar target ${t.id}`, `track ${t.id} name: ${v.name}`);
      checked++;
    }
    console.log(`${confirmedIds.size} confirmed track ids, ${checked} checked value by value ` +
      `against the last scan (${Object.keys(vessels).length} vessels on the server)`);
    const self = await getJson(`${base}/signalk/v1/api/vessels/self`);
    const nav = navs[navs.length - 1];
    const [olat, olon] = f.toLatLon(nav.north_m, nav.east_m);
    near(self.navigation.position.value.latitude, olat, 1e-9, 'own ship latitude');
    near(self.navigation.position.value.longitude, olon, 1e-9, 'own ship longitude');
    near(self.navigation.headingTrue.value, wrap2pi(nav.heading_rad), 1e-9, 'own ship heading');
    near(self.navigation.speedOverGround.value, nav.speed_mps, 1e-12, 'own ship SOG');
    const c = colavs[colavs.length - 1];
    check(self.pelorus.colav.active.value === (c.active !== 0), 'SB-MPC active');
    near(self.pelorus.colav.courseOffset.value, c.course_offset_rad, 1e-12, 'SB-MPC course offset');
    near(self.pelorus.colav.speedFactor.value, c.speed_factor, 1e-12, 'SB-MPC speed factor');

    // ---- 2. input
    const inj = new WebSocket(`ws://127.0.0.1:${port}/signalk/v1/stream?subscribe=none`);
    await new Promise((res, rej) => { inj.on('open', res); inj.on('error', rej); });
    const want = { lat: 63.4712345, lon: 10.3823456, cog: 5.5, sog: 3.25, heading: 5.4 };
    const delta = JSON.stringify({
      context: 'vessels.self',
      updates: [{ $source: 'e2e', values: [
        { path: 'navigation.position', value: { latitude: want.lat, longitude: want.lon } },
        { path: 'navigation.courseOverGroundTrue', value: want.cog },
        { path: 'navigation.speedOverGround', value: want.sog },
        { path: 'navigation.headingTrue', value: want.heading },
      ] }],
    });
    inj.send(delta);
    const timer = setInterval(() => inj.send(delta), 200);
    const inRec = path.join(work, 'in.mcap');
    const inRun = await new Promise((resolve) => {
      const p = spawn('nice', ['-n', '10', BIN, 'run', path.join(SRC, 'configs', 'signalk-input.yaml'),
        '--duration', '3', '--record', inRec,
        '--set', `vars.signalk_url=ws://127.0.0.1:${port}/signalk/v1/stream?subscribe=self`]);
      let err = '';
      p.stderr.on('data', (d) => { err += d; });
      p.on('close', (code) => resolve({ code, err }));
    });
    clearInterval(timer);
    inj.close();
    check(inRun.code === 0, `input run exit ${inRun.code}: ${inRun.err}`);
    const got = exportTopic(inRec, '/signalk_in/nav');
    check(got.length > 0, 'the input node published NavState');
    const [wn, we] = f.toNed(want.lat, want.lon);
    const full = got.filter((m) => m.valid === 15);
    check(full.length > 0, 'a NavState with position, heading, velocity and lat/lon valid');
    for (const m of full.slice(-3)) {
      near(m.north_m, wn, 1e-6, 'input north');
      near(m.east_m, we, 1e-6, 'input east');
      near(m.lat_rad, want.lat * Math.PI / 180, 1e-15, 'input lat');
      near(m.course_rad, want.cog - 2 * Math.PI, 1e-12, 'input course (wrapped to [-pi, pi))');
      near(m.heading_rad, want.heading - 2 * Math.PI, 1e-12, 'input heading');
      near(m.speed_mps, want.sog, 1e-12, 'input SOG');
      near(m.surge_mps, want.sog * Math.cos(want.cog - want.heading), 1e-9, 'input surge');
    }
    console.log(`input run: ${got.length} NavState messages, ${full.length} fully valid; ` +
      (inRun.err.split('\n').find((l) => l.includes('own-ship deltas')) || ''));

    // ---- 3. a refused connection: reported with the URL, counted, the run ends normally
    const dead = await freePort();
    const deadUrl = `ws://127.0.0.1:${dead}/signalk/v1/stream?subscribe=self`;
    const r = spawnSync('nice', ['-n', '10', BIN, 'run', path.join(SRC, 'configs', 'signalk-input.yaml'),
      '--duration', '1.5', '--no-record', '--set', `vars.signalk_url=${deadUrl}`], { encoding: 'utf8' });
    check(r.status === 0, `refused-connection run exit ${r.status}`);
    check(r.stderr.includes(deadUrl) && r.stderr.includes('cannot connect'),
      'the refused connection is logged with the URL: ' + r.stderr);
    check(/0 connections, [1-9]\d* failures/.test(r.stderr), 'failures are counted');
  } finally {
    stopServer();
  }
  if (failures) {
    console.error(`${failures} check(s) failed; server log and recordings in ${work}`);
    process.exit(1);
  }
  fs.rmSync(work, { recursive: true, force: true });
  console.log('signalk e2e: all checks passed');
}

main().catch((e) => {
  console.error('error: ' + (e.stack || e));
  process.exit(1);
});
