/** Writers of the two stream formats (as docs/api.md defines them), for fake servers and parser tests. */

export interface FakeFrame {
  index: number;
  t: number;
  positions: number[][];
}

export function meshHeader(count: number, frames: number): Record<string, unknown> {
  const times = Array.from({ length: frames }, (_, i) => (frames > 1 ? i / (frames - 1) : 0));
  return { type: "header", kind: "mesh", count, frames, times, fps: 30, method: "lsq", faces: [], diagnostics: {} };
}

export function fakeFrames(count: number, frames: number): FakeFrame[] {
  return Array.from({ length: frames }, (_, index) => ({
    index,
    t: frames > 1 ? index / (frames - 1) : 0,
    positions: Array.from({ length: count }, (_, v) => [v + 0.25, 0.5 - v - index / 8, index * 1.5 + v / 1024]),
  }));
}

export function ndjsonBytes(header: object, frames: FakeFrame[], tail: object | null): Uint8Array {
  const lines = [JSON.stringify(header), ...frames.map((f) => JSON.stringify({ type: "frame", ...f }))];
  if (tail !== null) lines.push(JSON.stringify(tail));
  return new TextEncoder().encode(lines.map((line) => line + "\n").join(""));
}

function padded(text: string): Uint8Array {
  const bytes = new TextEncoder().encode(text);
  const out = new Uint8Array(bytes.length + ((4 - (bytes.length % 4)) % 4)).fill(0x20);
  out.set(bytes);
  return out;
}

export function f32Header(header: object): Uint8Array {
  const json = padded(JSON.stringify(header));
  const out = new Uint8Array(8 + json.length);
  out.set([0x53, 0x53, 0x46, 0x31]);
  new DataView(out.buffer).setUint32(4, json.length, true);
  out.set(json, 8);
  return out;
}

export function f32Frame(frame: FakeFrame): Uint8Array {
  const count = frame.positions.length;
  const out = new Uint8Array(8 + 16 + 12 * count);
  const view = new DataView(out.buffer);
  view.setUint32(0, 1, true);
  view.setUint32(4, 16 + 12 * count, true);
  view.setUint32(8, frame.index, true);
  view.setUint32(12, 0, true);
  view.setFloat64(16, frame.t, true);
  frame.positions.forEach((p, v) => p.forEach((x, k) => view.setFloat32(24 + 12 * v + 4 * k, x, true)));
  return out;
}

export function f32End(frames: number): Uint8Array {
  const out = new Uint8Array(12);
  const view = new DataView(out.buffer);
  view.setUint32(0, 2, true);
  view.setUint32(4, 4, true);
  view.setUint32(8, frames, true);
  return out;
}

export function f32Error(record: object): Uint8Array {
  const json = padded(JSON.stringify(record));
  const out = new Uint8Array(8 + json.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, 3, true);
  view.setUint32(4, json.length, true);
  out.set(json, 8);
  return out;
}

export function concat(parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

export function f32Bytes(header: object, frames: FakeFrame[], tail: Uint8Array | null): Uint8Array {
  return concat([f32Header(header), ...frames.map(f32Frame), ...(tail === null ? [] : [tail])]);
}

/** A deterministic pseudo-random generator (mulberry32) for reproducible chunk sizes. */
export function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `bytes` cut into chunks of 1..maxChunk bytes (pseudo-random, reproducible). */
export function split(bytes: Uint8Array, maxChunk: number, seed = 1): Uint8Array[] {
  const next = random(seed);
  const out: Uint8Array[] = [];
  for (let at = 0; at < bytes.length;) {
    const size = 1 + Math.floor(next() * maxChunk);
    out.push(bytes.slice(at, at + size));
    at += size;
  }
  return out;
}

/** A fetch wrapper whose response bodies arrive re-cut into odd-sized chunks (1..maxChunk bytes). */
export function rechunkingFetch(maxChunk: number, seed = 7): (input: string, init?: RequestInit) => Promise<Response> {
  return async (input, init) => {
    const response = await fetch(input, init);
    if (response.body === null) return response;
    const reader = response.body.getReader();
    const next = random(seed);
    let pending: Uint8Array = new Uint8Array(0);
    const body = new ReadableStream<Uint8Array>({
      async pull(controller) {
        while (pending.length === 0) {
          const { done, value } = await reader.read();
          if (done) {
            controller.close();
            return;
          }
          pending = value;
        }
        const size = Math.min(pending.length, 1 + Math.floor(next() * maxChunk));
        controller.enqueue(pending.slice(0, size));
        pending = pending.subarray(size);
      },
      cancel(reason) {
        return reader.cancel(reason);
      },
    });
    return new Response(body, { status: response.status, statusText: response.statusText, headers: response.headers });
  };
}
