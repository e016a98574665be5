#!/usr/bin/env python3
"""Writes scipy_vectors.json: conformance vectors from scipy's Rotation.

gimbal_math is tested against these (tests/scipy_conformance.rs) without
needing scipy at test time. Regenerate after changing the cases:

    pip install scipy numpy
    python3 crates/gimbal_math/tests/conformance/generate_scipy_vectors.py

Quaternions are written scalar first, (w, x, y, z), as Gimbal's text format
writes them (scipy stores (x, y, z, w)). Angles are in radians.
"""
import json
import pathlib
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQUENCES = ORDERS + [s.lower() for s in ORDERS]

rng = np.random.default_rng(20261212)


def wxyz(r):
    x, y, z, w = r.as_quat()
    return [float(w), float(x), float(y), float(z)]


def euler_with_lock(r, seq):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = r.as_euler(seq)
    lock = any("Gimbal lock" in str(w.message) for w in caught)
    return {"angles": [float(a) for a in angles], "gimbal_lock": lock}


def describe(r):
    rotvec = r.as_rotvec()
    angle = float(np.linalg.norm(rotvec))
    return {
        "quat": wxyz(r),
        "matrix": r.as_matrix().tolist(),
        "rotvec": rotvec.tolist(),
        "angle": angle,
        "euler": {seq: euler_with_lock(r, seq) for seq in SEQUENCES},
    }


def special_rotations():
    """Angles where libraries go wrong: 0, tiny, near and at 180°, gimbal lock."""
    axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [-0.3, 0.8, -0.52]]
    cases = [Rotation.identity()]
    for axis in axes:
        n = np.array(axis, float) / np.linalg.norm(axis)
        for deg in [1e-7, 1e-3, 90.0, 179.9999, 180.0]:
            cases.append(Rotation.from_rotvec(np.radians(deg) * n))
    # Gimbal lock in every sequence: the middle angle at its limit.
    for seq in SEQUENCES:
        proper = seq[0].lower() == seq[2].lower()
        for middle in ([0.0, 180.0] if proper else [90.0, -90.0]):
            cases.append(Rotation.from_euler(seq, [37.0, middle, -21.0], degrees=True))
    return cases


def main():
    rotations = [Rotation.from_quat(q) for q in Rotation.random(40, random_state=7).as_quat()]
    rotations += special_rotations()

    euler_inputs = []
    for seq in SEQUENCES:
        for _ in range(6):
            angles = rng.uniform(-np.pi, np.pi, 3)
            euler_inputs.append({"seq": seq, "angles": angles.tolist(), "quat": wxyz(Rotation.from_euler(seq, angles))})

    slerps = []
    pairs = [(Rotation.random(random_state=s), Rotation.random(random_state=s + 100)) for s in range(8)]
    base = Rotation.from_euler("xyz", [10, 20, 30], degrees=True)
    pairs += [
        (base, base),  # identical endpoints
        (base, Rotation.from_quat(-base.as_quat())),  # antipodal quaternions, the same rotation
        (base, base * Rotation.from_rotvec([1e-9, 0, 0])),  # nearly parallel
        (base, base * Rotation.from_rotvec([0, 0, np.radians(179.0)])),  # almost half a turn apart
    ]
    for r0, r1 in pairs:
        both = Rotation.from_quat([r0.as_quat(), r1.as_quat()])
        slerp = Slerp([0.0, 1.0], both)
        for t in [0.0, 0.25, 0.5, 0.8, 1.0]:
            slerps.append({"from": wxyz(r0), "to": wxyz(r1), "t": t, "result": wxyz(slerp([t])[0])})

    out = {
        "generator": "generate_scipy_vectors.py",
        "scipy_version": scipy.__version__,
        "rotations": [describe(r) for r in rotations],
        "euler_to_quat": euler_inputs,
        "slerp": slerps,
    }
    path = pathlib.Path(__file__).with_name("scipy_vectors.json")
    path.write_text(json.dumps(out, indent=None, separators=(",", ":")) + "\n")
    print(f"wrote {path} ({path.stat().st_size} bytes) with scipy {scipy.__version__}")


if __name__ == "__main__":
    main()
