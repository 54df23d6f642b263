// A cylinder with a box-shaped cavity (sharp edges inside and out): bench/run_unseen.sh.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 2, 0.6};
Box(2) = {-0.2, -0.2, 0.5, 0.4, 0.4, 1};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.07;
