# The jobs' results (Parquet files), shared by the API pods that write and serve them:
# ReadWriteMany. With a bucket instead, set ATTITUDE_RESULTS_URL=s3://bucket/prefix
# and drop this claim and its mounts.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: suspension-attitude-results
  labels:
    app.kubernetes.io/name: suspension-attitude-results
    app.kubernetes.io/part-of: suspension-attitude
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 100Gi
