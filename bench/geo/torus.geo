// A smooth torus (no features but gmsh's seam curves): bench/run_unseen.sh.
SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 1, 0.35};
Mesh.CharacteristicLengthMax = 0.08;
