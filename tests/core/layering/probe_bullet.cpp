#include <btBulletCollisionCommon.h>
