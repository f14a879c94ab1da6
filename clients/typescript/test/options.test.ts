/**
 * Every mesh option of every method, through the TypeScript client, against a REAL service.
 *
 * `MESH_OPTIONS` must be the service's option registry (`shapespace.methods.OPTIONS`, read by
 * the same Python that runs the service) and the union of what `/v1/info` reports in
 * `method_options`, so an option added to the registry fails here until the client carries it.
 * Then each option is shown to reach the core: the service's frames with the option differ from
 * its frames without, and equal (as float32) the frames that `shapespace.MeshMorph` computes
 * with the same option in a Python process started by the test.
 */

import assert from "node:assert/strict";
import { execFile } from "node:child_process";
import { after, before, describe, test } from "node:test";
import { promisify } from "node:util";

import { APIError, Client, MESH_OPTIONS, type MeshMorphRequest, type MeshOptions } from "../src/index.js";
import { repoRoot, type Service, startService } from "./support/server.js";

type Shape = "sphere" | "octahedron";
interface Case {
  shape: Shape;
  method: string;
  options: MeshOptions;
}
interface Mesh {
  faces: Array<[number, number, number]>;
  pose0: Array<[number, number, number]>;
  pose1: Array<[number, number, number]>;
}
interface Core {
  registry: string[];
  shapes: Record<Shape, Mesh>;
  /** Per case (in CASES order): the core's frames (k, n, 3), or null when the core refused the mesh. */
  frames: Array<number[][][] | null>;
  refusals: Array<string | null>;
}

const FRAMES = 4;
/** (method, option, value): a value that changes the frames of that method on the sphere. */
const EFFECTS: Array<[string, keyof MeshOptions, number]> = [
  ["lsq", "iterations", 3],
  ["lsq", "first_edges", 4],
  ["averaging", "candidates", 1],
  ["averaging", "first_edges", 4],
];
const CASES: Case[] = [
  ...EFFECTS.flatMap(([method, name, value]): Case[] => [
    { shape: "sphere", method, options: {} },
    { shape: "sphere", method, options: { [name]: value } },
  ]),
  { shape: "octahedron", method: "exponential", options: {} },
  { shape: "octahedron", method: "exponential", options: { budget: 1 } },
];

/**
 * Run by the test's Python (PYTHON, as for the service) from the repository root: the shapes,
 * the option registry, and MeshMorph's frames for every case of argv[1].
 */
const CORE_SCRIPT = `
import json, sys
import numpy as np
import shapespace
from shapespace.errors import BudgetExceededError
from shapespace.methods import OPTIONS
from tests.shapes import icosphere

verts, faces = icosphere(1)
rng = np.random.default_rng(0)
sphere = (faces, verts, verts * [1.0, 1.3, 0.8] + rng.normal(scale=0.02, size=verts.shape))
octa = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64)
moved = octa.copy()
moved[4] = [0.3, 0.2, 0.4]
moved[0] = [1.2, 0.1, -0.3]
shapes = {"sphere": sphere,
          "octahedron": (np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5],
                                   [0, 3, 5]]), octa, moved)}
frames, refusals = [], []
for case in json.loads(sys.argv[1]):
    f, p0, p1 = shapes[case["shape"]]
    try:
        frames.append(shapespace.MeshMorph(f, p0, p1, method=case["method"], **case["options"])(
            np.linspace(0, 1, ${FRAMES})).tolist())
        refusals.append(None)
    except BudgetExceededError as error:
        frames.append(None)
        refusals.append(type(error).__name__)
print(json.dumps({"registry": list(OPTIONS), "frames": frames, "refusals": refusals,
                  "shapes": {k: {"faces": v[0].tolist(), "pose0": v[1].tolist(), "pose1": v[2].tolist()}
                             for k, v in shapes.items()}}))
`;

async function runCore(): Promise<Core> {
  const python = process.env["PYTHON"] ?? "python";
  const { stdout } = await promisify(execFile)(python, ["-c", CORE_SCRIPT, JSON.stringify(CASES)],
    { cwd: repoRoot(), maxBuffer: 64 * 1024 * 1024 });
  return JSON.parse(stdout) as Core;
}

let service: Service;
let client: Client;
let core: Core;

before(async () => {
  [service, core] = await Promise.all([startService(), runCore()]);
  client = new Client({ baseUrl: service.url });
});

after(async () => {
  await service?.stop();
  if (process.env["SHAPESPACE_TEST_LOG"] && service !== undefined) console.log(service.output());
});

function request(c: Case): MeshMorphRequest {
  return { ...core.shapes[c.shape], frames: FRAMES, method: c.method, format: "ndjson", ...c.options };
}

/** The service's frames of one case, flattened into one Float32Array (frame after frame). */
async function serviceFrames(c: Case): Promise<Float32Array> {
  const { header, frames } = await client.morphMesh(request(c)).collect();
  assert.equal(header.frames, FRAMES);
  const out = new Float32Array(frames.length * header.count * 3);
  frames.forEach((frame, i) => out.set(frame.positions, i * header.count * 3));
  return out;
}

/** The core's frames of case `index` as the float32 values a client receives. */
function coreFrames(index: number): Float32Array {
  const frames = core.frames[index];
  assert.ok(frames, `the core refused case ${JSON.stringify(CASES[index])}`);
  return Float32Array.from(frames.flat(2));
}

function caseIndex(shape: Shape, method: string, options: MeshOptions): number {
  const index = CASES.findIndex((c) => c.shape === shape && c.method === method
    && JSON.stringify(c.options) === JSON.stringify(options));
  assert.ok(index >= 0);
  return index;
}

function maxDiff(a: Float32Array, b: Float32Array): number {
  assert.equal(a.length, b.length);
  let most = 0;
  for (let i = 0; i < a.length; i++) most = Math.max(most, Math.abs(a[i]! - b[i]!));
  return most;
}

describe("one list of option names", () => {
  test("MESH_OPTIONS is the registry and the union of info().method_options", async () => {
    assert.equal(new Set(MESH_OPTIONS).size, MESH_OPTIONS.length);
    assert.deepEqual([...MESH_OPTIONS].sort(), [...core.registry].sort());
    const info = await client.info();
    assert.deepEqual(Object.keys(info.method_options).sort(), [...info.methods].sort());
    const reported = new Set(Object.values(info.method_options).flatMap((options) => Object.keys(options)));
    assert.deepEqual([...reported].sort(), [...MESH_OPTIONS].sort());
  });

  test("each option is sent only when given, as an integer, by morphMesh and download", async () => {
    const bodies: Array<Record<string, unknown>> = [];
    const recording = new Client({
      baseUrl: "http://recorder.invalid",
      fetch: async (_url, init) => {
        bodies.push(JSON.parse(String(init?.body)) as Record<string, unknown>);
        return new Response(JSON.stringify({ type: "about:blank", title: "Teapot", status: 418, detail: "recorded" }),
          { status: 418, headers: { "Content-Type": "application/problem+json" } });
      },
    });
    const sent = async (options: MeshOptions): Promise<Array<Record<string, unknown>>> => {
      bodies.length = 0;
      const base = { faces: [[0, 1, 2]] as Array<[number, number, number]>, pose0: [0, 0, 0, 1, 0, 0, 0, 1, 0],
        pose1: [0, 0, 0, 1, 0, 0, 0, 1, 1], frames: 2, ...options };
      await assert.rejects(recording.morphMesh(base).header, APIError);
      await assert.rejects(recording.download("mesh", base), APIError);
      assert.equal(bodies.length, 2);
      return bodies.map((body) => Object.fromEntries(MESH_OPTIONS.filter((n) => n in body).map((n) => [n, body[n]])));
    };
    assert.deepEqual(await sent({}), [{}, {}]);
    for (const [i, name] of MESH_OPTIONS.entries()) {
      assert.deepEqual(await sent({ [name]: i + 2 }), [{ [name]: i + 2 }, { [name]: i + 2 }]);
    }
    const all = Object.fromEntries(MESH_OPTIONS.map((n, i) => [n, i + 1])) as MeshOptions;
    assert.deepEqual(await sent(all), [all, all]);
    for (const bad of [2.5, "3", true, Number.NaN]) {
      assert.throws(() => recording.morphMesh({ ...core.shapes.octahedron, frames: 2, iterations: bad as number }),
        (e: unknown) => e instanceof TypeError && /iterations must be an integer/.test(e.message));
    }
  });
});

describe("each option reaches the core", () => {
  for (const [method, name, value] of EFFECTS) {
    test(`${method} with ${name}=${value}`, async () => {
      const plain = caseIndex("sphere", method, {});
      const chosen = caseIndex("sphere", method, { [name]: value });
      const [byDefault, withOption] = await Promise.all([serviceFrames(CASES[plain]!), serviceFrames(CASES[chosen]!)]);
      assert.deepEqual(byDefault, coreFrames(plain));
      assert.deepEqual(withOption, coreFrames(chosen));
      assert.ok(maxDiff(byDefault, withOption) > 1e-4, `${name}=${value} did not change method ${method}`);
    });
  }

  test("exponential with budget=1 is a 422 on field method; without, the core's frames", async () => {
    const plain = caseIndex("octahedron", "exponential", {});
    const tight = caseIndex("octahedron", "exponential", { budget: 1 });
    assert.deepEqual(await serviceFrames(CASES[plain]!), coreFrames(plain));
    assert.equal(core.refusals[tight], "BudgetExceededError");
    await assert.rejects(client.morphMesh(request(CASES[tight]!)).header, (e: unknown) => {
      assert.ok(e instanceof APIError);
      assert.equal(e.status, 422);
      assert.equal(e.field, "method");
      assert.equal(e.type, "urn:shapespace:problem:budget-exceeded");
      assert.match(e.detail, /more than 1 candidate coordinates/);
      return true;
    });
  });

  test("an option out of its range is a 422 naming it", async () => {
    const info = await client.info();
    const ranges = new Map<string, { minimum: number; maximum: number }>();
    for (const options of Object.values(info.method_options)) {
      for (const [name, option] of Object.entries(options)) ranges.set(name, option);
    }
    for (const name of MESH_OPTIONS) {
      const range = ranges.get(name);
      assert.ok(range, name);
      for (const value of [range.minimum - 1, range.maximum + 1]) {
        await assert.rejects(client.morphMesh({ ...core.shapes.octahedron, frames: 2, [name]: value }).header,
          (e: unknown) => e instanceof APIError && e.status === 422 && e.field === name, `${name}=${value}`);
      }
    }
  });

  test("an option the method does not read is a 422 naming the method, never ignored", async () => {
    const info = await client.info();
    for (const [method, options] of Object.entries(info.method_options)) {
      for (const name of MESH_OPTIONS.filter((n) => !(n in options))) {
        const body = { ...core.shapes.octahedron, frames: 2, method, [name]: 2 };
        for (const answer of [() => client.morphMesh(body).header, () => client.download("mesh", body)]) {
          await assert.rejects(answer, (e: unknown) => e instanceof APIError && e.status === 422 && e.field === name
            && e.detail.includes(`${name} is not read by method '${method}'`), `${method} with ${name}`);
        }
      }
    }
  });
});
