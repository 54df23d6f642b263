#!/usr/bin/python3
"""Optimises an Abaqus input file (or any mesh meshio reads) with dmo.

    python3 abaqus_roundtrip.py model.inp model_opt.inp [--boundary fixed]

meshio reads the file, dmo.optimize moves the nodes (element connectivity,
node and element sets stay as they are) and meshio writes the result in the
format of the output's extension. Needs meshio (Debian: python3-meshio).
"""
import argparse

import meshio

import dmo


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", help="mesh to read, e.g. model.inp")
    parser.add_argument("output", help="mesh to write, e.g. model_opt.inp")
    parser.add_argument("--boundary", choices=("slide", "fixed"), default="slide",
                        help="boundary nodes slide along the boundary surface or stay (default: slide)")
    args = parser.parse_args()

    mesh = meshio.read(args.input)
    optimized, report = dmo.optimize(mesh, boundary=args.boundary)
    meshio.write(args.output, optimized)

    before, after = report["before"], report["after"]
    print(f"{args.input}: {len(mesh.points)} nodes, {report['element_type']} "
          f"({', '.join(f'{n} {kind}' for kind, n in report['element_counts'].items())})")
    print(f"min quality {before['min']:.4f} -> {after['min']:.4f}, mean {before['mean']:.4f} -> {after['mean']:.4f}, "
          f"inverted {before['inverted']} -> {after['inverted']}")
    print(f"{report['iterations']} sweeps ({report['stop_reason']}); wrote {args.output}")


if __name__ == "__main__":
    main()
