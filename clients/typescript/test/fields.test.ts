/**
 * A request field the client does not know is a TypeError naming it, before anything is sent
 * (as the Python client's TypeError and the service's 422 do); the fields it knows reach the wire.
 */

import assert from "node:assert/strict";
import { describe, test } from "node:test";

import { Client } from "../src/index.js";

const SHEET = { faces: [[0, 1, 2]] as Array<[number, number, number]>, pose0: [0, 0, 0, 1, 0, 0, 0, 1, 0],
  pose1: [0, 0, 0, 1, 0, 0, 0, 1, 1] };
const CHAIN = { parents: [-1, 0], pose0: [0, 0, 0, 1, 0, 0], pose1: [0, 0, 0, 0, 1, 0] };

/** A client whose fetch records each body and answers 200 with an empty NDJSON stream. */
function recorder(): { client: Client; bodies: Array<Record<string, unknown>> } {
  const bodies: Array<Record<string, unknown>> = [];
  const client = new Client({
    baseUrl: "http://recorder.invalid",
    fetch: async (_url, init) => {
      bodies.push(JSON.parse(String(init?.body)) as Record<string, unknown>);
      return new Response("{}", { status: 200, headers: { "Content-Type": "application/json" } });
    },
  });
  return { client, bodies };
}

const refused = (name: string) => (e: unknown): boolean =>
  e instanceof TypeError && e.message.includes(`has no field "${name}"`);

describe("unknown request fields", () => {
  test("frame for frames is refused by every morph and download, before a request", async () => {
    const { client, bodies } = recorder();
    const mesh = { ...SHEET, frame: 3 } as never;
    const skeleton = { ...CHAIN, frame: 3 } as never;
    assert.throws(() => client.morphMesh(mesh), refused("frame"));
    assert.throws(() => client.morphSkeleton(skeleton), refused("frame"));
    await assert.rejects(client.download("mesh", mesh), refused("frame"));
    await assert.rejects(client.download("skeleton", skeleton), refused("frame"));
    await assert.rejects(client.morphMeshGlb(mesh), refused("frame"));
    assert.equal(bodies.length, 0);
  });

  test("encodes refuse them too; a misspelt option is named", async () => {
    const { client } = recorder();
    await assert.rejects(client.encodeMesh({ ...SHEET, method: "lsq" } as never), refused("method"));
    assert.throws(() => client.encodeSkeleton({ ...CHAIN, frames: 3 } as never), refused("frames"));
    assert.throws(() => client.morphMesh({ ...SHEET, frames: 2, candidate: 8 } as never), refused("candidate"));
  });

  test("every known field is sent, and one left undefined is not a refusal", async () => {
    const { client, bodies } = recorder();
    const known = { ...SHEET, frames: 2, method: "lsq", align: false, weld: false, iterations: 1, first_edges: 2,
      fps: 24, timeline: "uniform", interpolation: "LINEAR", name: "clip", topology: undefined } as const;
    await client.download("mesh", known);
    await client.encodeSkeleton({ ...CHAIN, names: ["a", "b"], align: true });
    assert.deepEqual(Object.keys(bodies[0]!).sort(), ["align", "faces", "first_edges", "format", "fps", "frames",
      "interpolation", "iterations", "method", "name", "pose0", "pose1", "timeline", "weld"]);
    assert.deepEqual(Object.keys(bodies[1]!).sort(), ["align", "names", "parents", "pose0", "pose1"]);
  });
});
