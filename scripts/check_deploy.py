#!/usr/bin/env python3
"""Consistency checks of the deployment files (no Docker engine or cluster runs here).

docker/compose.yaml and docker/k8s/*.yaml must parse; the Kubernetes objects must be the ones
the service needs; and the three must agree with docker/Dockerfile and the OpenAPI document:
the same port, the same non-root user, probes on routes that exist (/healthz for liveness,
/readyz for readiness), a HEALTHCHECK through the binary's own subcommand and no curl or wget.
"""
import glob
import json
import sys

import yaml

errors = []


def need(cond, msg):
    if not cond:
        errors.append(msg)


dockerfile = open("docker/Dockerfile", encoding="utf-8").read()
final = dockerfile[dockerfile.rindex("\nFROM "):]
need("USER 65532:65532" in final, "the runtime stage runs as 65532:65532")
need("EXPOSE 8080" in final, "the runtime stage exposes 8080")
need('HEALTHCHECK' in final and '"healthcheck"]' in final, "HEALTHCHECK runs the binary's healthcheck subcommand")
need("curl" not in dockerfile and "wget" not in dockerfile, "no curl or wget in the image")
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

if errors:
    for e in errors:
        print(f"check_deploy: FAILED: {e}")
    sys.exit(1)
print(f"check_deploy: Dockerfile, compose and {len(objs)} Kubernetes objects agree")
