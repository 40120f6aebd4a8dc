apiVersion: apps/v1
kind: Deployment
metadata:
  name: baxter-kinematics
  labels:
    app.kubernetes.io/name: baxter-kinematics
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: baxter-kinematics
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: baxter-kinematics
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      # Longer than the server's grace period for in-flight requests plus the preStop pause.
      terminationGracePeriodSeconds: 45
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 65532
        runAsGroup: 65532
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: api
          image: baxter-kinematics:0.1.0
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          env:
            - name: BAXTER_LISTEN
              value: "0.0.0.0:8080"
            - name: BAXTER_LOG_FORMAT
              value: json
            - name: RUST_LOG
              value: info
            - name: BAXTER_MAX_CONCURRENCY
              value: "512"
            - name: BAXTER_REQUEST_TIMEOUT_MS
              value: "30000"
            - name: BAXTER_SHUTDOWN_TIMEOUT
              value: "30"
            # Optional: create the secret to require a bearer token on everything but the probes.
            - name: BAXTER_AUTH_TOKEN
              valueFrom:
                secretKeyRef:
                  name: baxter-kinematics
                  key: auth-token
                  optional: true
          resources:
            requests:
              cpu: 250m
              memory: 64Mi
            limits:
              cpu: "2"
              memory: 256Mi
          startupProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 1
            failureThreshold: 30
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          lifecycle:
            # Let the endpoints controller take the pod out of the Service before SIGTERM
            # (the image has no shell; the sleep action needs Kubernetes 1.30 or later).
            preStop:
              sleep:
                seconds: 5
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
