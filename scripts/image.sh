#!/usr/bin/env bash
# Builds the service's container image with buildah, without a Docker engine and without pulling
# a base image: FROM scratch, holding the release binary (debug info stripped), the shared
# libraries `ldd` lists for it, and an /etc/passwd and /etc/group naming user 65532 (`nonroot`,
# as in the distroless base). The image's configuration (ENV, USER, EXPOSE, STOPSIGNAL,
# HEALTHCHECK, ENTRYPOINT, CMD, LABELs) is docker/Dockerfile's runtime stage itself: the
# Containerfile built here is that stage with its FROM replaced by `scratch` and its COPY by the
# staged root filesystem, so the two cannot drift. Docker format, so the HEALTHCHECK is kept.
#
# Writes target/image/baxter-kinematics.oci.tar (an OCI archive whose manifest and configuration
# are Docker's v2s2, which keep the HEALTHCHECK: `podman load -i FILE`, `docker load -i FILE`) and
# target/image/inspect.json (`buildah inspect` of the image). Installs buildah (Debian) if
# missing. Run as root (buildah's chroot isolation). Builds the release binary if it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN=${BIN:-target/release/baxter-kinematics}
OUT=${OUT:-target/image}
NAME=baxter-kinematics
if ! command -v buildah >/dev/null; then
  echo "image: installing buildah (Debian)"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq -o DPkg::Lock::Timeout=600 buildah >/dev/null
fi
[ -x "$BIN" ] || cargo build --release --locked --bin "$NAME"

VERSION=$("$BIN" --version | awk '{print $2}')
REVISION=$(git rev-parse HEAD 2>/dev/null || echo unknown)
if [ "$REVISION" != unknown ] && [ -n "$(git status --porcelain --untracked-files=no 2>/dev/null)" ]; then
  REVISION="$REVISION-dirty"
fi
TAG="localhost/$NAME:$VERSION"

mkdir -p "$OUT"
CTX=$(mktemp -d)
trap 'rm -rf "$CTX"' EXIT
ROOT="$CTX/rootfs"
eval "$(python3 scripts/image_config.py docker/Dockerfile)"
ENTRY=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])[0])' "$IMAGE_ENTRYPOINT")

# The binary, at the entrypoint's path, without debug info (docker/Dockerfile strips it alike).
mkdir -p "$ROOT$(dirname "$ENTRY")"
strip --strip-debug -o "$ROOT$ENTRY" "$BIN"
chmod 0755 "$ROOT$ENTRY"

# Every shared library the dynamic loader resolves (and the loader), at the path it resolves.
libs=$(ldd "$BIN" | awk '$2 == "=>" && $3 ~ /^\// {print $3} $1 ~ /^\// {print $1}' | sort -u)
for lib in $libs; do
  mkdir -p "$ROOT$(dirname "$lib")"
  cp -L "$lib" "$ROOT$lib"
done

# The user of the distroless base (USER 65532:65532 resolves by number either way; the names are
# for tools that look them up), and a /tmp as it has.
mkdir -p "$ROOT/etc" "$ROOT/tmp"
chmod 1777 "$ROOT/tmp"
printf '%s\n' 'root:x:0:0:root:/root:/sbin/nologin' 'nobody:x:65534:65534:nobody:/nonexistent:/sbin/nologin' \
  'nonroot:x:65532:65532:nonroot:/home/nonroot:/sbin/nologin' >"$ROOT/etc/passwd"
printf '%s\n' 'root:x:0:' 'nobody:x:65534:' 'nonroot:x:65532:' >"$ROOT/etc/group"

# docker/Dockerfile's runtime stage, FROM scratch and with the staged files.
python3 - docker/Dockerfile "$CTX/Containerfile" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
stage = text[text.rindex("\nFROM ") + 1:]
lines = stage.splitlines()
assert lines[0].startswith("FROM "), lines[0]
lines[0] = "FROM scratch"
copies = [i for i, l in enumerate(lines) if re.match(r"COPY --from=builder ", l)]
assert len(copies) == 1, "the runtime stage copies one file from the builder"
lines[copies[0]] = "COPY rootfs/ /"
open(sys.argv[2], "w", encoding="utf-8").write("\n".join(lines) + "\n")
PY

buildah rmi -f "$TAG" >/dev/null 2>&1 || true
buildah bud --quiet --isolation=chroot --format docker --layers=false \
  --build-arg "VERSION=$VERSION" --build-arg "REVISION=$REVISION" \
  -f "$CTX/Containerfile" -t "$TAG" "$CTX" >/dev/null
rm -f "$OUT/$NAME.oci.tar"
# An OCI layout holding the Docker (v2s2) manifest and configuration: converting them to OCI's
# would drop the HEALTHCHECK, which OCI's image configuration has no field for.
buildah push --quiet --format v2s2 "$TAG" "oci-archive:$OUT/$NAME.oci.tar:$TAG"
buildah inspect --type image "$TAG" >"$OUT/inspect.json"

size=$(stat -c %s "$OUT/$NAME.oci.tar")
echo "image: $TAG ($REVISION) -> $OUT/$NAME.oci.tar, $(awk -v s="$size" 'BEGIN {printf "%.1f MB", s / 1e6}')"
echo "image: contents: $ENTRY, $(echo "$libs" | wc -w) shared libraries ($(echo $libs | tr ' ' ',')), /etc/passwd, /etc/group, /tmp"
