// Sharing a sweep's cases among processes that do not talk while they run: MPI ranks and Slurm
// job-array tasks. Share k of n holds the cases with index % n == k (cyclic, so neighbouring
// cases - often of similar cost - go to different processes). Case records travel between
// processes packed into one string.
#pragma once

#include <string>
#include <vector>

#include "sweep/case_run.hpp"
#include "sweep/cases.hpp"

namespace bs::sweep {

std::vector<const Case*> share(const Sweep& sweep, int part, int parts);

std::string pack(const std::vector<CaseRecord>& records);
std::vector<CaseRecord> unpack(const std::string& packed);  // std::runtime_error when corrupt

// The exit status of a sweep with these records: 0 when every case is done, else the exit
// status of the first failed case (2 bad input, 3 model error, 4 internal error or a crash), or
// kExitFailure (1) when cases are pending (not run yet; core/error.hpp).
int exit_status(const std::vector<CaseRecord>& records);

}  // namespace bs::sweep
