#!/usr/bin/env python3
"""Consistency checks of the deployment files (no Docker engine or cluster runs here).

Without arguments: docker/compose.yaml and docker/k8s/*.yaml must parse; the Kubernetes objects
must be the ones the service needs; and the three must agree with docker/Dockerfile and the
OpenAPI document: the same port, the same non-root user, probes on routes that exist (/healthz
for liveness, /readyz for readiness), a HEALTHCHECK through the binary's own subcommand and no
curl or wget.

With `--image INSPECT.json --rootfs DIR` (scripts/image_run.sh): the image scripts/image.sh built
(its `buildah inspect` and its mounted root filesystem) must carry what docker/Dockerfile's runtime
stage gives the distroless image: the same ENV, USER, EXPOSE, STOPSIGNAL, HEALTHCHECK (command and
timings), ENTRYPOINT, CMD and labels (version = Cargo.toml's, revision = a git commit), the binary
at the entrypoint's path without debug info, every shared library it needs, each one that
distroless/cc provides, user 65532 in /etc/passwd, and no shell.
"""
import glob
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from image_config import runtime_stage  # noqa: E402

errors = []


def need(cond, msg):
    if not cond:
        errors.append(msg)


def check_manifests():
    import yaml

    dockerfile = open("docker/Dockerfile", encoding="utf-8").read()
    final = dockerfile[dockerfile.rindex("\nFROM "):]
    need("USER 65532:65532" in final, "the runtime stage runs as 65532:65532")
    need("EXPOSE 8080" in final, "the runtime stage exposes 8080")
    need('HEALTHCHECK' in final and '"healthcheck"]' in final, "HEALTHCHECK runs the binary's healthcheck subcommand")
    need("curl" not in dockerfile and "wget" not in dockerfile, "no curl or wget in the image")
    stage = runtime_stage("docker/Dockerfile")
    need(stage["args"].get("VERSION") == cargo_version(), f"Dockerfile ARG VERSION is Cargo.toml's {cargo_version()}")
    for key in ["org.opencontainers.image.version", "org.opencontainers.image.revision"]:
        need(key in stage["labels"], f"the runtime stage is labelled {key}")
    need("strip --strip-debug target/release/baxter-kinematics" in dockerfile, "the Dockerfile strips the binary's debug info (as scripts/image.sh)")
    need("distroless" in final.strip().splitlines()[0] or "scratch" in final.strip().splitlines()[0], "a minimal runtime base")

    paths = json.load(open("openapi/openapi.json", encoding="utf-8"))["paths"]

    compose = yaml.safe_load(open("docker/compose.yaml", encoding="utf-8"))
    api = compose["services"]["api"]
    need(api["build"]["dockerfile"] == "docker/Dockerfile", "compose builds docker/Dockerfile")
    need(any(str(p).endswith(":8080") for p in api["ports"]), "compose publishes 8080")
    need(api["healthcheck"]["test"][-1] == "healthcheck", "compose health check uses the subcommand")
    need(api.get("read_only") is True, "compose runs read-only")

    objs = {}
    for f in sorted(glob.glob("docker/k8s/*.yaml")):
        for doc in yaml.safe_load_all(open(f, encoding="utf-8")):
            if doc and "kind" in doc:
                objs[doc["kind"]] = doc
    for kind in ["Deployment", "Service", "HorizontalPodAutoscaler"]:
        need(kind in objs, f"a {kind} in docker/k8s")
    if "Deployment" in objs:
        spec = objs["Deployment"]["spec"]["template"]["spec"]
        c = spec["containers"][0]
        need(c["ports"][0]["containerPort"] == 8080, "container port 8080")
        need(spec["securityContext"]["runAsUser"] == 65532 and spec["securityContext"]["runAsNonRoot"], "non-root 65532")
        need(c["livenessProbe"]["httpGet"]["path"] == "/healthz", "liveness on /healthz")
        need(c["readinessProbe"]["httpGet"]["path"] == "/readyz", "readiness on /readyz")
        for probe in ["livenessProbe", "readinessProbe", "startupProbe"]:
            if probe in c:
                need(c[probe]["httpGet"]["path"] in paths, f"{probe} path is a route")
        need(c["securityContext"]["readOnlyRootFilesystem"], "read-only root filesystem")
        env = {e["name"]: e.get("value") for e in c["env"]}
        need(env.get("BAXTER_LISTEN") == "0.0.0.0:8080", "listens on all addresses in the pod")
        grace = spec["terminationGracePeriodSeconds"]
        need(grace > int(env.get("BAXTER_SHUTDOWN_TIMEOUT", "30")), "grace period longer than the server's")
        sel = objs["Deployment"]["spec"]["selector"]["matchLabels"]
        if "Service" in objs:
            need(objs["Service"]["spec"]["selector"] == sel, "the Service selects the Deployment's pods")
        if "HorizontalPodAutoscaler" in objs:
            ref = objs["HorizontalPodAutoscaler"]["spec"]["scaleTargetRef"]
            need(ref["kind"] == "Deployment" and ref["name"] == objs["Deployment"]["metadata"]["name"], "the HPA scales it")
            need(c["resources"]["requests"].get("cpu"), "a CPU request (the HPA's utilisation needs one)")

    return f"Dockerfile, compose and {len(objs)} Kubernetes objects agree"


# What gcr.io/distroless/cc-debian12 provides beside the base (glibc, libgcc_s, libstdc++): the
# libraries a FROM-scratch copy may hold so that the distroless image can run the same binary.
DISTROLESS_CC_LIBS = {"ld-linux-x86-64.so.2", "libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0",
                      "librt.so.1", "libgcc_s.so.1", "libstdc++.so.6"}


def cargo_version():
    text = open("Cargo.toml", encoding="utf-8").read()
    return re.search(r'^version = "([^"]+)"', text, re.M).group(1)


def duration_ns(text):
    units = {"ms": 10**6, "s": 10**9, "m": 60 * 10**9, "h": 3600 * 10**9}
    m = re.fullmatch(r"(\d+)(ms|s|m|h)", text)
    return int(m.group(1)) * units[m.group(2)] if m else None


def readelf(flag, path):
    return subprocess.run(["readelf", flag, "-W", path], check=True, capture_output=True, text=True).stdout


def check_image(inspect_path, rootfs):
    stage = runtime_stage("docker/Dockerfile")
    d = json.load(open(inspect_path, encoding="utf-8"))
    oci, docker = d["OCIv1"]["config"], d["Docker"]["config"]
    image_env = dict(e.split("=", 1) for e in oci.get("Env", []))
    for item in stage["env"]:
        name, _, value = item.partition("=")
        need(image_env.get(name) == value, f"image ENV {name}={image_env.get(name)!r}, Dockerfile {value!r}")
    extra = set(image_env) - {e.split("=", 1)[0] for e in stage["env"]} - {"PATH"}
    need(not extra, f"image ENV has variables the Dockerfile does not set: {sorted(extra)}")
    need(oci.get("User") == stage["user"], f"image USER {oci.get('User')!r}, Dockerfile {stage['user']!r}")
    need(oci.get("Entrypoint") == stage["entrypoint"], "the same ENTRYPOINT")
    need(oci.get("Cmd") == stage["cmd"], "the same CMD")
    need(sorted(oci.get("ExposedPorts", {})) == sorted(p if "/" in p else p + "/tcp" for p in stage["expose"]),
         f"the same EXPOSE ({sorted(oci.get('ExposedPorts', {}))})")
    need(oci.get("StopSignal") == stage["stopsignal"], "the same STOPSIGNAL")
    health = docker.get("Healthcheck") or {}
    need(health.get("Test") == ["CMD"] + stage["healthcheck"], f"the same HEALTHCHECK command ({health.get('Test')})")
    for key, field in [("interval", "Interval"), ("timeout", "Timeout"), ("start-period", "StartPeriod")]:
        want = duration_ns(stage["healthcheck_options"].get(key, ""))
        need(health.get(field) == want, f"HEALTHCHECK --{key}: image {health.get(field)} ns, Dockerfile {want} ns")
    need(str(health.get("Retries")) == stage["healthcheck_options"].get("retries"), "the same HEALTHCHECK --retries")
    labels = oci.get("Labels") or {}
    for key, value in stage["labels"].items():
        if "${" not in value:
            need(labels.get(key) == value, f"label {key}")
    version = labels.get("org.opencontainers.image.version")
    need(version == cargo_version(), f"version label {version!r} is Cargo.toml's {cargo_version()!r}")
    revision = labels.get("org.opencontainers.image.revision", "")
    need(re.fullmatch(r"[0-9a-f]{40}(-dirty)?", revision), f"revision label {revision!r} is a git commit")

    binary = rootfs + stage["entrypoint"][0]
    need(os.path.isfile(binary) and os.access(binary, os.X_OK), "the binary at the entrypoint's path")
    libs = []
    if os.path.isfile(binary):
        sections = readelf("-S", binary)
        need(not re.search(r"\.debug_(info|line|str|abbrev)\b", sections), "the binary carries no debug info (stripped, as in the Dockerfile)")
        libs = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", readelf("-d", binary))
        interp = re.search(r"Requesting program interpreter: ([^\]]+)\]", readelf("-l", binary))
        if interp:
            need(os.path.isfile(rootfs + interp.group(1)), f"the program interpreter {interp.group(1)}")
    found = {os.path.basename(p) for p in glob.glob(rootfs + "/**/*.so*", recursive=True)}
    for lib in libs:
        need(lib in found, f"shared library {lib} in the image")
        need(lib in DISTROLESS_CC_LIBS, f"shared library {lib} is one distroless/cc provides")
    passwd = open(rootfs + "/etc/passwd", encoding="utf-8").read() if os.path.isfile(rootfs + "/etc/passwd") else ""
    uid = stage["user"].split(":")[0]
    need(any(l.split(":")[2:3] == [uid] for l in passwd.splitlines()), f"/etc/passwd names user {uid}")
    need(not os.path.exists(rootfs + "/bin/sh"), "no shell in the image (as distroless)")
    need(not any(os.path.exists(rootfs + p) for p in ["/usr/bin/curl", "/usr/bin/wget"]), "no curl or wget")
    return (f"the image's configuration equals docker/Dockerfile's runtime stage; rootfs: the binary, "
            f"{len(libs)} needed libraries ({', '.join(libs)}), all in distroless/cc; user {uid}")


if "--image" in sys.argv:
    args = dict(zip(sys.argv[1::2], sys.argv[2::2]))
    summary = check_image(args["--image"], args["--rootfs"])
else:
    summary = check_manifests()
if errors:
    for e in errors:
        print(f"check_deploy: FAILED: {e}")
    sys.exit(1)
print(f"check_deploy: {summary}")
