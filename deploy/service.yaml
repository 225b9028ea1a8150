apiVersion: v1
kind: Service
metadata:
  name: suspension-attitude
  labels:
    app.kubernetes.io/name: suspension-attitude
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: suspension-attitude
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
