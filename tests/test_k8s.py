"""The Kubernetes manifests of deploy/k8s, proved without a cluster.

* yamllint (deploy/k8s/.yamllint.yaml, strict: a warning fails too) on every file;
* every document validated with PyPI ``kubernetes-validate`` against the schemas of Kubernetes
  ``KUBERNETES_VERSION`` in strict mode (an unknown field fails), and the validator shown to
  refuse a broken copy, so that it is really checking;
* the facts the schemas do not check: the objects name each other (selectors, scale target,
  service port, probe ports), probes on /readyz and /healthz, the non-root user is the image's,
  the root filesystem is read-only with emptyDirs for /tmp and NUMBA_CACHE_DIR, the grace period
  covers the preStop sleep and the shutdown timeout, every SHAPESPACE_ variable is a real setting
  of app/settings.py with a valid value;
* and the Deployment's environment run: the init container's copy fills a cache directory, and
  ``python -m app.main`` with the container's env (host and port forced to loopback) answers its
  liveness and readiness probes.
"""

from __future__ import annotations

import copy
import os
import signal
import socket
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import httpx
import pytest
import yaml

from tests.test_docker import ENV as IMAGE_ENV
from tests.test_docker import INSTRUCTIONS

ROOT = Path(__file__).resolve().parents[1]
K8S = ROOT / "deploy" / "k8s"
KUBERNETES_VERSION = "1.31.0"
MANIFESTS = sorted(p for p in K8S.glob("*.yaml") if not p.name.startswith("."))


def load_all() -> dict[str, dict]:
    """Every object by kind, and by ``kind/name`` when its name is not the app's (the second
    Service and Ingress, of the mesh routes)."""
    docs: dict[str, dict] = {}
    for path in MANIFESTS:
        for doc in yaml.safe_load_all(path.read_text()):
            assert doc, f"{path.name}: an empty document"
            own = doc["metadata"]["name"]
            name = doc["kind"] if own == "shapespace" else f"{doc['kind']}/{own}"
            assert name not in docs, f"two {name} objects"
            docs[name] = doc
    return docs


DOCS = load_all()


def deployment() -> dict:
    return DOCS["Deployment"]


def pod_spec() -> dict:
    return deployment()["spec"]["template"]["spec"]


def container() -> dict:
    (found,) = [c for c in pod_spec()["containers"] if c["name"] == "shapespace"]
    return found


def env_of(c: dict) -> dict[str, dict]:
    return {e["name"]: e for e in c.get("env", [])}


def test_the_objects_are_there():
    assert set(DOCS) == {"Deployment", "Service", "HorizontalPodAutoscaler", "PodDisruptionBudget", "Ingress",
                         "Service/shapespace-meshes", "Ingress/shapespace-meshes"}
    assert {p.name for p in MANIFESTS} == {"deployment.yaml", "service.yaml", "hpa.yaml", "pdb.yaml", "ingress.yaml"}


def test_yamllint_passes_strict():
    from yamllint import linter
    from yamllint.config import YamlLintConfig

    config = YamlLintConfig(file=str(K8S / ".yamllint.yaml"))
    problems = [f"{p.name}:{problem.line}:{problem.column} {problem.level} {problem.message} ({problem.rule})"
                for p in MANIFESTS for problem in linter.run(p.read_text(), config, str(p))]
    assert not problems, "\n".join(problems)
    # and the configuration does catch something
    assert list(linter.run("a: 1\na: 2\n", config))


def test_every_document_validates_against_the_kubernetes_schemas():
    import kubernetes_validate

    for kind, doc in DOCS.items():
        try:
            checked = kubernetes_validate.validate(doc, KUBERNETES_VERSION, strict=True)
        except kubernetes_validate.ValidationError as exc:
            pytest.fail(f"{kind}: {exc.message} at {'.'.join(map(str, exc.path))}")
        assert checked == KUBERNETES_VERSION.rsplit(".", 1)[0]


def test_the_validator_refuses_broken_manifests():
    import kubernetes_validate

    broken = copy.deepcopy(deployment())
    broken["spec"]["template"]["spec"]["containers"][0]["readinesProbe"] = {"httpGet": {"path": "/readyz"}}
    with pytest.raises(kubernetes_validate.ValidationError):
        kubernetes_validate.validate(broken, KUBERNETES_VERSION, strict=True)
    wrong_type = copy.deepcopy(DOCS["HorizontalPodAutoscaler"])
    wrong_type["spec"]["minReplicas"] = "two"
    with pytest.raises(kubernetes_validate.ValidationError):
        kubernetes_validate.validate(wrong_type, KUBERNETES_VERSION, strict=True)


def test_the_objects_name_each_other():
    labels = deployment()["spec"]["template"]["metadata"]["labels"]
    assert deployment()["spec"]["selector"]["matchLabels"].items() <= labels.items()
    service = DOCS["Service"]
    assert service["spec"]["selector"].items() <= labels.items()
    assert DOCS["PodDisruptionBudget"]["spec"]["selector"]["matchLabels"].items() <= labels.items()
    target = DOCS["HorizontalPodAutoscaler"]["spec"]["scaleTargetRef"]
    assert (target["apiVersion"], target["kind"], target["name"]) == ("apps/v1", "Deployment",
                                                                      deployment()["metadata"]["name"])
    ports = {p["name"]: p["containerPort"] for p in container()["ports"]}
    assert ports == {"http": int(IMAGE_ENV["SHAPESPACE_PORT"])}
    (service_port,) = service["spec"]["ports"]
    assert service_port["targetPort"] in ports
    meshes = DOCS["Service/shapespace-meshes"]
    assert meshes["spec"]["selector"] == service["spec"]["selector"]
    assert meshes["spec"]["ports"] == service["spec"]["ports"]
    for ingress, target, prefix in ((DOCS["Ingress"], service, "/v1"),
                                    (DOCS["Ingress/shapespace-meshes"], meshes, "/v1/meshes")):
        assert ingress["spec"]["tls"] == DOCS["Ingress"]["spec"]["tls"]
        for rule in ingress["spec"]["rules"]:
            assert rule["host"] == DOCS["Ingress"]["spec"]["rules"][0]["host"]
            for path in rule["http"]["paths"]:
                backend = path["backend"]["service"]
                assert backend["name"] == target["metadata"]["name"]
                assert backend["port"].get("name") == service_port["name"] or \
                    backend["port"].get("number") == service_port["port"]
                assert path["path"] == prefix, "only the API goes outside: not /metrics, /healthz, /readyz"


def test_mesh_routes_are_hashed_by_the_topology_header_the_clients_send():
    from app.routes import meshes

    sys.path.insert(0, str(ROOT / "clients" / "python"))
    from shapespace_client import TOPOLOGY_HEADER

    ts = (ROOT / "clients" / "typescript" / "src" / "client.ts").read_text()
    assert f'export const TOPOLOGY_HEADER = "{TOPOLOGY_HEADER}";' in ts
    variable = "$http_" + TOPOLOGY_HEADER.lower().replace("-", "_")  # nginx's name of the request header
    hashed = DOCS["Ingress/shapespace-meshes"]["metadata"]["annotations"]
    assert hashed["nginx.ingress.kubernetes.io/upstream-hash-by"] == variable
    assert "nginx.ingress.kubernetes.io/upstream-hash-by" not in DOCS["Ingress"]["metadata"]["annotations"]
    plain = {k: v for k, v in hashed.items() if k != "nginx.ingress.kubernetes.io/upstream-hash-by"}
    assert plain == DOCS["Ingress"]["metadata"]["annotations"], "the same body size and timeouts on both"
    # the hashed prefix is the router of every route that takes faces or a topology
    (rule,) = DOCS["Ingress/shapespace-meshes"]["spec"]["rules"]
    assert [p["path"] for p in rule["http"]["paths"]] == ["/v1" + meshes.router.prefix]


def test_probes_readiness_on_readyz_and_liveness_on_healthz():
    c = container()
    assert c["readinessProbe"]["httpGet"]["path"] == "/readyz"
    assert c["livenessProbe"]["httpGet"]["path"] == "/healthz"
    assert c["startupProbe"]["httpGet"]["path"] == "/healthz", "startup gates liveness, not readiness"
    for probe in ("readinessProbe", "livenessProbe", "startupProbe"):
        assert c[probe]["httpGet"]["port"] in {p["name"] for p in c["ports"]}
        assert c[probe]["timeoutSeconds"] < c[probe]["periodSeconds"] or probe == "startupProbe"
    assert "replicas" not in deployment()["spec"], "the HorizontalPodAutoscaler owns the replica count"
    rolling = deployment()["spec"]["strategy"]["rollingUpdate"]
    assert rolling["maxUnavailable"] == 0, "a rollout keeps every ready pod until its successor is ready"


def test_security_context_non_root_read_only_with_writable_emptydirs():
    pod = pod_spec()
    image_user = next(ins.rest for ins in reversed(INSTRUCTIONS) if ins.keyword == "USER")
    uid, gid = (int(x) for x in image_user.split(":"))
    security = pod["securityContext"]
    assert security["runAsNonRoot"] is True
    assert (security["runAsUser"], security["runAsGroup"]) == (uid, gid) == (10001, 10001)
    assert security["seccompProfile"]["type"] == "RuntimeDefault"
    assert pod["automountServiceAccountToken"] is False
    volumes = {v["name"]: v for v in pod["volumes"]}
    for c in [*pod["initContainers"], *pod["containers"]]:
        sc = c["securityContext"]
        assert sc["readOnlyRootFilesystem"] is True and sc["allowPrivilegeEscalation"] is False
        assert sc["capabilities"]["drop"] == ["ALL"]
        assert c["image"] == container()["image"], "the init container copies from the same image"
        for mount in c["volumeMounts"]:
            assert "emptyDir" in volumes[mount["name"]], mount
    mounts = {m["mountPath"]: m["name"] for m in container()["volumeMounts"]}
    cache = env_of(container())["NUMBA_CACHE_DIR"]["value"]
    assert cache in mounts and "/tmp" in mounts, "numba's cache and /tmp must be writable"
    assert cache != IMAGE_ENV["NUMBA_CACHE_DIR"], "the image's compiled cache would be hidden by the mount"
    (init,) = pod["initContainers"]
    script = init["command"][-1]
    assert repr(IMAGE_ENV["NUMBA_CACHE_DIR"]) in script and repr(cache) in script
    assert {m["mountPath"]: m["name"] for m in init["volumeMounts"]} == {cache: mounts[cache]}


def test_resources_and_scaling():
    resources = container()["resources"]
    units = {"Ki": 2**10, "Mi": 2**20, "Gi": 2**30}

    def memory(value: str) -> int:
        return int(value[:-2]) * units[value[-2:]]

    def cpu(value: str) -> float:
        return float(value[:-1]) / 1000 if value.endswith("m") else float(value)

    assert memory(resources["requests"]["memory"]) <= memory(resources["limits"]["memory"])
    assert cpu(resources["requests"]["cpu"]) <= cpu(resources["limits"]["cpu"])
    workers = int(env_of(container())["SHAPESPACE_WORKERS"]["value"])
    assert cpu(resources["requests"]["cpu"]) >= workers, "one CPU per uvicorn worker"
    hpa = DOCS["HorizontalPodAutoscaler"]["spec"]
    assert 2 <= hpa["minReplicas"] < hpa["maxReplicas"]
    assert hpa["metrics"][0]["resource"]["name"] == "cpu", "utilization needs the cpu request above"
    pdb = DOCS["PodDisruptionBudget"]["spec"]
    assert pdb.get("maxUnavailable", 0) == 1 or pdb.get("minAvailable", 0) == hpa["minReplicas"] - 1


def test_grace_period_covers_prestop_and_the_shutdown_timeout():
    from app.settings import Settings

    env = env_of(container())
    timeout = int(env["SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS"]["value"]) if "SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS" \
        in env else Settings.model_fields["shutdown_timeout_seconds"].default
    sleep = container()["lifecycle"]["preStop"]["sleep"]["seconds"]
    assert pod_spec()["terminationGracePeriodSeconds"] >= sleep + timeout + 1


def test_image_tag_is_the_project_version():
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert container()["image"] == f"shapespace:{version}"


def test_environment_uses_real_settings_with_valid_values(monkeypatch):
    from app.settings import Settings

    names = {f"SHAPESPACE_{name.upper()}" for name in Settings.model_fields}
    for c in [*pod_spec()["initContainers"], *pod_spec()["containers"]]:
        env = env_of(c)
        assert {k for k in env if k.startswith("SHAPESPACE_")} <= names, \
            f"{c['name']}: not settings: {sorted(k for k in env if k.startswith('SHAPESPACE_') and k not in names)}"
    env = env_of(container())
    keys = env["SHAPESPACE_API_KEYS"]
    assert "value" not in keys and keys["valueFrom"]["secretKeyRef"]["optional"] is True, \
        "API keys come from a Secret, never from the manifest"
    for key in list(os.environ):
        if key.startswith("SHAPESPACE_"):
            monkeypatch.delenv(key)
    for name, entry in env.items():
        if name.startswith("SHAPESPACE_") and "value" in entry:
            assert isinstance(entry["value"], str), f"{name}: env values are strings"
            monkeypatch.setenv(name, entry["value"])
    settings = Settings()  # raises on an invalid value
    assert settings.port == int(IMAGE_ENV["SHAPESPACE_PORT"]) and settings.host == "0.0.0.0"
    assert settings.workers == int(env["SHAPESPACE_WORKERS"]["value"])
    assert settings.max_body_bytes == 128 * 2**20, "the ingress's proxy-body-size is 128m"
    annotations = DOCS["Ingress"]["metadata"]["annotations"]
    assert annotations["nginx.ingress.kubernetes.io/proxy-body-size"] == f"{settings.max_body_bytes // 2**20}m"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_the_deployment_environment_serves_its_probes(tmp_path, image_kernel_cache):
    """The init container's copy of the cache the image's build compiled (`image_kernel_cache`),
    then the container's env run as `python -m app.main`."""
    image_cache, pod_cache = IMAGE_ENV["NUMBA_CACHE_DIR"], env_of(container())["NUMBA_CACHE_DIR"]["value"]
    built, copied = image_kernel_cache.path, tmp_path / "pod-cache"
    base_env = {k: v for k, v in os.environ.items() if not k.startswith("SHAPESPACE_")}
    (init,) = pod_spec()["initContainers"]
    assert init["command"][:2] == ["python", "-c"]
    script = init["command"][2].replace(repr(image_cache), repr(str(built))).replace(repr(pod_cache), repr(str(copied)))
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    files = sorted(p.relative_to(built) for p in built.rglob("*") if p.is_file())
    assert files and files == sorted(p.relative_to(copied) for p in copied.rglob("*") if p.is_file())

    port = _free_port()
    env = dict(base_env)
    env.update({name: e["value"] for name, e in env_of(container()).items() if "value" in e})
    env.update(SHAPESPACE_HOST="127.0.0.1", SHAPESPACE_PORT=str(port), NUMBA_CACHE_DIR=str(copied))
    c = container()
    log_path = tmp_path / "server.log"
    with open(log_path, "wb") as log:
        proc = subprocess.Popen([sys.executable, "-m", "app.main"], cwd=ROOT, env=env, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)
    try:
        def probe(name: str) -> int | None:
            try:
                return httpx.get(f"http://127.0.0.1:{port}{c[name]['httpGet']['path']}",
                                 timeout=c[name]["timeoutSeconds"]).status_code
            except httpx.TransportError:
                return None

        startup = c["startupProbe"]
        deadline = time.monotonic() + startup["periodSeconds"] * startup["failureThreshold"]
        while probe("startupProbe") != 200:
            assert proc.poll() is None and time.monotonic() < deadline, log_path.read_text()
            time.sleep(0.2)
        assert probe("livenessProbe") == 200
        deadline = time.monotonic() + 60
        while (status := probe("readinessProbe")) != 200:
            assert status in (503, None) and time.monotonic() < deadline, log_path.read_text()
            time.sleep(0.2)
        # the deployment runs two workers behind one port: each connection reaches one of them, and a
        # worker still warming up answers 503, so read the figure from the first worker that answers 200
        while (ready := httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=5)).status_code != 200:
            assert ready.status_code == 503 and time.monotonic() < deadline, ready.text
            time.sleep(0.2)
        seconds = ready.json()["warmup_seconds"]
        compiled = image_kernel_cache.compile_seconds
        print(f"ready with the copied cache: warm-up {seconds:.2f} s (compiling into an empty cache: {compiled:.2f} s)")
        assert seconds < compiled / 2, "the pod's copied cache was not used: the worker compiled again"
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
