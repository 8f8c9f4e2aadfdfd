#include "sweeps/run/mpi_driver.hpp"

#include <cstdlib>

namespace snake {

namespace {
MpiSession* g_session = nullptr;
}

bool launched_by_mpirun() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

MpiSession* current_mpi() { return g_session; }
void set_current_mpi(MpiSession* session) { g_session = session; }

}  // namespace snake
