#!/usr/bin/env python3
"""Re-measures the table of tests/scenario_regression_test.cpp after an intended physics or
controller change: flies every short run with seeds 1-5 and prints the new kRuns entries
(seed-1 value, seed-to-seed standard deviation). Paste them into the test and say why in the
commit. Usage: scripts/measure_regression.py [build/hongsim] [-j 2]"""
import argparse, concurrent.futures, json, pathlib, re, statistics, subprocess, tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
TEST = ROOT / "tests" / "scenario_regression_test.cpp"


def cases():
    text = TEST.read_text()
    for m in re.finditer(r'\{"(\w+)", ([\d.]+), \{((?:\{"\w+", [-\d.]+, [\d.]+\},? ?)+)\}\}', text):
        metrics = re.findall(r'\{"(\w+)", [-\d.]+, [\d.]+\}', m.group(3))
        yield m.group(1), m.group(2), metrics


def fly(hongsim, scenario, duration, seed, tmp):
    out = pathlib.Path(tmp) / f"{scenario}_{seed}"
    subprocess.run([hongsim, "run", str(ROOT / "scenarios" / f"{scenario}.yaml"), "--out", str(out), "--seed",
                    str(seed), "--set", f"duration={duration}", "--quiet"], check=True, stdout=subprocess.DEVNULL)
    return json.loads((out / "metrics.json").read_text())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hongsim", nargs="?", default=str(ROOT / "build" / "hongsim"))
    ap.add_argument("-j", type=int, default=2)
    a = ap.parse_args()
    runs = list(cases())
    with tempfile.TemporaryDirectory() as tmp, concurrent.futures.ThreadPoolExecutor(a.j) as pool:
        jobs = {(s, k): pool.submit(fly, a.hongsim, s, d, k, tmp) for s, d, _ in runs for k in range(1, 6)}
        for s, d, metrics in runs:
            got = [jobs[(s, k)].result() for k in range(1, 6)]
            cells = ", ".join('{"%s", %.4f, %.4f}' % (m, got[0][m], statistics.stdev(g[m] for g in got))
                              for m in metrics)
            print('    {"%s", %s, {%s}},' % (s, d, cells))


if __name__ == "__main__":
    main()
