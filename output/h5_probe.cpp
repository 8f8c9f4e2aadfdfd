#include "output/h5_probe.hpp"

#include "output/h5_atomic_driver.hpp"
#include "output/h5_inspect.hpp"

#include <hdf5.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>
#include <vector>

namespace snake::out {

namespace {

// Seconds a probe may take before the file is taken as one that hangs the library (a large
// sweep's metadata reads in a few seconds).
constexpr int kProbeSeconds = 30;
// Objects a probe reads at most: the root and /summary (what every command reads) first, then
// the groups and datasets in name order up to this many (about 570 runs of a sweep, 0.6 s on
// 2 cores; a larger file's later runs are read unprobed).
constexpr long kProbeObjects = 8000;

herr_t read_attr_cb(hid_t obj, const char* name, const H5A_info_t*, void*) {
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    if (a < 0) return 0;
    try {
        (void)inspect::read_attr(a, name);
    } catch (...) {  // the parent's checks say what is wrong; the probe only looks for crashes
    }
    H5Aclose(a);
    return 0;
}

herr_t visit_cb(hid_t root, const char* name, const H5O_info_t* info, void* data) {
    long& left = *static_cast<long*>(data);
    if (--left < 0) return 1;  // enough: stop the walk
    const hid_t obj = H5Oopen(root, name, H5P_DEFAULT);
    if (obj < 0) return 0;
    hsize_t n = 0;
    H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_NATIVE, &n, read_attr_cb, nullptr);
    if (info->type == H5O_TYPE_DATASET) {
        const hid_t t = H5Dget_type(obj), s = H5Dget_space(obj);
        if (t >= 0) {
            if (H5Tget_class(t) == H5T_COMPOUND) {
                const int members = H5Tget_nmembers(t);
                for (int m = 0; m < members && m < 100000; ++m) {
                    char* mn = H5Tget_member_name(t, static_cast<unsigned>(m));
                    if (mn) H5free_memory(mn);
                    const hid_t mt = H5Tget_member_type(t, static_cast<unsigned>(m));
                    if (mt >= 0) H5Tclose(mt);
                }
            }
            H5Tclose(t);
        }
        if (s >= 0) H5Sclose(s);
    }
    H5Oclose(obj);
    return 0;
}

[[noreturn]] void probe_child(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t fapl = static_cast<hid_t>(atomic_fapl());
    const hid_t f = fapl < 0 ? -1 : H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
    if (f >= 0) {
        long left = kProbeObjects;
        H5O_info_t info;
        for (const char* first : {".", "summary"})
            if (H5Oget_info_by_name(f, first, &info, H5P_DEFAULT) >= 0) visit_cb(f, first, &info, &left);
        H5Ovisit(f, H5_INDEX_NAME, H5_ITER_INC, visit_cb, &left);
    }
    std::_Exit(0);  // no atexit handlers, no HDF5 shutdown: nothing of the parent's is touched
}

// A file that passed the probe, as stat(2) saw it then: the same device, inode, size and
// modification and change times (nanoseconds) are the same bytes, unless someone wrote them
// back within one timestamp tick at the same size. A command that opens its file two or three
// times (info, classify, a sweep's --resume and its labels) probes it once; any write, ours
// included, changes the times and so probes again.
using FileIdentity = std::tuple<dev_t, ino_t, off_t, long long, long long, long long, long long>;

bool identity_of(const std::string& path, FileIdentity& id) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return false;
    id = {st.st_dev, st.st_ino, st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec, st.st_ctim.tv_sec,
          st.st_ctim.tv_nsec};
    return true;
}

std::mutex g_probed_mutex;
std::vector<FileIdentity> g_probed;  // a handful per process
long g_probes_started = 0;

bool probed_before(const FileIdentity& id) {
    std::lock_guard<std::mutex> lock(g_probed_mutex);
    for (const FileIdentity& p : g_probed)
        if (p == id) return true;
    return false;
}

void remember_probed(const FileIdentity& id) {
    std::lock_guard<std::mutex> lock(g_probed_mutex);
    if (g_probed.size() >= 64) g_probed.erase(g_probed.begin());
    g_probed.push_back(id);
}

/// What the child found ("" for nothing), or nullopt where no child read the file (no process
/// to spare): then nothing is remembered.
std::optional<std::string> probe_child_of(const std::string& path, long limit_ms);

}  // namespace

std::string probe_metadata(const std::string& path) { return probe_metadata_within(path, kProbeSeconds * 1000L); }

std::string probe_metadata_within(const std::string& path, long limit_ms) {
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("SNAKESWEEP_NO_PROBE")) return {};
    FileIdentity before;
    const bool known = identity_of(path, before);
    if (known && probed_before(before)) return {};
    const std::optional<std::string> crash = probe_child_of(path, limit_ms);
    if (!crash) return {};  // not probed: the parent reads as before
    FileIdentity after;
    // remembered only if the file did not change while the child read it
    if (crash->empty() && known && identity_of(path, after) && after == before) remember_probed(before);
    return *crash;
}

long probes_started() {
    std::lock_guard<std::mutex> lock(g_probed_mutex);
    return g_probes_started;
}

void remember_written(const std::string& path) {
    FileIdentity id;
    if (identity_of(path, id)) remember_probed(id);
}

namespace {

/// waitpid(pid, &status, 0), again where a signal interrupted it.
pid_t wait_ended(pid_t pid, int& status) {
    pid_t r;
    do r = ::waitpid(pid, &status, 0);
    while (r < 0 && errno == EINTR);
    return r;
}

std::string seconds_text(long ms) {
    return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
}

bool wait_child_polling(pid_t pid, std::chrono::steady_clock::time_point until, int& status, bool& failed) {
    for (auto wait = std::chrono::microseconds(20);; wait = std::min(wait * 2, std::chrono::microseconds(2000))) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) return true;
        if (r < 0 && errno != EINTR) {
            failed = true;
            return false;
        }
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::sleep_for(wait);
    }
}

// Waits for the child `pid` at most `limit_ms`: true once it has ended (its status in
// `status`), false at the limit or where waiting failed (`failed` set). A pidfd (Linux 5.3)
// wakes the parent the moment the child ends; without one, waitpid is polled at a growing
// interval of at most 2 ms.
bool wait_child(pid_t pid, long limit_ms, int& status, bool& failed) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(limit_ms);
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
    if (pidfd >= 0) {
        for (;;) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
            pollfd p{pidfd, POLLIN, 0};
            const int r = ::poll(&p, 1, static_cast<int>(std::max<long long>(0, left.count())));
            if (r > 0) break;
            if (r == 0) {
                ::close(pidfd);
                return false;
            }
            if (errno != EINTR) {  // cannot wait on the pidfd: poll waitpid instead
                ::close(pidfd);
                return wait_child_polling(pid, until, status, failed);
            }
        }
        ::close(pidfd);
        if (wait_ended(pid, status) != pid) failed = true;
        return !failed;
    }
    return wait_child_polling(pid, until, status, failed);
}

std::optional<std::string> probe_child_of(const std::string& path, long limit_ms) {
    {
        std::lock_guard<std::mutex> lock(g_probed_mutex);
        ++g_probes_started;
    }
    const pid_t pid = ::fork();
    if (pid < 0) return std::nullopt;  // no process to spare
    if (pid == 0) probe_child(path);
    int status = 0;
    bool failed = false;
    if (!wait_child(pid, limit_ms, status, failed)) {
        if (failed) return std::nullopt;
        ::kill(pid, SIGKILL);
        wait_ended(pid, status);
        return "the HDF5 library did not finish reading its metadata in " + seconds_text(limit_ms) +
               " (a damaged file that makes it loop)";
    }
    if (WIFSIGNALED(status))
        return "the HDF5 library crashed reading its metadata (signal " + std::to_string(WTERMSIG(status)) +
               "): the file is damaged";
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0)  // a sanitizer's report in the child
        return "the HDF5 library failed reading its metadata (status " + std::to_string(WEXITSTATUS(status)) +
               "): the file is damaged";
    return std::string();  // read to the end: nothing found
}

}  // namespace

}  // namespace snake::out
