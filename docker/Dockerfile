# syntax=docker/dockerfile:1
#
# baxter-kinematics: a stateless HTTP/JSON service; build from the repository root:
#   docker build -f docker/Dockerfile -t baxter-kinematics:0.1.0 \
#     --build-arg REVISION="$(git rev-parse HEAD)" .
#
# Stages: chef (cargo-chef) -> planner (dependency recipe) -> builder (dependencies cooked in their
# own layer, rebuilt only when Cargo.toml or Cargo.lock change; then the crate) -> runtime
# (distroless, glibc only, no shell, no package manager, non-root).

ARG RUST_VERSION=1.95

FROM rust:${RUST_VERSION}-slim-bookworm AS chef
WORKDIR /app
# The repository's release profile, as CI builds it (it keeps line tables for profiling; the
# binary is stripped of them when it goes into the image, as scripts/image.sh does).
ENV CARGO_TERM_COLOR=never
RUN cargo install cargo-chef --locked --version "^0.1"

FROM chef AS planner
COPY . .
RUN cargo chef prepare --recipe-path recipe.json

FROM chef AS builder
COPY --from=planner /app/recipe.json recipe.json
RUN cargo chef cook --release --locked --recipe-path recipe.json
COPY . .
RUN cargo build --release --locked --bin baxter-kinematics \
    && ./target/release/baxter-kinematics check-model \
    && strip --strip-debug target/release/baxter-kinematics

# scripts/image.sh builds this same stage FROM scratch with buildah (no Docker engine needed): the
# binary, the shared libraries it links (glibc, libgcc_s: what distroless/cc has), user 65532.
FROM gcr.io/distroless/cc-debian12:nonroot AS runtime
ARG VERSION=0.1.0
ARG REVISION=unknown
LABEL org.opencontainers.image.title="baxter-kinematics" \
      org.opencontainers.image.description="HTTP/JSON service for the kinematics and dynamics of the Baxter robot's two 7-DOF arms" \
      org.opencontainers.image.version="${VERSION}" \
      org.opencontainers.image.revision="${REVISION}" \
      org.opencontainers.image.licenses="MIT OR Apache-2.0"
COPY --from=builder /app/target/release/baxter-kinematics /usr/local/bin/baxter-kinematics
# The model is compiled into the binary; nothing is written at run time (read-only root is fine).
ENV BAXTER_LISTEN=0.0.0.0:8080 \
    BAXTER_LOG_FORMAT=json \
    RUST_LOG=info
USER 65532:65532
EXPOSE 8080
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD ["/usr/local/bin/baxter-kinematics", "healthcheck"]
ENTRYPOINT ["/usr/local/bin/baxter-kinematics"]
CMD ["serve"]
