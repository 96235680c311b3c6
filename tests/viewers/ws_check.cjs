// A Foxglove WebSocket client (@foxglove/ws-protocol over the `ws` package) for a live run:
// connects (retrying while the run starts), subscribes to every advertised channel, decodes
// each message as JSON and counts them per topic until every channel named by --want has
// --min messages or --timeout seconds pass. --slow: subscribe, then stop reading (a client
// that has fallen behind); the process stays until the server closes the connection.
// Prints {"topics": {...}, "time_messages": N} on stdout; problems on stderr, exit code 1.
//
// usage: node ws_check.cjs PORT [--want t1,t2] [--min N] [--timeout S] [--slow]
"use strict";
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");

const port = process.argv[2];
const arg = (name, def) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : def;
};
const want = (arg("--want", "") || "").split(",").filter((x) => x);
const min = Number(arg("--min", "1"));
const timeoutS = Number(arg("--timeout", "20"));
const slow = process.argv.includes("--slow");
const problems = [];
const counts = {};
let times = 0;
let advertised = 0;

function finish() {
  for (const t of want)
    if ((counts[t] ?? 0) < min) problems.push(`${t}: ${counts[t] ?? 0} messages, wanted ${min}`);
  process.stdout.write(JSON.stringify({ topics: counts, time_messages: times, advertised }) + "\n");
  for (const p of problems) process.stderr.write(`ws_check: ${p}\n`);
  process.exit(problems.length ? 1 : 0);
}

const deadline = Date.now() + timeoutS * 1000;
function connect() {
  const ws = new WebSocket(`ws://127.0.0.1:${port}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  ws.binaryType = "arraybuffer";
  let opened = false;
  ws.on("open", () => (opened = true));
  ws.on("error", () => {
    if (!opened && Date.now() < deadline) setTimeout(connect, 100); // the run is starting
  });
  const client = new FoxgloveClient({ ws });
  const topicOf = new Map(); // subscription id -> topic
  client.on("advertise", (channels) => {
    for (const c of channels) {
      advertised++;
      if (c.encoding !== "json") problems.push(`${c.topic}: encoding ${c.encoding}`);
      counts[c.topic] = counts[c.topic] ?? 0;
      topicOf.set(client.subscribe(c.id), c.topic);
    }
    if (slow) setTimeout(() => ws._socket && ws._socket.pause(), 200);
  });
  client.on("time", () => times++);
  client.on("message", ({ subscriptionId, data }) => {
    const topic = topicOf.get(subscriptionId);
    if (topic === undefined) return problems.push(`message for unknown subscription ${subscriptionId}`);
    try {
      JSON.parse(new TextDecoder().decode(data));
    } catch (e) {
      return problems.push(`${topic}: not JSON: ${e.message}`);
    }
    counts[topic]++;
    if (!slow && want.length && want.every((t) => (counts[t] ?? 0) >= min)) finish();
  });
  client.on("close", () => opened && finish());
}
connect();
setTimeout(finish, timeoutS * 1000);
