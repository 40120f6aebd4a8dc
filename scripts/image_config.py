#!/usr/bin/env python3
"""Prints what docker/Dockerfile's runtime stage runs, for scripts/smoke.sh to run the same.

Reads the last stage's ENV, USER, ENTRYPOINT, CMD and HEALTHCHECK and prints shell assignments:
IMAGE_ENV (NAME=VALUE words), IMAGE_USER, IMAGE_ENTRYPOINT, IMAGE_CMD, IMAGE_HEALTHCHECK (words of
the exec forms, as JSON arrays) — so the smoke test cannot drift from the image.
"""
import json
import shlex
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "docker/Dockerfile"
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
final = stages[-1]
env, user, entry, cmd, health = [], "", [], [], []
for line in final:
    word, _, rest = line.partition(" ")
    word = word.upper()
    if word == "ENV":
        env += shlex.split(rest)
    elif word == "USER":
        user = rest.strip()
    elif word == "ENTRYPOINT":
        entry = json.loads(rest)
    elif word == "CMD":
        cmd = json.loads(rest)
    elif word == "HEALTHCHECK":
        health = json.loads(rest[rest.index("CMD") + 3:].strip())
for name, value in [("IMAGE_ENV", " ".join(env)), ("IMAGE_USER", user), ("IMAGE_ENTRYPOINT", json.dumps(entry)),
                    ("IMAGE_CMD", json.dumps(cmd)), ("IMAGE_HEALTHCHECK", json.dumps(health))]:
    print(f"{name}={shlex.quote(value)}")
