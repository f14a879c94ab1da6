# The shapespace HTTP service: `python -m app.main` (uvicorn, host/port/workers/log level from
# the SHAPESPACE_* environment, see app/settings.py). Build from the repository root:
#
#     docker build -f docker/Dockerfile -t shapespace .
#
# docs/docker.md describes the image; tests/test_docker.py checks it without a Docker engine.

# The CPython CI runs (3.11), Debian bookworm slim: glibc, so numpy/scipy/numba install as wheels.
FROM python:3.11-slim-bookworm

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PIP_NO_CACHE_DIR=1

WORKDIR /srv/shapespace

# OpenBLAS for CHOLMOD's supernodal factorisation (shapespace/blas.py: 0.25 s instead of 0.69 s
# with the wheel's reference BLAS at 166,000 vertices); bookworm's version, pinned.
RUN apt-get update \
    && apt-get install -y --no-install-recommends libopenblas0-pthread=0.3.21+ds-4 \
    && rm -rf /var/lib/apt/lists/*

# Dependencies first, from pyproject.toml alone: the runtime dependencies and the `service` extra,
# without the project itself, so that this layer is rebuilt only when pyproject.toml changes;
# every version pinned by constraints.txt (the versions CI installs; scripts/lock refreshes it).
COPY pyproject.toml constraints.txt ./
RUN python -c "import tomllib; project = tomllib.load(open('pyproject.toml', 'rb'))['project']; reqs = project['dependencies'] + project['optional-dependencies']['service']; print('\n'.join(r for r in reqs if not r.startswith('shapespace')))" > /tmp/requirements.txt \
    && pip install --no-cache-dir -c constraints.txt -r /tmp/requirements.txt \
    && rm /tmp/requirements.txt

# A non-root user; the code below stays owned by root, so the service cannot rewrite it.
# numba (cache=True in shapespace/kernels.py) writes its cache to NUMBA_CACHE_DIR instead.
RUN groupadd --system --gid 10001 shapespace \
    && useradd --system --no-log-init --uid 10001 --gid shapespace \
        --home-dir /home/shapespace --create-home --shell /usr/sbin/nologin shapespace \
    && mkdir -p /tmp/numba-cache \
    && chown shapespace:shapespace /tmp/numba-cache

# The source last: only the two packages the service imports (no tests, no bench, no data),
# installed as the package itself, so the `shapespace` command is there too. Then every numba
# kernel is compiled once into NUMBA_CACHE_DIR, so no request of a new container pays for it.
COPY README.md ./
COPY shapespace/ ./shapespace/
COPY app/ ./app/
RUN pip install --no-cache-dir --no-deps . \
    && NUMBA_CACHE_DIR=/tmp/numba-cache python -m shapespace.warmup \
    && chown -R shapespace:shapespace /tmp/numba-cache

# One BLAS/OpenMP thread per uvicorn worker: the workers are the parallelism.
ENV SHAPESPACE_HOST=0.0.0.0 \
    SHAPESPACE_PORT=8000 \
    SHAPESPACE_WORKERS=2 \
    SHAPESPACE_LOG_LEVEL=info \
    OPENBLAS_NUM_THREADS=1 \
    OMP_NUM_THREADS=1 \
    MKL_NUM_THREADS=1 \
    NUMBA_CACHE_DIR=/tmp/numba-cache

# Numeric, so that orchestrators (runAsNonRoot) can tell it is not root without /etc/passwd.
USER 10001:10001

EXPOSE 8000

# Readiness, not liveness: /readyz is 200 once this worker has compiled (or loaded) its numba
# kernels, 503 before (urlopen raises, exit 1). Standard library only (slim images have no
# curl); the port comes from the environment.
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
    CMD ["python", "-c", "import json, os, sys, urllib.request; port = os.environ.get('SHAPESPACE_PORT', '8000'); r = urllib.request.urlopen(f'http://127.0.0.1:{port}/readyz', timeout=4); sys.exit(0 if r.status == 200 and json.load(r).get('status') == 'ready' else 1)"]

# uvicorn handles SIGTERM itself (finishes in-flight requests, then stops its workers).
CMD ["python", "-m", "app.main"]
