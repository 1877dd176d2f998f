// Must not compile: a strategy sees its episode read-only; only the driver makes looks.
#include "core/episode/episode.h"
#include "core/strategies/registry.h"

void probeLook(const asr::Episode& episode) { episode.look(asr::Look{}); }
