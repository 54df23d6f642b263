// A unit box split by a tilted plane into two volumes (BooleanFragments makes the
// shared face conforming): the interface is planar, so its vertices can be checked
// for exact flatness. Each volume is its own Physical Volume; only the outer boundary
// is a Physical Surface. bench/run_cad.sh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {-1, -1, -1, 3, 3, 1.5};                 // the half-space z < 0.5, before the tilt
Rotate {{1, 0.3, 0}, {0.5, 0.5, 0.5}, 0.3} { Volume{2}; }
BooleanIntersection(3) = { Volume{1}; }{ Volume{2}; };
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
BooleanFragments{ Volume{3, 4}; Delete; }{}
Physical Volume("lower") = {3};
Physical Volume("upper") = {4};
Physical Surface("outside") = CombinedBoundary{ Volume{:}; };
Mesh.CharacteristicLengthMax = 0.11;
