// m5_ga3.geo -- 2D M5 "GA3" vocal-fold section for vfsim (physics spec §2).
//
// Units: METRES. The spec tabulates the vertices in cm; the literals below are the
// same digits with the decimal point moved two places (no float multiply, so e.g.
// P10 keeps y = 0.005 exactly and y_max = max nodal y is exact).
//
// Frame: x runs inferior -> superior (flow direction), y runs from the fixed tracheal
// wall (y = 0) towards the glottal midline. One fold; the other is its mirror image.
//
// Vertices:
//   P1  (0, 0)          outer surface start, on the fixed wall
//   P2                  body/cover interface start, on the fixed wall
//   P3..P6              interface corners (parallel to the outer surface, 0.5 mm inside)
//   P7                  interface end, on the fixed wall
//   P8                  outer surface end, on the fixed wall
//   P9                  outer, where the superior arc meets the vertical superior face
//                       -> point "separation-sup"
//   P10 (y = 0.005)     outer, downstream end of the medial line, the highest point of
//                       the fold (y_max)                  -> point "separation-inf"
//   P11                 outer, upstream end of the medial line
//   P12                 outer, upper end of the inferior 50 deg line
//   C1, C2              arc centres (C1 shared by P12-P11 and P3-P4, C2 by P10-P9 and P5-P6)
//   P11->P10 is the 3 deg convergent "medial surface" (y grows downstream).
//
// Curves:
//   outer (fluid side)  P1-P12 line, P12-P11 arc C1, P11-P10 line, P10-P9 arc C2, P9-P8 line
//   interface           P2-P3 line, P3-P4 arc C1, P4-P5 line, P5-P6 arc C2, P6-P7 line
//   fixed wall y = 0    P1-P2, P2-P7, P7-P8
//
// Regions / labels (read BY NAME by the kernel, ids are incidental):
//   Surface "cover"  between outer surface and interface: E_cover, swelling v, m'
//   Surface "body"   inside the interface: E_body, v = 1
//   Curve "pressure" outer curves P1->...->P8: fluid pressure, epithelium membrane,
//                    contact, FSI nodes (chain walked from P1)
//   Curve "fixed"    every y = 0 edge: Dirichlet u = 0
//   Point "separation-inf" = P10, "separation-sup" = P9 (not used by the area-ratio
//                    fluid model; kept for compatibility with the reference labels)
//
// Size (spec §2.3): h = 2.5e-4 m on the medial line, growing linearly with distance to
// 1.25e-3 m at d >= 1.25e-3 m; all SIZES are multiplied by clscale through
// Mesh.MeshSizeFactor (distances are not scaled). Usage:
//   gmsh -2 -setnumber clscale 0.5 -format msh22 -o out.msh m5_ga3.geo

// -setnumber on the command line takes precedence over these defaults.
// hmin/hmax are the unscaled sizes of spec §2.3 (0.025 cm, 0.125 cm); they are exposed
// only so that a density study can vary them without editing this file.
DefineConstant[
  clscale = {0.5,     Name "Parameters/clscale"},
  hmin    = {2.5e-4,  Name "Parameters/hmin"},
  hmax    = {1.25e-3, Name "Parameters/hmax"}
];

// Dummy point size; ignored because sizes from points are switched off below.
lc = 1e-3;

Point(1)  = {0,                     0,                     0, lc};
Point(2)  = {0.0006527036446661426, 0,                     0, lc};
Point(3)  = {0.004040937093914942,  0.004037939385690081,  0, lc};
Point(4)  = {0.004754645580790971,  0.004393781310758110,  0, lc};
Point(5)  = {0.006794493926343603,  0.004500685232622709,  0, lc};
Point(6)  = {0.007306981537033913,  0.004014352649197235,  0, lc};
Point(7)  = {0.007306981537033914,  0,                     0, lc};
Point(8)  = {0.007806981537033915,  0,                     0, lc};
Point(9)  = {0.007806981537033915,  0.004014352649197235,  0, lc};
Point(10) = {0.006768325948222129,  0.005,                 0, lc};
Point(11) = {0.004728477602669499,  0.004893096078135399,  0, lc};
Point(12) = {0.003657914872355453,  0.004359333190533355,  0, lc};
Point(21) = {0.004806981537033915,  0.003395151776003539,  0, lc}; // C1
Point(22) = {0.006819981537033917,  0.004014352649197235,  0, lc}; // C2

// Outer surface, streamwise (P1 -> P8); orientation matters only for readability,
// the kernel walks the chain by connectivity.
Line(1)   = {1, 12};
Circle(2) = {12, 21, 11};
Line(3)   = {11, 10};       // medial surface, carries the size field
Circle(4) = {10, 22, 9};
Line(5)   = {9, 8};

// Body/cover interface (P2 -> P7).
Line(6)   = {2, 3};
Circle(7) = {3, 21, 4};
Line(8)   = {4, 5};
Circle(9) = {5, 22, 6};
Line(10)  = {6, 7};

// Fixed wall y = 0.
Line(11) = {1, 2};
Line(12) = {2, 7};
Line(13) = {7, 8};

// Loops run counter-clockwise so that gmsh writes positively oriented triangles.
Curve Loop(1) = {11, 6, 7, 8, 9, 10, 13, -5, -4, -3, -2, -1}; // cover
Curve Loop(2) = {12, -10, -9, -8, -7, -6};                    // body
Plane Surface(1) = {1};
Plane Surface(2) = {2};

// m5_ga3_3d.geo includes this file for its section and sets its own labels.
If (!Exists(section_only))
Physical Surface("body")  = {2};
Physical Surface("cover") = {1};
Physical Curve("pressure") = {1, 2, 3, 4, 5};
Physical Curve("fixed")    = {11, 12, 13};
Physical Point("separation-inf") = {10};
Physical Point("separation-sup") = {9};
EndIf

// Size field: distance to the medial line, linear ramp between DistMin and DistMax.
Field[1] = Distance;
Field[1].CurvesList = {3};
// gmsh measures d to sample points of the curve; 20 (the default) leaves d up to ~5e-5 m
// on the line itself, enough to lose one medial edge. "NumPointsPerCurve" is the gmsh 4.8
// name (newer gmsh calls it "Sampling" and still accepts this one).
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = hmin;
Field[2].SizeMax = hmax;
Field[2].DistMin = 0;
Field[2].DistMax = 1.25e-3;
Background Field = 2;

// Let the field alone decide the size.
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeFactor = clscale;

Mesh.ElementOrder = 1;
Mesh.MshFileVersion = 2.2;
Mesh.Binary = 0;
Mesh.SaveAll = 0;           // write only elements of physical groups
