// The live view of `cablesim run --live` (docs/live.md) read by the npm Foxglove client:
// FoxgloveClient of @foxglove/ws-protocol on a `ws` socket that offers `foxglove.sdk.v1`, as the
// Foxglove app's own WebSocket does, with /state decoded by protobufjs from the schema the
// server advertises. FoxgloveClient 0.8 neither sends playback control requests nor parses
// playback states (binary opcodes 3 and 5 of the protocol), so this file writes and reads
// those frames itself. It checks, on `--scenario sea-state-4 --realtime 5`:
// - a request to play at 20x makes simulated time advance 20 +/- 2 s per wall-clock second;
// - the server broadcasts a time message (the `time` capability) with each step it sends:
//   every /state's log time is a time message's, and the time messages increase;
// - at the end (after a request for 1000x, the top of the range) the last /state is the run's
//   last step (the trajectory's last row), a playback state "ended" arrives, and cablesim
//   exits 0.
//
//   cd tests/node && npm ci --silent && node live.mjs ../../target/release/cablesim
import { spawn } from "node:child_process";
import { mkdtemp, readFile, rm } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createInterface } from "node:readline";
import wsProtocol from "@foxglove/ws-protocol";
import protobuf from "protobufjs";
import "protobufjs/ext/descriptor/index.js";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
const [cablesim] = process.argv.slice(2);
if (!cablesim) {
  console.error("usage: node live.mjs CABLESIM");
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
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
async function until(what, cond, ms = 10000) {
  const deadline = Date.now() + ms;
  while (!cond()) {
    if (Date.now() > deadline) {
      throw new Error(`timed out waiting for ${what}`);
    }
    await sleep(5);
  }
}

/** A playback control request (client binary opcode 3): command (0 play, 1 pause), speed
 * (f32), whether it seeks (u8) and the seek time (u64), then the request id (u32 length and
 * UTF-8), all little-endian. */
function playbackRequest(command, speed, requestId) {
  const id = new TextEncoder().encode(requestId);
  const buf = new ArrayBuffer(1 + 1 + 4 + 1 + 8 + 4 + id.length);
  const v = new DataView(buf);
  v.setUint8(0, 3);
  v.setUint8(1, command);
  v.setFloat32(2, speed, true);
  v.setUint8(6, 0);
  v.setBigUint64(7, 0n, true);
  v.setUint32(15, id.length, true);
  new Uint8Array(buf, 19).set(id);
  return new Uint8Array(buf);
}

/** A playback state (server binary opcode 5): status (0 playing, 1 paused, 2 buffering,
 * 3 ended), current time (u64 ns), speed (f32), whether it follows a seek (u8), the request id
 * (u32 length and UTF-8; empty when no request caused it). */
function parsePlaybackState(view) {
  const n = view.getUint32(15, true);
  return {
    status: view.getUint8(1),
    time: view.getBigUint64(2, true),
    speed: view.getFloat32(10, true),
    didSeek: view.getUint8(14) !== 0,
    requestId: new TextDecoder().decode(new Uint8Array(view.buffer, view.byteOffset + 19, n)),
    at: performance.now(),
  };
}

const out = await mkdtemp(join(tmpdir(), "cablesim-live-"));
const child = spawn(
  cablesim,
  ["run", "--scenario", "sea-state-4", "--out", out, "--live", "--live-port", "0", "--realtime", "5"],
  { stdio: ["ignore", "ignore", "pipe"] },
);
const exited = new Promise((resolve) => child.on("exit", (code) => resolve(code)));
const lines = createInterface({ input: child.stderr });
const stderr = [];
const port = await new Promise((resolve, reject) => {
  lines.on("line", (line) => {
    stderr.push(line);
    const m = line.match(/live view: ws:\/\/127\.0\.0\.1:(\d+)/);
    if (m) {
      resolve(Number(m[1]));
    }
  });
  child.on("exit", (code) => reject(new Error(`cablesim exited (${code}): ${stderr.join("\n")}`)));
});

const ws = new WebSocket(`ws://127.0.0.1:${port}`, ["foxglove.sdk.v1"]);
const client = new FoxgloveClient({ ws });
// playback states go to this file's parser, everything else to FoxgloveClient's
const states = [];
const clientOnMessage = ws.onmessage;
ws.onmessage = (event) => {
  if (event.data instanceof ArrayBuffer && new Uint8Array(event.data)[0] === 5) {
    states.push(parsePlaybackState(new DataView(event.data)));
  } else {
    clientOnMessage(event);
  }
};
const errors = [];
client.on("error", (e) => errors.push(String(e)));
let info;
const channels = new Map();
client.on("serverInfo", (m) => {
  info = m;
});
client.on("advertise", (cs) => cs.forEach((c) => channels.set(c.topic, c)));
await until("the server's info and /state", () => info && channels.has("/state"));
check(ws.protocol === "foxglove.sdk.v1", `subprotocol ${ws.protocol}`);
check(
  info.capabilities.includes("time") && info.capabilities.includes("playbackControl"),
  `capabilities ${JSON.stringify(info.capabilities)}`,
);

// /state decoded with the FileDescriptorSet the channel advertises
const channel = channels.get("/state");
check(channel.encoding === "protobuf" && channel.schemaEncoding === "protobuf", "protobuf /state");
const root = protobuf.Root.fromDescriptor(Buffer.from(channel.schema, "base64"));
const State = root.lookupType(channel.schemaName);
const received = []; // { at (ms, performance.now), stamp (ns), time (s), lastClock (ns) }
const clock = []; // time messages, ns
const sub = client.subscribe(channel.id);
client.on("time", ({ timestamp }) => clock.push(BigInt(timestamp)));
client.on("message", ({ subscriptionId, timestamp, data }) => {
  if (subscriptionId !== sub) {
    return;
  }
  const m = State.decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
  received.push({ at: performance.now(), stamp: BigInt(timestamp), time: m.time, lastClock: clock.at(-1) });
});
await until("a /state", () => received.length > 0);

// play at 20x: the pace from the echo on
ws.send(playbackRequest(0, 20, "fast"));
await until("the echo of 20x", () => states.some((s) => s.requestId === "fast"));
const echo = states.find((s) => s.requestId === "fast");
check(echo.status === 0 && echo.speed === 20, `echo ${JSON.stringify({ ...echo, time: String(echo.time) })}`);
const from = echo.at + 100; // the step under way when the request landed is done by then
await sleep(1200);
const window = received.filter((r) => r.at >= from);
let pace = NaN;
if (window.length >= 10) {
  // least squares slope of simulated time over wall-clock time
  const n = window.length;
  const mx = window.reduce((a, r) => a + r.at, 0) / n;
  const my = window.reduce((a, r) => a + r.time, 0) / n;
  const sxy = window.reduce((a, r) => a + (r.at - mx) * (r.time - my), 0);
  const sxx = window.reduce((a, r) => a + (r.at - mx) ** 2, 0);
  pace = (sxy / sxx) * 1000;
}
check(Math.abs(pace - 20) <= 2, `pace at 20x: ${pace} s per s over ${window.length} messages`);
console.log(`pace at 20x: ${pace.toFixed(2)} simulated s per wall-clock s (${window.length} /state messages)`);

// on to the end at the top of the range
ws.send(playbackRequest(0, 1e6, "end"));
await until("the echo of the top speed", () => states.some((s) => s.requestId === "end"));
check(states.find((s) => s.requestId === "end").speed === 1000, "a speed above the range is clamped to 1000");
await until("ended", () => states.some((s) => s.status === 3), 60000);
const code = await exited;
check(code === 0, `cablesim exit code ${code}: ${stderr.join("\n")}`);
const rows = (await readFile(join(out, "trajectory.csv"), "utf8")).trim().split("\n");
const lastRow = Number(rows.at(-1).split(",")[0]);
const last = received.at(-1);
check(last.time === lastRow, `the last /state at ${last.time} s, the run's last step at ${lastRow} s`);
const ended = states.find((s) => s.status === 3);
check(ended.time === last.stamp, `"ended" at ${ended.time}, the last /state at ${last.stamp}`);

// the time messages: increasing, one with each step sent, on the messages' clock
const epoch = last.stamp - BigInt(Math.round(last.time * 1e9));
check(clock.every((t, k) => k === 0 || t > clock[k - 1]), "time messages increase");
const clockSet = new Set(clock);
check(received.every((r) => clockSet.has(r.stamp)), "every /state's log time was broadcast as a time message");
check(
  received.every((r) => Math.abs(Number(r.stamp - epoch) - r.time * 1e9) < 1e3),
  "every /state's log time is the epoch plus its simulated time",
);
const inOrder = received.filter((r) => r.lastClock === r.stamp).length;
console.log(
  `${received.length} /state messages, ${clock.length} time messages; ${inOrder} /state arrived after their own time message`,
);
check(errors.length === 0, `client errors: ${errors.join("; ")}`);
client.close();
await rm(out, { recursive: true, force: true });

console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
