// Built when OpenMPI was not found: one process, no ranks.
#include "sweeps/run/mpi_driver.hpp"

namespace snake {

bool mpi_available() { return false; }
MpiSession::MpiSession(int*, char***) {}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int) {}
SweepResult run_sweep_mpi(const SweepConfig& c, const SweepOptions& o, const MpiSession&) { return run_sweep(c, o); }

}  // namespace snake
