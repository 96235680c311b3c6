// Reads an MCAP file with the official TypeScript reader (@mcap/core + @mcap/nodejs)
// and checks what a viewer relies on: every record parses, every CRC checks (chunks,
// summary, data section), the summary's statistics agree with the messages, and
// reading by time (readMessages with startTime/endTime) returns exactly the
// messages of that window. Prints a JSON summary on stdout; any problem goes to
// stderr as "mcap_check: FILE: ..." and the exit code is 1.
//
// usage: node mcap_check.cjs FILE [--expect-compression none|lz4|zstd]
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { FileHandleReadable } = require("@mcap/nodejs");
const { crc32 } = require("@foxglove/crc");
const fzstd = require("fzstd");
const lz4 = require("lz4js");

const decompressHandlers = {
  zstd: (buf, size) => fzstd.decompress(buf, new Uint8Array(Number(size))),
  lz4: (buf, size) => {
    const out = lz4.decompress(buf, Number(size));
    return out instanceof Uint8Array ? out : Uint8Array.from(out);
  },
};

const file = process.argv[2];
const expectIdx = process.argv.indexOf("--expect-compression");
const expectCompression = expectIdx > 0 ? process.argv[expectIdx + 1] : undefined;
const problems = [];
const fail = (what) => problems.push(what);

async function main() {
  const bytes = fs.readFileSync(file);

  // 1. Streaming: every record in file order, chunk CRCs checked by the reader.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let afterDataEnd = false;
  let footer = false;
  const streamCounts = { messages: 0, schemas: 0, channels: 0, chunksSeen: 0 };
  const perChannel = new Map();
  const times = [];
  for (let rec; (rec = stream.nextRecord()); ) {
    if (rec.type === "DataEnd") afterDataEnd = true;
    if (rec.type === "Footer") footer = true;
    if (afterDataEnd) continue; // the summary repeats the definitions
    if (rec.type === "Schema") streamCounts.schemas++;
    if (rec.type === "Channel") streamCounts.channels++;
    if (rec.type === "Message") {
      streamCounts.messages++;
      perChannel.set(rec.channelId, (perChannel.get(rec.channelId) ?? 0) + 1);
      times.push(rec.logTime);
    }
  }
  if (!stream.done()) fail("the stream reader did not reach the end of the file");
  if (!footer) fail("no Footer record");

  // 2. Indexed: footer, summary (its CRC is checked by Initialize), chunk indexes.
  const handle = await fs.promises.open(file, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle),
    decompressHandlers,
  });
  const stats = reader.statistics;
  if (!stats) fail("no Statistics record in the summary");
  if (reader.chunkIndexes.length === 0 && streamCounts.messages > 0)
    fail("messages but no ChunkIndex records: a viewer cannot seek");
  const compressions = [...new Set(reader.chunkIndexes.map((c) => c.compression || "none"))];
  if (expectCompression && (compressions.length !== 1 || compressions[0] !== expectCompression))
    fail(`chunks compressed as ${compressions.join(",") || "(no chunks)"}, expected ${expectCompression}`);
  if (reader.footer.summaryCrc === 0) fail("the Footer has no summary CRC");

  // Data section CRC: DataEnd stands right before the summary section.
  const dataEnd = Number(reader.footer.summaryStart) - 13;
  if (reader.footer.summaryStart === 0n || bytes[dataEnd] !== 0x0f) {
    fail("cannot locate the DataEnd record before the summary");
  } else if (reader.dataSectionCrc === undefined) {
    fail("DataEnd has no data section CRC");
  } else {
    const crc = crc32(bytes.subarray(0, dataEnd));
    if (crc !== reader.dataSectionCrc)
      fail(`data section CRC mismatch (stored ${reader.dataSectionCrc}, computed ${crc})`);
  }

  // Every message through the index (chunk CRCs validated again), in log-time order.
  const all = [];
  for await (const m of reader.readMessages()) all.push(m);
  for (let i = 1; i < all.length; ++i)
    if (all[i].logTime < all[i - 1].logTime) {
      fail(`readMessages is not in log-time order at message ${i}`);
      break;
    }
  if (all.length !== streamCounts.messages)
    fail(`indexed reader found ${all.length} messages, the stream reader ${streamCounts.messages}`);
  if (stats) {
    if (stats.messageCount !== BigInt(streamCounts.messages))
      fail(`Statistics say ${stats.messageCount} messages, the file has ${streamCounts.messages}`);
    if (stats.channelCount !== streamCounts.channels)
      fail(`Statistics say ${stats.channelCount} channels, the file has ${streamCounts.channels}`);
    if (stats.schemaCount !== streamCounts.schemas)
      fail(`Statistics say ${stats.schemaCount} schemas, the file has ${streamCounts.schemas}`);
    if (stats.chunkCount !== reader.chunkIndexes.length)
      fail(`Statistics say ${stats.chunkCount} chunks, the summary indexes ${reader.chunkIndexes.length}`);
    for (const [ch, n] of perChannel)
      if (stats.channelMessageCounts.get(ch) !== BigInt(n))
        fail(`Statistics count ${stats.channelMessageCounts.get(ch)} messages on channel ${ch}, the file has ${n}`);
  }
  if (reader.channelsById.size !== streamCounts.channels)
    fail(`the summary has ${reader.channelsById.size} channels, the data section ${streamCounts.channels}`);
  if (reader.schemasById.size !== streamCounts.schemas)
    fail(`the summary has ${reader.schemasById.size} schemas, the data section ${streamCounts.schemas}`);

  // 3. Seeking: the middle third of the run, all topics and one topic.
  const window = {};
  if (all.length > 0) {
    const t0 = all[0].logTime;
    const t1 = all[all.length - 1].logTime;
    const start = t0 + (t1 - t0) / 3n;
    const end = t0 + ((t1 - t0) * 2n) / 3n;
    const want = all.filter((m) => m.logTime >= start && m.logTime <= end);
    const got = [];
    for await (const m of reader.readMessages({ startTime: start, endTime: end })) got.push(m);
    if (got.length !== want.length)
      fail(`readMessages(${start}..${end}) gave ${got.length} messages, ${want.length} lie in that window`);
    if (got.some((m) => m.logTime < start || m.logTime > end))
      fail(`readMessages(${start}..${end}) gave messages outside the window`);
    const topic = reader.channelsById.get(all[Math.floor(all.length / 2)].channelId).topic;
    const wantTopic = want.filter((m) => reader.channelsById.get(m.channelId).topic === topic);
    let gotTopic = 0;
    for await (const m of reader.readMessages({ topics: [topic], startTime: start, endTime: end })) {
      if (reader.channelsById.get(m.channelId).topic !== topic) fail(`topic filter ${topic} leaked`);
      gotTopic++;
    }
    if (gotTopic !== wantTopic.length)
      fail(`readMessages(${topic}, window) gave ${gotTopic} messages, expected ${wantTopic.length}`);
    Object.assign(window, {
      start: String(start),
      end: String(end),
      messages: got.length,
      topic,
      topic_messages: gotTopic,
    });
  }
  await handle.close();
  const topics = {};
  for (const [id, ch] of reader.channelsById) topics[ch.topic] = perChannel.get(id) ?? 0;
  process.stdout.write(
    JSON.stringify({
      file,
      messages: streamCounts.messages,
      channels: streamCounts.channels,
      schemas: streamCounts.schemas,
      chunks: reader.chunkIndexes.length,
      compression: compressions,
      metadata: reader.metadataIndexes.length,
      window,
      topics,
    }) + "\n",
  );
}

main()
  .catch((e) => fail(`the reader failed: ${e && e.message ? e.message : e}`))
  .finally(() => {
    for (const p of problems) process.stderr.write(`mcap_check: ${file}: ${p}\n`);
    process.exitCode = problems.length ? 1 : 0;
  });
