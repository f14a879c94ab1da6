/**
 * Incremental parsers of the two stream formats. Both take the response body in chunks of any
 * size, split anywhere (inside a line, a record header, a float), and append whole records to
 * an output list as soon as they are complete.
 *
 * - NDJSON: one JSON record per line (header, frames, then end or error).
 * - f32 (SSF1): "SSF1", u32 header_len, header JSON padded with spaces, then records
 *   `u32 kind, u32 payload_len, payload`, all little-endian: kind 1 frame (u32 index, u32 0,
 *   f64 t, count * 3 f32 positions), kind 2 end (u32 frames), kind 3 error (JSON, padded).
 *
 * A malformed input throws a {@link StreamError} with reason "protocol".
 */

import { type ErrorRecord, StreamError } from "./errors.js";
import type { Frame, FrameReport, IntersectionsSummary, MorphHeader } from "./types.js";

export type StreamRecord =
  | { type: "header"; header: MorphHeader }
  | { type: "frame"; frame: Frame }
  | { type: "end"; frames: number; intersections?: IntersectionsSummary }
  | { type: "error"; error: ErrorRecord };

export interface RecordParser {
  /** Feed the next chunk; complete records are appended to `out`. */
  push(chunk: Uint8Array, out: StreamRecord[]): void;
  /** The body ended: parse what is left if it makes a record (an NDJSON last line without its newline). */
  finish(out: StreamRecord[]): void;
  /** Frames parsed so far. */
  readonly frames: number;
  /** Bytes held that do not make a whole record yet. */
  readonly pending: number;
  /** True once the end or error record was parsed (later bytes are ignored). */
  readonly finished: boolean;
}

/** True on little-endian hosts (all current browsers and node platforms): f32 payloads are copied as bytes. */
const LITTLE_ENDIAN = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
const NEWLINE = 0x0a;
const MAX_HEADER_BYTES = 1 << 30;

const utf8 = new TextDecoder("utf-8");

function protocol(message: string, frames: number): StreamError {
  return new StreamError("protocol", message, frames);
}

function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

function checkHeader(value: unknown, frames: number): MorphHeader {
  if (!isObject(value) || value["type"] !== "header") {
    throw protocol("the stream does not start with a header record", frames);
  }
  const count = value["count"];
  if (typeof count !== "number" || !Number.isInteger(count) || count < 0) {
    throw protocol("the header has no valid count", frames);
  }
  return value as unknown as MorphHeader;
}

function errorRecord(value: Record<string, unknown>): ErrorRecord {
  return {
    type: "error",
    status: typeof value["status"] === "number" ? value["status"] : 500,
    title: typeof value["title"] === "string" ? value["title"] : "Error",
    detail: typeof value["detail"] === "string" ? value["detail"] : "",
  };
}

/** Nested [[x, y, z], ...] (count points of `width` numbers) as one flat Float32Array. */
function flatten(points: unknown, count: number, width: number, name: string, frames: number): Float32Array {
  if (!Array.isArray(points) || points.length !== count) {
    throw protocol(`frame ${frames}: ${name} has ${Array.isArray(points) ? points.length : "no"} points, `
      + `the header says ${count}`, frames);
  }
  const out = new Float32Array(count * width);
  for (let i = 0, o = 0; i < count; i++) {
    const p: unknown = points[i];
    if (!Array.isArray(p) || p.length !== width) {
      throw protocol(`frame ${frames}: ${name}[${i}] is not a list of ${width} numbers`, frames);
    }
    for (let j = 0; j < width; j++) out[o++] = p[j] as number;
  }
  return out;
}

/** Incremental NDJSON (JSON Lines) parser of a morph stream. */
export class NDJSONParser implements RecordParser {
  private parts: Uint8Array[] = [];
  private partBytes = 0;
  private header: MorphHeader | undefined;
  private count = 0;
  frames = 0;
  finished = false;

  get pending(): number {
    return this.partBytes;
  }

  push(chunk: Uint8Array, out: StreamRecord[]): void {
    let start = 0;
    while (!this.finished && start < chunk.length) {
      const stop = chunk.indexOf(NEWLINE, start);
      if (stop < 0) {
        // Keep a copy: the caller may reuse the chunk's memory.
        this.parts.push(chunk.slice(start));
        this.partBytes += chunk.length - start;
        return;
      }
      let line: Uint8Array;
      if (this.parts.length === 0) {
        line = chunk.subarray(start, stop);
      } else {
        line = new Uint8Array(this.partBytes + stop - start);
        let at = 0;
        for (const part of this.parts) {
          line.set(part, at);
          at += part.length;
        }
        line.set(chunk.subarray(start, stop), at);
        this.parts = [];
        this.partBytes = 0;
      }
      start = stop + 1;
      this.line(line, out);
    }
  }

  finish(out: StreamRecord[]): void {
    if (this.finished || this.parts.length === 0) return;
    const rest = new Uint8Array(this.partBytes);
    let at = 0;
    for (const part of this.parts) {
      rest.set(part, at);
      at += part.length;
    }
    this.parts = [];
    this.partBytes = 0;
    // A cut inside a record is a truncation, not a protocol error: only a whole last line counts.
    let text = utf8.decode(rest);
    try {
      JSON.parse(text);
    } catch {
      text = "";
    }
    if (text !== "") this.line(rest, out);
  }

  private line(bytes: Uint8Array, out: StreamRecord[]): void {
    const text = utf8.decode(bytes);
    if (text.trim() === "") return;
    let record: unknown;
    try {
      record = JSON.parse(text);
    } catch (cause) {
      throw new StreamError("protocol", `record ${this.frames + 1} is not JSON: ${String(cause)}`, this.frames,
        { cause });
    }
    if (this.header === undefined) {
      this.header = checkHeader(record, this.frames);
      this.count = this.header.count;
      out.push({ type: "header", header: this.header });
      return;
    }
    if (!isObject(record)) throw protocol("a record is not a JSON object", this.frames);
    switch (record["type"]) {
      case "frame": {
        const index = record["index"], t = record["t"];
        if (typeof index !== "number" || typeof t !== "number") {
          throw protocol(`frame record ${this.frames} has no index or t`, this.frames);
        }
        const frame: Frame = { index, t, positions: flatten(record["positions"], this.count, 3, "positions", this.frames) };
        if (record["orientations"] !== undefined && record["orientations"] !== null) {
          frame.orientations = flatten(record["orientations"], this.count, 4, "orientations", this.frames);
        }
        if (typeof record["intersections"] === "number") {
          frame.report = {
            intersections: record["intersections"],
            new_intersections: record["new_intersections"],
            new_pairs: record["new_pairs"],
          } as FrameReport;
        }
        this.frames++;
        out.push({ type: "frame", frame });
        return;
      }
      case "end": {
        this.finished = true;
        const frames = record["frames"];
        const end: { type: "end"; frames: number; intersections?: IntersectionsSummary } =
          { type: "end", frames: typeof frames === "number" ? frames : -1 };
        if (isObject(record["intersections"])) end.intersections = record["intersections"] as unknown as IntersectionsSummary;
        out.push(end);
        return;
      }
      case "error":
        this.finished = true;
        out.push({ type: "error", error: errorRecord(record) });
        return;
      default:
        throw protocol(`unknown record type ${JSON.stringify(record["type"])}`, this.frames);
    }
  }
}

/** A byte queue over one growing buffer: append chunks, read little-endian values, consume records. */
class ByteQueue {
  private buf = new Uint8Array(1 << 16);
  private view = new DataView(this.buf.buffer);
  private start = 0;
  private end = 0;

  get length(): number {
    return this.end - this.start;
  }

  append(chunk: Uint8Array): void {
    const n = chunk.length;
    if (this.end + n > this.buf.length) {
      const live = this.end - this.start;
      if (live + n <= this.buf.length) {
        this.buf.copyWithin(0, this.start, this.end);
      } else {
        let size = this.buf.length * 2;
        while (size < live + n) size *= 2;
        const grown = new Uint8Array(size);
        grown.set(this.buf.subarray(this.start, this.end));
        this.buf = grown;
        this.view = new DataView(grown.buffer);
      }
      this.start = 0;
      this.end = live;
    }
    this.buf.set(chunk, this.end);
    this.end += n;
  }

  u32(offset: number): number {
    return this.view.getUint32(this.start + offset, true);
  }

  f64(offset: number): number {
    return this.view.getFloat64(this.start + offset, true);
  }

  /** A view (not a copy) of `length` bytes at `offset`: valid until the next append. */
  bytes(offset: number, length: number): Uint8Array {
    return this.buf.subarray(this.start + offset, this.start + offset + length);
  }

  /** `count` little-endian float32 at `offset`, copied into a new (aligned) Float32Array. */
  floats(offset: number, count: number): Float32Array {
    const out = new Float32Array(count);
    if (LITTLE_ENDIAN) {
      new Uint8Array(out.buffer).set(this.bytes(offset, count * 4));
    } else {
      const at = this.start + offset;
      for (let i = 0; i < count; i++) out[i] = this.view.getFloat32(at + 4 * i, true);
    }
    return out;
  }

  consume(n: number): void {
    this.start += n;
    if (this.start === this.end) this.start = this.end = 0;
  }
}

const MAGIC = [0x53, 0x53, 0x46, 0x31]; // "SSF1"
const KIND_FRAME = 1, KIND_END = 2, KIND_ERROR = 3;

/** Incremental parser of the binary f32 (SSF1) stream. */
export class F32Parser implements RecordParser {
  private queue = new ByteQueue();
  private header: MorphHeader | undefined;
  private count = 0;
  frames = 0;
  finished = false;

  get pending(): number {
    return this.queue.length;
  }

  finish(_out: StreamRecord[]): void {
    // Nothing to flush: an incomplete record is a truncation.
  }

  push(chunk: Uint8Array, out: StreamRecord[]): void {
    if (this.finished) return;
    this.queue.append(chunk);
    const q = this.queue;
    for (;;) {
      if (this.header === undefined) {
        if (q.length < 8) return;
        const magic = q.bytes(0, 4);
        if (MAGIC.some((byte, i) => magic[i] !== byte)) {
          throw protocol("the stream does not start with the SSF1 magic", 0);
        }
        const headerLen = q.u32(4);
        if (headerLen % 4 !== 0 || headerLen > MAX_HEADER_BYTES) {
          throw protocol(`invalid header length ${headerLen}`, 0);
        }
        if (q.length < 8 + headerLen) return;
        let value: unknown;
        try {
          value = JSON.parse(utf8.decode(q.bytes(8, headerLen)));
        } catch (cause) {
          throw new StreamError("protocol", `the header is not JSON: ${String(cause)}`, 0, { cause });
        }
        this.header = checkHeader(value, 0);
        this.count = this.header.count;
        q.consume(8 + headerLen);
        out.push({ type: "header", header: this.header });
        continue;
      }
      if (q.length < 8) return;
      const kind = q.u32(0), length = q.u32(4);
      if (length % 4 !== 0) throw protocol(`record ${this.frames}: payload length ${length} is not a multiple of 4`, this.frames);
      if (kind === KIND_FRAME) {
        const expected = 16 + 12 * this.count;
        if (length !== expected) {
          throw protocol(`frame record ${this.frames}: payload of ${length} bytes, expected ${expected}`, this.frames);
        }
        if (q.length < 8 + length) return;
        const frame: Frame = { index: q.u32(8), t: q.f64(16), positions: q.floats(24, this.count * 3) };
        q.consume(8 + length);
        this.frames++;
        out.push({ type: "frame", frame });
      } else if (kind === KIND_END) {
        if (length !== 4) throw protocol(`end record: payload of ${length} bytes, expected 4`, this.frames);
        if (q.length < 12) return;
        const frames = q.u32(8);
        q.consume(12);
        this.finished = true;
        out.push({ type: "end", frames });
        return;
      } else if (kind === KIND_ERROR) {
        if (q.length < 8 + length) return;
        let value: unknown;
        try {
          value = JSON.parse(utf8.decode(q.bytes(8, length)));
        } catch {
          value = { detail: utf8.decode(q.bytes(8, length)).trim() };
        }
        q.consume(8 + length);
        this.finished = true;
        out.push({ type: "error", error: errorRecord(isObject(value) ? value : {}) });
        return;
      } else {
        throw protocol(`unknown record kind ${kind}`, this.frames);
      }
    }
  }
}

/** A whole morph response held in memory, parsed. */
export interface ParsedMorph {
  header: MorphHeader;
  frames: Frame[];
}

function parseWhole(parser: RecordParser, bytes: Uint8Array): ParsedMorph {
  const records: StreamRecord[] = [];
  parser.push(bytes, records);
  parser.finish(records);
  let header: MorphHeader | undefined;
  const frames: Frame[] = [];
  for (const record of records) {
    if (record.type === "header") header = record.header;
    else if (record.type === "frame") frames.push(record.frame);
    else if (record.type === "error") {
      throw new StreamError("error-record", `${record.error.status} ${record.error.title}: ${record.error.detail}`,
        frames.length, { record: record.error });
    } else if (record.frames !== frames.length) {
      throw protocol(`the end record counts ${record.frames} frames, the stream has ${frames.length}`, frames.length);
    }
  }
  if (header === undefined || !parser.finished) {
    throw new StreamError("truncated", "the data ends before the end record", frames.length);
  }
  return { header, frames };
}

function asBytes(data: ArrayBuffer | ArrayBufferView): Uint8Array {
  return data instanceof ArrayBuffer ? new Uint8Array(data)
    : new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
}

/** Parse a whole f32 (SSF1) response, e.g. a saved `frames.ssf` file. */
export function parseF32(data: ArrayBuffer | ArrayBufferView): ParsedMorph {
  return parseWhole(new F32Parser(), asBytes(data));
}

/** Parse a whole NDJSON morph response. */
export function parseNDJSON(data: string | ArrayBuffer | ArrayBufferView): ParsedMorph {
  return parseWhole(new NDJSONParser(), typeof data === "string" ? new TextEncoder().encode(data) : asBytes(data));
}
