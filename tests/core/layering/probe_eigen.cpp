#include <Eigen/Geometry>
#include <vector>
#include "core/scenario/scenario.h"
int probe() { return 0; }
