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
#
# The sizes (the archive, the unpacked root filesystem, the binary) are checked against the line of
# docs/deployment.md that states them (`The image is X MB as an archive and Y MB unpacked; the
# binary is Z MB.`): more than 10 % off fails. `scripts/image.sh --update-docs` rewrites the line.
set -euo pipefail
cd "$(dirname "$0")/.."

UPDATE_DOCS=no
[ "${1:-}" = "--update-docs" ] && UPDATE_DOCS=yes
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

# The sizes, against what docs/deployment.md says.
unpacked=$(du -sb --apparent-size "$ROOT" | cut -f1)
binary=$(stat -c %s "$ROOT$ENTRY")
python3 - docs/deployment.md "$size" "$unpacked" "$binary" "$UPDATE_DOCS" <<'PY'
import re, sys
path, sizes, update = sys.argv[1], [int(v) / 1e6 for v in sys.argv[2:5]], sys.argv[5] == "yes"
pattern = re.compile(r"The image is ([0-9.]+) MB as an archive and ([0-9.]+) MB unpacked; the binary is ([0-9.]+) MB\.")
line = "The image is %.1f MB as an archive and %.1f MB unpacked; the binary is %.1f MB." % tuple(sizes)
print("image: " + line)
text = open(path, encoding="utf-8").read()
m = pattern.search(text)
if update:
    text = pattern.sub(line, text) if m else text
    open(path, "w", encoding="utf-8").write(text)
    sys.exit(0 if m else f"image: {path} has no line 'The image is ... MB ...' to update")
if not m:
    sys.exit(f"image: {path} does not state the image's sizes ('The image is X MB as an archive and ...')")
said = [float(v) for v in m.groups()]
off = [(what, s, a) for what, s, a in zip(("archive", "unpacked", "binary"), said, sizes) if abs(s - a) > 0.1 * a]
if off:
    sys.exit("image: %s says %s; the image built here is %s: run scripts/image.sh --update-docs"
             % (path, ", ".join("%s %.1f MB" % (w, s) for w, s, _ in off), ", ".join("%s %.1f MB" % (w, a) for w, _, a in off)))
print("image: docs/deployment.md states these sizes (within 10 %)")
PY
