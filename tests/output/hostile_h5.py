#!/usr/bin/python3
"""Mutation test of the HDF5 reading layer (output/h5_file.cpp, output/h5_inspect.cpp).

Makes a valid sweep file with the real program, then, for every kind of object in it (each
root attribute, the summary table and its units, a run group's attributes, each of its
datasets and their attributes, the groups themselves), writes variants that a damaged or
crafted file could hold: an array where a scalar is expected, another element type, rank 0,
2 or 3, zero-length dimensions, a huge declared size, the object missing or of another kind.
Every reader command runs on every variant: it must exit 0, 1 or 2 (never a signal, never an
abort), print no sanitizer report, leave the file byte for byte as it was when it refuses
(exit 2) and never write into another file (victim.h5, the target of a crafted link), and
for the variants that break what the format promises it must exit 2 with a message naming
the file.

    hostile_h5.py SNAKESWEEP WORKDIR [--only NAME] [--list] [--server CLI_FORKSERVER]

With --server, the commands of every variant but each 8th run in forked children of the fork
server (tests/support/cli_forkserver.cpp: the executable's main, without its start-up), the
8th by the executable itself.
"""
import concurrent.futures as cf
import os
import shutil
import subprocess
import sys
import threading

import h5py
import numpy as np

CONFIG = """name = "hostile"
[fixed]
cars = 2
duration = 2
transient = 1
record_rate = 20
[vary]
k = [0.5, 2.0]
"""

# What some variants must give (variant -> command, exit status, text of the message): the
# test is not vacuous, and the messages name the object and what was expected.
EXPECT = {
    "root.evil_float_array": ("info", 2, "/ attribute 'evil': expected a scalar number or string attribute, "
                                         "found a float64 array of 8000"),
    "root.evil_vlen_string_array": ("merge", 2, "found a variable-length string array of 500"),
    "root.config.other_kind": ("info", 2, "attribute 'config': expected a scalar string, found a float"),
    "root.run_count.other_kind": ("merge", 2, "attribute 'run_count': expected a scalar integer, found a string"),
    "root.run_count.huge": ("merge", 2, "attribute 'run_count': expected an integer in 0..1000000000, found "
                                        "4611686018427387904"),
    "summary.rank2": ("info", 2, "/summary: expected a 1-D compound table, found a compound 2-D array of 2 x 2"),
    "summary.no_run_id": ("classify_dry", 2, "expected an integer run_id as the first column"),
    "summary.numeric_status": ("classify_dry", 2, "column 'status': expected a string column, found a float64"),
    "summary.huge_declared": ("info", 2, "/summary: declares 100000000000 rows, more than the 2 runs of the sweep"),
    "runs/000000/t.zero_cols": ("report", 2, "/runs/000000/t: expected a 1-D dataset, found a 2-D array of 41 x 0"),
    "runs/000000/omega.huge_declared": ("classify_dry", 2, "/runs/000000/omega: declares 100000000000 elements"),
    "runs/000000/omega.nan": ("classify_dry", 0, "f.h5: /runs/000000/omega: sample 0 of 41 (t = 0 s), column 0, is NaN; labelled error"),
    "runs/000000@evil_array": ("classify_dry", 2, "/runs/000000 attribute 'evil': expected a scalar"),
    "runs.foreign_group": ("resume", 2, "/runs/zzz: expected a run group named by its run id"),
    # links: the file's own objects only (an external /runs made --resume write into victim.h5)
    "runs.external_link": ("resume", 2, "/runs: is an external link (into another file), not an object of this file"),
    "runs/000000.soft_link": ("classify_dry", 2, "/runs/000000: is a soft link to '/runs/000001'"),
    "runs/000000/omega.external_link": ("series", 2, "/runs/000000/omega: is an external link"),
    "summary.soft_link": ("info", 2, "/summary: is a soft link to '/elsewhere'"),
    # decompression bombs and shapes against the run's record (t: 41 samples of 2 s at 20 Hz)
    "runs/000000/omega.one_chunk_bomb": ("series", 2, "/runs/000000/omega: stored in chunks of 800000000 bytes each, "
                                                      "more than 64 MiB"),
    "runs/000000/omega.long": ("series", 2, "/runs/000000/omega: expected 41 rows (t's length), found a 2-D array of "
                                            "20000 x 4"),
    "runs/000000/omega.wide": ("report", 2, "/runs/000000/omega: expected 4 columns, found a 2-D array of 41 x 7"),
    # run ids and merges: the checks of --resume in every reader (the file has runs 0 and 1)
    "summary.duplicate_ids": [("info", 2, "/summary: run 0 is listed twice (rows 0 and 1)"),
                              ("report", 2, "/summary: run 0 is listed twice"),
                              ("resume", 0, "/summary row of run 0: the run is listed twice; the extra row removed")],
    "summary.claims_many_rows": [("info", 2, "/summary: declares 300000 rows, more than the 2 runs of the sweep"),
                                 ("resume", 2, "/summary: declares 300000 rows")],
    "summary.foreign_id": [("classify_dry", 2, "/summary: row 1 lists run 7, outside the sweep's runs 0..1"),
                           ("resume", 0, "/summary row of run 7: not a run of this sweep's shard; the row removed")],
    "runs/000000.empty_group": [("merge", 2, "f.h5: run 000000 cannot be trusted (runs/000000: no data hash"),
                                ("resume", 0, "run 000000: runs/000000: no data hash (not a run snakesweep finished); "
                                              "simulating it again")],
    "runs/000000/com.changed": ("merge", 2, "f.h5: run 000000 cannot be trusted (runs/000000: its data hash"),
    "runs/000000/omega.strings": ("merge", 2, "/runs/000000/omega: expected a 1-D or 2-D float dataset, found a fixed string"),
    "runs/000000/t.long": ("report", 2, "/runs/000000/t: expected at most 42 rows (the run's duration x record_rate), "
                                        "found a 1-D array of 20000"),
}

SANITIZER_MARKS = ("ERROR: AddressSanitizer", "runtime error:", "ERROR: LeakSanitizer", "terminate called")


def attr_variants(name, value, every_kind=False):
    """(tag, function(obj)) pairs that replace attribute `name` on obj (every_kind: also an
    integer or a variable-length string array; the root's attributes get those)."""
    def setter(v, dtype=None):
        def f(obj):
            del obj.attrs[name]
            if dtype is None:
                obj.attrs[name] = v
            else:
                obj.attrs.create(name, v, dtype=dtype)
        return f

    def remove(obj):
        del obj.attrs[name]

    is_str = isinstance(value, (str, bytes))
    out = [
        ("float_array", setter(np.arange(8000.0))),
        ("fixed_string_array", setter(np.array([b"abc"] * 50))),
        ("rank2", setter(np.ones((2, 3)))),
        ("zero_length", setter(np.zeros((0,)))),
        ("missing", remove),
        ("other_kind", setter(3.5 if is_str else "not a number")),
    ]
    if every_kind and not is_str:
        out.append(("int_array", setter(np.arange(100, dtype=np.int64))))
    elif every_kind:
        out.append(("vlen_string_array", setter(["a", "b", "c"], dtype=h5py.string_dtype())))
    return out


def dataset_variants(path, ds_shape):
    """Replacements of dataset `path` (its group and name)."""
    group, name = path.rsplit("/", 1)

    def replace(make):
        def f(h):
            del h[path]
            make(h[group] if group else h, name)
        return f

    rows = ds_shape[0] if ds_shape else 1
    return [
        ("scalar", replace(lambda g, n: g.create_dataset(n, data=1.5))),
        ("rank3", replace(lambda g, n: g.create_dataset(n, data=np.ones((2, 2, 2))))),
        ("zero_rows", replace(lambda g, n: g.create_dataset(n, shape=(0,), dtype="f8"))),
        ("zero_cols", replace(lambda g, n: g.create_dataset(n, shape=(rows, 0), dtype="f8"))),
        ("compound", replace(lambda g, n: g.create_dataset(n, data=np.zeros(3, dtype=[("a", "f8"), ("b", "i4")])))),
        ("huge_declared", replace(lambda g, n: g.create_dataset(n, shape=(10 ** 11,), dtype="f8", chunks=(10000,),
                                                                compression="gzip"))),
        ("group", replace(lambda g, n: g.create_group(n))),
        ("missing", lambda h: h.__delitem__(path)),
        ("nan", replace(lambda g, n: g.create_dataset(n, data=np.full(ds_shape or (1,), np.nan)))),
    ]


def summary_variants(good):
    cols = good.dtype.names
    mk = lambda dtype, shape=None, data=None: (lambda h: (h.__delitem__("summary"),
                                                         h.create_dataset("summary", shape=shape, data=data,
                                                                          dtype=dtype)))
    two_d = np.zeros((2, 2), dtype=good.dtype)
    no_run_id = np.zeros(2, dtype=[(c, good.dtype[c]) for c in cols if c != "run_id"])
    float_id = np.zeros(2, dtype=[(c, "f8" if c == "run_id" else good.dtype[c]) for c in cols])
    num_status = np.zeros(2, dtype=[(c, "f8" if c == "status" else good.dtype[c]) for c in cols])
    vlen = [(c, h5py.string_dtype() if c == "status" else good.dtype[c]) for c in cols]
    vlen_status = np.empty(2, dtype=vlen)
    for c in cols:
        vlen_status[c] = ["ok", "ok"] if c == "status" else good[c][:2]
    return [
        ("rank2", mk(good.dtype, data=two_d)),
        ("no_run_id", mk(no_run_id.dtype, data=no_run_id)),
        ("float_run_id", mk(float_id.dtype, data=float_id)),
        ("numeric_status", mk(num_status.dtype, data=num_status)),
        ("vlen_status", mk(vlen_status.dtype, data=vlen_status)),
        ("plain_floats", mk("f8", data=np.ones(10))),
        ("huge_declared", lambda h: (h.__delitem__("summary"),
                                     h.create_dataset("summary", shape=(10 ** 11,), dtype=good.dtype, chunks=(256,)))),
        ("zero_rows", mk(good.dtype, shape=(0,))),
        ("missing", lambda h: h.__delitem__("summary")),
        ("group", lambda h: (h.__delitem__("summary"), h.create_group("summary"))),
        ("scalar", mk(good.dtype, data=good[0])),
        ("duplicate_ids", mk(good.dtype, data=np.concatenate([good[:1], good[:1]]))),
        ("claims_many_rows", lambda h: (h.__delitem__("summary"),
                                        h.create_dataset("summary", data=np.zeros(300000, dtype=good.dtype),
                                                         chunks=(10000,), compression="gzip", maxshape=(None,)))),
        ("foreign_id", mk(good.dtype, data=np.concatenate([good[:1], with_id(good[1:2], 7)]))),
    ]


def with_id(rows, run_id):
    rows = rows.copy()
    rows["run_id"] = run_id
    return rows


def build_variants(h5):
    """[(name, mutate)] for every object kind in the file."""
    out = []
    with h5py.File(h5, "r") as f:
        for name, value in f.attrs.items():
            for tag, fn in attr_variants(name, value, every_kind=True):
                out.append((f"root.{name}.{tag}", (lambda fn: lambda h: fn(h))(fn)))
        for tag, arr in [("float", np.arange(8000.0)), ("int", np.arange(8000)),
                         ("fixed_string", np.array([b"abcdefgh"] * 500)),
                         ("vlen_string", np.array(["x" * 10] * 500, dtype=object))]:
            out.append((f"root.evil_{tag}_array", (lambda a: lambda h: h.attrs.__setitem__("evil", a))(arr)))
        summary = f["summary"]
        for tag, fn in summary_variants(summary[()]):
            out.append((f"summary.{tag}", fn))
        units = [n for n in summary.attrs if n.startswith("units.")][:2]
        for name in units:
            for tag, fn in attr_variants(name, summary.attrs[name]):
                out.append((f"summary@{name}.{tag}", (lambda fn: lambda h: fn(h["summary"]))(fn)))
        run = "runs/000000"
        g = f[run]
        run_attrs = ["data_hash", "run_id", "k", "transient", "units.k", "evil"]
        for name in run_attrs:
            value = g.attrs.get(name, 1.0)
            if name not in g.attrs:  # a foreign array attribute on a run group
                out.append((f"{run}@evil_array", lambda h: h[run].attrs.__setitem__("evil", np.arange(8000.0))))
                continue
            for tag, fn in attr_variants(name, value):
                out.append((f"{run}@{name}.{tag}", (lambda fn: lambda h: fn(h[run]))(fn)))
        # The datasets the readers use (t, omega, joint_yaw, pose; the others they only copy or hash).
        for ds in ("t", "omega", "joint_yaw", "pose"):
            for tag, fn in dataset_variants(f"{run}/{ds}", g[ds].shape):
                out.append((f"{run}/{ds}.{tag}", fn))
        for name in g["omega"].attrs:
            for tag, fn in attr_variants(name, g["omega"].attrs[name])[:3]:
                out.append((f"{run}/omega@{name}.{tag}", (lambda fn: lambda h: fn(h[run + "/omega"]))(fn)))
    out.append(("root.run_count.huge", lambda h: h.attrs.__setitem__("run_count", np.int64(2 ** 62))))
    out += [
        ("runs.foreign_group", lambda h: h["runs"].create_group("zzz")),
        ("runs.foreign_dataset", lambda h: h["runs"].create_dataset("000099", data=[1.0])),
        ("runs.dataset", lambda h: (h.__delitem__("runs"), h.create_dataset("runs", data=[1.0]))),
        ("runs.missing", lambda h: h.__delitem__("runs")),
        ("runs/000000.dataset", lambda h: (h.__delitem__("runs/000000"), h["runs"].create_dataset("000000", data=[1.0]))),
        ("runs/000000.nested_group", lambda h: h["runs/000000"].create_group("inner")),
        ("runs.external_link", lambda h: (victim(h), h.__delitem__("runs"),
                                          h.__setitem__("runs", h5py.ExternalLink(VICTIM, "/runs")))),
        ("runs/000000.soft_link", lambda h: (h.__delitem__("runs/000000"),
                                             h.__setitem__("runs/000000", h5py.SoftLink("/runs/000001")))),
        ("runs/000000/omega.external_link", lambda h: (victim(h), h.__delitem__("runs/000000/omega"),
                                                       h.__setitem__("runs/000000/omega",
                                                                     h5py.ExternalLink(VICTIM, "/runs/000000/omega")))),
        ("runs/000000/omega.one_chunk_bomb", one_chunk_bomb),
        ("runs/000000.empty_group", lambda h: (h.__delitem__("runs/000000"), h["runs"].create_group("000000"))),
        ("runs/000000/com.changed", lambda h: h["runs/000000/com"].__setitem__((5, 0), h["runs/000000/com"][5, 0] + 1)),
        ("runs/000000/omega.strings", lambda h: (h.__delitem__("runs/000000/omega"),
                                                 h["runs/000000"].create_dataset("omega", data=np.array([b"a"] * 41)))),
        ("runs/000000/omega.long", lambda h: (h.__delitem__("runs/000000/omega"),
                                              h["runs/000000"].create_dataset("omega", data=np.random.default_rng(1)
                                                                              .normal(size=(20000, 4)).astype("f4")))),
        ("runs/000000/omega.wide", lambda h: (h.__delitem__("runs/000000/omega"),
                                              h["runs/000000"].create_dataset("omega", data=np.ones((41, 7), "f4")))),
        ("runs/000000/t.long", lambda h: (h.__delitem__("runs/000000/t"),
                                          h["runs/000000"].create_dataset("t", data=np.arange(20000) * 0.05))),
        ("summary.soft_link", lambda h: (h.move("summary", "elsewhere"),
                                         h.__setitem__("summary", h5py.SoftLink("/elsewhere")))),
    ]
    return out


def one_chunk_bomb(h):
    """omega as one gzip chunk of 50,000,000 x 4 zeros (800 MB; about 0.8 MB in the file)."""
    import zlib
    rows = 50_000_000
    del h["runs/000000/omega"]
    ds = h["runs/000000"].create_dataset("omega", shape=(rows, 4), dtype="f4", chunks=(rows, 4), compression="gzip")
    z, block, parts = zlib.compressobj(1), bytes(1 << 20), []
    left = rows * 4 * 4
    while left > 0:
        n = min(left, len(block))
        parts.append(z.compress(block[:n]))
        left -= n
    parts.append(z.flush())
    ds.id.write_direct_chunk((0, 0), b"".join(parts), 0)


REFUSAL_SECONDS, REFUSAL_MB = 5.0, 300.0  # issue 43: a refusal in under 5 s, within a few hundred MB
STATS = {"refusals": 0, "slowest": 0.0, "largest": 0.0}  # of this process's variants


class Finished:
    def __init__(self, returncode, stderr):
        self.returncode, self.stderr = returncode, stderr


class ForkServer:
    """One tests/support/cli_forkserver process per worker thread: a command line runs in a
    forked child of it (snake::cli_main, the executable's whole main) without the dynamic
    loader's ~25 ms per command. Its children's peak is their own (the server holds no heap)."""
    local = threading.local()
    path = None
    scratch = None  # where the children's standard output and error go (not beside the file)
    counts = {"server": 0, "executable": 0}
    started = []

    @classmethod
    def stop_all(cls):
        for proc in cls.started:
            proc.stdin.close()
            proc.wait()

    @classmethod
    def run(cls, args, cwd):
        if getattr(cls.local, "proc", None) is None:
            # LD_BIND_NOW: the server resolves every symbol once, not each child lazily (7 % of a command)
            cls.local.proc = subprocess.Popen([cls.path, "--timeout", "120"], stdin=subprocess.PIPE,
                                              stdout=subprocess.PIPE, text=True, env=dict(os.environ, LD_BIND_NOW="1"))
            cls.started.append(cls.local.proc)
        out = os.path.join(cls.scratch, f"out_{threading.get_ident()}")
        err = os.path.join(cls.scratch, f"err_{threading.get_ident()}")
        proc = cls.local.proc
        proc.stdin.write("\x1f".join([cwd, out, err] + list(args)) + "\n")
        proc.stdin.flush()
        kind, number, kb = proc.stdout.readline().split()
        with open(err, errors="replace") as f:
            stderr = f.read()
        os.remove(out)
        os.remove(err)
        code = -int(number) if kind == "signal" else int(number)
        return code, stderr, float(kb)


def run_measured(argv, cwd, server=False):
    """(result, wall seconds, peak resident MB) of one command, run by the executable or (server)
    by the fork server. The executable's peak is GNU time's (%M): a child forked from this Python
    process would count the parent's pages as its own."""
    import tempfile
    import time
    if server:
        t0 = time.monotonic()
        code, err, kb = ForkServer.run(argv[1:], cwd)
        if code == -14:
            err += "\n(killed after 120 s)"
        return Finished(code, err), time.monotonic() - t0, kb / 1024.0
    with tempfile.NamedTemporaryFile(mode="r") as peak:
        t0 = time.monotonic()
        try:
            r = subprocess.run(["/usr/bin/time", "-q", "-f", "%M", "-o", peak.name] + argv, capture_output=True,
                               text=True, errors="replace", timeout=120, cwd=cwd)
            code, err = r.returncode, r.stderr
        except subprocess.TimeoutExpired as e:  # a hang is a finding, not a stuck suite
            code, err = -9, (e.stderr or b"").decode("utf-8", "replace") + "\n(killed after 120 s)"
        seconds = time.monotonic() - t0
        text = peak.read().split()
    # GNU time reports a child killed by a signal as "Command terminated by signal N"
    if code >= 0 and any(t == "signal" for t in text):
        code = -1
    kb = float(text[-1]) if text and text[-1].isdigit() else 0.0
    return Finished(code, err), seconds, kb / 1024.0


VICTIM = "victim.h5"  # another user's file beside the crafted one: no command may write into it


def victim(h):
    """victim.h5 beside the mutated file: a copy of it, with its own /runs."""
    path = os.path.join(os.path.dirname(h.filename), VICTIM)
    with h5py.File(path, "w") as v:
        h.copy("runs", v)


def digest(path):
    import hashlib
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def commands(bin_, h5, work):
    return [
        ("info", [bin_, "info", h5, "--config"]),
        ("classify_dry", [bin_, "classify", h5, "--dry-run"]),
        # these two read what info and classify --dry-run read (then write): every 8th variant
        ("export", [bin_, "export", h5, "--json", "-o", os.path.join(work, "e.json")]),
        ("classify", [bin_, "classify", h5]),
        ("report", [bin_, "report", h5, "-o", os.path.join(work, "rep")]),
        ("merge", [bin_, "merge", h5, "-o", os.path.join(work, "merged.h5")]),
        ("resume", [bin_, "run", os.path.join(work, "..", "..", "hostile.toml"), "-o", h5, "--resume"]),
        ("series", [bin_, "series", h5 + ":/runs/000000/omega", "--column", "0"]),
    ]


SAMPLED = {"export": 8, "classify": 8}  # command -> every n-th variant
EXECUTABLE_EVERY = 8  # with --server: every 8th variant's commands run by the executable itself


def run_variant(bin_, root, good, index, name, mutate):
    work = os.path.join(root, "v", name.replace("/", "_"))
    os.makedirs(work, exist_ok=True)
    problems = []
    mutated = os.path.join(work, "mutated.h5")
    shutil.copyfile(good, mutated)
    with h5py.File(mutated, "r+") as h:
        mutate(h)
    victim_path = os.path.join(work, VICTIM)
    victim_hash = digest(victim_path) if os.path.exists(victim_path) else None
    for cname, argv in commands(bin_, os.path.join(work, "f.h5"), work):
        if index % SAMPLED.get(cname, 1) != 0 and name not in EXPECT:
            continue
        h5 = os.path.join(work, "f.h5")
        shutil.copyfile(mutated, h5)  # fresh for each command: classify and --resume write to it
        for side in ("rep", "merged.h5"):
            p = os.path.join(work, side)
            shutil.rmtree(p, ignore_errors=True) if os.path.isdir(p) else (os.path.exists(p) and os.remove(p))
        before = digest(h5)
        by_server = ForkServer.path is not None and index % EXECUTABLE_EVERY != 0
        ForkServer.counts["server" if by_server else "executable"] += 1
        r, seconds, peak_mb = run_measured(argv, work, server=by_server)
        err = r.stderr
        if r.returncode == 2:
            # a refusal: the file as it was, one line, at once, in little memory
            if digest(h5) != before:
                problems.append(f"{name} | {cname}: refused (exit 2) but changed the file it was given")
            said = [l for l in err.splitlines() if l.strip() and " warning: " not in l]
            if len(said) != 1:
                problems.append(f"{name} | {cname}: a refusal of {len(said)} lines: {err.strip()[-300:]}")
            if seconds > REFUSAL_SECONDS or peak_mb > REFUSAL_MB:
                problems.append(f"{name} | {cname}: a refusal after {seconds:.1f} s in {peak_mb:.0f} MB")
            STATS["refusals"] += 1
            STATS["slowest"] = max(STATS["slowest"], seconds)
            STATS["largest"] = max(STATS["largest"], peak_mb)
            if os.environ.get("HOSTILE_VERBOSE") and peak_mb > 100:
                print(f"large refusal: {name} {cname} {peak_mb:.0f} MB", flush=True)
        if r.returncode < 0 or r.returncode not in (0, 1, 2):
            problems.append(f"{name} | {cname}: exit {r.returncode}: {err.strip()[-300:]}")
        elif any(m in err for m in SANITIZER_MARKS):
            problems.append(f"{name} | {cname}: sanitizer report: {err.strip()[-300:]}")
        elif r.returncode == 2 and "error" not in err:
            problems.append(f"{name} | {cname}: exit 2 without an error message")
        elif "std::get" in err or "bad_alloc" in err or "stoll" in err or "bad_variant" in err:
            problems.append(f"{name} | {cname}: a library exception as the message: {err.strip()[-200:]}")
        if victim_hash is not None and digest(victim_path) != victim_hash:
            problems.append(f"{name} | {cname}: wrote into {VICTIM}, a file it was not given")
            victim_hash = digest(victim_path)
        wants = EXPECT.get(name, [])
        for want in [wants] if isinstance(wants, tuple) else wants:
            if want[0] != cname:
                continue
            if r.returncode != want[1] or want[2] not in err:
                problems.append(f"{name} | {cname}: expected exit {want[1]} with '{want[2]}', got exit {r.returncode}: "
                                f"{err.strip()[-300:]}")
            elif want[1] == 2 and "f.h5: /" not in err and "f.h5: run " not in err:
                problems.append(f"{name} | {cname}: the message does not name the file and object: {err.strip()}")
    shutil.rmtree(work, ignore_errors=True)
    return name, problems


def main():
    bin_, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    only = sys.argv[sys.argv.index("--only") + 1] if "--only" in sys.argv else None
    if "--server" in sys.argv:
        ForkServer.path = os.path.abspath(sys.argv[sys.argv.index("--server") + 1])
        ForkServer.scratch = os.path.join(root, "server")
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(os.path.join(root, "v"))
    os.makedirs(os.path.join(root, "server"))
    cfg = os.path.join(root, "hostile.toml")
    with open(cfg, "w") as f:
        f.write(CONFIG)
    good = os.path.join(root, "good.h5")
    subprocess.run([bin_, "run", cfg, "-o", good], check=True, capture_output=True)
    variants = build_variants(good)
    missing = set(EXPECT) - {n for n, _ in variants}
    if missing:
        print("FAIL expectations for variants that were not made:", sorted(missing))
        return 1
    if "--list" in sys.argv:
        print("\n".join(n for n, _ in variants))
        return 0
    if only:
        variants = [(n, m) for n, m in variants if only in n]
    jobs = int(os.environ.get("HOSTILE_JOBS", "2"))
    problems = []
    with cf.ThreadPoolExecutor(jobs) as ex:
        for name, p in ex.map(lambda iv: run_variant(bin_, root, good, iv[0], *iv[1]), enumerate(variants)):
            problems += p
    ForkServer.stop_all()
    names = [c for c, _ in commands(bin_, "", "")]
    for p in problems:
        print("FAIL", p)
    print(f"hostile_h5: {len(variants)} variants x {len(names)} commands ({', '.join(names)}; "
          f"{', '.join(f'{c} on every {k}th' for c, k in SAMPLED.items())}), {len(problems)} problems; "
          f"{STATS['refusals']} refusals, the slowest {STATS['slowest']:.2f} s, the largest {STATS['largest']:.0f} MB; "
          f"{ForkServer.counts['executable']} commands by the executable, {ForkServer.counts['server']} by the fork server")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
