// The worker side of sweep/local_runner.hpp: a process started by a sweep (its environment has
// BUOYSCOPE_SWEEP_PARENT) arranges to be killed when that process dies (Linux
// PR_SET_PDEATHSIG), so a SIGKILLed sweep leaves no worker behind writing into its folder.
#pragma once

namespace bs::sweep {

// Call first thing in a worker; exits at once (status 4) when the sweep is already gone.
void become_worker();

}  // namespace bs::sweep
