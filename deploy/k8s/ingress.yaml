# An example for ingress-nginx: only /v1 is routed from outside (/healthz, /readyz and
# /metrics stay on the in-cluster Service). Streams go out as they are decoded (no response
# buffering), bodies up to SHAPESPACE_MAX_BODY_BYTES (128 MiB), long streams are not cut.
# Change the host, the class and TLS to your cluster's.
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
