#!/usr/bin/python3
"""Writes the data file of the symmetric Taylor impact (in.taylor_bar -var symmetric yes) from a
bar of make_cylinder.py: the bar (type 1) and its copy (type 2) shifted by -L0 along z, current and
reference positions alike, so that the copy's top layer lies one layer distance below the
bar's bottom layer: the two impact faces touch, particle facing particle.
Usage: two_bars.py <bar data file> <length L0> <output>"""
import sys


def main():
    source, length, output = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    lines = open(source).read().splitlines()
    start = lines.index(next(line for line in lines if line.startswith("Atoms"))) + 2
    atoms = [line.split() for line in lines[start:] if line.strip()]
    count = len(atoms)
    copies = []
    for words in atoms:
        words[1] = "1"    # make_cylinder.py marks its end layers with types 3 and 4
        values = words[:]
        values[0] = str(int(words[0]) + count)
        values[1] = "2"
        for column in (6, 9):    # z and z0 (id type vfrac rmass x y z x0 y0 z0)
            values[column] = repr(float(words[column]) - length)
        copies.append(values)
    header = [line.replace(f"{count} atoms", f"{2 * count} atoms") for line in lines[:start]]
    with open(output, "w") as out:
        out.write("\n".join(header) + "\n")
        for words in atoms + copies:
            out.write(" ".join(words) + "\n")
    print(f"{output}: {2 * count} particles, two bars of {count}")


if __name__ == "__main__":
    main()
