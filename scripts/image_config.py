#!/usr/bin/env python3
"""Prints what docker/Dockerfile's runtime stage runs, for scripts/smoke.sh to run the same.

Reads the last stage's ENV, USER, ENTRYPOINT, CMD and HEALTHCHECK and prints shell assignments:
IMAGE_ENV (NAME=VALUE words), IMAGE_USER, IMAGE_ENTRYPOINT, IMAGE_CMD, IMAGE_HEALTHCHECK (words of
the exec forms, as JSON arrays) — so the smoke test cannot drift from the image.
scripts/check_deploy.py imports `runtime_stage` to compare a built image with the same stage.
"""
import json
import shlex
import sys


def runtime_stage(path="docker/Dockerfile"):
    """The last stage of a Dockerfile: its instructions and what they configure."""
    lines, cur = [], ""
    for raw in open(path, encoding="utf-8"):
        line = raw.rstrip("\n")
        if not cur and (not line.strip() or line.lstrip().startswith("#")):
            continue
        if line.endswith("\\"):
            cur += line[:-1] + " "
            continue
        lines.append((cur + line).strip())
        cur = ""
    stages = [[]]
    for line in lines:
        if line.upper().startswith("FROM "):
            stages.append([])
        stages[-1].append(line)
    stage = {"lines": stages[-1], "env": [], "user": "", "entrypoint": [], "cmd": [], "healthcheck": [],
             "healthcheck_options": {}, "expose": [], "stopsignal": "", "labels": {}, "args": {}}
    for line in stages[-1]:
        word, _, rest = line.partition(" ")
        word = word.upper()
        if word == "ENV":
            stage["env"] += shlex.split(rest)
        elif word == "USER":
            stage["user"] = rest.strip()
        elif word == "ENTRYPOINT":
            stage["entrypoint"] = json.loads(rest)
        elif word == "CMD":
            stage["cmd"] = json.loads(rest)
        elif word == "HEALTHCHECK":
            options, _, command = rest.partition("CMD")
            stage["healthcheck"] = json.loads(command.strip())
            for opt in shlex.split(options):
                key, _, value = opt.lstrip("-").partition("=")
                stage["healthcheck_options"][key] = value
        elif word == "EXPOSE":
            stage["expose"] += rest.split()
        elif word == "STOPSIGNAL":
            stage["stopsignal"] = rest.strip()
        elif word == "LABEL":
            for item in shlex.split(rest):
                key, _, value = item.partition("=")
                stage["labels"][key] = value
        elif word == "ARG":
            name, _, default = rest.strip().partition("=")
            stage["args"][name] = default
    return stage


if __name__ == "__main__":
    s = runtime_stage(sys.argv[1] if len(sys.argv) > 1 else "docker/Dockerfile")
    for name, value in [("IMAGE_ENV", " ".join(s["env"])), ("IMAGE_USER", s["user"]),
                        ("IMAGE_ENTRYPOINT", json.dumps(s["entrypoint"])), ("IMAGE_CMD", json.dumps(s["cmd"])),
                        ("IMAGE_HEALTHCHECK", json.dumps(s["healthcheck"]))]:
        print(f"{name}={shlex.quote(value)}")
