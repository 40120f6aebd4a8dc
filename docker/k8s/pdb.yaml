apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: baxter-kinematics
  labels:
    app.kubernetes.io/name: baxter-kinematics
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: baxter-kinematics
