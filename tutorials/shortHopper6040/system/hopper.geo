// Hopper slice: cylinder D=0.105 H=0.079, cone
// half-angle 30.0 deg, orifice 0.025, slice 5.0 deg
lc = 0.005;
Point(1) = {0.0002, 0, 0, lc};
Point(2) = {0.0125, 0, 0, lc};
Point(3) = {0.0525, 0, 0.06928203230275508, lc};
Point(4) = {0.0525, 0, 0.14828203230275508, lc};
Point(5) = {0.0002, 0, 0.14828203230275508, lc};
Line(1) = {1, 2};   // orifice
Line(2) = {2, 3};   // cone wall
Line(3) = {3, 4};   // cylinder wall
Line(4) = {4, 5};   // top
Line(5) = {5, 1};   // axis
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Rotate {{0, 0, 1}, {0, 0, 0}, -0.0436332312998582} { Surface{1}; }
out[] = Extrude {{0, 0, 1}, {0, 0, 0}, 0.0872664625997165} { Surface{1}; Layers{1}; Recombine; };
// out[0] back, out[1] volume, out[2..6] from lines 1..5
Physical Surface("front") = {1};
Physical Surface("back") = {out[0]};
Physical Surface("orifice") = {out[2]};
Physical Surface("walls") = {out[3], out[4]};
Physical Surface("top") = {out[5]};
Physical Surface("axis") = {out[6]};
Physical Volume("hopper") = {out[1]};
Mesh.MshFileVersion = 2.2;
