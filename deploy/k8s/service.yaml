# In-cluster address of the pods of deployment.yaml: http://shapespace/ (port 80 -> 8000).
apiVersion: v1
kind: Service
metadata:
  name: shapespace
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
---
# The same pods for the mesh routes of ingress.yaml, balanced there by topology id
# (ingress-nginx's upstream-hash-by applies per Service).
apiVersion: v1
kind: Service
metadata:
  name: shapespace-meshes
  labels:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: shapespace
    app.kubernetes.io/component: api
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
