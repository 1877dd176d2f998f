#pragma once
// An episode's budget (core/episode/episode.h): the views and the simulated time a strategy may
// spend before the episode ends it.

namespace asr {

struct Budget {
  int max_views = 50;          // looks with a detection, the first included
  double time_limit_s = 3600;  // simulated seconds
};

}  // namespace asr
