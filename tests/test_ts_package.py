"""The TypeScript client installs the way its README says: `npm pack` in its folder, then
`npm install` of the tarball in another project, whose node imports `@shapespace/client`."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "clients" / "typescript"


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("npm") is None or not (PACKAGE / "node_modules" / "typescript").is_dir(),
                    reason="needs npm and `npm ci --prefix clients/typescript` (.ci/run does both)")
def test_the_packed_client_installs_and_imports(tmp_path):
    version = json.loads((PACKAGE / "package.json").read_text())["version"]
    packed = subprocess.run(["npm", "pack", "--pack-destination", tmp_path], cwd=PACKAGE, capture_output=True,
                            text=True, timeout=300)
    assert packed.returncode == 0, packed.stderr
    tarball = tmp_path / f"shapespace-client-{version}.tgz"
    assert tarball.is_file()
    project = tmp_path / "project"
    project.mkdir()
    (project / "package.json").write_text(json.dumps({"name": "user", "version": "1.0.0", "type": "module"}))
    install = subprocess.run(["npm", "install", "--no-audit", "--no-fund", str(tarball)], cwd=project,
                             capture_output=True, text=True, timeout=300)
    assert install.returncode == 0, install.stderr
    (project / "use.mjs").write_text('import { Client, MESH_OPTIONS, APIError } from "@shapespace/client";\n'
                                     'const c = new Client({ baseUrl: "http://127.0.0.1:9" });\n'
                                     'console.log(JSON.stringify([typeof Client, typeof APIError, MESH_OPTIONS]));\n')
    run = subprocess.run(["node", "use.mjs"], cwd=project, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout) == ["function", "function", ["candidates", "budget", "iterations", "first_edges"]]


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("npm") is None, reason="needs npm")
def test_installing_the_folder_builds_it(tmp_path):
    """`npm install ./clients/typescript` of a fresh clone's folder (no node_modules, no dist):
    npm links it and its `prepare` step installs the compiler there and builds dist/src."""
    folder = tmp_path / "typescript"
    shutil.copytree(PACKAGE, folder, ignore=shutil.ignore_patterns("node_modules", "dist"))
    project = tmp_path / "project"
    project.mkdir()
    (project / "package.json").write_text(json.dumps({"name": "user", "version": "1.0.0", "type": "module"}))
    install = subprocess.run(["npm", "install", "--no-audit", "--no-fund", str(folder)], cwd=project,
                             capture_output=True, text=True, timeout=600)
    assert install.returncode == 0, install.stderr
    (project / "use.mjs").write_text('import { Client, MESH_OPTIONS } from "@shapespace/client";\n'
                                     'console.log(JSON.stringify([typeof Client, MESH_OPTIONS.length]));\n')
    run = subprocess.run(["node", "use.mjs"], cwd=project, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout) == ["function", 4]
