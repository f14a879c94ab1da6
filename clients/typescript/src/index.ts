/**
 * shapespace TypeScript client: skeleton and mesh morphs streamed from the shapespace service
 * as Float32Arrays (NDJSON or the binary f32 framing), glTF downloads, shape-space encodings.
 * No runtime dependencies: fetch, ReadableStream, AbortController, TextDecoder.
 */

export { Client, F32_THRESHOLD, MEDIA_TYPES, MESH_OPTIONS, TOPOLOGY_HEADER, topologyId } from "./client.js";
export type { ClientOptions, FetchLike } from "./client.js";
export { MorphStream } from "./stream.js";
export { APIError, ShapespaceError, StreamError, TransportError } from "./errors.js";
export type { ErrorRecord, FieldError, Problem, StreamErrorReason } from "./errors.js";
export { F32Parser, NDJSONParser, parseF32, parseNDJSON } from "./parsers.js";
export type { ParsedMorph, RecordParser, StreamRecord } from "./parsers.js";
export type * from "./types.js";
