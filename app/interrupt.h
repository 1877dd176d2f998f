#pragma once
// SIGINT and SIGTERM for long commands (`asr evaluate`): the first one asks the command to stop at
// the next safe point (whole runs kept, no half-written file), and the command exits with
// kInterrupted; a second one ends the process at once, as without a handler.

namespace asr::app {

// 128 + SIGINT, the exit code shells give a process stopped by Ctrl-C.
inline constexpr int kInterrupted = 130;

// Installs the handlers; safe to call more than once.
void installInterruptHandlers();
// Whether SIGINT or SIGTERM arrived since installInterruptHandlers().
bool interrupted();

}  // namespace asr::app
