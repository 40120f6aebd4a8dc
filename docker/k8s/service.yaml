apiVersion: v1
kind: Service
metadata:
  name: baxter-kinematics
  labels:
    app.kubernetes.io/name: baxter-kinematics
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: baxter-kinematics
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
