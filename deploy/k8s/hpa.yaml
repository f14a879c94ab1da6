# Replicas by CPU: a morph is CPU-bound on its worker (encode, factorisation, every frame).
# At least 2 pods, so one can be drained (pdb.yaml) while the other serves.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: shapespace
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: shapespace
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0
      policies:
        - type: Pods
          value: 2
          periodSeconds: 60
    scaleDown:
      # streams can last minutes; scale down slowly
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 120
