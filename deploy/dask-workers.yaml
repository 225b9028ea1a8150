# Dask workers of the job chunks: the service's own image running `dask worker`, one
# thread per worker process, one process per pod; scale with replicas (README, "Jobs",
# the sizing rule). A worker that dies costs its chunks: the scheduler runs them again.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: suspension-attitude-dask-worker
  labels:
    app.kubernetes.io/name: suspension-attitude-dask-worker
    app.kubernetes.io/part-of: suspension-attitude
    app.kubernetes.io/component: dask-worker
spec:
  replicas: 4
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: suspension-attitude-dask-worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: suspension-attitude-dask-worker
        app.kubernetes.io/part-of: suspension-attitude
        app.kubernetes.io/component: dask-worker
    spec:
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: worker
          image: suspension-attitude:1.0.0
          imagePullPolicy: IfNotPresent
          command: ["dask", "worker", "tcp://suspension-attitude-dask-scheduler:8786",
                    "--preload", "service.jobs.preload",
                    "--nthreads", "1", "--nworkers", "1", "--memory-limit", "1536MiB",
                    "--worker-port", "8788", "--nanny-port", "8789",
                    "--dashboard-address", ":8790", "--local-directory", "/tmp/dask"]
          ports:
            - name: worker
              containerPort: 8788
              protocol: TCP
            - name: nanny
              containerPort: 8789
              protocol: TCP
          env:
            - name: HOME
              value: /tmp
            - name: MPLCONFIGDIR
              value: /tmp/matplotlib
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "1"
              memory: 2Gi
          livenessProbe:
            tcpSocket:
              port: worker
            initialDelaySeconds: 20
            periodSeconds: 10
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 1Gi
