// A ball with an off-centre spherical cavity, graded sizes: bench/run_unseen.sh.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Sphere(2) = {0.3, 0.2, 0.1, 0.3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.06;
Mesh.CharacteristicLengthMin = 0.02;
