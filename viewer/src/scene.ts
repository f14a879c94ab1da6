/**
 * The three.js side of the viewer: one scene holding the shape-space morph and its linear
 * baseline (a mesh, or a skeleton drawn as bones), shown alone, overlaid, or side by side.
 */

import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  DynamicDrawUsage,
  HemisphereLight,
  InstancedMesh,
  Material,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  Object3D,
  PerspectiveCamera,
  Quaternion,
  Scene,
  SphereGeometry,
  Sphere,
  Vector2,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

export type Compare = "none" | "overlay" | "side";

/** What one drawn morph needs: the topology from the header. */
export type Topology = { kind: "mesh"; faces: ArrayLike<number> } | { kind: "skeleton"; parents: number[] };

const SHAPE_COLOR = new Color(0x3fb6a8);
const LINEAR_COLOR = new Color(0xf08c3a);
const CONTACT_COLOR = new Color(0xe0314b);

/** A bone: a long octahedron from the parent joint (y = 0) to the child (y = 1), as in DCC tools. */
function boneGeometry(): BufferGeometry {
  const w = 0.08;
  const neck = 0.18;
  const p = [[0, 0, 0], [w, neck, w], [w, neck, -w], [-w, neck, -w], [-w, neck, w], [0, 1, 0]] as const;
  const tri = [[0, 2, 1], [0, 3, 2], [0, 4, 3], [0, 1, 4], [5, 1, 2], [5, 2, 3], [5, 3, 4], [5, 4, 1]];
  const positions = new Float32Array(tri.length * 9);
  tri.forEach((face, f) => face.forEach((v, k) => positions.set(p[v]!, f * 9 + k * 3)));
  const geometry = new BufferGeometry();
  geometry.setAttribute("position", new BufferAttribute(positions, 3));
  geometry.computeVertexNormals();
  return geometry;
}

/** One drawn pose sequence (the shape-space one or the linear one). */
class Figure {
  readonly root = new Object3D();
  private readonly materials: MeshStandardMaterial[] = [];
  private mesh: Mesh | undefined;
  /** The faces marked as passing through another (`mark`), drawn over the mesh in red. */
  private marked: Mesh | undefined;
  private bones: InstancedMesh | undefined;
  private joints: InstancedMesh | undefined;
  private topology: Topology | undefined;
  private scale = 1;
  /** Bones with a non-zero length in the last pose drawn. */
  visibleBones = 0;

  constructor(private readonly color: Color, private readonly ghost: boolean) {}

  setTopology(topology: Topology, count: number): void {
    this.clear();
    this.topology = topology;
    if (topology.kind === "mesh") {
      const geometry = new BufferGeometry();
      const position = new BufferAttribute(new Float32Array(count * 3), 3);
      position.setUsage(DynamicDrawUsage);
      geometry.setAttribute("position", position);
      geometry.setIndex(new BufferAttribute(Uint32Array.from(topology.faces), 1));
      const material = this.material();
      this.mesh = new Mesh(geometry, material);
      const marks = new BufferGeometry();
      marks.setAttribute("position", position);  // shared: the marks move with the mesh
      marks.setIndex(new BufferAttribute(new Uint32Array(0), 1));
      this.marked = new Mesh(marks, new MeshStandardMaterial({
        color: CONTACT_COLOR, emissive: CONTACT_COLOR, emissiveIntensity: 0.4, side: DoubleSide,
        polygonOffset: true, polygonOffsetFactor: -1, polygonOffsetUnits: -1,
      }));
      this.root.add(this.mesh, this.marked);
    } else {
      const bones = topology.parents.filter((p) => p >= 0).length;
      this.bones = new InstancedMesh(boneGeometry(), this.material(), Math.max(bones, 1));
      this.joints = new InstancedMesh(new SphereGeometry(1, 12, 8), this.material(), Math.max(count, 1));
      this.bones.count = bones;
      this.joints.count = count;
      this.root.add(this.bones, this.joints);
    }
  }

  /** Bone thickness and joint size follow the figure's size. */
  setScale(radius: number): void {
    this.scale = radius;
  }

  setWireframe(on: boolean): void {
    for (const material of this.materials) material.wireframe = on;
  }

  /** Mark these faces (indices into the topology's triangles) in red; an empty list clears. */
  mark(faces: ArrayLike<number>): void {
    const topology = this.topology;
    if (this.marked === undefined || topology === undefined || topology.kind !== "mesh") return;
    const index = new Uint32Array(faces.length * 3);
    for (let k = 0; k < faces.length; k++) {
      for (let c = 0; c < 3; c++) index[3 * k + c] = topology.faces[3 * faces[k]! + c]!;
    }
    this.marked.geometry.setIndex(new BufferAttribute(index, 1));
    this.marked.geometry.computeBoundingSphere();
  }

  /** Faces marked now (`mark`). */
  get markedFaces(): number {
    return this.marked === undefined ? 0 : (this.marked.geometry.getIndex()?.count ?? 0) / 3;
  }

  draw(positions: Float32Array): void {
    const topology = this.topology;
    if (topology === undefined) return;
    if (topology.kind === "mesh" && this.mesh !== undefined) {
      const geometry = this.mesh.geometry;
      const attribute = geometry.getAttribute("position") as BufferAttribute;
      (attribute.array as Float32Array).set(positions);
      attribute.needsUpdate = true;
      geometry.computeVertexNormals();
      geometry.computeBoundingSphere();
    } else if (topology.kind === "skeleton" && this.bones !== undefined && this.joints !== undefined) {
      const matrix = new Matrix4();
      const a = new Vector3();
      const b = new Vector3();
      const dir = new Vector3();
      const q = new Quaternion();
      const up = new Vector3(0, 1, 0);
      const scale = new Vector3();
      const joint = this.scale * 0.012;
      let bone = 0;
      let visible = 0;
      topology.parents.forEach((parent, child) => {
        b.fromArray(positions, child * 3);
        matrix.compose(b, q.identity(), scale.setScalar(joint));
        this.joints!.setMatrixAt(child, matrix);
        if (parent < 0) return;
        a.fromArray(positions, parent * 3);
        dir.subVectors(b, a);
        const length = dir.length();
        if (length > 1e-9) {
          visible++;
          q.setFromUnitVectors(up, dir.divideScalar(length));
          const width = Math.min(length, this.scale * 0.12);
          matrix.compose(a, q, scale.set(width, length, width));
        } else {
          matrix.makeScale(0, 0, 0);
        }
        this.bones!.setMatrixAt(bone++, matrix);
      });
      this.visibleBones = visible;
      this.bones.instanceMatrix.needsUpdate = true;
      this.joints.instanceMatrix.needsUpdate = true;
      this.bones.computeBoundingSphere();
      this.joints.computeBoundingSphere();
    }
  }

  private material(): MeshStandardMaterial {
    const material = new MeshStandardMaterial({
      color: this.color, roughness: 0.55, metalness: 0.05, side: DoubleSide,
      transparent: this.ghost, opacity: this.ghost ? 0.45 : 1, depthWrite: !this.ghost,
    });
    this.materials.push(material);
    return material;
  }

  clear(): void {
    for (const child of [...this.root.children]) {
      this.root.remove(child);
      const mesh = child as Mesh;
      mesh.geometry?.dispose();
    }
    for (const material of this.materials) (material as Material).dispose();
    ((this.marked?.material) as Material | undefined)?.dispose();
    this.materials.length = 0;
    this.mesh = this.marked = this.bones = this.joints = undefined;
    this.topology = undefined;
    this.visibleBones = 0;
  }
}

export class View {
  readonly renderer: WebGLRenderer;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(40, 1, 0.01, 1000);
  private readonly controls: OrbitControls;
  readonly shape = new Figure(SHAPE_COLOR, false);
  readonly linear = new Figure(LINEAR_COLOR, true);
  private compare: Compare = "overlay";
  private hasLinear = false;
  private fitted: Sphere | undefined;
  private pending = false;
  private wireframe = false;

  constructor(private readonly canvas: HTMLCanvasElement, private readonly container: HTMLElement,
              private readonly labels: HTMLElement) {
    // preserveDrawingBuffer: the picture stays readable (screenshots, tests) between frames.
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene.background = new Color(0x1d2126);
    this.scene.add(new HemisphereLight(0xffffff, 0x3a3f46, 1.6), new AmbientLight(0xffffff, 0.25));
    const key = new DirectionalLight(0xffffff, 1.8);
    key.position.set(1, 2, 1.5);
    this.camera.add(key);
    this.scene.add(this.camera, this.shape.root, this.linear.root);
    this.controls = new OrbitControls(this.camera, container);
    this.controls.listenToKeyEvents(container);
    this.controls.addEventListener("change", () => this.render());
    new ResizeObserver(() => this.render()).observe(container);
    this.render();
  }

  /** A new morph: its topology, point count, and whether a linear baseline comes with it. */
  begin(topology: Topology, count: number, linear: boolean): void {
    this.shape.setTopology(topology, count);
    this.linear.setTopology(topology, count);
    this.linear.setWireframe(this.wireframe);
    this.shape.setWireframe(this.wireframe);
    this.hasLinear = linear;
    this.linear.root.visible = false;
    this.fitted = undefined;
  }

  /** Frame the camera on these positions (the first frame of a morph). */
  fit(positions: Float32Array): void {
    const points: Vector3[] = [];
    for (let i = 0; i < positions.length; i += 3) points.push(new Vector3(positions[i], positions[i + 1], positions[i + 2]));
    const sphere = new Sphere().setFromPoints(points);
    const radius = Math.max(sphere.radius, 1e-6);
    this.fitted = sphere;
    this.shape.setScale(radius);
    this.linear.setScale(radius);
    this.resetCamera();
  }

  resetCamera(): void {
    const sphere = this.fitted;
    if (sphere === undefined) return;
    const radius = Math.max(sphere.radius, 1e-6);
    const distance = radius / Math.sin((this.camera.fov * Math.PI) / 360) * 1.15;
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.position.copy(sphere.center).add(new Vector3(0.35, 0.25, 1).normalize().multiplyScalar(distance));
    this.controls.target.copy(sphere.center);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.render();
  }

  show(shape: Float32Array | undefined, linear: Float32Array | undefined): void {
    if (shape !== undefined) this.shape.draw(shape);
    if (linear !== undefined) this.linear.draw(linear);
    this.linear.root.userData["ready"] = linear !== undefined;
    this.render();
  }

  setCompare(compare: Compare): void {
    this.compare = compare;
    this.render();
  }

  setWireframe(on: boolean): void {
    this.wireframe = on;
    this.shape.setWireframe(on);
    this.linear.setWireframe(on);
    this.render();
  }

  /** Draw on the next animation frame (many changes in one frame draw once). */
  render(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.draw();
    });
  }

  private draw(): void {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    const size = this.renderer.getSize(new Vector2());
    if (size.x !== width || size.y !== height) this.renderer.setSize(width, height, false);
    const linearReady = this.hasLinear && this.linear.root.userData["ready"] === true;
    const side = this.compare === "side" && linearReady;
    this.renderer.setScissorTest(side);
    if (side) {
      const half = Math.floor(width / 2);
      this.camera.aspect = half / height;
      this.camera.updateProjectionMatrix();
      this.shape.root.visible = true;
      this.linear.root.visible = false;
      this.renderer.setViewport(0, 0, half, height);
      this.renderer.setScissor(0, 0, half, height);
      this.renderer.render(this.scene, this.camera);
      this.shape.root.visible = false;
      this.linear.root.visible = true;
      this.setGhost(false);
      this.renderer.setViewport(half, 0, width - half, height);
      this.renderer.setScissor(half, 0, width - half, height);
      this.renderer.render(this.scene, this.camera);
      this.setGhost(true);
      this.shape.root.visible = true;
    } else {
      this.camera.aspect = width / height;
      this.camera.updateProjectionMatrix();
      this.linear.root.visible = this.compare === "overlay" && linearReady;
      this.renderer.setViewport(0, 0, width, height);
      this.renderer.render(this.scene, this.camera);
    }
    this.labels.dataset["layout"] = side ? "side" : this.linear.root.visible ? "overlay" : "none";
  }

  /** Side by side, the linear figure is drawn solid; overlaid, as a see-through ghost. */
  private setGhost(ghost: boolean): void {
    this.linear.root.traverse((node) => {
      const material = (node as Mesh).material as MeshStandardMaterial | undefined;
      if (material === undefined) return;
      material.transparent = ghost;
      material.opacity = ghost ? 0.45 : 1;
      material.depthWrite = !ghost;
    });
  }
}
