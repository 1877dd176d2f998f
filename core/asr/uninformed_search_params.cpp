#include "core/asr/uninformed_search_params.h"

namespace asr {

ParameterErrors UninformedSearchParams::validate() const {
  ParameterCheck c;
  c.positive("grid_spacing", grid_spacing);
  c.nonNegative("clearance", clearance);
  c.positive("heading_step", heading_step);
  if (view_spacing) c.positive("view_spacing", *view_spacing);
  c.positive("surface_sample_spacing", surface_sample_spacing);
  c.nonNegative("sample_height", sample_height);
  c.nonNegative("object_radius", object_radius);
  c.positiveCount("min_new_targets", min_new_targets);
  c.positiveCount("max_views", max_views);
  return std::move(c).errors();
}

}  // namespace asr
