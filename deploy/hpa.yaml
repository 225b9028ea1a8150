apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: suspension-attitude
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: suspension-attitude
  minReplicas: 2
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
