/**
 * Wall time of a 10,000-vertex, 60-frame mesh morph through this client, NDJSON vs f32, against
 * a local service (spawned like the tests; or `SHAPESPACE_URL=http://host:port` to use a
 * running one). Prints time to the header, to the first frame, to the last frame, and the bytes
 * on the wire. `npm run bench` (options: BENCH_RUNS, BENCH_GRID=100x100, BENCH_FRAMES=60).
 */

import { Client, type FetchLike } from "../src/index.js";
import { startService } from "../test/support/server.js";
import { grid } from "../test/support/shapes.js";

const runs = Number(process.env["BENCH_RUNS"] ?? 5);
const [w, h] = (process.env["BENCH_GRID"] ?? "100x100").split("x").map(Number) as [number, number];
const frameCount = Number(process.env["BENCH_FRAMES"] ?? 60);

let wireBytes = 0;
/** fetch, counting the response bytes as they arrive. */
const countingFetch: FetchLike = async (input, init) => {
  const response = await fetch(input, init);
  if (response.body === null) return response;
  const counter = new TransformStream<Uint8Array, Uint8Array>({
    transform(chunk, controller) {
      wireBytes += chunk.length;
      controller.enqueue(chunk);
    },
  });
  return new Response(response.body.pipeThrough(counter), { status: response.status, headers: response.headers });
};

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)]!;
};

async function main(): Promise<void> {
  const external = process.env["SHAPESPACE_URL"];
  const service = external === undefined ? await startService() : undefined;
  const baseUrl = external ?? service!.url;
  const client = new Client({ baseUrl, fetch: countingFetch, apiKey: process.env["SHAPESPACE_API_KEY"] });
  const mesh = grid(w, h);
  const request = { faces: mesh.faces, pose0: mesh.pose0, pose1: mesh.pose1, frames: frameCount };
  console.log(`${mesh.vertices} vertices, ${mesh.faces.length / 3} faces, ${frameCount} frames, ${runs} runs each `
    + `(median; first run of each format is a warm-up and not counted), node ${process.version}`);
  try {
    // "auto" is the real morph (lsq on this grid); "linear" costs the service almost nothing, so its
    // times are mostly request upload, transfer and parsing in this client.
    for (const method of ["auto", "linear"]) for (const format of ["ndjson", "f32"] as const) {
      const header: number[] = [], first: number[] = [], total: number[] = [];
      let bytes = 0;
      for (let run = 0; run <= runs; run++) {
        wireBytes = 0;
        const start = performance.now();
        const stream = client.morphMesh({ ...request, method, format });
        await stream.header;
        const atHeader = performance.now();
        let atFirst = 0, frames = 0;
        for await (const frame of stream) {
          if (frames === 0) atFirst = performance.now();
          if (frame.positions.length !== mesh.vertices * 3) throw new Error("short frame");
          frames++;
        }
        const atEnd = performance.now();
        if (frames !== frameCount || !stream.completed) throw new Error(`${frames} frames`);
        if (run === 0) continue;
        header.push(atHeader - start);
        first.push(atFirst - start);
        total.push(atEnd - start);
        bytes = wireBytes;
      }
      console.log(`${method.padEnd(6)} ${format.padEnd(6)}  header ${median(header).toFixed(0).padStart(5)} ms   first frame `
        + `${median(first).toFixed(0).padStart(5)} ms   all ${frameCount} frames ${median(total).toFixed(0).padStart(5)} ms `
        + `(min ${Math.min(...total).toFixed(0)}, max ${Math.max(...total).toFixed(0)})   `
        + `${(bytes / 1e6).toFixed(1)} MB on the wire`);
    }
  } finally {
    await service?.stop();
  }
}

await main();
