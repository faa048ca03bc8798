#!/usr/bin/env python3
"""User CPU time of whole ASTEC runs, alternated: each round runs every program once
(the order reversed every other round), so that the runs of a round share the load.

    time_pairs.py [--rounds N] INPUT TRIAL NAME=PROGRAM[,VAR=VALUE...] ...

INPUT is ASTEC's input (the output of bin/get-input), TRIAL its trial model file. Each
NAME runs in its own directory ./time_pairs/NAME (made with ttt/, scratch/, emdl/,
amdl/, gong/ and a copy of TRIAL), with VAR=VALUE added to the environment (EPRGDIR
must be set). The user CPU time is the child's, from getrusage. For each run it prints
the time, the number of models (timesteps, counted as ASTEC's "th timestep" lines) and of
Newton iterations ("end of iteration after N steps"); then per program the minimum and
the median, the minimum divided by the models and by the iterations, and, against the
first program, the ratios of the minima and the ratio within each round.
"""
import os
import re
import resource
import shutil
import subprocess
import sys


def main(argv):
    rounds = 3
    if argv[:1] == ["--rounds"]:
        rounds, argv = int(argv[1]), argv[2:]
    if len(argv) < 3:
        sys.exit(__doc__)
    inp, trial = os.path.abspath(argv[0]), os.path.abspath(argv[1])
    progs = []
    for arg in argv[2:]:
        name, rest = arg.split("=", 1)
        exe, *pairs = rest.split(",")
        env = dict(os.environ)
        env.update(kv.split("=", 1) for kv in pairs)
        progs.append((name, os.path.abspath(exe), env))
    runs = {name: [] for name, _, _ in progs}
    for k in range(rounds):
        row = {}
        for name, exe, env in progs if k % 2 == 0 else progs[::-1]:
            row[name] = run(name, exe, env, inp, trial)
            runs[name].append(row[name])
        print("round %d: " % (k + 1)
              + "  ".join("%s %.3f s (%d models, %d iterations)" % ((n,) + row[n]) for n, _, _ in progs),
              flush=True)
    first = progs[0][0]
    for name, _, _ in progs:
        t = sorted(r[0] for r in runs[name])
        _, models, iters = runs[name][0]
        print("%s: min %.3f s, median %.3f s; %d models, %d iterations; min per model %.2f ms, per iteration %.2f ms"
              % (name, t[0], t[len(t) // 2], models, iters, 1e3 * t[0] / models, 1e3 * t[0] / iters))
    a = min(r[0] for r in runs[first])
    _, ma, ia = runs[first][0]
    for name, _, _ in progs[1:]:
        b = min(r[0] for r in runs[name])
        _, mb, ib = runs[name][0]
        print("%s / %s (minima): whole run %.3f, per model %.3f, per iteration %.3f"
              % (name, first, b / a, (b / mb) / (a / ma), (b / ib) / (a / ia)))
        print("  within each round: " + " ".join("%.3f" % (y[0] / x[0]) for x, y in zip(runs[first], runs[name])))


def run(name, exe, env, inp, trial):
    d = os.path.join("time_pairs", name)
    for sub in ("ttt", "scratch", "emdl", "amdl", "gong"):
        os.makedirs(os.path.join(d, sub), exist_ok=True)
    shutil.copy(trial, d)
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    with open(inp) as fin, open(os.path.join(d, "out.log"), "w") as fout:
        subprocess.run([exe], stdin=fin, stdout=fout, stderr=subprocess.DEVNULL, cwd=d, env=env, check=True)
    user = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before
    log = open(os.path.join(d, "out.log")).read()
    models = len(re.findall(r"th timestep", log))
    iters = sum(int(n) for n in re.findall(r"end of iteration after +(\d+) steps", log))
    return user, models, iters


if __name__ == "__main__":
    main(sys.argv[1:])
