// Three materials with conforming interfaces: a matrix (a box fused with a sphere that
// crosses its face x = 1), a box inclusion and a cylinder inclusion that starts on the
// box inclusion's face x = 0.6, so the cylinder's end circle is a curve where all three
// materials meet. Each volume is its own Physical Volume; only the outer boundary is a
// Physical Surface (the interfaces are not stored). bench/run_cad.sh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Sphere(2) = {1, 0.5, 0.5, 0.3};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {0.2, 0.25, 0.25, 0.4, 0.5, 0.5};
Cylinder(5) = {0.6, 0.5, 0.5, 0.25, 0, 0, 0.15};
BooleanFragments{ Volume{3}; Delete; }{ Volume{4, 5}; Delete; }
e = 1e-6;
box[] = Volume In BoundingBox{0.2 - e, 0.25 - e, 0.25 - e, 0.6 + e, 0.75 + e, 0.75 + e};
cyl[] = Volume In BoundingBox{0.6 - e, 0.35 - e, 0.35 - e, 0.85 + e, 0.65 + e, 0.65 + e};
matrix[] = Volume{:};
matrix[] -= {box[], cyl[]};
Physical Volume("matrix") = {matrix[]};
Physical Volume("box") = {box[]};
Physical Volume("cylinder") = {cyl[]};
Physical Surface("outside") = CombinedBoundary{ Volume{:}; };
Mesh.CharacteristicLengthMax = 0.09;
