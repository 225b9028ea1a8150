# The Dask scheduler of the job chunks: the service's own image running `dask scheduler`.
# One replica: the scheduler holds the cluster's state (the database holds the jobs').
apiVersion: apps/v1
kind: Deployment
metadata:
  name: suspension-attitude-dask-scheduler
  labels:
    app.kubernetes.io/name: suspension-attitude-dask-scheduler
    app.kubernetes.io/part-of: suspension-attitude
    app.kubernetes.io/component: dask-scheduler
spec:
  replicas: 1
  revisionHistoryLimit: 5
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: suspension-attitude-dask-scheduler
  template:
    metadata:
      labels:
        app.kubernetes.io/name: suspension-attitude-dask-scheduler
        app.kubernetes.io/part-of: suspension-attitude
        app.kubernetes.io/component: dask-scheduler
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: scheduler
          image: suspension-attitude:1.0.0
          imagePullPolicy: IfNotPresent
          command: ["dask", "scheduler", "--port", "8786", "--dashboard-address", ":8787"]
          ports:
            - name: scheduler
              containerPort: 8786
              protocol: TCP
            - name: dashboard
              containerPort: 8787
              protocol: TCP
          env:
            - name: HOME
              value: /tmp
          resources:
            requests:
              cpu: 250m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 1Gi
          readinessProbe:
            tcpSocket:
              port: scheduler
            periodSeconds: 5
          livenessProbe:
            tcpSocket:
              port: scheduler
            initialDelaySeconds: 10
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
            sizeLimit: 256Mi
