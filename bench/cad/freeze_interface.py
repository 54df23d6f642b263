#!/usr/bin/python3
"""A copy of a multi-material Gmsh mesh whose material interfaces are stored as triangles.

usage: freeze_interface.py MODEL.msh OUT.msh

MODEL is the mesh saved with every element (Mesh.SaveAll). OUT keeps its physical groups and
adds one, "interface", of the faces shared by two volumes, then is written with only the
elements of physical groups (as Gmsh writes a mesh by default): the input's elements plus the
interface triangles, the same nodes in the same order. dmo holds the vertices of stored
triangles inside the volume fixed, so OUT is the input with its interfaces frozen.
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
    gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, shared), "interface")
    gmsh.option.setNumber("Mesh.SaveAll", 0)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.write(out)
    gmsh.finalize()
    print("freeze_interface.py: %s: %d interface faces stored" % (out, len(shared)))


if __name__ == "__main__":
    main()
