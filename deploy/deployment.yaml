# Horizontally scaled: every replica answers any request; job records are in
# PostgreSQL (the Secret suspension-attitude-jobs, key database-url), results on the
# shared volume suspension-attitude-results, job chunks on the Dask cluster
# (dask-scheduler.yaml, dask-workers.yaml).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: suspension-attitude
  labels:
    app.kubernetes.io/name: suspension-attitude
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: suspension-attitude
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: suspension-attitude
        app.kubernetes.io/part-of: suspension-attitude
    spec:
      # preStop sleep (10 s) + drain (5 s) + graceful shutdown (20 s) < 45 s
      terminationGracePeriodSeconds: 45
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: api
          image: suspension-attitude:1.2.0
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8000
              protocol: TCP
          env:
            - name: ATTITUDE_WORKERS
              value: "1"
            - name: ATTITUDE_DRAIN_SECONDS
              value: "5"
            - name: ATTITUDE_GRACEFUL_SHUTDOWN_SECONDS
              value: "20"
            # README "Sizing the budget": (0.8 x 1536 MiB - 40 MiB) / 1 - 65 MiB - 100 MiB
            - name: ATTITUDE_MEMORY_IN_FLIGHT_MIB
              value: "800"
            - name: MPLCONFIGDIR          # matplotlib's cache, on the writable /tmp
              value: /tmp/matplotlib
            - name: ATTITUDE_DATABASE_URL
              valueFrom:
                secretKeyRef:
                  name: suspension-attitude-jobs
                  key: database-url
            - name: ATTITUDE_DASK_SCHEDULER
              value: tcp://suspension-attitude-dask-scheduler:8786
            - name: ATTITUDE_DATA_DIR
              value: /data
            - name: ATTITUDE_RESULTS_URL
              value: /data/results
            - name: TMPDIR                # .npz answers are built here, not in /tmp
              value: /data
          resources:
            requests:
              cpu: 500m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 1536Mi
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 5
            periodSeconds: 10
            failureThreshold: 3
          startupProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 1
            failureThreshold: 30
          lifecycle:
            preStop:
              exec:
                command: ["sleep", "10"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
            - name: results
              mountPath: /data
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
        - name: results
          persistentVolumeClaim:
            claimName: suspension-attitude-results
