// A box with a through hole (cylinder) and a spherical bite at one of its edges:
// planar, cylindrical and spherical faces; lines, circles and arcs. bench/run_cad.sh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
Cylinder(2) = {0.6, 0.5, -0.1, 0, 0, 1.2, 0.25};  // through hole along z
Sphere(3) = {2, 0.5, 1, 0.35};                      // bite at the edge x = 2, z = 1
BooleanDifference{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; }
e = 1e-6;
hole[] = Surface In BoundingBox{0.35 - e, 0.25 - e, -e, 0.85 + e, 0.75 + e, 1 + e};
bite[] = Surface In BoundingBox{1.65 - e, 0.15 - e, 0.65 - e, 2 + e, 0.85 + e, 1 + e};
outer[] = Abs(Boundary{ Volume{1}; });
outer[] -= {hole[], bite[]};
Physical Volume("part") = {1};
Physical Surface("outer") = {outer[]};
Physical Surface("hole") = {hole[]};
Physical Surface("bite") = {bite[]};
Mesh.CharacteristicLengthMax = 0.12;
