#pragma once
// Ctrl-C handling: SIGINT, SIGTERM and SIGHUP set a flag that the run loop checks once
// per frame; the loop then stops and finalises every output. A second signal
// while the first is being handled restores the default action (a user who
// presses Ctrl-C twice gets the process killed at once).
namespace mn::app {

void installInterruptHandlers();
bool interruptRequested();
int interruptSignal();        // the signal that asked to stop (0: none)
void clearInterrupt();        // for tests and window-mode reset

}  // namespace mn::app
