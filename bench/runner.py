"""Runs LAMMPS inputs for the benchmark suite and reads back what they measured: the loop and
pair times, steps, particles and peak memory from the log, and the time series each input
writes. Runs go through a pool of --jobs workers; each run is one process on one rank unless
it asks for more."""
import concurrent.futures
import os
import platform
import re
import subprocess
import time
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Run:
    name: str                 # unique, also the stem of its files
    args: list                # lmp arguments (input and -var pairs)
    ranks: int = 1
    rc: int = None
    log: dict = field(default_factory=dict)
    series: list = None       # rows of the time-series file, if it names one
    series_file: str = None
    header: list = None       # its column names (fix ave/time: TimeStep v_t ...)
    rss_kb: int = 0
    prefix: list = field(default_factory=list)    # before lmp on 1 rank (valgrind)

    def column(self, name):
        """the named column of the time series (fix ave/time names: v_t, c_mode_ave, ...);
        empty if the run wrote none"""
        if not self.series or not self.header or name not in self.header:
            return np.zeros(0)
        index = self.header.index(name)
        return np.array([row[index] for row in self.series])


def here(*parts):
    """a path in bench/"""
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), *parts)


def example(*parts):
    """a path in examples/"""
    return os.path.join(os.path.dirname(here()), "examples", *parts)


def failure_note(run):
    """why a run failed, and when (the last time of its series), for a table's note column"""
    if run.rc == 0:
        return ""
    reason = (run.log.get("error") or f"exit code {run.rc}").replace("|", "/")
    if not run.series:    # a run without a series file: the error names its step
        return f"failed: {reason[:160]}"
    return f"failed near t = {run.series[-1][1]:.4g}: {reason[:160]}"


LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
# the summary of pair csph/ulsph at the end of a run
UPDATES = re.compile(r"^Pair style \S+: (\d+) reference updates in this run \(.*\), (\d+) rows "
                     r"rebuilt(?:, (\d+) with renewed weights, (\d+) partners joined and (\d+) "
                     r"left rows)?")
PAIR = re.compile(r"^Pair\s+\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)")


def read_log(path):
    """the last run's loop time, steps, atoms and pair time; the LAMMPS version; errors"""
    found = {"loop": None, "steps": 0, "atoms": 0, "procs": 1, "pair": None, "version": None,
             "error": None, "updates": None}
    if not os.path.exists(path):
        return found
    with open(path, errors="replace") as log:
        for line in log:
            if found["version"] is None and line.startswith("LAMMPS ("):
                found["version"] = line.strip()
            match = LOOP.match(line)
            if match and int(match.group(3)) > 0:
                found.update(loop=float(match.group(1)), procs=int(match.group(2)),
                             steps=int(match.group(3)), atoms=int(match.group(4)))
            match = PAIR.match(line)
            if match and found["steps"]:
                found["pair"] = float(match.group(2))
            match = UPDATES.match(line)
            if match:    # the last run's: the one the measures come from
                found["updates"] = {key: int(value or 0) for key, value in zip(
                    ("updates", "rebuilt", "renewed", "joined", "left"), match.groups())}
            if line.startswith("ERROR") and found["error"] is None:
                found["error"] = line.strip()
    return found


def read_series(path):
    """numeric rows of a fix ave/time or fix print file, and the column names of its last
    comment line"""
    rows, header = [], []
    if not os.path.exists(path):
        return rows, header
    with open(path) as series:
        for line in series:
            if line.startswith("#"):
                header = line[1:].split()
                continue
            if not line.strip():
                continue
            try:
                rows.append([float(v) for v in line.split()])
            except ValueError:
                continue
    return rows, header


class Runner:
    def __init__(self, lmp, out, root, jobs, reuse=False):
        self.lmp, self.out, self.root, self.jobs = lmp, out, root, max(1, jobs)
        self.reuse = reuse    # read back runs that completed in an earlier invocation
        self.started = time.time()
        self.env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                        OMP_NUM_THREADS="1")
        self.env.setdefault("LAMMPS_POTENTIALS", os.path.join(root, "potentials"))
        self.done = {}
        self.work = os.path.join(out, "runs")
        os.makedirs(self.work, exist_ok=True)

    def elapsed(self):
        return time.time() - self.started

    def path(self, name):
        return os.path.join(self.work, name)

    def body(self, name, *options, generator=("cylinder", "make_cylinder.py")):
        """the data file `name` of an example's generator (default
        examples/cylinder/make_cylinder.py) with these options, made in the work folder unless
        it is there already"""
        if not os.path.exists(self.path(name)):
            self.shell(["/usr/bin/python3", example(*generator), *options, name])
        return name

    def shell(self, command):
        """a helper command (data-file generators) run in the work folder"""
        subprocess.run(command, cwd=self.work, env=self.env, check=True,
                       stdout=subprocess.DEVNULL)

    def _execute(self, run):
        log = self.path(f"{run.name}.log")
        rss = self.path(f"{run.name}.rss")
        command = ["/usr/bin/time", "-f", "%M", "-o", rss]
        if run.ranks > 1:
            command += ["mpirun", "-np", str(run.ranks), "--oversubscribe", "--bind-to", "none"]
        command += [*run.prefix, self.lmp, "-log", log, "-screen", "none", "-nocite", *run.args]
        started = time.time()
        if self.reuse and self.finished(log):
            run.rc = 0 if read_log(log)["error"] is None else 1
        else:
            run.rc = subprocess.run(command, cwd=self.work, env=self.env,
                                    stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL).returncode
        run.log = read_log(log)
        if run.series_file:
            run.series, run.header = read_series(self.path(run.series_file))
        try:
            with open(rss) as f:
                run.rss_kb = int(f.read().split()[-1])
        except (OSError, ValueError, IndexError):
            run.rss_kb = 0
        state = "ok" if run.rc == 0 else f"FAILED ({run.log.get('error') or f'rc {run.rc}'})"
        print(f"   {run.name}: {time.time() - started:.1f} s {state}", flush=True)
        return run

    @staticmethod
    def finished(log):
        """whether a log is that of a run that ended: LAMMPS's last line, or its error"""
        if not os.path.exists(log):
            return False
        with open(log, errors="replace") as f:
            return any(line.startswith(("Total wall time", "ERROR")) for line in f)

    def execute(self, runs, jobs=None):
        """runs them jobs at a time (default --jobs), each name once per invocation: a run
        named like one already done takes over its results; returns them in order"""
        jobs = jobs or self.jobs
        fresh = [run for run in runs if run.name not in self.done]
        if jobs == 1:
            for run in fresh:
                self._execute(run)
        else:
            with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
                list(pool.map(self._execute, fresh))
        for run in runs:
            if run.name in self.done:
                done = self.done[run.name]
                run.rc, run.log, run.series, run.header, run.rss_kb = \
                    done.rc, done.log, done.series, done.header, done.rss_kb
            else:
                self.done[run.name] = run
        return runs


def machine_info(runner):
    """what the numbers were measured on"""
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass

    def git(*args):
        try:
            return subprocess.run(["git", "-C", runner.root, *args], capture_output=True,
                                  text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return "unknown"

    version = subprocess.run([runner.lmp, "-h"], capture_output=True, text=True).stdout
    match = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)", version)
    dirty = " (with uncommitted changes)" if git("status", "--porcelain", "--untracked-files=no") else ""
    return {
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "machine": f"{platform.node()}, {platform.platform()}",
        "cpu": cpu,
        "cores": os.cpu_count(),
        "LAMMPS": match.group(1).strip() if match else "unknown",
        "git commit": git("rev-parse", "--short=12", "HEAD") + dirty,
        "jobs at once (error scenes)": runner.jobs,
    }
