"""Instructions per particle-step, counted by valgrind's callgrind (no cache simulation): two
runs of a case that differ only in their length, the difference of their totals over the
particle-steps between them, so that the set-up and the first neighbour build cancel. The
host's speed drifts by tens of per cent from one hour to the next; the instruction counts do
not, so they tell a change of the code from a change of the host."""
import math
import re

TOTALS = re.compile(r"^(?:summary|totals):\s+(\d+)")


def counted(runner, run):
    """the run under callgrind, its counts in <name>.callgrind of the work folder"""
    run.callgrind = runner.path(f"{run.name}.callgrind")
    run.prefix = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={run.callgrind}",
                  f"--log-file={runner.path(run.name + '.valgrind')}"]
    return run


def total(run):
    """the instructions a counted run executed; None if it wrote no counts"""
    try:
        with open(run.callgrind) as counts:
            for line in counts:
                match = TOTALS.match(line)
                if match:
                    return int(match.group(1))
    except OSError:
        pass
    return None


def per_particle_step(short, long):
    """instructions per particle-step between the ends of a short and a long run of a case"""
    counts = (total(short), total(long))
    steps = (long.log.get("steps") or 0) - (short.log.get("steps") or 0)
    atoms = long.log.get("atoms") or 0
    if None in counts or short.rc != 0 or long.rc != 0 or steps <= 0 or atoms <= 0:
        return math.nan
    return (counts[1] - counts[0]) / (atoms * steps)
