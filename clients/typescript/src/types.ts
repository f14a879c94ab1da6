/** Wire types of the shapespace HTTP API (docs/api.md). */

/** A point [x, y, z]. */
export type Vec3 = readonly [number, number, number];

/**
 * Points: a list of [x, y, z], or a flat array of n * 3 numbers (x0, y0, z0, x1, ...), such as a
 * three.js `BufferAttribute.array` (Float32Array) or a Float64Array.
 */
export type Points = ReadonlyArray<Vec3> | ArrayLike<number>;

/** Triangles: a list of [i, j, k], or a flat array of m * 3 indices (Uint32Array, Uint16Array, number[]). */
export type Faces = ReadonlyArray<readonly [number, number, number]> | ArrayLike<number>;

/** Stream formats this client parses. */
export type StreamFormat = "ndjson" | "f32";
/** Whole-document formats. */
export type DocumentFormat = "glb" | "gltf";

/** Give exactly one of `frames` (k >= 2 frames at t = i / (k - 1)) and `times` (explicit, in [0, 1]). */
export type Timing =
  | { frames: number; times?: undefined }
  | { times: ReadonlyArray<number>; frames?: undefined };

export interface Joint {
  name: string;
  /** Parent joint name; null (or absent) for the root. */
  parent?: string | null;
}

/** A skeleton: `parents` (index per joint, -1 for the root, optional `names`) or named `joints`. */
export type SkeletonTopology =
  | { parents: ReadonlyArray<number>; names?: ReadonlyArray<string>; joints?: undefined }
  | { joints: ReadonlyArray<Joint>; parents?: undefined; names?: undefined };

interface CommonMorph {
  pose0: Points;
  pose1: Points;
  /** Rigidly align pose1 onto pose0 before morphing (default true on the service). */
  align?: boolean;
  /** glTF output only: frame i plays at i / fps seconds (default 30). */
  fps?: number;
  /** Where frame i sits on the clip: "uniform" (default) at i / fps, "times" at times[i] * (k - 1) / fps. */
  timeline?: "uniform" | "times";
  /** Between frames in glTF output: "STEP" (default for meshes) or "LINEAR" (default for skeletons). */
  interpolation?: "STEP" | "LINEAR";
  /** The animation's name in glTF output and in every header (default "shapespace-morph"). */
  name?: string;
}

/**
 * A mesh's faces: the triangles, or the topology id of faces the service has stored
 * (`Client.putTopology`, or an earlier request with the faces). Both may be given if they agree.
 * An id the worker does not have is an `APIError` 404 whose `type` ends in "unknown-topology":
 * send the faces again.
 */
export type MeshFaces =
  | { faces: Faces; topology?: string }
  | { topology: string; faces?: undefined };

/** The answer of `Client.putTopology`. */
export interface TopologyStored {
  /** "sha256:" and the hex SHA-256 of the faces as little-endian int64, row-major. */
  id: string;
  face_count: number;
}

/** Options of every call. */
export interface CallOptions {
  /** Cancels the request and the stream (the call rejects / the iteration throws a TransportError with `aborted`). */
  signal?: AbortSignal;
}

export type SkeletonMorphRequest = SkeletonTopology & Timing & CommonMorph & {
  /** "ndjson" (default) or "f32". */
  format?: StreamFormat | "auto";
};

/**
 * The integer options of the mesh methods, named as the service names them (`MESH_OPTIONS` lists
 * them). Each is sent only when given; absent, the service's default applies. `info().method_options`
 * has, per method, the options it reads with their default, minimum and maximum; a value out of
 * range is an `APIError` 422 whose `field` is the option's name.
 */
export interface MeshOptions {
  /** Averaging budget K of method "averaging": candidates kept per vertex and paired per arc. */
  candidates?: number;
  /** Local/global refinement iterations of the least-squares fit (methods "lsq", and "auto" on a non-polygon); 0 is the plain fit. */
  iterations?: number;
  /** Root faces per component, chosen by farthest-point sampling, whose decodings are averaged (every method but "linear"). */
  first_edges?: number;
  /** Most candidate coordinates method "exponential" may compute before it refuses the mesh (an `APIError` 422). */
  budget?: number;
}

export type MeshMorphRequest = Timing & CommonMorph & MeshOptions & MeshFaces & {
  /** "auto" (default), "polygon", "lsq", "averaging", "exponential", "linear" (see `info().methods`). */
  method?: string;
  /** Merge vertices that coincide in both poses (UV seams); a number is the tolerance; default true (the service's). */
  weld?: boolean | number;
  /**
   * Report self-intersections (default false): every frame gets a `report`, the stream's `intersections`
   * the summary at its end, a glTF document the counts in its animation's extras. The auto format is
   * then ndjson (f32 cannot carry them).
   */
  intersections?: boolean;
  /**
   * Blend each frame toward linear interpolation around the faces where it passes through itself and linear
   * interpolation does not, by the least amount that clears them (default false).
   */
  avoid_intersections?: boolean;
  /** "auto" (default): f32 above 5,000 vertices (ndjson with `intersections`), else ndjson. */
  format?: StreamFormat | "auto";
};

export type SkeletonDocumentRequest = Omit<SkeletonMorphRequest, "format"> & { format?: DocumentFormat };
export type MeshDocumentRequest = Omit<MeshMorphRequest, "format"> & { format?: DocumentFormat };

export type SkeletonEncodeRequest = SkeletonTopology & {
  pose0: Points;
  pose1?: Points;
  align?: boolean;
};

export type MeshEncodeRequest = MeshFaces & {
  pose0: Points;
  pose1?: Points;
  align?: boolean;
  weld?: boolean | number;
};

/** The first record of every morph stream. */
export interface MorphHeaderBase {
  type: "header";
  /** Points per frame (vertices or joints). */
  count: number;
  /** Number of frames k. */
  frames: number;
  times: number[];
  fps: number;
  /** The animation's name. */
  name: string;
  timeline: "uniform" | "times";
  interpolation: "STEP" | "LINEAR";
  /** Seconds of each frame on the clip. */
  key_times: number[];
  /** The clip's length, frames / fps. */
  duration: number;
  diagnostics: Record<string, unknown>;
}

export interface MeshHeader extends MorphHeaderBase {
  kind: "mesh";
  /** The mesh method actually used ("auto" resolved). */
  method: string;
  /** The triangles in the caller's vertex order. */
  faces: Array<[number, number, number]>;
}

export interface SkeletonHeader extends MorphHeaderBase {
  kind: "skeleton";
  method: null;
  names: string[];
  parents: number[];
}

export type MorphHeader = MeshHeader | SkeletonHeader;

/** One decoded pose. */
export interface Frame {
  index: number;
  t: number;
  /** count * 3 floats: x0, y0, z0, x1, ... (float32 in either transport). */
  positions: Float32Array;
  /** count * 4 quaternion components (x, y, z, w), only when the service sends joint orientations. */
  orientations?: Float32Array;
  /** With `intersections: true`: this frame's self-intersections. */
  report?: FrameReport;
}

/** A frame's self-intersections (a mesh morph asked with `intersections: true`). */
export interface FrameReport {
  /** Face pairs of this frame that pass through each other. */
  intersections: number;
  /** Of those, the pairs neither pose has: what the morph added. */
  new_intersections: number;
  /** Those pairs, face indices of the header's faces, lower first. */
  new_pairs: Array<[number, number]>;
}

/** The end record's summary of a morph asked with `intersections: true`. */
export interface IntersectionsSummary {
  /** Face pairs through each other in pose0 and in pose1. */
  ends: [number, number];
  /** Frames with a pair neither pose has. */
  frames_with_new: number;
  /** The most such pairs in one frame. */
  most_new: number;
  /** The first frame with that many, null when none adds any. */
  frame_most_new: number | null;
}

export interface Health {
  status: "ok";
}

/** One option of a mesh method as `info().method_options` describes it. */
export interface MethodOption {
  default: number;
  minimum: number;
  maximum: number;
  help: string;
}

export interface Info {
  name: string;
  version: string;
  methods: string[];
  /** Per method, the options it reads (the names of `MESH_OPTIONS`). */
  method_options: Record<string, Record<string, MethodOption>>;
  formats: Record<string, string>;
  upload_formats: Record<string, string[]>;
  limits: Record<string, number>;
  settings: Record<string, unknown>;
}

export interface Stats {
  frames_decoded: number;
  streams_started: number;
  streams_completed: number;
  streams_failed: number;
  streams_disconnected: number;
  documents: number;
}

export interface Alignment {
  rotation: [number, number, number, number];
  center0: [number, number, number];
  center1: [number, number, number];
}

export interface SkeletonPoint {
  root: [number, number, number];
  lengths: number[];
  directions: Array<[number, number, number]>;
  spherical: Array<[number, number]>;
}

export interface SkeletonEncoding {
  kind: "skeleton";
  root: number;
  bones: number[];
  bone_parents: number[];
  names: string[];
  point0: SkeletonPoint;
  point1: SkeletonPoint | null;
  alignment: Alignment | null;
  diagnostics: Record<string, unknown>;
}

export interface MeshPoint {
  first_vertices: Array<[number, number, number]>;
  first_directions: Array<[number, number, number]>;
  spherical_directions: Array<[number, number]>;
  edge_lengths: number[];
  normals: Array<[number, number, number]>;
  spherical_normals: Array<[number, number]>;
}

export interface MeshEncoding {
  kind: "mesh";
  edges: Array<[number, number]>;
  first_edges: Array<[number, number]>;
  point0: MeshPoint;
  point1: MeshPoint | null;
  alignment: Alignment | null;
  diagnostics: Record<string, unknown>;
}
