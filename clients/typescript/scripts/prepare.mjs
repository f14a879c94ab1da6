/**
 * npm's `prepare` step: compile src/ into dist/src, the files the package's exports name.
 *
 * It runs on `npm pack` and on `npm install ./clients/typescript` in another project, which
 * links this folder but does not install its devDependencies: the compiler is installed here
 * first (`npm ci`, lifecycle scripts off, so this step does not run again) when it is missing.
 */

import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";

const here = new URL("..", import.meta.url);
const tsc = new URL("node_modules/typescript/bin/tsc", here);
const run = (command, args) => execFileSync(command, args, { cwd: here, stdio: "inherit" });

if (!existsSync(tsc)) {
  const npm = process.env.npm_execpath;
  const args = ["ci", "--ignore-scripts", "--no-audit", "--no-fund", "--loglevel=error"];
  if (npm) run(process.execPath, [npm, ...args]);
  else run("npm", args);
}
run(process.execPath, [tsc.pathname, "-p", "tsconfig.json"]);
