// Validates every message of the Foxglove view channels of an MCAP file against the
// JSON Schemas of @foxglove/schemas (with ajv), as Foxglove's panels expect them:
// channel encoding "json", schema encoding "jsonschema", schema name foxglove.<Type>,
// schema data equal to the published schema. Plain-JSON channels (pelorus.views.*)
// are validated against the schema the file carries. Prints {"topics": {topic: count}}
// on stdout; any problem goes to stderr as "foxglove_check: FILE: ..." with exit code 1.
//
// usage: node foxglove_check.cjs FILE
"use strict";
const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");
const { FileHandleReadable } = require("@mcap/nodejs");
const fzstd = require("fzstd");
const lz4 = require("lz4js");
const Ajv = require("ajv");
const foxglove = require("@foxglove/schemas/jsonschema");

const decompressHandlers = {
  zstd: (buf, size) => fzstd.decompress(buf, new Uint8Array(Number(size))),
  lz4: (buf, size) => Uint8Array.from(lz4.decompress(buf, Number(size))),
};
const file = process.argv[2];
const problems = [];
const fail = (what) => problems.push(what);
const MAX_REPORTED = 20;

async function main() {
  const handle = await fs.promises.open(file, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle),
    decompressHandlers,
  });
  const ajv = new Ajv({ strict: false, allErrors: true });
  const validators = new Map(); // channel id -> validate function
  const topics = {};
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    if (!schema) continue;
    const isFoxglove = schema.name.startsWith("foxglove.");
    const isView = isFoxglove || schema.name.startsWith("pelorus.views.");
    if (!isView) continue;
    topics[ch.topic] = 0;
    if (ch.messageEncoding !== "json") fail(`${ch.topic}: message encoding ${ch.messageEncoding}, not json`);
    if (schema.encoding !== "jsonschema") fail(`${ch.topic}: schema encoding ${schema.encoding}, not jsonschema`);
    let carried;
    try {
      carried = JSON.parse(new TextDecoder().decode(schema.data));
    } catch (e) {
      fail(`${ch.topic}: the schema ${schema.name} in the file is not JSON: ${e.message}`);
      continue;
    }
    let reference = carried;
    if (isFoxglove) {
      reference = foxglove[schema.name.slice("foxglove.".length)];
      if (!reference) {
        fail(`${ch.topic}: ${schema.name} is not a schema of @foxglove/schemas`);
        continue;
      }
      if (JSON.stringify(carried) !== JSON.stringify(reference))
        fail(`${ch.topic}: the file's ${schema.name} schema differs from @foxglove/schemas'`);
    }
    validators.set(id, { validate: ajv.compile(reference), topic: ch.topic, name: schema.name });
  }
  if (validators.size === 0) fail("no Foxglove view channels");
  let reported = 0;
  for await (const m of reader.readMessages()) {
    const v = validators.get(m.channelId);
    if (!v) continue;
    topics[v.topic]++;
    let msg;
    try {
      msg = JSON.parse(new TextDecoder().decode(m.data));
    } catch (e) {
      if (reported++ < MAX_REPORTED) fail(`${v.topic} at ${m.logTime} ns: not JSON: ${e.message}`);
      continue;
    }
    if (!v.validate(msg) && reported++ < MAX_REPORTED)
      fail(`${v.topic} at ${m.logTime} ns is not a valid ${v.name}: ${ajv.errorsText(v.validate.errors)}`);
  }
  if (reported > MAX_REPORTED) fail(`${reported - MAX_REPORTED} more invalid messages`);
  await handle.close();
  process.stdout.write(JSON.stringify({ file, topics }) + "\n");
}

main()
  .catch((e) => fail(`the reader failed: ${e && e.message ? e.message : e}`))
  .finally(() => {
    for (const p of problems) process.stderr.write(`foxglove_check: ${file}: ${p}\n`);
    process.exitCode = problems.length ? 1 : 0;
  });
