// Builds the assets the Python package ships (app/static/), from viewer/src and the pinned npm
// packages (package-lock.json):
//
//   app/static/viewer/  index.html, viewer.js and viewer.css (three.js and the TypeScript client
//                       in clients/typescript/src bundled and minified by esbuild)
//   app/static/docs/    Swagger UI and ReDoc, copied from swagger-ui-dist and redoc
//   app/static/manifest.json
//                       sha256 of every source the build read (outside node_modules, plus the
//                       lockfile) and of every file written: tests/test_viewer.py checks it
//
// `node build.mjs` writes them; `node build.mjs --check` builds in memory and exits 1 if any
// shipped byte differs (the build is deterministic: same sources and lockfile, same bytes).

import { createHash } from "node:crypto";
import { mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join, relative, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "..");
const staticDir = join(root, "app", "static");
const check = process.argv.includes("--check");

const sha256 = (bytes) => createHash("sha256").update(bytes).digest("hex");
const posix = (path) => relative(root, path).split("\\").join("/");
const modules = join(here, "node_modules");
const version = (name) => JSON.parse(readFileSync(join(modules, name, "package.json"), "utf8")).version;

/** Files to ship: path under app/static -> bytes. */
const outputs = new Map();

const result = await esbuild.build({
  absWorkingDir: here,
  entryPoints: { viewer: "src/main.ts" },
  bundle: true,
  minify: true,
  format: "esm",
  target: ["es2022", "chrome111", "firefox114", "safari16.4"],
  legalComments: "eof",
  charset: "utf8",
  metafile: true,
  write: false,
  outdir: join(staticDir, "viewer"),
  logLevel: "warning",
});
for (const file of result.outputFiles) outputs.set(posix(file.path).replace(/^app\/static\//, ""), file.contents);
outputs.set("viewer/index.html", readFileSync(join(here, "src", "index.html")));

const docs = [
  ["swagger-ui-dist", ["swagger-ui-bundle.js", "swagger-ui.css", "favicon-32x32.png", "LICENSE"]],
  ["redoc", ["bundles/redoc.standalone.js", "LICENSE"]],
];
// ReDoc's sidebar draws Redocly's logo from their CDN, unconditionally: point it at an empty
// inline SVG instead, so that /redoc sends no request off this origin (its link stays).
const offline = {
  "redoc.standalone.js": [["https://cdn.redoc.ly/redoc/logo-mini.svg",
    "data:image/svg+xml,%3Csvg xmlns='http://www.w3.org/2000/svg' width='1' height='1'/%3E"]],
};
for (const [pkg, files] of docs) {
  for (const file of files) {
    const name = file.split("/").pop();
    const target = name === "LICENSE" ? `${pkg}.LICENSE.txt` : name;
    let bytes = readFileSync(join(modules, pkg, file));
    for (const [from, to] of offline[name] ?? []) {
      const text = bytes.toString("utf8");
      const count = text.split(from).length - 1;
      if (count !== 1) throw new Error(`${pkg}/${file}: expected ${from} once, found it ${count} times`);
      bytes = Buffer.from(text.replace(from, to), "utf8");
    }
    outputs.set(`docs/${target}`, bytes);
  }
}

// The sources: what esbuild read outside node_modules (viewer/src and the client's src), the
// HTML page, this script and the npm pins (the lockfile fixes every package byte).
const sources = new Set(Object.keys(result.metafile.inputs)
  .map((p) => resolve(here, p))
  .filter((p) => !p.startsWith(modules + "/")));
for (const file of ["src/index.html", "src/env.d.ts", "tsconfig.json", "build.mjs", "package.json", "package-lock.json"]) sources.add(join(here, file));
const manifest = {
  note: "written by `npm run build --prefix viewer`; checked by tests/test_viewer.py",
  packages: Object.fromEntries(["three", "esbuild", "swagger-ui-dist", "redoc"].map((p) => [p, version(p)])),
  sources: Object.fromEntries([...sources].map(posix).sort().map((p) => [p, sha256(readFileSync(join(root, p)))])),
  outputs: Object.fromEntries([...outputs.keys()].sort().map((p) => [p, { sha256: sha256(outputs.get(p)),
    bytes: outputs.get(p).length }])),
};
outputs.set("manifest.json", Buffer.from(JSON.stringify(manifest, null, 2) + "\n"));

if (check) {
  const problems = [];
  for (const [path, bytes] of outputs) {
    let shipped;
    try {
      shipped = readFileSync(join(staticDir, path));
    } catch {
      problems.push(`${path}: missing`);
      continue;
    }
    if (!Buffer.from(bytes).equals(shipped)) problems.push(`${path}: differs from a fresh build`);
  }
  const listed = new Set(outputs.keys());
  for (const path of walk(staticDir)) if (!listed.has(path)) problems.push(`${path}: not written by the build`);
  if (problems.length > 0) {
    console.error(`app/static is stale; run \`npm run build --prefix viewer\`:\n  ${problems.join("\n  ")}`);
    process.exit(1);
  }
  console.log(`app/static matches a fresh build (${outputs.size} files)`);
} else {
  rmSync(staticDir, { recursive: true, force: true });
  for (const [path, bytes] of outputs) {
    mkdirSync(dirname(join(staticDir, path)), { recursive: true });
    writeFileSync(join(staticDir, path), bytes);
  }
  for (const [path, { bytes }] of Object.entries(manifest.outputs)) console.log(`${String(bytes).padStart(9)}  app/static/${path}`);
}

function walk(dir, prefix = "") {
  const out = [];
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = prefix ? `${prefix}/${entry.name}` : entry.name;
    if (entry.isDirectory()) out.push(...walk(join(dir, entry.name), path));
    else out.push(path);
  }
  return out;
}
