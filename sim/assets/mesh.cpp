#include "sim/assets/mesh.h"
