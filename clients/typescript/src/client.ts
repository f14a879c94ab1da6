/**
 * {@link Client}: the shapespace HTTP API over `fetch`. No runtime dependencies; works in
 * browsers (web editors) and in node >= 18 (pipelines) alike.
 */

import { APIError, type Problem, ShapespaceError, TransportError } from "./errors.js";
import { MorphStream } from "./stream.js";
import type {
  CallOptions,
  DocumentFormat,
  Faces,
  Health,
  Info,
  MeshDocumentRequest,
  MeshEncodeRequest,
  MeshEncoding,
  MeshHeader,
  MeshMorphRequest,
  MeshOptions,
  Points,
  SkeletonDocumentRequest,
  SkeletonEncodeRequest,
  SkeletonEncoding,
  SkeletonHeader,
  SkeletonMorphRequest,
  Stats,
  StreamFormat,
  TopologyStored,
} from "./types.js";

/** A `fetch` implementation (the global one by default). */
export type FetchLike = (input: string, init?: RequestInit) => Promise<Response>;

export interface ClientOptions {
  /** The service root, e.g. "http://localhost:8000" ("" or "/api" for the page's own origin in a browser). */
  baseUrl: string;
  /** Sent as `X-API-Key` when the service has API keys configured. */
  apiKey?: string;
  /** A fetch to use instead of the global one (a test double, a proxy-aware fetch, ...). */
  fetch?: FetchLike;
  /** Extra headers sent with every request. */
  headers?: Record<string, string>;
  /**
   * Further attempts (default 3) after a connection that failed or broke before the answer's status
   * line (a worker that died with the request) or a 503, waiting `backoff * 2 ** attempt` seconds
   * (default 0.25) capped at `maxBackoff` (default 10), or a 503's Retry-After up to the same cap. A
   * morph is a pure function of its request (and storing faces is by their content), so sending it
   * again is safe; a stream is retried only before its first byte. As the Python client does.
   */
  retries?: number;
  backoff?: number;
  maxBackoff?: number;
}

/** Meshes with more vertices than this go over f32 by default; smaller ones (and skeletons) over NDJSON. */
export const F32_THRESHOLD = 5000;

export const MEDIA_TYPES = {
  ndjson: "application/x-ndjson",
  f32: "application/octet-stream",
  glb: "model/gltf-binary",
  gltf: "model/gltf+json",
  json: "application/json",
} as const;

/**
 * The names of the mesh options ({@link MeshOptions}), as the service names them in its request
 * bodies and in `info().method_options`. The one list of them in this client: the request
 * builders send exactly these, and the compiler checks it against {@link MeshOptions}.
 */
export const MESH_OPTIONS = ["candidates", "budget", "iterations", "first_edges"] as const;

/** true only when A and B are the same union (so MESH_OPTIONS and MeshOptions cannot drift apart). */
type SameKeys<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
const meshOptionsComplete: SameKeys<(typeof MESH_OPTIONS)[number], keyof MeshOptions> = true;
void meshOptionsComplete;

/**
 * Sent with every mesh request whose topology id the client knows (given as `topology`, or
 * computed from the faces where Web Crypto is available): a load balancer may route by it so that
 * repeat requests of one mesh reach a worker that has its faces and its precomputation
 * (deploy/k8s/ingress.yaml hashes on it).
 */
export const TOPOLOGY_HEADER = "X-Shapespace-Topology";

/**
 * The service's content address of faces: "sha256:" and the hex SHA-256 of the indices as
 * little-endian int64, row-major (m, 3). The same id on every replica; needs Web Crypto
 * (`crypto.subtle`: node >= 19, or a browser page in a secure context).
 */
export async function topologyId(value: Faces): Promise<string> {
  const subtle = globalThis.crypto?.subtle;
  if (subtle === undefined) {
    throw new ShapespaceError("topologyId needs Web Crypto (crypto.subtle): node >= 19, or a secure browser context");
  }
  const rows = faces(value) as ArrayLike<ArrayLike<unknown>>;
  const bytes = new DataView(new ArrayBuffer(24 * rows.length));
  for (let i = 0; i < rows.length; i++) {
    const row = rows[i]!;
    if (row.length !== 3) throw new TypeError(`faces[${i}] must have 3 indices, got ${row.length}`);
    for (let j = 0; j < 3; j++) {
      const index = row[j];
      if (typeof index !== "number" || !Number.isInteger(index) || index < 0 || index > 0xffffffff) {
        throw new TypeError(`faces[${i}][${j}] must be a non-negative integer index, got ${String(index)}`);
      }
      bytes.setUint32(8 * (3 * i + j), index, true); // low word; the high word stays 0
    }
  }
  const digest = new Uint8Array(await subtle.digest("SHA-256", bytes.buffer));
  return "sha256:" + Array.from(digest, (b) => b.toString(16).padStart(2, "0")).join("");
}

/** The id to send in TOPOLOGY_HEADER: the request's `topology`, else computed from its faces when possible. */
async function knownTopology(request: { faces?: Faces | undefined; topology?: string | undefined }
): Promise<string | undefined> {
  if (request.topology !== undefined) return request.topology;
  if (request.faces === undefined || globalThis.crypto?.subtle === undefined) return undefined;
  return topologyId(request.faces);
}

function topologyHeaders(id: string | undefined): Record<string, string> {
  return id === undefined ? {} : { [TOPOLOGY_HEADER]: id };
}

/** The faces fields of a mesh body: `faces`, `topology` or both; TypeError when neither. */
function meshFaces(request: { faces?: Faces | undefined; topology?: string | undefined }): object {
  if (request.faces === undefined && request.topology === undefined) {
    throw new TypeError("give faces (triangles) or topology (the id of faces stored before)");
  }
  return { faces: request.faces === undefined ? undefined : faces(request.faces), topology: request.topology };
}

type Kind = "mesh" | "skeleton";
const MORPH_PATHS: Record<Kind, string> = { mesh: "/v1/meshes/morph", skeleton: "/v1/skeletons/morph" };

export class Client {
  readonly baseUrl: string;
  private readonly apiKey: string | undefined;
  private readonly fetchImpl: FetchLike;
  private readonly headers: Record<string, string>;
  private readonly retries: number;
  private readonly backoff: number;
  private readonly maxBackoff: number;

  constructor(options: ClientOptions) {
    if (typeof options?.baseUrl !== "string") throw new TypeError("Client: baseUrl is required");
    this.retries = options.retries ?? 3;
    this.backoff = options.backoff ?? 0.25;
    this.maxBackoff = options.maxBackoff ?? 10;
    for (const [name, value] of [["retries", this.retries], ["backoff", this.backoff], ["maxBackoff", this.maxBackoff]] as const) {
      if (!Number.isFinite(value) || value < 0) throw new TypeError(`Client: ${name} must be a number >= 0`);
    }
    this.baseUrl = options.baseUrl.replace(/\/+$/, "");
    this.apiKey = options.apiKey;
    this.headers = { ...options.headers };
    if (options.fetch !== undefined) {
      this.fetchImpl = options.fetch;
    } else if (typeof globalThis.fetch === "function") {
      // Bound: a browser's fetch called as a method of another object throws "Illegal invocation".
      this.fetchImpl = globalThis.fetch.bind(globalThis);
    } else {
      throw new TypeError("Client: no global fetch; pass options.fetch");
    }
  }

  /** GET /healthz. */
  health(options?: CallOptions): Promise<Health> {
    return this.json<Health>("GET", "/healthz", undefined, options);
  }

  /** GET /v1/info: version, methods, formats, limits. */
  info(options?: CallOptions): Promise<Info> {
    return this.json<Info>("GET", "/v1/info", undefined, options);
  }

  /** GET /v1/stats: counters of the worker that answers. */
  stats(options?: CallOptions): Promise<Stats> {
    return this.json<Stats>("GET", "/v1/stats", undefined, options);
  }

  /** POST /v1/skeletons/encode: the shape-space point of a skeleton pose (and of pose1, aligned). */
  encodeSkeleton(request: SkeletonEncodeRequest, options?: CallOptions): Promise<SkeletonEncoding> {
    knownFields(request, SKELETON_ENCODE_FIELDS, "encodeSkeleton");
    const body = {
      ...topology(request),
      pose0: points(request.pose0, "pose0"),
      pose1: request.pose1 === undefined ? undefined : points(request.pose1, "pose1"),
      align: request.align,
    };
    return this.json<SkeletonEncoding>("POST", "/v1/skeletons/encode", body, options);
  }

  /** POST /v1/meshes/encode: the shape-space point of a mesh pose (and of pose1, aligned). */
  async encodeMesh(request: MeshEncodeRequest, options?: CallOptions): Promise<MeshEncoding> {
    knownFields(request, MESH_ENCODE_FIELDS, "encodeMesh");
    const body = {
      ...meshFaces(request),
      pose0: points(request.pose0, "pose0"),
      pose1: request.pose1 === undefined ? undefined : points(request.pose1, "pose1"),
      align: request.align,
      weld: request.weld,
    };
    return this.json<MeshEncoding>("POST", "/v1/meshes/encode", body, options,
      topologyHeaders(await knownTopology(request)));
  }

  /**
   * PUT /v1/meshes/topologies: store faces on the worker that answers, so that later mesh
   * requests may send `topology: id` instead of `faces` (201 new, 200 already stored).
   */
  async putTopology(value: Faces, options?: CallOptions): Promise<TopologyStored> {
    return this.json<TopologyStored>("PUT", "/v1/meshes/topologies", { faces: faces(value) }, options,
      topologyHeaders(await knownTopology({ faces: value })));
  }

  /**
   * Morph a skeleton: the frames as an async iterable (NDJSON unless `format: "f32"`).
   *
   *     const stream = client.morphSkeleton({ parents, pose0, pose1, frames: 30 });
   *     const header = await stream.header;
   *     for await (const { index, t, positions } of stream) { ... }
   */
  morphSkeleton(request: SkeletonMorphRequest, options?: CallOptions): MorphStream<SkeletonHeader> {
    const format: StreamFormat = request.format === "f32" ? "f32" : "ndjson";
    const body = this.skeletonBody(request, format);
    return new MorphStream<SkeletonHeader>((signal) => this.send("POST", MORPH_PATHS.skeleton, body, MEDIA_TYPES[format],
      signal), format, options?.signal);
  }

  /**
   * Morph a triangle mesh: the frames as an async iterable. The transport is f32 for meshes of
   * more than 5,000 vertices and NDJSON otherwise, unless `format` says which.
   */
  morphMesh(request: MeshMorphRequest, options?: CallOptions): MorphStream<MeshHeader> {
    const format = request.format === undefined || request.format === "auto"
      ? (pointCount(request.pose0) > F32_THRESHOLD && request.intersections !== true ? "f32" : "ndjson")
      : request.format;
    if (format !== "f32" && format !== "ndjson") {
      throw new TypeError(`morphMesh streams ndjson or f32, not ${String(format)}: use download() for glb/gltf`);
    }
    const body = this.meshBody(request, format);
    return new MorphStream<MeshHeader>(async (signal) => this.send("POST", MORPH_PATHS.mesh, body,
      MEDIA_TYPES[format], signal, topologyHeaders(await knownTopology(request))), format, options?.signal);
  }

  /** A mesh morph as one GLB file (morph targets played by a STEP weights animation). */
  morphMeshGlb(request: Omit<MeshDocumentRequest, "format">, options?: CallOptions): Promise<ArrayBuffer> {
    return this.download("mesh", { ...request, format: "glb" }, options);
  }

  /** A skeleton morph as one GLB file (a skinned joint hierarchy with translation/rotation channels). */
  morphSkeletonGlb(request: Omit<SkeletonDocumentRequest, "format">, options?: CallOptions): Promise<ArrayBuffer> {
    return this.download("skeleton", { ...request, format: "glb" }, options);
  }

  /** A morph as a whole glTF document: `format` "glb" (default) or "gltf" (JSON with an embedded buffer). */
  download(kind: "mesh", request: MeshDocumentRequest, options?: CallOptions): Promise<ArrayBuffer>;
  download(kind: "skeleton", request: SkeletonDocumentRequest, options?: CallOptions): Promise<ArrayBuffer>;
  async download(kind: Kind, request: MeshDocumentRequest | SkeletonDocumentRequest,
                 options?: CallOptions): Promise<ArrayBuffer> {
    const format: DocumentFormat = request.format ?? "glb";
    if (format !== "glb" && format !== "gltf") throw new TypeError(`download() writes glb or gltf, not ${String(format)}`);
    const body = kind === "mesh" ? this.meshBody(request as MeshDocumentRequest, format)
      : this.skeletonBody(request as SkeletonDocumentRequest, format);
    const signal = options?.signal;
    const extra = kind === "mesh" ? topologyHeaders(await knownTopology(request as MeshDocumentRequest)) : {};
    const response = await this.send("POST", MORPH_PATHS[kind], body, MEDIA_TYPES[format], signal, extra);
    try {
      return await response.arrayBuffer();
    } catch (cause) {
      throw transportFailure(`reading the ${format} document failed`, signal, cause);
    }
  }

  private skeletonBody(request: SkeletonMorphRequest | SkeletonDocumentRequest, format: string): string {
    knownFields(request, SKELETON_MORPH_FIELDS, "a skeleton morph");
    return JSON.stringify({
      ...topology(request),
      pose0: points(request.pose0, "pose0"),
      pose1: points(request.pose1, "pose1"),
      frames: request.frames,
      times: request.times,
      align: request.align,
      fps: request.fps,
      ...clip(request),
      format,
    });
  }

  private meshBody(request: MeshMorphRequest | MeshDocumentRequest, format: string): string {
    knownFields(request, MESH_MORPH_FIELDS, "a mesh morph");
    return JSON.stringify({
      ...meshFaces(request),
      pose0: points(request.pose0, "pose0"),
      pose1: points(request.pose1, "pose1"),
      frames: request.frames,
      times: request.times,
      method: request.method,
      align: request.align,
      weld: request.weld,
      ...meshOptions(request),
      intersections: request.intersections === true ? true : undefined,
      avoid_intersections: request.avoid_intersections === true ? true : undefined,
      fps: request.fps,
      ...clip(request),
      format,
    });
  }

  private async json<T>(method: string, path: string, body: unknown, options?: CallOptions,
                        extra: Record<string, string> = {}): Promise<T> {
    const signal = options?.signal;
    const response = await this.send(method, path, body === undefined ? undefined : JSON.stringify(body),
      MEDIA_TYPES.json, signal, extra);
    let text: string;
    try {
      text = await response.text();
    } catch (cause) {
      throw transportFailure(`reading the answer of ${method} ${path} failed`, signal, cause);
    }
    try {
      return JSON.parse(text) as T;
    } catch (cause) {
      throw new ShapespaceError(`${method} ${path}: the answer is not JSON`, { cause });
    }
  }

  /** One request: the response if its status is 2xx, else an APIError; a TransportError if there is none. */
  private async send(method: string, path: string, body: string | undefined, accept: string,
                     signal: AbortSignal | undefined, extra: Record<string, string> = {}): Promise<Response> {
    const headers: Record<string, string> = { ...this.headers, ...extra, Accept: accept };
    if (body !== undefined) headers["Content-Type"] = "application/json";
    if (this.apiKey !== undefined) headers["X-API-Key"] = this.apiKey;
    const url = this.baseUrl + path;
    const init: RequestInit = { method, headers };
    if (body !== undefined) init.body = body;
    if (signal !== undefined) init.signal = signal;
    for (let attempt = 0; ; attempt++) {
      let response: Response;
      try {
        response = await this.fetchImpl(url, init);
      } catch (cause) {
        const failure = transportFailure(`${method} ${url} failed`, signal, cause);
        if (failure.aborted || isTimeout(cause) || attempt >= this.retries) throw failure;
        await this.pause(this.delay(attempt, undefined), signal);
        continue;
      }
      if (response.status === 503 && attempt < this.retries) {
        const wait = this.delay(attempt, response.headers.get("retry-after"));
        await response.body?.cancel().catch(() => undefined);
        await this.pause(wait, signal);
        continue;
      }
      if (!response.ok) throw await apiError(response, signal);
      return response;
    }
  }

  /** Seconds before retry number `attempt` (0-based): a Retry-After in seconds, else the backoff; capped. */
  private delay(attempt: number, retryAfter: string | null | undefined): number {
    const after = retryAfter === null || retryAfter === undefined ? NaN : Number(retryAfter.trim());
    const wait = Number.isFinite(after) && after >= 0 ? after : this.backoff * 2 ** attempt;
    return Math.min(this.maxBackoff, wait);
  }

  /** Wait `seconds`; a TransportError (aborted) as soon as the caller's signal aborts. */
  private pause(seconds: number, signal: AbortSignal | undefined): Promise<void> {
    return new Promise((resolve, reject) => {
      const aborted = (): TransportError => transportFailure("the request was aborted while waiting to retry",
        signal, signal?.reason);
      if (signal?.aborted) {
        reject(aborted());
        return;
      }
      const stop = (): void => {
        clearTimeout(timer);
        reject(aborted());
      };
      const timer = setTimeout(() => {
        signal?.removeEventListener("abort", stop);
        resolve();
      }, seconds * 1000);
      signal?.addEventListener("abort", stop, { once: true });
    });
  }
}

/** A fetch failure that is a timeout (the server is slow, not gone): not retried, as in the Python client. */
function isTimeout(cause: unknown): boolean {
  const code = (cause as { cause?: { code?: unknown } } | undefined)?.cause?.code;
  return typeof code === "string" && code.endsWith("_TIMEOUT");
}

/** The APIError of a non-2xx response, from its problem+json body when there is one. */
async function apiError(response: Response, signal: AbortSignal | undefined): Promise<ShapespaceError> {
  let text = "";
  try {
    text = await response.text();
  } catch (cause) {
    if (signal?.aborted) return transportFailure("the request was aborted", signal, cause);
  }
  let problem: Problem | undefined;
  try {
    const value: unknown = JSON.parse(text);
    if (typeof value === "object" && value !== null && !Array.isArray(value)) problem = value as Problem;
  } catch {
    problem = undefined;
  }
  const title = typeof problem?.title === "string" ? problem.title : response.statusText || `HTTP ${response.status}`;
  const detail = typeof problem?.detail === "string" ? problem.detail : text.slice(0, 500).trim();
  return new APIError(response.status, title, detail, problem);
}

function transportFailure(message: string, signal: AbortSignal | undefined, cause: unknown): TransportError {
  if (signal?.aborted) return new TransportError(`${message}: aborted`, true, signal.reason);
  const why = cause instanceof Error ? (cause.cause instanceof Error ? `${cause.message} (${cause.cause.message})`
    : cause.message) : String(cause);
  return new TransportError(`${message}: ${why}`, false, cause);
}

function topology(request: SkeletonEncodeRequest | SkeletonMorphRequest | SkeletonDocumentRequest): object {
  if (request.joints !== undefined) return { joints: request.joints };
  return { parents: request.parents === undefined ? undefined : Array.from(request.parents), names: request.names };
}

/** The clip fields given in `request` (undefined ones are left out of the JSON, so the service's defaults apply). */
function clip(request: { timeline?: string; interpolation?: string; name?: string }): object {
  return { timeline: request.timeline, interpolation: request.interpolation, name: request.name };
}

const CLIP_FIELDS = ["frames", "times", "align", "fps", "timeline", "interpolation", "name", "format"] as const;
const SKELETON_ENCODE_FIELDS: readonly string[] = ["parents", "names", "joints", "pose0", "pose1", "align"];
const MESH_ENCODE_FIELDS: readonly string[] = ["faces", "topology", "pose0", "pose1", "align", "weld"];
const SKELETON_MORPH_FIELDS: readonly string[] = ["parents", "names", "joints", "pose0", "pose1", ...CLIP_FIELDS];
const MESH_MORPH_FIELDS: readonly string[] = ["faces", "topology", "pose0", "pose1", "method", "weld", ...MESH_OPTIONS,
  "intersections", "avoid_intersections", ...CLIP_FIELDS];

/**
 * TypeError naming the first field of `request` (with a value) that the call does not send, as
 * the Python client's TypeError and the service's 422 do: a misspelt `frame: 3` is never dropped.
 */
function knownFields(request: object, known: readonly string[], call: string): void {
  const unknown = Object.entries(request).find(([name, value]) => value !== undefined && !known.includes(name));
  if (unknown !== undefined) {
    throw new TypeError(`${call} has no field ${JSON.stringify(unknown[0])}; its fields are ${known.join(", ")}`);
  }
}

/** The mesh options given in `request` (integers; undefined ones left out, so the service's defaults apply). */
function meshOptions(request: MeshOptions): MeshOptions {
  const chosen: MeshOptions = {};
  for (const name of MESH_OPTIONS) {
    const value: unknown = request[name];
    if (value === undefined || value === null) continue;
    if (typeof value !== "number" || !Number.isInteger(value)) {
      throw new TypeError(`${name} must be an integer, got ${typeof value === "number" ? value : typeof value}`);
    }
    chosen[name] = value;
  }
  return chosen;
}

function isFlat(value: ArrayLike<unknown>): value is ArrayLike<number> {
  return value.length > 0 && typeof value[0] === "number";
}

function pointCount(value: Points): number {
  return isFlat(value) ? Math.floor(value.length / 3) : value.length;
}

/** Points or faces as a JSON-ready list of triples (flat arrays are split, typed-array rows copied). */
function triples(value: ArrayLike<unknown>, name: string): unknown[] {
  if (isFlat(value)) {
    if (value.length % 3 !== 0) throw new TypeError(`${name}: a flat array needs 3 numbers per item, got ${value.length}`);
    const out = new Array<number[]>(value.length / 3);
    for (let i = 0, j = 0; j < value.length; i++, j += 3) out[i] = [value[j]!, value[j + 1]!, value[j + 2]!];
    return out;
  }
  const out = new Array<unknown>(value.length);
  for (let i = 0; i < value.length; i++) {
    const item = value[i];
    out[i] = Array.isArray(item) || typeof item !== "object" || item === null ? item
      : Array.from(item as ArrayLike<number>);
  }
  return out;
}

function points(value: Points, name: string): unknown[] {
  return triples(value, name);
}

function faces(value: Faces): unknown[] {
  return triples(value, "faces");
}
