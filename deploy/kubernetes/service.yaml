# The indicial service: one replica (its SQLite database has a single writer, held by a lock),
# its database on a persistent volume, probed on /v1/health.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: indicial-data
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: indicial
  labels: {app: indicial}
spec:
  replicas: 1
  strategy:
    type: Recreate  # the new pod takes the database lock only after the old one released it
  selector:
    matchLabels: {app: indicial}
  template:
    metadata:
      labels: {app: indicial}
    spec:
      securityContext:
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      terminationGracePeriodSeconds: 30  # SIGTERM: running jobs are left to be re-run on start
      containers:
        - name: indicial
          image: indicial:latest
          args: ["serve", "--host", "0.0.0.0", "--port", "8080",
                 "--db", "/var/lib/indicial/indicial.db"]
          ports:
            - {name: http, containerPort: 8080}
          readinessProbe:
            httpGet: {path: /v1/health, port: http}
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /v1/health, port: http}
            initialDelaySeconds: 10
            periodSeconds: 15
            timeoutSeconds: 5
            failureThreshold: 4
          resources:
            requests: {cpu: "1", memory: 256Mi}
            limits: {memory: 1Gi}
          volumeMounts:
            - {name: data, mountPath: /var/lib/indicial}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: indicial-data}
---
apiVersion: v1
kind: Service
metadata:
  name: indicial
spec:
  selector: {app: indicial}
  ports:
    - {name: http, port: 80, targetPort: http}
