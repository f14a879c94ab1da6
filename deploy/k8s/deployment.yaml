# The shapespace HTTP service: `python -m app.main` from the image of docker/Dockerfile.
# Stateless (every worker holds only its own counters), so it scales by replicas (hpa.yaml).
#
#   kubectl apply -f deploy/k8s/
#
# Readiness is /readyz (200 once a worker has compiled or loaded its numba kernels), liveness
# /healthz (the process answers HTTP). The root filesystem is read-only: /tmp (uploads spooled
# to disk, the metrics directory of the workers) and the numba cache are emptyDirs; an init
# container copies the kernels the image compiled at build into the cache, so a new pod loads
# them instead of compiling (about 0.2 s against several seconds). docs/operations.md explains
# every choice; tests/test_k8s.py validates this against the Kubernetes 1.31 schemas.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: shapespace
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
spec:
  # no `replicas`: the HorizontalPodAutoscaler owns the count (2 to 10)
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: shapespace
      app.kubernetes.io/component: api
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: shapespace
        app.kubernetes.io/component: api
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8000"
        prometheus.io/path: /metrics
    spec:
      automountServiceAccountToken: false
      # preStop sleep (5 s) + SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS (25 s) + margin
      terminationGracePeriodSeconds: 35
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      initContainers:
        - name: numba-cache
          image: shapespace:0.1.0
          imagePullPolicy: IfNotPresent
          # the kernels compiled at build (the image's NUMBA_CACHE_DIR) into the writable cache
          command:
            - python
            - -c
            - "import shutil; shutil.copytree('/tmp/numba-cache', '/var/cache/numba', dirs_exist_ok=True)"
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          resources:
            requests:
              cpu: 100m
              memory: 64Mi
            limits:
              cpu: 500m
              memory: 128Mi
          volumeMounts:
            - name: numba-cache
              mountPath: /var/cache/numba
      containers:
        - name: shapespace
          image: shapespace:0.1.0
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8000
              protocol: TCP
          env:
            # app/settings.py reads every SHAPESPACE_ variable; docs/operations.md lists them
            - name: SHAPESPACE_HOST
              value: "0.0.0.0"
            - name: SHAPESPACE_PORT
              value: "8000"
            - name: SHAPESPACE_WORKERS
              value: "2"
            - name: SHAPESPACE_LOG_LEVEL
              value: info
            - name: SHAPESPACE_MAX_CONCURRENT_MORPHS
              value: "2"
            - name: SHAPESPACE_MORPH_QUEUE_SIZE
              value: "32"
            - name: SHAPESPACE_QUEUE_TIMEOUT_SECONDS
              value: "30"
            - name: SHAPESPACE_SHUTDOWN_TIMEOUT_SECONDS
              value: "25"
            - name: SHAPESPACE_MAX_BODY_BYTES
              value: "134217728"
            - name: SHAPESPACE_MAX_VERTICES
              value: "250000"
            # API keys from a Secret (kubectl create secret generic shapespace-api-keys
            # --from-literal=keys=key1,key2); without the Secret the API is open
            - name: SHAPESPACE_API_KEYS
              valueFrom:
                secretKeyRef:
                  name: shapespace-api-keys
                  key: keys
                  optional: true
            - name: NUMBA_CACHE_DIR
              value: /var/cache/numba
          resources:
            # two uvicorn workers, one CPU each; memory for 2 workers x 2 slots of large meshes
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "2"
              memory: 4Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          startupProbe:
            # liveness waits for the first answer (imports take a few seconds on a busy node)
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 2
            timeoutSeconds: 2
            failureThreshold: 30
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
            successThreshold: 1
          lifecycle:
            # let the endpoints controller and the ingress drop this pod before SIGTERM closes
            # the listening socket; then uvicorn finishes running streams (shutdown timeout)
            preStop:
              sleep:
                seconds: 5
          volumeMounts:
            - name: tmp
              mountPath: /tmp
            - name: numba-cache
              mountPath: /var/cache/numba
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 1Gi
        - name: numba-cache
          emptyDir:
            sizeLimit: 256Mi
