#!/usr/bin/env python3
"""The largest relative metric differences between `spacearm run` folders, by kind of metric.

Usage: metric-differences.py REF1 NEW1 [REF2 NEW2 ...]: each pair the same scenario, REF at the
reference integrator. Runs whose verdict is `diverging` on either side are left out and listed
(a diverging trajectory's metrics are not converged quantities). A difference is relative to the
reference value; where that is below 1e-9 (a metric at rounding level, e.g. a joint that never
moves), absolute.
"""
import json
import sys

KINDS = [
    ("IAE, ISE, ITAE", ("iae", "ise", "itae")),
    ("effort (int u^T u dt)", ("effort",)),
    ("peak torque", ("peak_torque",)),
    ("overshoot, settling time, recovery time", ("overshoot_pct", "settling_time_s",
                                                 "recovery_time_s")),
    ("steady-state error (last 10 %)", ("steady_state_error_tail",)),
    ("disturbance peak, base rotation (max)", ("disturbance_peak", "base_rotation_max")),
    ("chattering", ("chattering",)),
    ("time outside the boundary layer", ("time_outside_boundary_s",)),
    ("rising shares", ("dV_rising_share", "dVM_rising_share")),
]


def metrics(run):
    """((joint, name), value) of every metric of a run, joints' included (joint "" for the
    run's own)."""
    for key, value in run.items():
        if key == "joints":
            for number, joint in value.items():
                for k, v in joint.items():
                    yield (number, k), v
        elif key != "verdict":
            yield ("", key), value


def runs(folder):
    with open(folder + "/summary.json") as f:
        return {r["controller"]: r for r in json.load(f)["runs"]}


def main(argv):
    worst = {kind: (0.0, "") for kind, _ in KINDS}
    left_out = []
    for ref_dir, new_dir in zip(argv[0::2], argv[1::2]):
        ref, new = runs(ref_dir), runs(new_dir)
        case = ref_dir.rstrip("/").split("/")[-1]
        for controller, r in ref.items():
            n = new[controller]
            if "diverging" in (r["verdict"]["verdict"], n["verdict"]["verdict"]):
                left_out.append(f"{case} / {controller}")
                continue
            b = dict(metrics(n))
            for key, a in metrics(r):
                what = f"{case} / {controller}: " + (f"joint {key[0]} " if key[0] else "") + key[1]
                for kind, names in KINDS:
                    if key[1] not in names or not isinstance(a, (int, float)):
                        continue
                    if not isinstance(b.get(key), (int, float)):
                        worst[kind] = (float("inf"), what + " missing")
                        continue
                    d = abs(b[key] - a) / (abs(a) if abs(a) > 1e-9 else 1.0)
                    if d > worst[kind][0]:
                        worst[kind] = (d, what)
    print("| metric | largest difference | where |")
    print("|---|---|---|")
    for kind, _ in KINDS:
        d, where = worst[kind]
        print(f"| {kind} | {d:.2g} | {where} |")
    if left_out:
        print("\nLeft out (diverging): " + ", ".join(left_out))


if __name__ == "__main__":
    if len(sys.argv) < 3 or len(sys.argv) % 2 == 0:
        sys.exit(__doc__)
    main(sys.argv[1:])
