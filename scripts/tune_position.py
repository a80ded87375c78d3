#!/usr/bin/env python3
"""Re-runs the position-loop tuning of docs/tuning.md: the still-air 1 m step task
(scenarios/tuning/step_x_{sea,cea}.yaml) over a grid of MPC_XY_P x MPC_XY_VEL_P_ACC for each
actuation, and applies the rule both share: the smallest mean rms x error after the two steps
with <= 10 cm overshoot, among the points whose grid neighbours also keep <= 10 cm and stay
within 1.5x of its score. Prints the tables (Markdown, * = overshoot > 10 cm) and the choice.
Usage: scripts/tune_position.py [build/hongsim] [-j 2]"""
import argparse, concurrent.futures, json, pathlib, subprocess, tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
XY_P = [0.8, 1.0, 1.4, 1.8, 2.2, 2.6]
VEL_P = [2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
OVERSHOOT_M = 0.10


def fly(hongsim, actuation, p, v, tmp):
    out = pathlib.Path(tmp) / f"{actuation}_{p}_{v}"
    subprocess.run([hongsim, "run", str(ROOT / "scenarios" / "tuning" / f"step_x_{actuation}.yaml"), "--out",
                    str(out), "--quiet", "--set", f"control.MPC_XY_P={p}", "--set",
                    f"control.MPC_XY_VEL_P_ACC={v}"], check=True, stdout=subprocess.DEVNULL)
    m = json.loads((out / "metrics.json").read_text())
    score = 0.5 * (m["x_err_rms_out_m"] + m["x_err_rms_back_m"])
    overshoot = max(m["overshoot_out_m"], -m["overshoot_back_m"])
    return score, overshoot


def choose(cells):
    best = None
    for (i, j), (score, over) in cells.items():
        if over > OVERSHOOT_M:
            continue
        neighbours = [cells.get((i + di, j + dj)) for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))]
        if all(n is None or (n[1] <= OVERSHOOT_M and n[0] <= 1.5 * score) for n in neighbours):
            if best is None or score < cells[best][0]:
                best = (i, j)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hongsim", nargs="?", default=str(ROOT / "build" / "hongsim"))
    ap.add_argument("-j", type=int, default=2)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp, concurrent.futures.ThreadPoolExecutor(a.j) as pool:
        for actuation in ("sea", "cea"):
            jobs = {(i, j): pool.submit(fly, a.hongsim, actuation, p, v, tmp)
                    for i, p in enumerate(XY_P) for j, v in enumerate(VEL_P)}
            cells = {k: f.result() for k, f in jobs.items()}
            best = choose(cells)
            print(f"\n| {actuation.upper()} | " + " | ".join(f"{v:.1f}" for v in VEL_P) + " |")
            print("|---" * (len(VEL_P) + 1) + "|")
            for i, p in enumerate(XY_P):
                row = []
                for j in range(len(VEL_P)):
                    score, over = cells[(i, j)]
                    text = f"{100 * score:.1f}" + ("*" if over > OVERSHOOT_M else "")
                    row.append(f"**{text}**" if (i, j) == best else text)
                print(f"| {p:.1f} | " + " | ".join(row) + " |")
            print(f"\nchosen {actuation}: MPC_XY_P {XY_P[best[0]]}, MPC_XY_VEL_P_ACC {VEL_P[best[1]]}" if best
                  else f"\nno choice for {actuation}")


if __name__ == "__main__":
    main()
