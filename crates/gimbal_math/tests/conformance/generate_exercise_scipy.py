#!/usr/bin/env python3
"""Writes exercise_scipy.json: scipy's answers to the committed exercise draws.

exercise_seeds.json lists each exercise's given data (in Gimbal's text
format) for its first seeds; this script reads the given data, works each
exercise out with scipy's Rotation and numpy, and writes the answers that
tests/exercises.rs compares with gimbal_math's expected ones:

    pip install scipy numpy
    python3 crates/gimbal_math/tests/conformance/generate_exercise_scipy.py

"compare" says how: "numbers" entry by entry, "quat" either sign,
"rotation" the same rotation (Euler angles, or a rotation vector).
"""
import json
import math
import pathlib

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

HERE = pathlib.Path(__file__).parent


def numbers(text):
    return [float(x) for x in text.split(",")]


def rotation(spec):
    kind, body = spec.split(":", 1)
    if kind == "axis":
        *axis, angle = numbers(body)
        axis = np.array(axis) / np.linalg.norm(axis)
        return Rotation.from_rotvec(axis * math.radians(angle))
    if kind == "matrix":
        return Rotation.from_matrix(np.array(numbers(body)).reshape(3, 3))
    if kind == "quat":
        w, x, y, z = numbers(body)
        return Rotation.from_quat([x, y, z, w])
    raise ValueError(spec)


def wxyz(r):
    x, y, z, w = r.as_quat()
    return [float(w), float(x), float(y), float(z)]


def factor(text):
    kind, body = text.strip().split(":", 1)
    v = numbers(body)
    m = np.eye(4)
    if kind == "translate":
        m[:3, 3] = v
    elif kind == "scale":
        m[:3, :3] = np.diag(v)
    elif kind == "shearz":
        m[0, 2], m[1, 2] = v
    elif kind in ("rotx", "roty", "rotz"):
        m[:3, :3] = Rotation.from_euler(kind[-1], v[0], degrees=True).as_matrix()
    else:
        raise ValueError(text)
    return m


def stack(text):
    m = np.eye(4)
    for part in text.split("*"):
        m = m @ factor(part)
    return m


def answer(case):
    g = case["given"]
    kind = case["id"]
    if kind == "affine-matrix":
        return "numbers", stack(g["stack"]).flatten().tolist()
    if kind == "affine-point":
        w, v = (1.0, g["p"]) if "p" in g else (0.0, g["d"])
        return "numbers", (stack(g["stack"]) @ np.array(numbers(v) + [w]))[:3].tolist()
    if kind == "matrix-of":
        return "numbers", rotation(g["rotation"]).as_matrix().flatten().tolist()
    if kind == "matrix-inverse":
        return "numbers", rotation(g["rotation"]).inv().as_matrix().flatten().tolist()
    if kind == "euler-angles":
        return "rotation", rotation(g["rotation"]).as_euler(g["convention"], degrees=True).tolist()
    if kind in ("axis-angle-of", "rotvec-of"):
        return "rotation", rotation(g["rotation"]).as_rotvec().tolist()
    if kind == "rodrigues-point":
        return "numbers", rotation(g["rotation"]).apply(numbers(g["p"])).tolist()
    if kind == "quat-of":
        return "quat", wxyz(rotation(g["rotation"]))
    if kind == "quat-product":
        return "quat", wxyz(rotation(g["q1"]) * rotation(g["q2"]))
    if kind == "quat-rotate":
        return "numbers", rotation(g["rotation"]).apply(numbers(g["v"])).tolist()
    if kind == "interp-slerp":
        ends = Rotation.concatenate([rotation(g["from"]), rotation(g["to"])])
        return "quat", wxyz(Slerp([0.0, 1.0], ends)(float(g["t"])))
    return None


def main():
    seeds = json.loads((HERE / "exercise_seeds.json").read_text())
    out = []
    for case in seeds:
        found = answer(case)
        if found is not None:
            how, values = found
            out.append({"id": case["id"], "seed": case["seed"], "compare": how, "answer": [float(x) for x in np.ravel(values)]})
    (HERE / "exercise_scipy.json").write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {len(out)} answers")


if __name__ == "__main__":
    main()
