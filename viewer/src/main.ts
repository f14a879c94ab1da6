/**
 * The viewer page (GET /): pick or drop the poses, morph, play and scrub t while the frames
 * stream in, compare with linear interpolation, download the GLB. Everything it offers (methods,
 * their options, stream formats, upload suffixes, limits) is read from GET /v1/info.
 *
 * `window.shapespace` is the page's test hook: `frame()` is the displayed shape-space frame.
 */

import "./viewer.css";
import { APIError, type MorphStream, StreamError, TransportError } from "../../clients/typescript/src/index.js";
import type { FrameReport, MorphHeader, StreamFormat } from "../../clients/typescript/src/types.js";
import { glb, info, type Kind, morphStream, type ServiceInfo } from "./api.js";
import { type Compare, type Topology, View } from "./scene.js";

type Mode = "mesh-files" | "mesh-model" | "bvh" | "skeleton-model";
const MODE_KIND: Record<Mode, Kind> = { "mesh-files": "mesh", "mesh-model": "mesh", bvh: "skeleton", "skeleton-model": "skeleton" };
const STREAMS: StreamFormat[] = ["ndjson", "f32"];
const KEY_STORAGE = "shapespace.apiKey";

function $<T extends HTMLElement = HTMLElement>(id: string): T {
  const element = document.getElementById(id);
  if (element === null) throw new Error(`the page has no #${id}`);
  return element as T;
}

const form = $<HTMLFormElement>("controls");
const apiKey = $<HTMLInputElement>("api_key");
const methodSelect = $<HTMLSelectElement>("method");
const formatSelect = $<HTMLSelectElement>("format");
const optionsBox = $("options");
const slider = $<HTMLInputElement>("t");
const readout = $<HTMLOutputElement>("t-readout");
const playButton = $<HTMLButtonElement>("play");
const loopBox = $<HTMLInputElement>("loop");
const morphButton = $<HTMLButtonElement>("morph");
const downloadButton = $<HTMLButtonElement>("download");
const statusLine = $("status");
const diagnosticsList = $("diagnostics");
const labels = $("labels");
const intersectionsBox = $<HTMLInputElement>("intersections");
const contactMarks = $("contact-marks");
const view = new View($<HTMLCanvasElement>("canvas"), $("viewport"), labels);

let service: ServiceInfo | undefined;
/** Option values typed so far, by name, kept across method changes. */
const optionValues = new Map<string, string>();

/** One morph on screen. */
interface Run {
  kind: Kind;
  header: MorphHeader;
  method: string;
  shape: Array<Float32Array | undefined>;
  received: number;
  complete: boolean;
  /** Linear baseline frames: a second stream (meshes) or interpolated end frames (skeletons). */
  linear: Array<Float32Array | undefined>;
  linearSource: "stream" | "ends" | "none";
  linearComplete: boolean;
  edges: Uint32Array;
  controller: AbortController;
  /** The open streams, referenced until the run is replaced (a collected body stream would abort its fetch). */
  streams: Array<MorphStream<MorphHeader>>;
  shown: number | undefined;
  q: { shape: number | undefined; linear: number | undefined };
  /** With intersections: each frame's report (face pairs through each other, those neither pose has). */
  reports: Array<FrameReport | undefined>;
}

let run: Run | undefined;
/** Morphs the service accepted so far (the test hook tells one run from the next). */
let runs = 0;
let playing = false;
let lastTick = 0;

// -- the service's registry -------------------------------------------------------------------

function mode(): Mode {
  return (form.querySelector<HTMLInputElement>("input[name=mode]:checked")?.value ?? "mesh-files") as Mode;
}

function activeSection(): HTMLElement {
  return form.querySelector<HTMLElement>(`.mode[data-mode="${mode()}"]`)!;
}

function showMode(): void {
  for (const section of form.querySelectorAll<HTMLElement>(".mode")) section.hidden = section.dataset["mode"] !== mode();
  for (const part of form.querySelectorAll<HTMLElement>(".mesh-only")) part.hidden = MODE_KIND[mode()] !== "mesh";
}

async function loadInfo(): Promise<void> {
  clearError("api_key");
  try {
    service = await info(apiKey.value.trim());
  } catch (error) {
    service = undefined;
    morphButton.disabled = downloadButton.disabled = true;
    for (const select of [methodSelect, formatSelect]) select.replaceChildren(new Option("unavailable", "", true, true));
    if (error instanceof APIError && error.status === 401) setError("api_key", error.detail);
    else setError("", describe(error));
    $("server").textContent = "";
    return;
  }
  morphButton.disabled = downloadButton.disabled = false;
  $("server").textContent = `shapespace ${service.version} on ${location.host}`;
  const chosen = methodSelect.value;
  methodSelect.replaceChildren(...service.methods.map((name) => new Option(name, name)));
  methodSelect.value = service.methods.includes(chosen) ? chosen : service.methods[0] ?? "";
  const chosenFormat = formatSelect.value;
  const streams = STREAMS.filter((f) => f in service!.formats);
  formatSelect.replaceChildren(...streams.map((name) => new Option(name, name)));
  formatSelect.value = streams.includes(chosenFormat as StreamFormat) ? chosenFormat : streams[0] ?? "ndjson";
  for (const input of form.querySelectorAll<HTMLInputElement>("input[type=file][data-upload]")) {
    const suffixes = service.upload_formats[input.dataset["upload"]!] ?? [];
    input.accept = suffixes.map((s) => `.${s}`).join(",");
    const label = form.querySelector(`label[for="${input.id}"]`);
    label?.setAttribute("title", suffixes.join(", "));
  }
  const maxFrames = service.limits["max_frames"];
  if (maxFrames !== undefined) $<HTMLInputElement>("frames").max = String(maxFrames);
  renderOptions();
}

function renderOptions(): void {
  for (const input of optionsBox.querySelectorAll<HTMLInputElement>("input")) optionValues.set(input.name, input.value);
  const options = service?.method_options[methodSelect.value] ?? {};
  const names = Object.keys(options);
  $("method-help").textContent = names.length === 0 ? "no options" : `options: ${names.join(", ")}`;
  const parts: HTMLElement[] = [];
  for (const [name, option] of Object.entries(options)) {
    const wrap = document.createElement("div");
    const label = document.createElement("label");
    label.htmlFor = `option-${name}`;
    label.textContent = name;
    const input = document.createElement("input");
    input.type = "number";
    input.id = `option-${name}`;
    input.name = name;
    input.step = "1";
    input.inputMode = "numeric";
    if (option.minimum !== null) input.min = String(option.minimum);
    if (option.maximum !== null) input.max = String(option.maximum);
    input.value = optionValues.get(name) ?? String(option.default);
    const hint = document.createElement("p");
    hint.className = "hint";
    hint.id = `option-${name}-help`;
    hint.textContent = `${option.help} (default ${option.default}${option.minimum !== null ? `, ${option.minimum} to ${option.maximum}` : ""})`;
    const error = document.createElement("p");
    error.className = "error";
    error.id = `error-option-${name}`;
    error.dataset["errorFor"] = name;
    error.setAttribute("role", "alert");
    input.setAttribute("aria-describedby", `${hint.id} ${error.id}`);
    wrap.append(label, input, hint, error);
    parts.push(wrap);
  }
  optionsBox.replaceChildren(...parts);
}

// -- errors next to their fields --------------------------------------------------------------

function errorSlot(field: string): HTMLElement {
  const candidates = [...form.querySelectorAll<HTMLElement>(`[data-error-for="${CSS.escape(field)}"]`)]
    .filter((slot) => slot.closest("[hidden]") === null);
  return candidates[0] ?? $("error-general");
}

function setError(field: string, message: string): void {
  const slot = errorSlot(field);
  slot.textContent = slot.textContent ? `${slot.textContent} ${message}` : message;
  const input = slot.parentElement?.querySelector<HTMLElement>(`[aria-describedby~="${slot.id}"]`);
  input?.setAttribute("aria-invalid", "true");
}

function clearError(field?: string): void {
  const slots = field === undefined ? form.querySelectorAll<HTMLElement>(".error") : [errorSlot(field)];
  for (const slot of slots) {
    slot.textContent = "";
    form.querySelector(`[aria-describedby~="${slot.id}"]`)?.removeAttribute("aria-invalid");
  }
}

function describe(error: unknown): string {
  if (error instanceof APIError) return error.detail || `${error.status} ${error.title}`;
  if (error instanceof StreamError) return error.detail ?? error.message;
  if (error instanceof TransportError) return `no answer from the service: ${error.message}`;
  return error instanceof Error ? error.message : String(error);
}

/** A refusal's problem+json detail, next to the field each of its errors names. */
function showError(error: unknown): void {
  if (error instanceof APIError) {
    if (error.status === 401) {
      setError("api_key", error.detail);
      return;
    }
    const named = error.errors.filter((e) => typeof e.field === "string" && e.field !== "");
    if (named.length === 0) {
      setError("", describe(error));
      return;
    }
    named.forEach((e, i) => setError(e.field!, i === 0 ? error.detail : e.message));
    errorSlot(named[0]!.field!).scrollIntoView({ block: "nearest" });
    return;
  }
  setError("", describe(error));
}

// -- the request ------------------------------------------------------------------------------

function fileInput(name: string): HTMLInputElement {
  return activeSection().querySelector<HTMLInputElement>(`input[type=file][name="${name}"]`)!;
}

function value(id: string): string {
  return $<HTMLInputElement>(id).value.trim();
}

/** The multipart body of the current form (null, with errors shown, if a file is missing). */
function body(method?: string): FormData | null {
  const data = new FormData();
  const current = mode();
  const files = current === "mesh-files" ? ["pose0", "pose1"] : current === "bvh" ? ["bvh"] : ["model"];
  let missing = false;
  for (const name of files) {
    const file = fileInput(name).files?.[0];
    if (file === undefined) {
      setError(name, "choose a file");
      missing = true;
    } else {
      data.append(name, file, file.name);
    }
  }
  if (missing) return null;
  data.set("frames", value("frames"));
  data.set("align", String($<HTMLInputElement>("align").checked));
  if (current === "mesh-model") data.set("target", value("target"));
  if (current === "bvh") {
    data.set("frame0", value("frame0"));
    data.set("frame1", value("frame1"));
  }
  if (current === "skeleton-model") {
    data.set("time0", value("time0"));
    data.set("time1", value("time1"));
    if (value("animation") !== "") data.set("animation", value("animation"));
  }
  if (MODE_KIND[current] === "mesh") {
    data.set("method", method ?? methodSelect.value);
    data.set("weld", String($<HTMLInputElement>("weld").checked));
    if (method === undefined && intersectionsBox.checked) data.set("intersections", "true");
    if (method === undefined) {
      for (const input of optionsBox.querySelectorAll<HTMLInputElement>("input")) data.set(input.name, input.value.trim());
    }
  }
  return data;
}

function uniqueEdges(header: MorphHeader): Uint32Array {
  if (header.kind === "skeleton") {
    const out: number[] = [];
    header.parents.forEach((p, c) => { if (p >= 0) out.push(p, c); });
    return Uint32Array.from(out);
  }
  const seen = new Set<number>();
  const out: number[] = [];
  const n = header.count;
  for (const face of header.faces) {
    for (let k = 0; k < 3; k++) {
      const a = Math.min(face[k]!, face[(k + 1) % 3]!);
      const b = Math.max(face[k]!, face[(k + 1) % 3]!);
      const key = a * n + b;
      if (!seen.has(key)) {
        seen.add(key);
        out.push(a, b);
      }
    }
  }
  return Uint32Array.from(out);
}

async function morph(): Promise<void> {
  clearError();
  if (service === undefined) await loadInfo();
  if (service === undefined) return;
  const kind = MODE_KIND[mode()];
  const data = body();
  if (data === null) return;
  run?.controller.abort();
  stop();
  const controller = new AbortController();
  // the report travels in NDJSON records (f32 cannot carry it)
  const format = (kind === "mesh" && intersectionsBox.checked ? "ndjson" : formatSelect.value || "ndjson") as StreamFormat;
  const method = kind === "mesh" ? methodSelect.value : "";
  const wantLinear = kind === "mesh" && method !== "linear" && service.methods.includes("linear");
  status("morphing…");
  morphButton.disabled = true;
  const stream = morphStream(kind, data, format, apiKey.value.trim(), controller.signal);
  let header: MorphHeader;
  try {
    header = await stream.header;
  } catch (error) {
    controller.abort();
    status("");
    showError(error);
    return;
  } finally {
    morphButton.disabled = false;
  }
  const current: Run = {
    kind, header, method: header.method ?? "skeleton", shape: new Array(header.frames), received: 0, complete: false,
    linear: new Array(header.frames), linearSource: kind === "skeleton" ? "ends" : wantLinear ? "stream" : "none",
    linearComplete: false, edges: uniqueEdges(header), controller, streams: [stream], shown: undefined, q: { shape: undefined, linear: undefined },
    reports: new Array(header.frames),
  };
  contactMarks.replaceChildren();
  contactMarks.hidden = true;
  run = current;
  runs++;
  const topology: Topology = header.kind === "mesh" ? { kind: "mesh", faces: header.faces.flat() }
    : { kind: "skeleton", parents: header.parents };
  view.begin(topology, header.count, current.linearSource !== "none");
  $("drop-hint").hidden = true;
  labels.innerHTML = "";
  labels.append(tag(`shape space (${current.method})`, "shape"), tag("linear", "linear"));
  slider.disabled = false;
  slider.step = header.frames > 1 ? String(1 / (header.frames - 1)) : "any";
  slider.value = "0";
  playButton.disabled = false;
  diagnostics(current);
  // The baseline is asked for once the service has accepted the morph (a refusal is not sent twice).
  const linearBody = wantLinear ? body("linear") : null;
  if (linearBody !== null) {
    const linear = morphStream(kind, linearBody, format, apiKey.value.trim(), controller.signal);
    current.streams.push(linear);
    void readLinear(current, linear);
  }
  try {
    for await (const frame of stream) {
      if (run !== current) return;
      current.shape[frame.index] = frame.positions;
      if (frame.report !== undefined) markFrame(current, frame.index, frame.report);
      current.received++;
      if (current.received === 1) view.fit(frame.positions);
      status(`${current.received} of ${header.frames} frames received (${format})`);
      display();
    }
    current.complete = true;
    status(`${header.frames} frames (${format}), ${header.count.toLocaleString()} ${header.kind === "mesh" ? "vertices" : "joints"}`);
    display();
  } catch (error) {
    if (run !== current || controller.signal.aborted) return;
    status(`the stream stopped after ${current.received} frames`);
    showError(error);
  }
}

async function readLinear(current: Run, stream: MorphStream<MorphHeader>): Promise<void> {
  try {
    for await (const frame of stream) {
      if (run !== current) return;
      current.linear[frame.index] = frame.positions;
      display();
    }
    current.linearComplete = true;
    display();
  } catch (error) {
    if (run !== current || current.controller.signal.aborted) return;
    current.linearSource = "none";
    setError("", `linear baseline: ${describe(error)}`);
  }
}

function tag(text: string, kind: string): HTMLElement {
  const span = document.createElement("span");
  span.className = `tag tag-${kind}`;
  span.textContent = text;
  return span;
}

// -- what is shown at t -----------------------------------------------------------------------

function nearestIndex(times: number[], t: number): number {
  let best = 0;
  for (let i = 1; i < times.length; i++) if (Math.abs(times[i]! - t) < Math.abs(times[best]! - t)) best = i;
  return best;
}

/** The frame at index, or the latest received before it (frames arrive in order). */
function available(frames: Array<Float32Array | undefined>, index: number): [number, Float32Array] | undefined {
  for (let i = index; i >= 0; i--) {
    const frame = frames[i];
    if (frame !== undefined) return [i, frame];
  }
  return undefined;
}

function linearAt(current: Run, index: number): Float32Array | undefined {
  if (current.linearSource === "stream") return current.linear[index];
  if (current.linearSource !== "ends") return undefined;
  const cached = current.linear[index];
  if (cached !== undefined) return cached;
  const first = current.shape[0];
  const last = current.shape[current.header.frames - 1];
  if (first === undefined || last === undefined) return undefined;
  const t = current.header.times[index]!;
  const out = new Float32Array(first.length);
  for (let i = 0; i < out.length; i++) out[i] = (1 - t) * first[i]! + t * last[i]!;
  current.linear[index] = out;
  return out;
}

/** The paper's Q of a frame: sum over edges of (length - target)^2, the targets interpolated
 * linearly between the end poses' lengths (taken from the linear frames, which are the input
 * poses, when there are any). */
function energy(current: Run, positions: Float32Array, t: number): number | undefined {
  const k = current.header.frames - 1;
  const ends = current.linearSource === "stream" ? [current.linear[0], current.linear[k]] : [current.shape[0], current.shape[k]];
  const [p0, p1] = ends;
  if (p0 === undefined || p1 === undefined) return undefined;
  const e = current.edges;
  let q = 0;
  const length = (p: Float32Array, a: number, b: number): number =>
    Math.hypot(p[3 * b]! - p[3 * a]!, p[3 * b + 1]! - p[3 * a + 1]!, p[3 * b + 2]! - p[3 * a + 2]!);
  for (let i = 0; i < e.length; i += 2) {
    const a = e[i]!;
    const b = e[i + 1]!;
    const target = (1 - t) * length(p0, a, b) + t * length(p1, a, b);
    q += (length(positions, a, b) - target) ** 2;
  }
  return q;
}

/** Keep a frame's intersections report and draw its tick under the slider (red: it adds pairs). */
function markFrame(current: Run, index: number, report: FrameReport): void {
  current.reports[index] = report;
  if (contactMarks.childElementCount !== current.header.frames) {
    contactMarks.replaceChildren(...Array.from({ length: current.header.frames }, () => document.createElement("span")));
  }
  contactMarks.hidden = false;
  const tick = contactMarks.children[index] as HTMLElement;
  tick.className = report.new_intersections > 0 ? "new" : report.intersections > 0 ? "touching" : "clear";
  tick.title = `frame ${index + 1}: ${report.intersections} face pairs through each other, ${report.new_intersections} new`;
}

/** The faces of a frame's new pairs, each once. */
function newFaces(report: FrameReport | undefined): number[] {
  return report === undefined ? [] : [...new Set(report.new_pairs.flat())];
}

function display(): void {
  const current = run;
  if (current === undefined) return;
  const t = Number(slider.value);
  const want = nearestIndex(current.header.times, t);
  const got = available(current.shape, want);
  if (got === undefined) return;
  const [index, positions] = got;
  current.shown = index;
  const frameT = current.header.times[index]!;
  const linear = linearAt(current, index);
  view.shape.mark(newFaces(current.reports[index]));
  view.show(positions, linear);
  current.q.shape = energy(current, positions, frameT);
  current.q.linear = linear === undefined ? undefined : energy(current, linear, frameT);
  const waiting = index !== want ? ` (frame ${want + 1} still streaming)` : "";
  const report = current.reports[index];
  const contact = report === undefined ? "" : ` · ${report.new_intersections} new intersecting face pairs`;
  readout.value = `t = ${frameT.toFixed(3)} · frame ${index + 1} of ${current.header.frames}${contact}${waiting}`;
  slider.setAttribute("aria-valuetext", readout.value);
  const q = document.getElementById("q-value");
  if (q !== null) q.textContent = qText(current);
}

function qText(current: Run): string {
  const fmt = (v: number | undefined): string => (v === undefined ? "…" : v.toPrecision(3));
  return `shape space ${fmt(current.q.shape)} · linear ${current.linearSource === "none" ? "n/a" : fmt(current.q.linear)}`;
}

function diagnostics(current: Run): void {
  const h = current.header;
  const rows: Array<[string, string]> = [["kind", h.kind], ["frames", `${h.frames} at ${h.fps} fps`]];
  if (h.kind === "mesh") rows.push(["method", h.method]);
  for (const [key, v] of Object.entries(h.diagnostics ?? {})) {
    if (key === "method" && v === h.method) continue;
    rows.push([key.replaceAll("_", " "), typeof v === "number" ? v.toLocaleString() : typeof v === "object" ? JSON.stringify(v) : String(v)]);
  }
  const items: HTMLElement[] = [];
  for (const [key, v] of rows) {
    const dt = document.createElement("dt");
    dt.textContent = key;
    const dd = document.createElement("dd");
    dd.textContent = v;
    items.push(dt, dd);
  }
  diagnosticsList.replaceChildren(...items);
}

function status(text: string): void {
  statusLine.textContent = text;
}

// -- playback ---------------------------------------------------------------------------------

function play(): void {
  if (run === undefined) return;
  if (Number(slider.value) >= 1 - 1e-9) slider.value = "0";
  playing = true;
  playButton.textContent = "Pause";
  playButton.setAttribute("aria-pressed", "true");
  lastTick = performance.now();
  requestAnimationFrame(tick);
}

function stop(): void {
  playing = false;
  playButton.textContent = "Play";
  playButton.setAttribute("aria-pressed", "false");
}

function tick(now: number): void {
  const current = run;
  if (!playing || current === undefined) return;
  const k = Math.max(1, current.header.frames - 1);
  const dt = Math.min(0.1, (now - lastTick) / 1000);
  lastTick = now;
  let t = Number(slider.value) + (dt * current.header.fps) / k;
  const received = available(current.shape, current.header.frames - 1);
  const limit = received === undefined ? 0 : current.header.times[received[0]]!;
  if (t > limit && !current.complete) t = limit;
  if (t >= 1) {
    if (loopBox.checked) t = 0;
    else {
      t = 1;
      stop();
    }
  }
  slider.value = String(t);
  display();
  if (playing) requestAnimationFrame(tick);
}

// -- download ---------------------------------------------------------------------------------

async function download(): Promise<void> {
  clearError();
  if (service === undefined) await loadInfo();
  if (service === undefined) return;
  const kind = MODE_KIND[mode()];
  const data = body();
  if (data === null) return;
  status("writing the GLB…");
  downloadButton.disabled = true;
  try {
    const blob = await glb(kind, data, apiKey.value.trim());
    const first = (data.get("pose0") ?? data.get("bvh") ?? data.get("model")) as File | null;
    const stem = (first?.name ?? "morph").replace(/\.[^.]*$/, "");
    const link = document.createElement("a");
    link.href = URL.createObjectURL(blob);
    link.download = `${stem}-morph.glb`;
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 60_000);
    status(`${link.download}: ${blob.size.toLocaleString()} bytes`);
  } catch (error) {
    status("");
    showError(error);
  } finally {
    downloadButton.disabled = false;
  }
}

// -- files: pick, drop, BVH frame count -------------------------------------------------------

function setMode(next: Mode): void {
  const radio = form.querySelector<HTMLInputElement>(`input[name=mode][value="${next}"]`)!;
  radio.checked = true;
  showMode();
}

function assign(input: HTMLInputElement, file: File): void {
  const transfer = new DataTransfer();
  transfer.items.add(file);
  input.files = transfer.files;
  input.dispatchEvent(new Event("change", { bubbles: true }));
}

function dropped(files: File[]): void {
  if (files.length === 0) return;
  const suffix = (f: File): string => f.name.split(".").pop()?.toLowerCase() ?? "";
  const bvh = files.find((f) => suffix(f) === "bvh");
  if (bvh !== undefined) {
    setMode("bvh");
    assign($<HTMLInputElement>("bvh"), bvh);
  } else if (files.length >= 2) {
    setMode("mesh-files");
    const sorted = [...files].sort((a, b) => a.name.localeCompare(b.name, undefined, { numeric: true }));
    assign($<HTMLInputElement>("pose0"), sorted[0]!);
    assign($<HTMLInputElement>("pose1"), sorted[1]!);
  } else if (["glb", "gltf"].includes(suffix(files[0]!))) {
    if (mode() !== "skeleton-model") setMode("mesh-model");
    assign(fileInput("model"), files[0]!);
  } else {
    setMode("mesh-files");
    const target = fileInput("pose0").files?.length ? fileInput("pose1") : fileInput("pose0");
    assign(target, files[0]!);
  }
  status(`dropped ${files.map((f) => f.name).join(", ")}`);
}

async function bvhFrames(): Promise<void> {
  const file = $<HTMLInputElement>("bvh").files?.[0];
  const hint = $("bvh-frames");
  hint.textContent = "";
  if (file === undefined) return;
  const match = /Frames:\s*(\d+)/.exec(await file.text());
  if (match === null) return;
  const count = Number(match[1]);
  hint.textContent = `${count.toLocaleString()} frames: 0 to ${(count - 1).toLocaleString()}`;
  for (const id of ["frame0", "frame1"]) $<HTMLInputElement>(id).max = String(count - 1);
}

// -- wiring -----------------------------------------------------------------------------------

apiKey.value = sessionStorage.getItem(KEY_STORAGE) ?? "";
apiKey.addEventListener("change", () => {
  const key = apiKey.value.trim();
  if (key === "") sessionStorage.removeItem(KEY_STORAGE);
  else sessionStorage.setItem(KEY_STORAGE, key);
  void loadInfo();
});
for (const radio of form.querySelectorAll<HTMLInputElement>("input[name=mode]")) {
  radio.addEventListener("change", () => { clearError(); showMode(); });
}
methodSelect.addEventListener("change", renderOptions);
form.addEventListener("input", (event) => {
  const target = event.target as HTMLElement;
  const slotId = target.getAttribute("aria-describedby")?.split(" ").find((id) => id.startsWith("error-"));
  if (slotId !== undefined && target.getAttribute("aria-invalid") === "true") {
    $(slotId).textContent = "";
    target.removeAttribute("aria-invalid");
  }
});
form.addEventListener("submit", (event) => {
  event.preventDefault();
  void morph();
});
downloadButton.addEventListener("click", () => void download());
$("bvh").addEventListener("change", () => void bvhFrames());
slider.addEventListener("input", () => {
  stop();
  display();
});
playButton.addEventListener("click", () => (playing ? stop() : play()));
$<HTMLSelectElement>("compare").addEventListener("change", (e) => view.setCompare((e.target as HTMLSelectElement).value as Compare));
$<HTMLInputElement>("wireframe").addEventListener("change", (e) => view.setWireframe((e.target as HTMLInputElement).checked));
$("reset-camera").addEventListener("click", () => view.resetCamera());
const viewport = $("viewport");
for (const target of [viewport, form]) {
  target.addEventListener("dragover", (e) => {
    if ((e.target as HTMLElement).matches?.("input[type=file]")) return;
    e.preventDefault();
    viewport.classList.add("dragging");
  });
  target.addEventListener("dragleave", () => viewport.classList.remove("dragging"));
  target.addEventListener("drop", (e) => {
    if ((e.target as HTMLElement).matches?.("input[type=file]")) return;
    e.preventDefault();
    viewport.classList.remove("dragging");
    dropped([...(e.dataTransfer?.files ?? [])]);
  });
}
viewport.addEventListener("keydown", (e) => {
  if (e.key === " " && run !== undefined) {
    e.preventDefault();
    if (playing) stop();
    else play();
  }
});
view.setCompare(($<HTMLSelectElement>("compare").value as Compare));
showMode();
void loadInfo();

function snapshot(positions: Float32Array | undefined, current: Run, index: number | undefined) {
  if (positions === undefined || index === undefined) return null;
  return { kind: current.kind, index, t: current.header.times[index]!, count: current.header.count,
    positions: Array.from(positions) };
}

declare global {
  interface Window {
    shapespace: {
      frame(): ReturnType<typeof snapshot>;
      linearFrame(): ReturnType<typeof snapshot>;
      state(): Record<string, unknown>;
    };
  }
}

window.shapespace = {
  /** The shape-space frame on screen: kind, index, t, count and the flat positions. */
  frame() {
    const current = run;
    if (current === undefined || current.shown === undefined) return null;
    return snapshot(current.shape[current.shown], current, current.shown);
  },
  /** The linear baseline frame on screen (null when there is none yet). */
  linearFrame() {
    const current = run;
    if (current === undefined || current.shown === undefined) return null;
    return snapshot(linearAt(current, current.shown), current, current.shown);
  },
  state() {
    const current = run;
    return {
      ready: service !== undefined, runs, kind: current?.kind ?? null, method: current?.method ?? null,
      frames: current?.header.frames ?? 0, received: current?.received ?? 0, complete: current?.complete ?? false,
      linearComplete: current === undefined ? false : current.linearSource === "ends" ? current.complete : current.linearComplete,
      bones: current?.kind === "skeleton" ? view.shape.visibleBones : 0, q: current?.q ?? null, playing,
      newIntersections: current?.reports.map((r) => r?.new_intersections ?? null) ?? [],
      markedFaces: view.shape.markedFaces,
    };
  },
};
