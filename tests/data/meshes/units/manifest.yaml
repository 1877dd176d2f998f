# Test manifest: units for the meshes in this folder tree.
meshes:
  box_mm.obj: {unit_m: 0.001, up_axis: z}
  box_y_up.obj: {unit_m: 1.0, up_axis: y}
  sub/box_cm.obj: {unit_m: 0.01, up_axis: z}
  sub/box_inch.obj: {unit_m: 1.0, up_axis: z}  # sub/ overrides
