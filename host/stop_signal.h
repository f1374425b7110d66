// Ctrl-C and SIGTERM end a live run cleanly: the handler only sets a lock-free atomic flag,
// and the control loop sees it, stops the stream and finalises the recording.
#pragma once

namespace msd::host {

void InstallStopSignals();  // control thread, once
bool StopRequested();       // any thread
int StopSignal();           // the signal that asked (0: none)

}  // namespace msd::host
