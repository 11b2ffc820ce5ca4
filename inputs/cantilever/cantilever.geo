// A plane-strain cantilever, 100 mm × 10 mm, in metres: clamped at x = 0, loaded on the
// face x = L. The point "tip" sits at mid-height of that face (a probe for the deflection).
// Regenerate: gmsh -2 -format msh22 -setnumber h 1e-3 -o cantilever.msh cantilever.geo
If (!Exists(h))
  h = 1e-3;  // element size (m)
EndIf
L = 0.1;
H = 0.01;
Point(1) = {0, 0, 0, h};
Point(2) = {L, 0, 0, h};
Point(3) = {L, H / 2, 0, h};
Point(4) = {L, H, 0, h};
Point(5) = {0, H, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Physical Surface("beam") = {1};
Physical Curve("clamp") = {5};
Physical Curve("tip_face") = {2, 3};
Physical Point("tip") = {3};
Mesh.MshFileVersion = 2.2;
