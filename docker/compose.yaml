# The shapespace service, built from the repository root with docker/Dockerfile:
#
#     docker compose -f docker/compose.yaml up --build
#
# Every SHAPESPACE_* value can be overridden from the shell or a .env file beside this file;
# the defaults below are those of app/settings.py. API keys are passed through, never written here.

services:
  shapespace:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: shapespace:latest
    ports:
      - "8000:8000"
    environment:
      SHAPESPACE_WORKERS: ${SHAPESPACE_WORKERS:-2}
      SHAPESPACE_LOG_LEVEL: ${SHAPESPACE_LOG_LEVEL:-info}
      SHAPESPACE_API_KEYS: ${SHAPESPACE_API_KEYS:-}
      SHAPESPACE_CORS_ORIGINS: ${SHAPESPACE_CORS_ORIGINS:-}
      SHAPESPACE_MAX_BODY_BYTES: ${SHAPESPACE_MAX_BODY_BYTES:-134217728}
      SHAPESPACE_MAX_VERTICES: ${SHAPESPACE_MAX_VERTICES:-250000}
      SHAPESPACE_MAX_JOINTS: ${SHAPESPACE_MAX_JOINTS:-10000}
      SHAPESPACE_MAX_FRAMES: ${SHAPESPACE_MAX_FRAMES:-2000}
      SHAPESPACE_MAX_OUTPUT_BYTES: ${SHAPESPACE_MAX_OUTPUT_BYTES:-2147483648}
      SHAPESPACE_MAX_WORK: ${SHAPESPACE_MAX_WORK:-200000000}
      SHAPESPACE_MAX_DOCUMENT_BYTES: ${SHAPESPACE_MAX_DOCUMENT_BYTES:-134217728}
      SHAPESPACE_HEADER_TIMEOUT_SECONDS: ${SHAPESPACE_HEADER_TIMEOUT_SECONDS:-10}
      SHAPESPACE_BODY_TIMEOUT_SECONDS: ${SHAPESPACE_BODY_TIMEOUT_SECONDS:-30}
      SHAPESPACE_STREAM_WRITE_TIMEOUT_SECONDS: ${SHAPESPACE_STREAM_WRITE_TIMEOUT_SECONDS:-10}
      SHAPESPACE_TOPOLOGY_CACHE_BYTES: ${SHAPESPACE_TOPOLOGY_CACHE_BYTES:-268435456}
    # The image's HEALTHCHECK (readiness, /readyz), restated so that `docker compose ps` shows it
    # from this file.
    healthcheck:
      test:
        - CMD
        - python
        - -c
        - "import json, os, sys, urllib.request; port = os.environ.get('SHAPESPACE_PORT', '8000'); r = urllib.request.urlopen(f'http://127.0.0.1:{port}/readyz', timeout=4); sys.exit(0 if r.status == 200 and json.load(r).get('status') == 'ready' else 1)"
      interval: 30s
      timeout: 5s
      start_period: 20s
      retries: 3
    restart: unless-stopped
    # Time for in-flight streams to finish after SIGTERM before Docker sends SIGKILL.
    stop_grace_period: 30s
    deploy:
      resources:
        limits:
          cpus: "2"
          memory: 4g
