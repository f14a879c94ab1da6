/**
 * The viewer's requests, on the TypeScript client (clients/typescript/src, bundled from source):
 * `Client.info()` for the registry, and the client's `MorphStream` over a multipart upload for
 * the frames (NDJSON or f32), so the page parses streams exactly as the client does.
 */

import { APIError, Client, MEDIA_TYPES, MorphStream, type Problem, TransportError } from "../../clients/typescript/src/index.js";
import type { MorphHeader, StreamFormat } from "../../clients/typescript/src/types.js";

/** GET /v1/info as the viewer reads it (`method_options` is newer than the client's `Info`). */
export interface ServiceInfo {
  version: string;
  methods: string[];
  method_options: Record<string, Record<string, { default: number; minimum: number | null; maximum: number | null;
    help: string }>>;
  formats: Record<string, string>;
  upload_formats: Record<string, string[]>;
  limits: Record<string, number>;
}

export type Kind = "mesh" | "skeleton";
const PATHS: Record<Kind, string> = { mesh: "/v1/meshes/morph", skeleton: "/v1/skeletons/morph" };

function headers(apiKey: string, accept: string): Record<string, string> {
  const out: Record<string, string> = { Accept: accept };
  if (apiKey !== "") out["X-API-Key"] = apiKey;
  return out;
}

export function info(apiKey: string): Promise<ServiceInfo> {
  const client = new Client(apiKey === "" ? { baseUrl: "" } : { baseUrl: "", apiKey });
  return client.info() as unknown as Promise<ServiceInfo>;
}

/** The APIError of a non-2xx answer, from its problem+json body (as the client builds it). */
async function refusal(response: Response): Promise<APIError> {
  const text = await response.text().catch(() => "");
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

async function post(kind: Kind, form: FormData, apiKey: string, accept: string, signal?: AbortSignal): Promise<Response> {
  let response: Response;
  try {
    response = await fetch(PATHS[kind], { method: "POST", body: form, headers: headers(apiKey, accept),
      ...(signal === undefined ? {} : { signal }) });
  } catch (cause) {
    const aborted = signal?.aborted === true;
    throw new TransportError(`POST ${PATHS[kind]} failed${aborted ? ": aborted" : ""}`, aborted, cause);
  }
  if (!response.ok) throw await refusal(response);
  return response;
}

/** A streamed morph of an upload: the client's MorphStream over NDJSON or f32. */
export function morphStream(kind: Kind, form: FormData, format: StreamFormat, apiKey: string,
                            signal: AbortSignal): MorphStream<MorphHeader> {
  form.set("format", format);
  return new MorphStream<MorphHeader>((s) => post(kind, form, apiKey, MEDIA_TYPES[format], s), format, signal);
}

/** The morph as one GLB document. */
export async function glb(kind: Kind, form: FormData, apiKey: string): Promise<Blob> {
  form.set("format", "glb");
  const response = await post(kind, form, apiKey, MEDIA_TYPES.glb);
  return new Blob([await response.arrayBuffer()], { type: MEDIA_TYPES.glb });
}
