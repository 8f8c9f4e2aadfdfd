// The number of threads a parallel part runs on, once for the project: the one asked for
// (--threads, options.threads) if > 0, else OpenMP's default (all cores, or OMP_NUM_THREADS).
// For targets that link OpenMP.
//
// Errors: throws nothing.
#pragma once

#include <omp.h>

namespace snake {

inline int thread_count(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

}  // namespace snake
