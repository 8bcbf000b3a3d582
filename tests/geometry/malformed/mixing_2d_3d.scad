// 2D child in a 3D union: openscad's two warnings on the child's line, the 3D part is kept
// expect-exit: 0
// expect-stderr: WARNING: Mixing 2D and 3D objects is not supported in file mixing_2d_3d.scad, line 6
// expect-stderr: WARNING: Ignoring 2D child object for 3D operation in file mixing_2d_3d.scad, line 6
union() { cube(1);
  square(2); }
