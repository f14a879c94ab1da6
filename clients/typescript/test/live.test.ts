/**
 * The client against a REAL shapespace service: uvicorn spawned from the repository root on a
 * free loopback port (with an API key configured), killed at the end.
 */

import assert from "node:assert/strict";
import { after, before, describe, test } from "node:test";

import { APIError, Client, type Frame, ShapespaceError, StreamError, TransportError } from "../src/index.js";
import { type Service, startService } from "./support/server.js";
import { ARM, boneLengths, grid, maxDiff, SHEET } from "./support/shapes.js";
import { rechunkingFetch } from "./support/wire.js";

const API_KEY = "ts-client-test-key";
let service: Service;
let client: Client;

before(async () => {
  service = await startService({ SHAPESPACE_API_KEYS: API_KEY });
  client = new Client({ baseUrl: service.url, apiKey: API_KEY });
});

after(async () => {
  await service?.stop();
  // SHAPESPACE_TEST_LOG=1 shows what the service printed (warnings and errors; uvicorn runs at log level warning).
  if (process.env["SHAPESPACE_TEST_LOG"] && service !== undefined) console.log(service.output());
});

const sleep = (ms: number): Promise<void> => new Promise((ok) => setTimeout(ok, ms));

/** The three edge lengths of every face of a frame (flat positions) */
function edgeLengths(positions: Float32Array, faces: ReadonlyArray<readonly number[]>): number[] {
  const out: number[] = [];
  for (const [a, b, c] of faces as Array<[number, number, number]>) {
    for (const [i, j] of [[a, b], [b, c], [c, a]] as const) {
      out.push(Math.hypot(positions[3 * i]! - positions[3 * j]!, positions[3 * i + 1]! - positions[3 * j + 1]!,
        positions[3 * i + 2]! - positions[3 * j + 2]!));
    }
  }
  return out;
}

describe("service", () => {
  test("health and info", async () => {
    assert.deepEqual(await client.health(), { status: "ok" });
    const info = await client.info();
    assert.equal(info.name, "shapespace");
    assert.ok(info.methods.includes("lsq") && info.methods.includes("polygon"));
    assert.equal(info.formats["f32"], "application/octet-stream");
  });

  test("a missing API key is an APIError 401", async () => {
    const anonymous = new Client({ baseUrl: service.url });
    await assert.rejects(anonymous.morphMesh({ ...SHEET, frames: 3 }).header,
      (e: unknown) => e instanceof APIError && e.status === 401 && e.type === "urn:shapespace:problem:unauthorized");
  });
});

describe("mesh morph", () => {
  test("a small mesh over NDJSON (the default below 5,000 vertices)", async () => {
    const stream = client.morphMesh({ ...SHEET, frames: 5, method: "polygon" });
    assert.equal(stream.format, "ndjson");
    const header = await stream.header;
    assert.equal(header.kind, "mesh");
    assert.equal(header.method, "polygon");
    assert.equal(header.count, 4);
    assert.equal(header.frames, 5);
    assert.deepEqual(header.times, [0, 0.25, 0.5, 0.75, 1]);
    assert.deepEqual(header.faces, SHEET.faces);
    const frames: Frame[] = [];
    for await (const frame of stream) frames.push(frame);
    assert.ok(stream.completed);
    assert.deepEqual(frames.map((f) => f.index), [0, 1, 2, 3, 4]);
    assert.deepEqual(frames.map((f) => f.t), [0, 0.25, 0.5, 0.75, 1]);
    for (const frame of frames) {
      assert.ok(frame.positions instanceof Float32Array);
      assert.equal(frame.positions.length, 12);
    }
    assert.ok(maxDiff(frames[0]!.positions, SHEET.pose0) < 1e-6);
    assert.ok(maxDiff(frames[4]!.positions, SHEET.pose1) < 1e-6);
    // Shape space interpolates every edge length linearly (exactly, for the polygon method).
    const l0 = edgeLengths(frames[0]!.positions, SHEET.faces), l1 = edgeLengths(frames[4]!.positions, SHEET.faces);
    for (const { t, positions } of frames) {
      edgeLengths(positions, SHEET.faces).forEach((length, i) =>
        assert.ok(Math.abs(length - ((1 - t) * l0[i]! + t * l1[i]!)) < 1e-6, `edge ${i} at t=${t}: ${length}`));
    }
  });

  test("the same small mesh over f32, from flat typed arrays, matches NDJSON", async () => {
    const request = {
      faces: Uint32Array.from(SHEET.faces.flat()),
      pose0: Float32Array.from(SHEET.pose0.flat()),
      pose1: Float64Array.from(SHEET.pose1.flat()),
      times: [0, 0.3, 0.3, 1],
      method: "polygon",
    };
    const f32 = await client.morphMesh({ ...request, format: "f32" }).collect();
    const ndjson = await client.morphMesh({ ...request, format: "ndjson" }).collect();
    assert.deepEqual(f32.header, ndjson.header);
    assert.equal(f32.frames.length, 4);
    assert.deepEqual(f32.frames.map((f) => f.t), [0, 0.3, 0.3, 1]);
    f32.frames.forEach((frame, i) => assert.deepEqual(frame.positions, ndjson.frames[i]!.positions));
  });

  test("a 6,000-vertex grid goes over f32 by default and matches NDJSON, through odd-sized chunks", async () => {
    const mesh = grid(100, 60);
    assert.equal(mesh.vertices, 6000);
    const request = { faces: mesh.faces, pose0: mesh.pose0, pose1: mesh.pose1, frames: 6 };
    // The body re-cut into chunks of 1..4093 bytes: records, the t field and the floats straddle chunks.
    const chunked = new Client({ baseUrl: service.url, apiKey: API_KEY, fetch: rechunkingFetch(4093) });
    const stream = chunked.morphMesh(request);
    assert.equal(stream.format, "f32");
    const f32 = await stream.collect();
    assert.equal(f32.header.count, 6000);
    assert.equal(f32.header.method, "lsq");
    assert.equal(f32.frames.length, 6);
    f32.frames.forEach((frame, i) => {
      assert.equal(frame.index, i);
      assert.equal(frame.t, f32.header.times[i]);
      assert.ok(Math.abs(frame.t - i / 5) < 1e-12);
      assert.equal(frame.positions.length, 18_000);
    });
    assert.ok(maxDiff(f32.frames[0]!.positions, mesh.pose0) < 1e-6);
    assert.ok(maxDiff(f32.frames[5]!.positions, mesh.pose1) < 1e-6);
    // The plain f32 stream (the runtime's own chunking) and NDJSON give the same float32 frames.
    const plain = await client.morphMesh({ ...request, format: "f32" }).collect();
    const ndjson = await client.morphMesh({ ...request, format: "ndjson" }).collect();
    f32.frames.forEach((frame, i) => {
      assert.deepEqual(frame.positions, plain.frames[i]!.positions);
      assert.deepEqual(frame.positions, ndjson.frames[i]!.positions);
    });
  });

  test("GLB download: magic, version and length", async () => {
    const glb = await client.morphMeshGlb({ ...SHEET, frames: 4, fps: 24 });
    assert.ok(glb instanceof ArrayBuffer);
    const view = new DataView(glb);
    assert.equal(new TextDecoder().decode(new Uint8Array(glb, 0, 4)), "glTF");
    assert.equal(view.getUint32(4, true), 2);
    assert.equal(view.getUint32(8, true), glb.byteLength);
    const jsonLength = view.getUint32(12, true);
    assert.equal(view.getUint32(16, true), 0x4e4f534a); // "JSON"
    const doc = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, jsonLength))) as
      { meshes: Array<{ primitives: Array<{ targets: unknown[] }> }> };
    assert.equal(doc.meshes[0]!.primitives[0]!.targets.length, 4);
  });

  test("glTF (JSON) download of a skeleton", async () => {
    const gltf = await client.download("skeleton", { ...ARM, frames: 3, format: "gltf" });
    const doc = JSON.parse(new TextDecoder().decode(gltf)) as { asset: { version: string }; skins: unknown[] };
    assert.equal(doc.asset.version, "2.0");
    assert.equal(doc.skins.length, 1);
  });
});

describe("skeleton morph", () => {
  test("NDJSON frames: bone lengths interpolated linearly", async () => {
    const stream = client.morphSkeleton({ ...ARM, names: ["hips", "spine", "head", "arm"], frames: 9 });
    assert.equal(stream.format, "ndjson");
    const { header, frames } = await stream.collect();
    assert.equal(header.kind, "skeleton");
    assert.deepEqual(header.parents, ARM.parents);
    assert.deepEqual(header.names, ["hips", "spine", "head", "arm"]);
    assert.equal(frames.length, 9);
    assert.ok(maxDiff(frames[0]!.positions, ARM.pose0) < 1e-6);
    assert.ok(maxDiff(frames[8]!.positions, ARM.pose1) < 1e-6);
    // Bone lengths are interpolated linearly in shape space.
    const l0 = boneLengths(frames[0]!.positions, ARM.parents), l1 = boneLengths(frames[8]!.positions, ARM.parents);
    for (const { t, positions, orientations } of frames) {
      assert.equal(orientations, undefined);
      boneLengths(positions, ARM.parents).forEach((length, i) =>
        assert.ok(Math.abs(length - ((1 - t) * l0[i]! + t * l1[i]!)) < 1e-6, `bone ${i} at t=${t}: ${length}`));
    }
  });

  test("named joints over f32 with explicit times", async () => {
    const joints = [{ name: "hips", parent: null }, { name: "spine", parent: "hips" },
      { name: "head", parent: "spine" }, { name: "arm", parent: "spine" }];
    const f32 = await client.morphSkeleton({ joints, pose0: ARM.pose0, pose1: ARM.pose1, times: [1, 0.5, 0],
      format: "f32" }).collect();
    assert.equal(f32.header.kind, "skeleton");
    assert.deepEqual(f32.frames.map((f) => f.t), [1, 0.5, 0]);
    assert.ok(maxDiff(f32.frames[0]!.positions, ARM.pose1) < 1e-6);
  });

  test("encodeSkeleton and encodeMesh", async () => {
    const skeleton = await client.encodeSkeleton({ parents: [-1, 0, 1], pose0: [[0, 0, 0], [0, 1, 0], [0, 2, 0]],
      pose1: [[0, 0, 0], [0, 1, 0], [1, 1, 0]] });
    assert.equal(skeleton.kind, "skeleton");
    assert.deepEqual(skeleton.bones, [1, 2]);
    assert.deepEqual(skeleton.point0.lengths, [1, 1]);
    assert.ok(skeleton.alignment !== null);
    const mesh = await client.encodeMesh({ faces: SHEET.faces, pose0: SHEET.pose0 });
    assert.equal(mesh.kind, "mesh");
    assert.equal(mesh.edges.length, 5);
    assert.equal(mesh.point1, null);
  });
});

describe("errors", () => {
  test("a face index past the vertices: APIError 422 with field 'faces'", async () => {
    const stream = client.morphMesh({ faces: [[0, 1, 2], [0, 2, 9]], pose0: SHEET.pose0, pose1: SHEET.pose1,
      frames: 3 });
    const error = await stream.header.then(() => undefined, (e: unknown) => e);
    assert.ok(error instanceof APIError, String(error));
    assert.ok(error instanceof ShapespaceError);
    assert.equal(error.status, 422);
    assert.equal(error.field, "faces");
    assert.equal(error.type, "urn:shapespace:problem:index-out-of-range");
    assert.equal(error.problem?.status, 422);
    assert.ok(error.detail.length > 0);
    // The iteration throws the same error.
    await assert.rejects(async () => {
      for await (const _ of stream) assert.fail("no frame expected");
    }, (e: unknown) => e === error);
  });

  test("a request field out of range: frames = 1", async () => {
    await assert.rejects(client.morphSkeleton({ ...ARM, frames: 1 }).collect(),
      (e: unknown) => e instanceof APIError && e.status === 422 && e.field === "frames"
        && e.type === "urn:shapespace:problem:invalid-request");
  });

  test("an encode error: pose sizes differ", async () => {
    await assert.rejects(client.encodeMesh({ faces: SHEET.faces, pose0: SHEET.pose0, pose1: SHEET.pose1.slice(0, 3) }),
      (e: unknown) => e instanceof APIError && e.status === 422 && e.field === "pose1");
  });
});

describe("cancellation", () => {
  const big = grid(100, 60);
  const long = { faces: big.faces, pose0: big.pose0, pose1: big.pose1, frames: 2000 };

  async function waitForStats(check: (s: Awaited<ReturnType<Client["stats"]>>) => boolean): Promise<void> {
    for (let i = 0; i < 100; i++) {
      if (check(await client.stats())) return;
      await sleep(100);
    }
    assert.fail(`stats never matched: ${JSON.stringify(await client.stats())}`);
  }

  test("AbortController mid-stream: the iteration throws TransportError(aborted) and the service stops", async () => {
    const before = await client.stats();
    const controller = new AbortController();
    const stream = client.morphMesh(long, { signal: controller.signal });
    let received = 0;
    const error = await (async () => {
      try {
        for await (const frame of stream) {
          assert.equal(frame.index, received);
          received++;
          if (received === 3) controller.abort(new Error("user cancelled"));
        }
      } catch (e) {
        return e;
      }
      return undefined;
    })();
    assert.equal(received, 3);
    assert.ok(error instanceof TransportError, String(error));
    assert.ok(error.aborted);
    assert.equal((error.cause as Error).message, "user cancelled");
    assert.ok(stream.signal.aborted);
    assert.equal(stream.completed, false);
    await waitForStats((s) => s.streams_disconnected > before.streams_disconnected);
    const decoded = (await client.stats()).frames_decoded - before.frames_decoded;
    // Measured: 4 frames decoded in total (5 at most with the machine's two cores busy), i.e. one
    // frame ahead of the 3 received; 12 is three times that, far below the 2,000 asked for.
    assert.ok(decoded >= received && decoded <= 12, `the service decoded ${decoded} frames for ${received} received`);
    await sleep(500);
    assert.equal((await client.stats()).frames_decoded - before.frames_decoded, decoded, "decoding went on after the abort");
  });

  test("break out of for-await cancels the request", async () => {
    const before = await client.stats();
    const stream = client.morphMesh({ ...long, format: "ndjson" });
    for await (const frame of stream) {
      if (frame.index === 1) break;
    }
    assert.ok(stream.signal.aborted);
    await waitForStats((s) => s.streams_disconnected > before.streams_disconnected);
    const decoded = (await client.stats()).frames_decoded - before.frames_decoded;
    // Measured: 3-4 frames decoded for the 2 read; 12 is three times that.
    assert.ok(decoded >= 2 && decoded <= 12, `the service decoded ${decoded} frames for 2 read`);
  });

  test("an already aborted signal rejects the header without a frame", async () => {
    const stream = client.morphMesh({ ...SHEET, frames: 3 }, { signal: AbortSignal.abort() });
    await assert.rejects(stream.header, (e: unknown) => e instanceof TransportError && e.aborted);
    await assert.rejects(stream.collect(), (e: unknown) => e instanceof TransportError && e.aborted);
  });

  test("stream.abort() while waiting for the next frame", async () => {
    const stream = client.morphMesh(long);
    await stream.header;
    const iterator = stream[Symbol.asyncIterator]();
    await iterator.next();
    setTimeout(() => stream.abort(), 10);
    await assert.rejects((async () => {
      for (;;) if ((await iterator.next()).done) break;
    })(), (e: unknown) => e instanceof TransportError && e.aborted);
  });

  test("aborting a GLB download", async () => {
    const controller = new AbortController();
    const pending = client.morphMeshGlb({ ...long, frames: 400 }, { signal: controller.signal });
    setTimeout(() => controller.abort(), 50);
    await assert.rejects(pending, (e: unknown) => e instanceof TransportError && e.aborted);
  });

  test("a StreamError is not raised for a complete stream", async () => {
    const { frames } = await client.morphMesh({ ...SHEET, frames: 2 }).collect().catch((e: unknown) => {
      assert.ok(!(e instanceof StreamError));
      throw e;
    });
    assert.equal(frames.length, 2);
  });
});

/** A 7 x 5 sheet over [0, 1]^2 with the part beyond x = hinge turned by `angle` about the line x = hinge. */
function foldedSheet(hinge: number, angle: number): { faces: Array<[number, number, number]>; pose: Array<[number, number, number]> } {
  const pose: Array<[number, number, number]> = [];
  for (let i = 0; i <= 6; i++) {
    for (let j = 0; j <= 4; j++) {
      const x = i / 6, y = j / 4, dx = x - hinge;
      pose.push(dx > 1e-12 ? [hinge + dx * Math.cos(angle), y, dx * Math.sin(angle)] : [x, y, 0]);
    }
  }
  const faces: Array<[number, number, number]> = [];
  for (let i = 0; i < 6; i++) {
    for (let j = 0; j < 4; j++) {
      const a = i * 5 + j, b = a + 5, c = b + 1, d = a + 1;
      faces.push([a, b, c], [a, c, d]);
    }
  }
  return { faces, pose };
}

describe("intersections", () => {
  const { faces, pose: pose0 } = foldedSheet(0.4, 3.35);
  const pose1 = foldedSheet(0.4, 1.2).pose;
  const times = [0, 1 / 6, 2 / 6, 0.5, 4 / 6, 5 / 6, 1];

  test("every frame carries its report and the stream the summary", async () => {
    const stream = client.morphMesh({ faces, pose0, pose1, times, intersections: true, method: "lsq" });
    const reports = [];
    for await (const frame of stream) reports.push(frame.report!);
    assert.equal(stream.format, "ndjson");
    const added = reports.map((r) => r.new_intersections);
    assert.ok(Math.max(...added) > 0, "lsq folds the sheet through itself between these poses");
    for (const report of reports) {
      assert.equal(report.new_pairs.length, report.new_intersections);
      assert.ok(report.new_intersections <= report.intersections);
      for (const [f, g] of report.new_pairs) {
        assert.ok(f < g && !faces[f]!.some((v) => faces[g]!.includes(v)), "pairs share no vertex, lower first");
      }
    }
    assert.deepEqual([added[0], added[added.length - 1]], [0, 0]);
    const most = Math.max(...added);
    assert.deepEqual(stream.intersections, {
      ends: [reports[0]!.intersections, reports[reports.length - 1]!.intersections],
      frames_with_new: added.filter((k) => k > 0).length, most_new: most, frame_most_new: added.indexOf(most),
    });
  });

  test("without it frames have no report; f32 cannot carry one (422 naming the field)", async () => {
    const { frames } = await client.morphMesh({ faces, pose0, pose1, times }).collect();
    assert.ok(frames.every((frame) => frame.report === undefined));
    await assert.rejects(client.morphMesh({ faces, pose0, pose1, times, intersections: true, format: "f32" }).header,
      (e: unknown) => e instanceof APIError && e.status === 422 && e.field === "intersections");
  });
});
