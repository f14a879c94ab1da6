/** Test shapes: a triangulated grid sheet rolled into a half cylinder, a sheet of two triangles, an arm. */

export interface MeshPair {
  faces: Uint32Array;
  pose0: Float64Array;
  pose1: Float64Array;
  vertices: number;
}

/**
 * A w x h grid of vertices (w * h of them) in the unit square, two triangles per cell; pose1 rolls
 * it about the y axis into a half cylinder (an isometric bend, so the morph is well posed).
 */
export function grid(w: number, h: number): MeshPair {
  const n = w * h;
  const pose0 = new Float64Array(n * 3);
  const pose1 = new Float64Array(n * 3);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const v = j * w + i, x = i / (w - 1), y = j / (h - 1), angle = x * Math.PI;
      pose0.set([x, y, 0], v * 3);
      pose1.set([Math.sin(angle) / Math.PI, y, (1 - Math.cos(angle)) / Math.PI], v * 3);
    }
  }
  const faces = new Uint32Array((w - 1) * (h - 1) * 6);
  let f = 0;
  for (let j = 0; j < h - 1; j++) {
    for (let i = 0; i < w - 1; i++) {
      const a = j * w + i, b = a + 1, c = a + w, d = c + 1;
      faces.set([a, b, d, a, d, c], f);
      f += 6;
    }
  }
  return { faces, pose0, pose1, vertices: n };
}

/** Two triangles, flat and folded along the diagonal (a triangulated polygon: method "polygon"). */
export const SHEET = {
  faces: [[0, 1, 2], [0, 2, 3]] as Array<[number, number, number]>,
  pose0: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]] as Array<[number, number, number]>,
  pose1: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1]] as Array<[number, number, number]>,
};

/** A four-joint arm from the service's examples. */
export const ARM = {
  parents: [-1, 0, 1, 1],
  pose0: [[0, 0, 0], [0, 1, 0], [0, 2, 0], [0.5, 1.5, 0]] as Array<[number, number, number]>,
  pose1: [[0, 0, 0], [0, 1, 0], [0.7, 1.7, 0], [-0.4, 1.6, 0.2]] as Array<[number, number, number]>,
};

/** Largest absolute difference between a Float32Array and flat or nested reference points. */
export function maxDiff(actual: Float32Array, expected: ArrayLike<number> | ReadonlyArray<ReadonlyArray<number>>): number {
  const flat: number[] = [];
  for (let i = 0; i < expected.length; i++) {
    const item = expected[i];
    if (typeof item === "number") flat.push(item);
    else if (item !== undefined) flat.push(...item);
  }
  if (flat.length !== actual.length) return Infinity;
  let worst = 0;
  for (let i = 0; i < flat.length; i++) worst = Math.max(worst, Math.abs(actual[i]! - flat[i]!));
  return worst;
}

/** Bone lengths of a skeleton frame (flat positions), in joint order, skipping the root. */
export function boneLengths(positions: Float32Array, parents: ReadonlyArray<number>): number[] {
  const out: number[] = [];
  parents.forEach((p, j) => {
    if (p < 0) return;
    const dx = positions[3 * j]! - positions[3 * p]!;
    const dy = positions[3 * j + 1]! - positions[3 * p + 1]!;
    const dz = positions[3 * j + 2]! - positions[3 * p + 2]!;
    out.push(Math.hypot(dx, dy, dz));
  });
  return out;
}
