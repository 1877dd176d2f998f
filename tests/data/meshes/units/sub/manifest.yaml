# Test manifest: nearer than ../manifest.yaml.
meshes:
  box_inch.obj: {unit_m: 0.0254, up_axis: z}
