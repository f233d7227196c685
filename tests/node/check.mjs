// Opens a step log with @mcap/core's indexed reader (the reader Foxglove uses) and checks what
// Foxglove needs: the summary and indexes, the topics and schemas, increasing log times, the
// metadata and the attachment.
//
//   cd tests/node && npm ci --silent && node check.mjs FILE [STATE_MESSAGES]
// e.g. on the FMU's log left by `cargo test --release --test suite fmu_log::`:
//   node check.mjs ../../target/tmp/fmu-log/robot.mcap 1500
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import lz4 from "lz4js";

const [file, expectedStates] = process.argv.slice(2);
if (!file) {
  console.error("usage: node check.mjs FILE.mcap [STATE_MESSAGES]");
  process.exit(2);
}

let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) {
    passed += 1;
  } else {
    failed += 1;
    console.error(`FAIL: ${what}`);
  }
}

const handle = await open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buf = new Uint8Array(Number(size));
    const { bytesRead } = await handle.read(buf, 0, Number(size), Number(offset));
    return buf.subarray(0, bytesRead);
  },
};
const reader = await McapIndexedReader.Initialize({
  readable,
  decompressHandlers: {
    lz4: (data, size) => lz4.decompress(data, Number(size)),
  },
});

const expectedSchemas = {
  "/state": "cablerobot.State",
  "/tf": "foxglove.FrameTransforms",
  "/scene": "foxglove.SceneUpdate",
  "/log": "foxglove.Log",
};
const topics = new Map();
for (const channel of reader.channelsById.values()) {
  const schema = reader.schemasById.get(channel.schemaId);
  topics.set(channel.topic, channel.id);
  check(schema?.name === expectedSchemas[channel.topic], `${channel.topic}: schema ${schema?.name}`);
  check(schema?.encoding === "protobuf" && channel.messageEncoding === "protobuf", `${channel.topic}: protobuf`);
  check(schema?.data.length > 0, `${channel.topic}: schema data present`);
}
for (const topic of Object.keys(expectedSchemas)) {
  check(topics.has(topic), `channel ${topic} present`);
}
check(reader.chunkIndexes.length > 0, "chunk indexes present");

const counts = new Map();
const last = new Map();
let total = 0;
let disordered = 0;
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const topic = reader.channelsById.get(m.channelId).topic;
  counts.set(topic, (counts.get(topic) ?? 0) + 1);
  const prev = last.get(topic);
  // /state, /tf and /scene have one message per instant; /log may hold several.
  const backwards = topic === "/log" ? m.logTime < prev : m.logTime <= prev;
  if ((prev !== undefined && backwards) || m.logTime === 0n) {
    disordered += 1;
    console.error(`${topic}: log time ${m.logTime} after ${prev}`);
  }
  last.set(topic, m.logTime);
  total += 1;
}
const stats = reader.statistics;
check(stats !== undefined, "statistics present");
check(BigInt(total) === stats?.messageCount, `read ${total} messages, statistics say ${stats?.messageCount}`);
for (const [topic, id] of topics) {
  check(BigInt(counts.get(topic) ?? 0) === (stats?.channelMessageCounts.get(id) ?? 0n), `${topic}: count matches statistics`);
}
check(total > 0 && disordered === 0, `log times increase on every topic (never back on /log) and are never 0: ${disordered} of ${total} messages out of order`);
check((counts.get("/state") ?? 0) > 0 && (counts.get("/scene") ?? 0) > 0 && (counts.get("/tf") ?? 0) > 0, "state, tf and scene messages present");
if (expectedStates !== undefined) {
  check(counts.get("/state") === Number(expectedStates), `/state: ${counts.get("/state")} messages, expected ${expectedStates}`);
}

const metadata = [];
for await (const m of reader.readMetadata({ name: "two-stage-cable-robot" })) {
  metadata.push(m);
}
check(metadata.length === 1, `one parameter metadata record, found ${metadata.length}`);
for (const key of ["guid", "crate_version", "instance_name"]) {
  check(metadata[0]?.metadata.has(key), `metadata has ${key}`);
}
const attachments = [];
for await (const a of reader.readAttachments({ name: "modelDescription.xml", validateCrcs: true })) {
  attachments.push(a);
}
check(attachments.length === 1 && attachments[0].mediaType === "application/xml", "modelDescription.xml attached");
check(new TextDecoder().decode(attachments[0]?.data ?? new Uint8Array()).includes("fmiModelDescription"), "the attachment is the model description");

await handle.close();
console.log(`messages by topic: ${JSON.stringify(Object.fromEntries(counts))}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
