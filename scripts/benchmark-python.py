#!/usr/bin/python3
"""The Python module's overhead against the CLI on the paper's line (configs/paper.yaml).

    PYTHONPATH=build/python /usr/bin/python3 scripts/benchmark-python.py [--runs 7] [--threads N]
                                                                        [--binary B]

For each of solve and simulate it measures, RUNS times and alternating so that the machine's
load falls on both alike, the wall time and the CPU time (user + system) of
  - the CLI: the whole `mfswarm solve -o policy.h5` (or `simulate --policy policy.h5 -o run.h5`)
    process: loading the config, the memory check, the work, writing the file;
  - Python: load_config + solve (or simulate) + save in this process, the module imported;
  - Python cold: a new /usr/bin/python3 process that imports mfswarm and does the same,
and prints each median, the overhead of the medians against the CLI's, and the median of each
round's ratio ("paired", which a load drifting between rounds does not move). Every way runs on
every core (the CLI's --threads 0, the module's threads=None), or on --threads N. On a shared
machine the CPU times are the steadier figure (the wall times carry the other jobs' load), and
steadiest on one thread: the solver's threads wait for each other by spinning, so the CPU time
of a two-thread solve on a loaded machine depends on the load too.
"""
import argparse
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
CONFIG = str(ROOT / "configs" / "paper.yaml")


def cpu():
    """User + system CPU seconds of this process and of its finished children."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def wall_and_cpu(f):
    t0, c0 = time.perf_counter(), cpu()
    f()
    return time.perf_counter() - t0, cpu() - c0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--threads", type=int, default=0, help="0: every core")
    ap.add_argument("--binary", default=str(ROOT / "build" / "mfswarm"))
    args = ap.parse_args()
    threads = args.threads or None
    import mfswarm
    module_dir = str(pathlib.Path(mfswarm.__file__).resolve().parent.parent)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="mfswarm-bench-"))
    policy_file = tmp / "cli_policy.h5"
    subprocess.run([args.binary, "solve", "--config", CONFIG, "-q", "-o", policy_file], check=True)

    def cli(*a):
        subprocess.run([args.binary, *map(str, a), "--threads", str(args.threads)], check=True,
                       capture_output=True)

    def py_solve():
        mfswarm.solve(mfswarm.load_config(CONFIG), threads=threads).save(tmp / "py_policy.h5")

    policy = mfswarm.load_policy(policy_file)

    def py_simulate():
        mfswarm.simulate(mfswarm.load_config(CONFIG), policy, threads=threads).save(
            tmp / "py_run.h5")

    def cold(code):
        env = dict(os.environ, PYTHONPATH=module_dir)
        subprocess.run(["/usr/bin/python3", "-c", "import mfswarm\n" + code], check=True, env=env)

    ways = {
        ("solve", "CLI"): lambda: cli("solve", "--config", CONFIG, "-q", "-o", tmp / "p.h5"),
        ("solve", "Python"): py_solve,
        ("solve", "Python cold"): lambda: cold(
            f"mfswarm.solve(mfswarm.load_config({CONFIG!r}), threads={threads})"
            f".save({str(tmp / 'q.h5')!r})"),
        ("simulate", "CLI"): lambda: cli("simulate", "--config", CONFIG, "--policy", policy_file,
                                         "-q", "-o", tmp / "r.h5"),
        ("simulate", "Python"): py_simulate,
        ("simulate", "Python cold"): lambda: cold(
            f"c = mfswarm.load_config({CONFIG!r})\n"
            f"mfswarm.simulate(c, mfswarm.load_policy({str(policy_file)!r}), threads={threads})"
            f".save({str(tmp / 's.h5')!r})"),
    }
    times = {k: [] for k in ways}
    for _ in range(args.runs):
        for k, f in ways.items():
            times[k].append(wall_and_cpu(f))
    print(f"configs/paper.yaml (the paper's line: N = 100, 600 cells x 801 levels; 50 replications "
          f"x 800 steps), {args.threads or os.cpu_count()} threads on {os.cpu_count()} cores, "
          f"median of {args.runs} runs each, alternating; load average before "
          f"{os.getloadavg()[0]:.1f}:")
    for work in ("solve", "simulate"):
        for i, what in ((0, "wall"), (1, "CPU")):
            base = statistics.median(t[i] for t in times[(work, "CLI")])
            cli_t = [x[i] for x in times[(work, "CLI")]]
            for way in ("CLI", "Python", "Python cold"):
                t = [x[i] for x in times[(work, way)]]
                m = statistics.median(t)
                # Paired: the median over the rounds of each round's ratio, which the machine's
                # load drifting between rounds does not move.
                paired = statistics.median(a / b for a, b in zip(t, cli_t))
                extra = "" if way == "CLI" else (f"  overhead {100 * (m / base - 1):+5.1f}%, "
                                                 f"paired {100 * (paired - 1):+5.1f}%")
                runs = " ".join(f"{x:.2f}" for x in t)
                print(f"  {work:8s} {what:4s} {way:12s} median {m:6.3f} s{extra:34s} (runs: {runs})")
    subprocess.run(["rm", "-rf", str(tmp)], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
