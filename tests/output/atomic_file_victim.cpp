// Test helper for test_atomic_file.cpp: commits victim_step(0..K-1) to a new AtomicFile,
// one commit per step, and prints the number of commits done. Exit 0, or 3 after a failed
// commit (the fault injector's ENOSPC), having checked the object then says failed().
#include "output/atomic_file.hpp"

#include "tests/output/atomic_victim_steps.hpp"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc != 3) return 2;
    const int steps = std::atoi(argv[2]);
    int done = 0;
    try {
        snake::out::AtomicFile f(argv[1], snake::out::AtomicFile::Mode::create);
        for (int i = 0; i < steps; ++i) {
            snake_test::victim_step(i, f);
            try {
                f.commit(true);
            } catch (const snake::out::IoError& e) {
                std::printf("%d\n%s\n", done, e.what());
                return f.failed() ? 3 : 4;
            }
            ++done;
        }
    } catch (const snake::out::IoError& e) {
        std::printf("%d\n%s\n", done, e.what());
        return 5;
    }
    std::printf("%d\n", done);
    return 0;
}
