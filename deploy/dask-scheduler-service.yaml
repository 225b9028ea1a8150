# The scheduler's address for the API pods and the workers:
# tcp://suspension-attitude-dask-scheduler:8786 (the dashboard on 8787).
apiVersion: v1
kind: Service
metadata:
  name: suspension-attitude-dask-scheduler
  labels:
    app.kubernetes.io/name: suspension-attitude-dask-scheduler
    app.kubernetes.io/part-of: suspension-attitude
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: suspension-attitude-dask-scheduler
  ports:
    - name: scheduler
      port: 8786
      targetPort: scheduler
      protocol: TCP
    - name: dashboard
      port: 8787
      targetPort: dashboard
      protocol: TCP
