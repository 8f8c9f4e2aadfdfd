// Sweeps over MPI ranks: `mpirun -np N snakesweep run CONFIG.toml -o OUT.h5`. Rank 0
// coordinates and writes, ranks 1..N-1 simulate and ask for more when done; the file
// equals a one-process sweep. Without OpenMPI at build time a stub reports that MPI is
// missing (and refuses to run under mpirun, where N processes would write one file).
//
// Errors: as run_sweep (driver.hpp), thrown on rank 0; the workers end when rank 0 does.
#pragma once

#include "sweeps/run/driver.hpp"

namespace snake {

/// True if this process was started by mpirun/mpiexec (from the launcher's environment).
bool launched_by_mpirun();
/// True if snakesweep was built with MPI.
bool mpi_available();

class MpiSession {
public:
    MpiSession(int* argc, char*** argv);  ///< MPI_Init (only call when launched_by_mpirun())
    ~MpiSession();                        ///< MPI_Finalize
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }
    void abort(int status);

private:
    int rank_ = 0, size_ = 1;
};

/// The session of this process, or nullptr when not under mpirun.
MpiSession* current_mpi();
void set_current_mpi(MpiSession* session);

/// Rank 0: runs the sweep as coordinator and writer and returns its result; other ranks
/// simulate until told to stop and return an empty result. With one rank: run_sweep().
/// Throws SweepError on rank 0 when the file cannot be written (the workers then stop).
SweepResult run_sweep_mpi(const SweepConfig& config, const SweepOptions& options, const MpiSession& mpi);

}  // namespace snake
