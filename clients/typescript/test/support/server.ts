/**
 * A real shapespace service for the tests and the benchmark: `python -m uvicorn app.main:app`
 * spawned from the repository root on a free loopback port, waited for on /healthz, killed at
 * the end. `PYTHON` overrides the interpreter (default `python`).
 */

import { type ChildProcess, spawn } from "node:child_process";
import { existsSync } from "node:fs";
import { createServer } from "node:net";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

export interface Service {
  url: string;
  port: number;
  stop(): Promise<void>;
  /** What the process printed so far (for failure messages). */
  output(): string;
}

/** The repository root: the nearest parent holding app/main.py and pyproject.toml. */
export function repoRoot(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  for (;;) {
    if (existsSync(join(dir, "app", "main.py")) && existsSync(join(dir, "pyproject.toml"))) return dir;
    const parent = resolve(dir, "..");
    if (parent === dir) throw new Error("cannot find the repository root (app/main.py) above " + fileURLToPath(import.meta.url));
    dir = parent;
  }
}

export function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const server = createServer();
    server.unref();
    server.on("error", fail);
    server.listen(0, "127.0.0.1", () => {
      const address = server.address();
      const port = typeof address === "object" && address !== null ? address.port : 0;
      server.close(() => ok(port));
    });
  });
}

const sleep = (ms: number): Promise<void> => new Promise((ok) => setTimeout(ok, ms));

function exited(child: ChildProcess): Promise<void> {
  return new Promise((ok) => {
    if (child.exitCode !== null || child.signalCode !== null) ok();
    else child.once("exit", () => ok());
  });
}

export async function startService(env: Record<string, string> = {}, timeoutMs = 60_000): Promise<Service> {
  const port = await freePort();
  const python = process.env["PYTHON"] ?? "python";
  const child = spawn(python, ["-m", "uvicorn", "app.main:app", "--host", "127.0.0.1", "--port", String(port),
    "--log-level", "warning"], {
    cwd: repoRoot(),
    env: { ...process.env, ...env },
    stdio: ["ignore", "pipe", "pipe"],
  });
  let log = "";
  const keep = (data: Buffer): void => {
    log = (log + data.toString()).slice(-20_000);
  };
  child.stdout?.on("data", keep);
  child.stderr?.on("data", keep);
  let spawnError: Error | undefined;
  child.on("error", (error) => {
    spawnError = error;
  });
  const url = `http://127.0.0.1:${port}`;
  const stop = async (): Promise<void> => {
    if (child.exitCode !== null || child.signalCode !== null) return;
    child.kill("SIGTERM");
    const killer = setTimeout(() => child.kill("SIGKILL"), 5_000);
    await exited(child);
    clearTimeout(killer);
  };
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    if (spawnError !== undefined) throw new Error(`cannot start ${python}: ${spawnError.message}`);
    if (child.exitCode !== null) throw new Error(`uvicorn exited with ${child.exitCode}:\n${log}`);
    try {
      const response = await fetch(`${url}/healthz`, { signal: AbortSignal.timeout(2_000) });
      if (response.ok) {
        await response.arrayBuffer();
        break;
      }
    } catch {
      // not up yet
    }
    if (Date.now() > deadline) {
      await stop();
      throw new Error(`uvicorn did not answer /healthz within ${timeoutMs} ms:\n${log}`);
    }
    await sleep(100);
  }
  return { url, port, stop, output: () => log };
}
