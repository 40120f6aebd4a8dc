#!/usr/bin/env bash
# Vendors three.js for the viewer from the npm registry: the minified module, the add-ons the
# page uses (OrbitControls, TransformControls, GLTFLoader and the BufferGeometryUtils it imports)
# and the licence, into src/viewer/assets/three/. The version is pinned here; the page's import
# map points `three` at three.module.min.js. Run from the repository root.
set -euo pipefail
VERSION=0.178.0
OUT=src/viewer/assets/three
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && npm pack --silent "three@$VERSION" >/dev/null && tar xzf "three-$VERSION.tgz")
pkg=$tmp/package
rm -rf "$OUT"
mkdir -p "$OUT/addons/controls" "$OUT/addons/loaders" "$OUT/addons/utils"
cp "$pkg/LICENSE" "$OUT/LICENSE"
cp "$pkg/build/three.module.min.js" "$pkg/build/three.core.min.js" "$OUT/"
cp "$pkg/examples/jsm/controls/OrbitControls.js" "$pkg/examples/jsm/controls/TransformControls.js" "$OUT/addons/controls/"
cp "$pkg/examples/jsm/loaders/GLTFLoader.js" "$OUT/addons/loaders/"
cp "$pkg/examples/jsm/utils/BufferGeometryUtils.js" "$OUT/addons/utils/"
integrity=$(cd "$tmp" && npm view --silent "three@$VERSION" dist.integrity)
printf 'three %s (npm), %s\nMIT licence: LICENSE\n' "$VERSION" "$integrity" >"$OUT/VERSION"
echo "vendored three $VERSION into $OUT"
