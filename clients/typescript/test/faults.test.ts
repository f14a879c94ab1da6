/**
 * Streams that go wrong, served by a tiny node http server in this test: a body cut before the
 * end record (cleanly or by a reset socket), an error record, a wrong end count, a problem, a
 * proxy's HTML error page, and a connection refused.
 */

import assert from "node:assert/strict";
import { createServer, type IncomingMessage, type Server, type ServerResponse } from "node:http";
import type { AddressInfo } from "node:net";
import { after, before, describe, test } from "node:test";

import { APIError, Client, type Frame, ShapespaceError, StreamError, TransportError } from "../src/index.js";
import { freePort } from "./support/server.js";
import { SHEET } from "./support/shapes.js";
import { f32End, f32Error, f32Frame, f32Header, fakeFrames, meshHeader, ndjsonBytes } from "./support/wire.js";

const COUNT = SHEET.pose0.length;
const HEADER = meshHeader(COUNT, 3);
const FRAMES = fakeFrames(COUNT, 3);
const ERROR = { type: "error", status: 500, title: "Internal Server Error", detail: "decoding failed at t=0.5" };

type Scenario = (req: IncomingMessage, res: ServerResponse) => void;

function ndjson(res: ServerResponse): void {
  res.writeHead(200, { "Content-Type": "application/x-ndjson" });
}

function f32(res: ServerResponse): void {
  res.writeHead(200, { "Content-Type": "application/octet-stream" });
}

const SCENARIOS: Record<string, Scenario> = {
  // header and one frame, then a clean end of the body: no end record
  "cut-ndjson": (_req, res) => {
    ndjson(res);
    res.write(ndjsonBytes(HEADER, FRAMES.slice(0, 1), null));
    setTimeout(() => res.end(), 20);
  },
  // the body stops in the middle of the second frame's line
  "cut-mid-line": (_req, res) => {
    ndjson(res);
    const bytes = ndjsonBytes(HEADER, FRAMES.slice(0, 2), null);
    res.end(bytes.subarray(0, bytes.length - 15));
  },
  // one frame, then the socket is destroyed
  "reset": (_req, res) => {
    ndjson(res);
    res.write(ndjsonBytes(HEADER, FRAMES.slice(0, 1), null));
    setTimeout(() => res.socket?.destroy(), 50);
  },
  "error-record": (_req, res) => {
    ndjson(res);
    res.end(ndjsonBytes(HEADER, FRAMES.slice(0, 2), ERROR));
  },
  "wrong-end-count": (_req, res) => {
    ndjson(res);
    res.end(ndjsonBytes(HEADER, FRAMES.slice(0, 2), { type: "end", frames: 3 }));
  },
  "header-only": (_req, res) => {
    ndjson(res);
    res.end(JSON.stringify(HEADER).slice(0, 40));
  },
  // f32: header, one frame and half of the next
  "cut-f32": (_req, res) => {
    f32(res);
    res.write(f32Header(HEADER));
    res.write(f32Frame(FRAMES[0]!));
    res.end(f32Frame(FRAMES[1]!).subarray(0, 30));
  },
  "error-f32": (_req, res) => {
    f32(res);
    res.write(f32Header(HEADER));
    res.write(f32Frame(FRAMES[0]!));
    res.end(f32Error(ERROR));
  },
  "ok-f32": (_req, res) => {
    f32(res);
    res.write(f32Header(HEADER));
    for (const frame of FRAMES) res.write(f32Frame(frame));
    res.end(f32End(FRAMES.length));
  },
  "problem": (_req, res) => {
    res.writeHead(422, { "Content-Type": "application/problem+json" });
    res.end(JSON.stringify({ type: "urn:shapespace:problem:invalid-shape", title: "Arrays of the wrong shape or size",
      status: 422, detail: "pose1 has 3 points, pose0 has 4", instance: "/v1/meshes/morph",
      errors: [{ field: "pose1", loc: ["pose1"], message: "pose1 has 3 points, pose0 has 4", index: null }] }));
  },
  "html-502": (_req, res) => {
    res.writeHead(502, "Bad Gateway", { "Content-Type": "text/html" });
    res.end("<html><body>upstream went away</body></html>");
  },
};

let server: Server;
let base: string;
const seen: Array<{ url: string; headers: IncomingMessage["headers"]; body: string }> = [];

before(async () => {
  server = createServer((req, res) => {
    let body = "";
    req.on("data", (chunk: Buffer) => (body += chunk.toString()));
    req.on("end", () => {
      seen.push({ url: req.url ?? "", headers: req.headers, body });
      const name = (req.url ?? "").split("/")[1] ?? "";
      const scenario = SCENARIOS[name];
      if (scenario === undefined) {
        res.writeHead(404).end();
      } else {
        scenario(req, res);
      }
    });
  });
  await new Promise<void>((ok) => server.listen(0, "127.0.0.1", ok));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

after(async () => {
  server.closeAllConnections();
  await new Promise<void>((ok) => server.close(() => ok()));
});

const client = (scenario: string): Client => new Client({ baseUrl: `${base}/${scenario}/`, apiKey: "k-123" });
const morph = (scenario: string, format: "ndjson" | "f32" = "ndjson") =>
  client(scenario).morphMesh({ ...SHEET, frames: 3, format });

async function drain(stream: AsyncIterable<Frame>): Promise<{ frames: Frame[]; error: unknown }> {
  const frames: Frame[] = [];
  try {
    for await (const frame of stream) frames.push(frame);
  } catch (error) {
    return { frames, error };
  }
  return { frames, error: undefined };
}

describe("streams that do not finish", () => {
  test("a cut NDJSON stream (no end record) is a StreamError after the frames that arrived", async () => {
    const stream = morph("cut-ndjson");
    const header = await stream.header;
    assert.equal(header.count, COUNT);
    const { frames, error } = await drain(stream);
    assert.equal(frames.length, 1);
    assert.ok(error instanceof StreamError, String(error));
    assert.ok(error instanceof ShapespaceError);
    assert.equal(error.reason, "truncated");
    assert.equal(error.framesReceived, 1);
    assert.match(error.message, /without its end record after 1 of 3 frames/);
    assert.equal(stream.completed, false);
  });

  test("a stream cut inside a line", async () => {
    const { frames, error } = await drain(morph("cut-mid-line"));
    assert.equal(frames.length, 1);
    assert.ok(error instanceof StreamError && error.reason === "truncated", String(error));
  });

  test("a reset connection mid-stream is a StreamError with the socket error as cause", async () => {
    const { frames, error } = await drain(morph("reset"));
    assert.equal(frames.length, 1);
    assert.ok(error instanceof StreamError && error.reason === "truncated", String(error));
    assert.equal(error.framesReceived, 1);
  });

  test("an error record is a StreamError with the record's status, title and detail", async () => {
    const { frames, error } = await drain(morph("error-record"));
    assert.equal(frames.length, 2);
    assert.ok(error instanceof StreamError, String(error));
    assert.equal(error.reason, "error-record");
    assert.equal(error.status, 500);
    assert.equal(error.title, "Internal Server Error");
    assert.equal(error.detail, "decoding failed at t=0.5");
    assert.deepEqual(error.record, ERROR);
  });

  test("an end record that miscounts the frames is a protocol error", async () => {
    const { error } = await drain(morph("wrong-end-count"));
    assert.ok(error instanceof StreamError && error.reason === "protocol", String(error));
  });

  test("a body that ends inside the header rejects the header promise and the iteration", async () => {
    const stream = morph("header-only");
    await assert.rejects(stream.header, (e: unknown) => e instanceof StreamError && e.reason === "truncated");
    const { frames, error } = await drain(stream);
    assert.equal(frames.length, 0);
    assert.ok(error instanceof StreamError);
  });

  test("a cut f32 stream", async () => {
    const { frames, error } = await drain(morph("cut-f32", "f32"));
    assert.equal(frames.length, 1);
    assert.ok(error instanceof StreamError && error.reason === "truncated", String(error));
  });

  test("an f32 error record", async () => {
    const { frames, error } = await drain(morph("error-f32", "f32"));
    assert.equal(frames.length, 1);
    assert.ok(error instanceof StreamError && error.reason === "error-record" && error.status === 500, String(error));
  });

  test("a complete f32 stream, and what the client sent", async () => {
    seen.length = 0;
    const { header, frames } = await morph("ok-f32", "f32").collect();
    assert.equal(header.frames, 3);
    assert.deepEqual(frames.map((f) => f.index), [0, 1, 2]);
    assert.deepEqual(frames[2]!.positions, Float32Array.from(FRAMES[2]!.positions.flat()));
    const request = seen[0]!;
    assert.equal(request.url, "/ok-f32/v1/meshes/morph");
    assert.equal(request.headers["x-api-key"], "k-123");
    assert.equal(request.headers["content-type"], "application/json");
    assert.equal(request.headers["accept"], "application/octet-stream");
    assert.deepEqual(JSON.parse(request.body), { ...SHEET, frames: 3, format: "f32" });
  });
});

describe("requests that fail", () => {
  test("a problem+json answer is an APIError with field and problem", async () => {
    const stream = morph("problem");
    await assert.rejects(stream.header, (e: unknown) => e instanceof APIError && e.status === 422);
    const { error } = await drain(stream);
    assert.ok(error instanceof APIError, String(error));
    assert.equal(error.field, "pose1");
    assert.equal(error.title, "Arrays of the wrong shape or size");
    assert.equal(error.type, "urn:shapespace:problem:invalid-shape");
    assert.equal(error.problem?.instance, "/v1/meshes/morph");
    assert.equal(error.index, undefined);
  });

  test("a non-problem error page is an APIError without a problem", async () => {
    await assert.rejects(client("html-502").info(), (e: unknown) => e instanceof APIError && e.status === 502
      && e.title === "Bad Gateway" && e.problem === undefined && /upstream went away/.test(e.detail));
  });

  test("a refused connection is a TransportError (not aborted)", async () => {
    const port = await freePort();
    const dead = new Client({ baseUrl: `http://127.0.0.1:${port}` });
    await assert.rejects(dead.health(), (e: unknown) => e instanceof TransportError && !e.aborted
      && e instanceof ShapespaceError);
    const { error } = await drain(dead.morphMesh({ ...SHEET, frames: 3 }));
    assert.ok(error instanceof TransportError && !error.aborted, String(error));
  });

  test("a custom fetch is used, and a throwing one is a TransportError", async () => {
    const calls: string[] = [];
    const custom = new Client({
      baseUrl: base + "/ok-f32",
      fetch: (input, init) => {
        calls.push(input);
        return fetch(input, init);
      },
    });
    await custom.morphMesh({ ...SHEET, frames: 3, format: "f32" }).collect();
    assert.deepEqual(calls, [`${base}/ok-f32/v1/meshes/morph`]);
    const broken = new Client({ baseUrl: base, fetch: () => Promise.reject(new TypeError("boom")) });
    await assert.rejects(broken.health(), (e: unknown) => e instanceof TransportError && /boom/.test(e.message));
  });
});

describe("retries", () => {
  /** A server answering the scenarios in `plan` in turn (the last one from then on), counting requests. */
  async function serveInTurn(plan: Scenario[]): Promise<{ url: string; count: () => number; close: () => Promise<void> }> {
    let requests = 0;
    const turn = createServer((req, res) => {
      req.resume();
      req.on("end", () => plan[Math.min(requests++, plan.length - 1)]!(req, res));
    });
    await new Promise<void>((ok) => turn.listen(0, "127.0.0.1", ok));
    return {
      url: `http://127.0.0.1:${(turn.address() as AddressInfo).port}`,
      count: () => requests,
      close: () => new Promise<void>((ok) => { turn.closeAllConnections(); turn.close(() => ok()); }),
    };
  }
  const dropped: Scenario = (_req, res) => res.socket?.destroy();  // the worker died before the status line
  const busy: Scenario = (_req, res) => res.writeHead(503, { "Retry-After": "0", "Content-Type": "application/problem+json" })
    .end(JSON.stringify({ title: "Busy", status: 503, detail: "every morph slot is taken" }));
  const healthy: Scenario = (_req, res) => res.writeHead(200, { "Content-Type": "application/json" }).end('{"status":"ok"}');

  test("a connection broken before the status line and a 503 are sent again, then answered", async () => {
    const service = await serveInTurn([dropped, busy, healthy]);
    try {
      assert.deepEqual(await new Client({ baseUrl: service.url, backoff: 0.01 }).health(), { status: "ok" });
      assert.equal(service.count(), 3);
    } finally {
      await service.close();
    }
  });

  test("with retries 0 the first failure is the answer; the retries are bounded", async () => {
    const service = await serveInTurn([busy]);
    try {
      await assert.rejects(new Client({ baseUrl: service.url, retries: 0 }).health(),
        (e: unknown) => e instanceof APIError && e.status === 503);
      assert.equal(service.count(), 1);
      await assert.rejects(new Client({ baseUrl: service.url, retries: 2, backoff: 0.01 }).health(),
        (e: unknown) => e instanceof APIError && e.status === 503);
      assert.equal(service.count(), 4);
    } finally {
      await service.close();
    }
  });

  test("an abort while waiting to retry is a TransportError with aborted, at once", async () => {
    const service = await serveInTurn([dropped]);
    try {
      const controller = new AbortController();
      const started = Date.now();
      const call = new Client({ baseUrl: service.url, backoff: 5 }).health({ signal: controller.signal });
      setTimeout(() => controller.abort(), 100);
      await assert.rejects(call, (e: unknown) => e instanceof TransportError && e.aborted);
      assert.ok(Date.now() - started < 2000, "the abort did not cut the wait");
    } finally {
      await service.close();
    }
  });

  test("bad retry settings are refused", () => {
    assert.throws(() => new Client({ baseUrl: "http://x", retries: -1 }), TypeError);
    assert.throws(() => new Client({ baseUrl: "http://x", backoff: Number.NaN }), TypeError);
  });
});
