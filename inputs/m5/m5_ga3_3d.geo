// m5_ga3_3d.geo -- the M5 "GA3" section extruded in z for vfsim's 3D model
// (physics-spec-3d-growth.md A1, A2).
//
// Units: METRES, like m5_ga3.geo, whose geometry (points, curves, surfaces, size field and
// mesh options) this file includes unchanged. The section lies in the (x, y) plane; it is
// extruded along +z by dz (default 0.015 m = 1.5 cm) in nz equal layers (default 15).
//
// Structured extrusion: gmsh meshes the section once (as the 2D mesh of the same clscale)
// and copies it onto the nz + 1 planes z_j = j dz/nz. Without "Recombine" every prism
// (triangle x layer) is split into 3 tetrahedra and every lateral quad into 2 triangles.
// gmsh chooses the split from the order of the prism's node numbers, and it numbers the
// nodes of every plane in the same order, so the split is the same in every layer (the
// mesh test tests/unit/test_m5_3d_mesh.py checks it on the committed meshes).
//
// Labels (read BY NAME):
//   Volume  "body"  (id 1)  inside the body/cover interface
//   Volume  "cover" (id 2)  the 0.5 mm cover
//   Surface "pressure" (3)  the 5 extruded outer-contour curves P1->P12->P11->P10->P9->P8
//   Surface "fixed"    (4)  the y = 0 faces and the whole z = 0 and z = dz end faces
//   Curve "separation-inf" (5) / "separation-sup" (6): the lines along z through P10 / P9
//
// Usage:
//   gmsh -3 -setnumber clscale 0.75 -setnumber nz 15 -format msh22 -o out.msh m5_ga3_3d.geo

DefineConstant[
  nz = {15,    Name "Parameters/nz"},
  dz = {0.015, Name "Parameters/dz"}
];

section_only = 1;  // the section without its 2D labels
Include "m5_ga3.geo";

// Extruding both surfaces at once shares the lateral surface of the interface curves.
// out[] for the cover (curve loop {11, 6, 7, 8, 9, 10, 13, -5, -4, -3, -2, -1}):
//   [0] top (z = dz), [1] volume, [2] from 11 (y = 0), [3..7] interface, [8] from 13 (y = 0),
//   [9..13] from 5, 4, 3, 2, 1 (outer contour); then for the body (loop {12, -10, ..., -6}):
//   [14] top, [15] volume, [16] from 12 (y = 0), [17..21] interface (the cover's, reused).
out[] = Extrude {0, 0, dz} { Surface{1, 2}; Layers{nz}; };

Physical Volume("body", 1)  = {out[15]};
Physical Volume("cover", 2) = {out[1]};
Physical Surface("pressure", 3) = {out[9], out[10], out[11], out[12], out[13]};
Physical Surface("fixed", 4)    = {out[2], out[8], out[16], 1, 2, out[0], out[14]};

// The lines along z through P10 (separation-inf) and P9 (separation-sup).
eps = 1e-9;
Physical Curve("separation-inf", 5) = Curve In BoundingBox{0.006768325948222129 - eps, 0.005 - eps, -eps,
                                                           0.006768325948222129 + eps, 0.005 + eps, dz + eps};
Physical Curve("separation-sup", 6) = Curve In BoundingBox{0.007806981537033915 - eps, 0.004014352649197235 - eps, -eps,
                                                           0.007806981537033915 + eps, 0.004014352649197235 + eps, dz + eps};
