# Voluntary disruptions (node drains, upgrades) take one pod at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: shapespace
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: shapespace
      app.kubernetes.io/component: api
