/** The incremental parsers on bytes split at every offset and in random chunks (no server). */

import assert from "node:assert/strict";
import { describe, test } from "node:test";

import { F32Parser, NDJSONParser, parseF32, parseNDJSON, type RecordParser, type StreamRecord, StreamError } from "../src/index.js";
import { f32Bytes, f32End, f32Error, fakeFrames, meshHeader, ndjsonBytes, split } from "./support/wire.js";

function run(parser: RecordParser, chunks: Uint8Array[]): StreamRecord[] {
  const out: StreamRecord[] = [];
  for (const chunk of chunks) parser.push(chunk, out);
  parser.finish(out);
  return out;
}

function checkRecords(records: StreamRecord[], count: number, frames: number): void {
  assert.equal(records.length, frames + 2);
  const [head, ...rest] = records;
  assert.equal(head?.type, "header");
  const expected = fakeFrames(count, frames);
  rest.slice(0, frames).forEach((record, i) => {
    assert.equal(record.type, "frame");
    if (record.type !== "frame") return;
    assert.equal(record.frame.index, i);
    assert.equal(record.frame.t, expected[i]!.t);
    assert.ok(record.frame.positions instanceof Float32Array);
    assert.equal(record.frame.positions.length, count * 3);
    assert.deepEqual(record.frame.positions, Float32Array.from(expected[i]!.positions.flat()));
  });
  assert.deepEqual(records[records.length - 1], { type: "end", frames });
}

describe("f32 parser", () => {
  const count = 5, frames = 4;
  const bytes = f32Bytes(meshHeader(count, frames), fakeFrames(count, frames), f32End(frames));

  test("one buffer", () => {
    checkRecords(run(new F32Parser(), [bytes]), count, frames);
  });

  test("split at every offset into two chunks", () => {
    for (let cut = 0; cut <= bytes.length; cut++) {
      checkRecords(run(new F32Parser(), [bytes.subarray(0, cut), bytes.subarray(cut)]), count, frames);
    }
  });

  test("one byte at a time", () => {
    checkRecords(run(new F32Parser(), Array.from(bytes, (b) => Uint8Array.of(b))), count, frames);
  });

  test("random chunk sizes, large frames (positions land at odd chunk offsets)", () => {
    const big = 6000, k = 6;
    const data = f32Bytes(meshHeader(big, k), fakeFrames(big, k), f32End(k));
    for (const [max, seed] of [[7, 1], [1000, 2], [4099, 3], [65_537, 4], [200_001, 5]] as const) {
      checkRecords(run(new F32Parser(), split(data, max, seed)), big, k);
    }
  });

  test("t is read as f64 and index as u32", () => {
    const header = meshHeader(1, 1);
    const data = f32Bytes(header, [{ index: 4_000_000_000, t: 1 / 3, positions: [[1.5, -2, 3e-8]] }], f32End(1));
    const records = run(new F32Parser(), split(data, 3));
    const frame = records[1];
    assert.ok(frame?.type === "frame");
    assert.equal(frame.frame.index, 4_000_000_000);
    assert.equal(frame.frame.t, 1 / 3);
    assert.deepEqual(Array.from(frame.frame.positions), [1.5, -2, Math.fround(3e-8)]);
  });

  test("error record", () => {
    const data = f32Bytes(meshHeader(2, 3), fakeFrames(2, 1),
      f32Error({ type: "error", status: 500, title: "Internal Server Error", detail: "decoding failed" }));
    const records = run(new F32Parser(), split(data, 5));
    assert.equal(records.length, 3);
    assert.deepEqual(records[2], { type: "error", error: { type: "error", status: 500, title: "Internal Server Error",
      detail: "decoding failed" } });
    assert.throws(() => parseF32(data), (e: unknown) => e instanceof StreamError && e.reason === "error-record"
      && e.status === 500 && e.framesReceived === 1);
  });

  test("bad magic and bad frame length are protocol errors", () => {
    const data = f32Bytes(meshHeader(2, 1), fakeFrames(2, 1), f32End(1));
    const bad = data.slice();
    bad[0] = 0x58;
    assert.throws(() => run(new F32Parser(), [bad]), (e: unknown) => e instanceof StreamError && e.reason === "protocol");
    const wrongCount = f32Bytes(meshHeader(3, 1), fakeFrames(2, 1), f32End(1));
    assert.throws(() => run(new F32Parser(), [wrongCount]), /payload of 40 bytes, expected 52/);
  });

  test("a whole buffer without its end record is truncated", () => {
    const data = f32Bytes(meshHeader(2, 2), fakeFrames(2, 2), null);
    assert.throws(() => parseF32(data.subarray(0, data.length - 3)),
      (e: unknown) => e instanceof StreamError && e.reason === "truncated" && e.framesReceived === 1);
  });
});

describe("NDJSON parser", () => {
  const count = 4, frames = 3;
  const bytes = ndjsonBytes(meshHeader(count, frames), fakeFrames(count, frames), { type: "end", frames });

  test("split at every offset into two chunks", () => {
    for (let cut = 0; cut <= bytes.length; cut++) {
      checkRecords(run(new NDJSONParser(), [bytes.subarray(0, cut), bytes.subarray(cut)]), count, frames);
    }
  });

  test("one byte at a time, and random chunks", () => {
    checkRecords(run(new NDJSONParser(), Array.from(bytes, (b) => Uint8Array.of(b))), count, frames);
    for (const max of [2, 17, 300]) checkRecords(run(new NDJSONParser(), split(bytes, max, max)), count, frames);
  });

  test("a last line without its newline still counts", () => {
    checkRecords(run(new NDJSONParser(), [bytes.subarray(0, bytes.length - 1)]), count, frames);
  });

  test("multi-byte UTF-8 split across chunks", () => {
    const header = { ...meshHeader(1, 1), kind: "skeleton", names: ["hüfte-骨"], parents: [-1], method: null };
    const data = ndjsonBytes(header, fakeFrames(1, 1), { type: "end", frames: 1 });
    for (let cut = 0; cut <= data.length; cut++) {
      const records = run(new NDJSONParser(), [data.subarray(0, cut), data.subarray(cut)]);
      const head = records[0];
      assert.ok(head?.type === "header" && head.header.kind === "skeleton");
      assert.deepEqual(head.header.names, ["hüfte-骨"]);
    }
  });

  test("orientations become a Float32Array of count * 4", () => {
    const text = JSON.stringify(meshHeader(2, 1)) + "\n"
      + JSON.stringify({ type: "frame", index: 0, t: 0, positions: [[0, 0, 0], [1, 1, 1]],
        orientations: [[0, 0, 0, 1], [0, 0.5, 0, 0.5]] }) + "\n"
      + JSON.stringify({ type: "end", frames: 1 }) + "\n";
    const { frames: [frame] } = parseNDJSON(text);
    assert.deepEqual(Array.from(frame!.orientations!), [0, 0, 0, 1, 0, 0.5, 0, 0.5]);
  });

  test("a frame with the wrong point count is a protocol error", () => {
    const data = ndjsonBytes(meshHeader(3, 1), fakeFrames(2, 1), { type: "end", frames: 1 });
    assert.throws(() => parseNDJSON(data), (e: unknown) => e instanceof StreamError && e.reason === "protocol"
      && /has 2 points, the header says 3/.test(e.message));
  });

  test("a cut inside a record is truncated, not a protocol error", () => {
    assert.throws(() => parseNDJSON(bytes.subarray(0, bytes.length - 10)),
      (e: unknown) => e instanceof StreamError && e.reason === "truncated" && e.framesReceived === frames);
  });
});
