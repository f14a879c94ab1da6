/**
 * Topology ids and the clip fields through the TypeScript client, against a REAL service.
 *
 * The id is checked against node's own SHA-256 of the int64 bytes (node:crypto, not the client's
 * Web Crypto code); what went over the wire is read by a recording fetch.
 */

import assert from "node:assert/strict";
import { createHash } from "node:crypto";
import { after, before, describe, test } from "node:test";

import { APIError, Client, type Frame, TOPOLOGY_HEADER, topologyId } from "../src/index.js";
import { type Service, startService } from "./support/server.js";
import { ARM, grid, SHEET } from "./support/shapes.js";

let service: Service;
const sent: Array<{ url: string; method: string; headers: Record<string, string>; body: Record<string, unknown> }> = [];
let client: Client;

before(async () => {
  service = await startService();
  const recording = (input: string, init?: RequestInit): Promise<Response> => {
    const body = typeof init?.body === "string" ? JSON.parse(init.body) as Record<string, unknown> : {};
    sent.push({ url: input, method: init?.method ?? "GET", headers: { ...(init?.headers as Record<string, string>) },
      body });
    return fetch(input, init);
  };
  client = new Client({ baseUrl: service.url, fetch: recording });
});

after(async () => {
  await service?.stop();
});

/** The oracle: sha256 of the faces as little-endian int64, row-major, by node:crypto. */
function sha(flat: ArrayLike<number>): string {
  const bytes = Buffer.alloc(8 * flat.length);
  Array.from(flat).forEach((index, i) => bytes.writeBigInt64LE(BigInt(index), 8 * i));
  return "sha256:" + createHash("sha256").update(bytes).digest("hex");
}

async function collect(stream: AsyncIterable<Frame>): Promise<Float32Array[]> {
  const out: Float32Array[] = [];
  for await (const frame of stream) out.push(frame.positions);
  return out;
}

describe("topology ids", () => {
  test("topologyId is the service's id, flat or nested", async () => {
    const mesh = grid(5, 4);
    const id = await topologyId(mesh.faces);
    assert.equal(id, sha(mesh.faces));
    const nested = Array.from({ length: mesh.faces.length / 3 }, (_, i) => Array.from(mesh.faces.slice(3 * i, 3 * i + 3)));
    assert.equal(await topologyId(nested as Array<[number, number, number]>), id);
    const stored = await client.putTopology(mesh.faces);
    assert.deepEqual(stored, { id, face_count: mesh.faces.length / 3 });
    assert.equal(sent.at(-1)!.headers[TOPOLOGY_HEADER], id);
  });

  test("a morph by topology gives the frames of the morph with faces, and sends the header", async () => {
    const mesh = grid(6, 5);
    const withFaces = await collect(client.morphMesh({ faces: mesh.faces, pose0: mesh.pose0, pose1: mesh.pose1, frames: 4 }));
    assert.equal(sent.at(-1)!.headers[TOPOLOGY_HEADER], sha(mesh.faces)); // computed from the faces
    assert.ok(Array.isArray(sent.at(-1)!.body["faces"]));
    const id = sha(mesh.faces); // the service kept the faces of that morph
    const byId = await collect(client.morphMesh({ pose0: mesh.pose0, pose1: mesh.pose1, topology: id, frames: 4 }));
    const last = sent.at(-1)!;
    assert.equal(last.body["faces"], undefined);
    assert.equal(last.body["topology"], id);
    assert.equal(last.headers[TOPOLOGY_HEADER], id);
    assert.deepEqual(byId, withFaces);
    const encoded = await client.encodeMesh({ topology: id, pose0: mesh.pose0 });
    assert.deepEqual(encoded, await client.encodeMesh({ faces: mesh.faces, pose0: mesh.pose0 }));
  });

  test("an unknown id is an APIError 404 that says to send the faces again", async () => {
    const unknown = "sha256:" + "cd".repeat(32);
    await assert.rejects(client.morphMesh({ pose0: SHEET.pose0, pose1: SHEET.pose1, topology: unknown, frames: 3 }).header,
      (e: unknown) => e instanceof APIError && e.status === 404 && e.type === "urn:shapespace:problem:unknown-topology"
        && e.detail.includes("send the faces again") && e.field === "topology");
    assert.throws(() => client.morphMesh({ pose0: SHEET.pose0, pose1: SHEET.pose1, frames: 3 } as never), TypeError);
  });
});

describe("clip fields", () => {
  test("timeline, interpolation and name reach the header and the glb", async () => {
    const times = [0, 0.1, 1];
    const stream = client.morphMesh({ ...SHEET, times, fps: 10, timeline: "times", interpolation: "LINEAR",
      name: "sheet-fold" });
    const header = await stream.header;
    await collect(stream);
    assert.equal(header.name, "sheet-fold");
    assert.equal(header.timeline, "times");
    assert.equal(header.interpolation, "LINEAR");
    header.key_times.forEach((seconds, i) => assert.ok(Math.abs(seconds - times[i]! * 2 / 10) < 1e-12));
    const plain = client.morphMesh({ ...SHEET, times, fps: 10 });
    const defaults = await plain.header;
    await collect(plain);
    assert.equal(defaults.name, "shapespace-morph");
    assert.equal(defaults.timeline, "uniform");
    assert.deepEqual(defaults.key_times, [0, 0.1, 0.2]);
    const glb = await client.morphSkeletonGlb({ ...ARM, frames: 3, interpolation: "STEP", name: "arm-swing" });
    const jsonLength = new DataView(glb).getUint32(12, true);
    const doc = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, jsonLength))) as
      { animations: Array<{ name: string; samplers: Array<{ interpolation: string }> }> };
    assert.equal(doc.animations[0]!.name, "arm-swing");
    assert.deepEqual(new Set(doc.animations[0]!.samplers.map((s) => s.interpolation)), new Set(["STEP"]));
  });
});
