# The Dask cluster takes connections only from the service's own pods (the API pods
# submitting chunks, the scheduler and the workers among themselves).
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: suspension-attitude-dask
  labels:
    app.kubernetes.io/part-of: suspension-attitude
spec:
  podSelector:
    matchExpressions:
      - key: app.kubernetes.io/component
        operator: In
        values: ["dask-scheduler", "dask-worker"]
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - podSelector:
            matchLabels:
              app.kubernetes.io/part-of: suspension-attitude
