# docker compose -f docker/compose.yaml up --build
# The service is stateless: scale it with `--scale api=N` behind any load balancer.
name: baxter-kinematics

services:
  api:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: baxter-kinematics:0.1.0
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      BAXTER_LOG_FORMAT: json
      RUST_LOG: info
      BAXTER_MAX_CONCURRENCY: "512"
      BAXTER_REQUEST_TIMEOUT_MS: "30000"
      # Set BAXTER_AUTH_TOKEN in the shell (or an .env file) to require a bearer token.
      BAXTER_AUTH_TOKEN: ${BAXTER_AUTH_TOKEN:-}
      BAXTER_CORS_ORIGINS: ${BAXTER_CORS_ORIGINS:-}
    read_only: true
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true
    # Longer than the server's own grace period (BAXTER_SHUTDOWN_TIMEOUT, 30 s) for in-flight requests.
    stop_grace_period: 35s
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "/usr/local/bin/baxter-kinematics", "healthcheck"]
      interval: 10s
      timeout: 3s
      start_period: 5s
      retries: 3
    deploy:
      resources:
        limits:
          cpus: "2"
          memory: 256M
