apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: suspension-attitude
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: suspension-attitude
