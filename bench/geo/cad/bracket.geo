// An L-shaped bracket (two plates fused) with a fillet along the inner edge and a
// hole through each plate: planar and cylindrical faces (the fillet meets its planes
// tangentially), curves that are lines and circles. bench/run_cad.sh.
SetFactory("OpenCASCADE");
t = 0.3;                                   // plate thickness
Box(1) = {0, 0, 0, 2, 1, t};               // base plate
Box(2) = {0, 0, 0, t, 1, 1.5};             // upright plate
BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }
e = 1e-6;
inner[] = Curve In BoundingBox{t - e, -e, t - e, t + e, 1 + e, t + e};
Fillet{1}{inner[]}{0.2}
Cylinder(3) = {1.4, 0.5, -0.1, 0, 0, t + 0.2, 0.2};   // hole through the base
Cylinder(4) = {-0.1, 0.5, 1.0, t + 0.2, 0, 0, 0.15};  // hole through the upright
BooleanDifference{ Volume{1}; Delete; }{ Volume{3, 4}; Delete; }
holes[] = Surface In BoundingBox{1.2 - e, 0.3 - e, -e, 1.6 + e, 0.7 + e, t + e};
holes[] += Surface In BoundingBox{-e, 0.35 - e, 0.85 - e, t + e, 0.65 + e, 1.15 + e};
fillet[] = Surface In BoundingBox{t - e, -e, t - e, t + 0.2 + e, 1 + e, t + 0.2 + e};
faces[] = Abs(Boundary{ Volume{1}; });
faces[] -= {holes[], fillet[]};
Physical Volume("bracket") = {1};
Physical Surface("faces") = {faces[]};
Physical Surface("holes") = {holes[]};
Physical Surface("fillet") = {fillet[]};
Mesh.CharacteristicLengthMax = 0.09;
