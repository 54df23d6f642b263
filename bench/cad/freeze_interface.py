#!/usr/bin/python3
"""A copy of a multi-material Gmsh mesh whose material interface vertices are frozen.

usage: freeze_interface.py MODEL.msh OUT.msh

MODEL is the mesh saved with every element (Mesh.SaveAll). OUT keeps its physical groups and
adds one, "interface", of point elements (type 15) on every node of the faces shared by two
volumes, then is written with only the elements of physical groups (as Gmsh writes a mesh by
default): the input's elements plus those points, the same nodes in the same order. dmo holds
the vertices of point elements fixed, so OUT is the input with its interfaces frozen.
"""
import sys

import gmsh


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    model, out = sys.argv[1:]
    gmsh.initialize(["freeze_interface"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(model)
    shared = [t for d, t in gmsh.model.getEntities(2) if len(gmsh.model.getAdjacencies(2, t)[0]) == 2]
    if not shared:
        sys.exit("freeze_interface.py: %s: no face is shared by two volumes" % model)
    nodes = set()
    for t in shared:
        tags, _, _ = gmsh.model.mesh.getNodes(2, t, includeBoundary=True)
        nodes.update(int(n) for n in tags)
    point = gmsh.model.addDiscreteEntity(0)
    gmsh.model.mesh.addElementsByType(point, 15, [], sorted(nodes))
    gmsh.model.setPhysicalName(0, gmsh.model.addPhysicalGroup(0, [point]), "interface")
    gmsh.option.setNumber("Mesh.SaveAll", 0)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.write(out)
    gmsh.finalize()
    print("freeze_interface.py: %s: %d interface vertices frozen" % (out, len(nodes)))


if __name__ == "__main__":
    main()
