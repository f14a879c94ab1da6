# An example for ingress-nginx: only /v1 is routed from outside (/healthz, /readyz and
# /metrics stay on the in-cluster Service). Streams go out as they are decoded (no response
# buffering), bodies up to SHAPESPACE_MAX_BODY_BYTES (128 MiB), long streams are not cut.
# Change the host, the class and TLS to your cluster's.
#
# Two Ingresses on one host: /v1 goes round robin to the Service shapespace; /v1/meshes (the
# longer prefix wins) goes to the Service shapespace-meshes, the same pods, by a consistent
# hash of the X-Shapespace-Topology header (the topology id the Python and TypeScript clients
# send with every mesh request), so that repeat requests of one mesh reach the pod whose
# workers hold its faces and its precomputation. ingress-nginx keeps the balancing per Service,
# hence the second Service; requests without the header share one hash key (one pod).
# docs/operations.md explains it.
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: shapespace
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
  annotations:
    nginx.ingress.kubernetes.io/proxy-body-size: 128m
    nginx.ingress.kubernetes.io/proxy-buffering: "off"
    nginx.ingress.kubernetes.io/proxy-read-timeout: "300"
    nginx.ingress.kubernetes.io/proxy-send-timeout: "300"
spec:
  ingressClassName: nginx
  tls:
    - hosts:
        - shapespace.example.com
      secretName: shapespace-tls
  rules:
    - host: shapespace.example.com
      http:
        paths:
          - path: /v1
            pathType: Prefix
            backend:
              service:
                name: shapespace
                port:
                  name: http
---
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: shapespace-meshes
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
  annotations:
    nginx.ingress.kubernetes.io/proxy-body-size: 128m
    nginx.ingress.kubernetes.io/proxy-buffering: "off"
    nginx.ingress.kubernetes.io/proxy-read-timeout: "300"
    nginx.ingress.kubernetes.io/proxy-send-timeout: "300"
    # consistent hashing on the header the clients send (shapespace_client.TOPOLOGY_HEADER)
    nginx.ingress.kubernetes.io/upstream-hash-by: "$http_x_shapespace_topology"
spec:
  ingressClassName: nginx
  tls:
    - hosts:
        - shapespace.example.com
      secretName: shapespace-tls
  rules:
    - host: shapespace.example.com
      http:
        paths:
          - path: /v1/meshes
            pathType: Prefix
            backend:
              service:
                name: shapespace-meshes
                port:
                  name: http
