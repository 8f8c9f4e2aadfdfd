#!/usr/bin/python3
"""Runs many invocations of the figure scripts from one interpreter: numpy, matplotlib, its
pyplot and PIL are imported once (half a second of every script's start), then each
invocation runs in a child process forked from that state, so nothing of one script (its
modules, rcParams, figures) reaches the next: each starts as `/usr/bin/python3 SCRIPT ARGS`
would, with the third-party modules already loaded. The project's own modules (plot_common,
the snakesweep package) are imported by each script as usual.

    script_batch.py BATCH PREFIX
    script_batch.py --serve


BATCH: one invocation per line, `SCRIPT<TAB>ENV<TAB>ARGS` (ENV: NAME=VALUE words or empty;
ARGS: a shell-quoted argument string). For invocation i (from 0) the child's standard output
and error go to PREFIX_i.out and PREFIX_i.err, and line i of PREFIX.status holds its exit
status (what `sys.exit` gave, 1 for an uncaught exception, 128 + N for signal N).
Exit status 0 when every invocation ran (whatever its own status), 2 for a bad batch.

--serve: the same, one invocation at a time as a test asks for it: a line
`SCRIPT<TAB>ENV<TAB>ARGS<TAB>OUT<TAB>ERR` on standard input runs it (standard output and error
to the files OUT and ERR) and answers its exit status as a line on standard output; ends at
the end of its input (tests/scripts/test_plot_scripts.cpp starts one per test process)."""
import os
import runpy
import shlex
import sys
import traceback

import numpy  # noqa: F401  (imported once for every child)
import matplotlib  # noqa: F401
import matplotlib.pyplot  # noqa: F401
import PIL.Image  # noqa: F401

BASE_PATH = list(sys.path[1:])  # sys.path without this script's folder


def run_child(script, env, args, out, err):
    """In the forked child: the script as its own __main__; never returns."""
    code = 0
    try:
        fd_out = os.open(out, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        fd_err = os.open(err, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(fd_out, 1)
        os.dup2(fd_err, 2)
        os.environ.update(env)
        sys.argv = [script] + args
        sys.path[:] = [os.path.dirname(os.path.abspath(script))] + BASE_PATH
        try:
            runpy.run_path(script, run_name="__main__")
        except SystemExit as e:
            if e.code is None:
                code = 0
            elif isinstance(e.code, int):
                code = e.code
            else:  # sys.exit("message"): printed, status 1, as the interpreter does
                print(e.code, file=sys.stderr)
                code = 1
        except BaseException:  # noqa: B036 - the child reports everything, as the interpreter would
            traceback.print_exc()
            code = 1
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code if 0 <= code < 256 else 1)


def run_one(script, env, args, out, err):
    """Runs one invocation in a forked child; its exit status (128 + N for signal N)."""
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:
        run_child(script, env, args, out, err)
    _, status = os.waitpid(pid, 0)
    return os.WEXITSTATUS(status) if os.WIFEXITED(status) else 128 + os.WTERMSIG(status)


def parse_env(words):
    return dict(w.split("=", 1) for w in words.split() if "=" in w)


def serve():
    for line in sys.stdin:
        parts = line.rstrip("\n").split("\t")
        if len(parts) != 5:
            sys.stderr.write("script_batch --serve: expected SCRIPT<TAB>ENV<TAB>ARGS<TAB>OUT<TAB>ERR\n")
            return 2
        script, env, args, out, err = parts
        print(run_one(script, parse_env(env), shlex.split(args), out, err), flush=True)
    return 0


def main():
    if sys.argv[1:] == ["--serve"]:
        return serve()
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    batch, prefix = sys.argv[1], sys.argv[2]
    jobs = []
    with open(batch, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line:
                continue
            parts = line.split("\t")
            if len(parts) != 3:
                sys.stderr.write(f"script_batch: {batch}:{n}: expected SCRIPT<TAB>ENV<TAB>ARGS\n")
                return 2
            jobs.append((parts[0], parse_env(parts[1]), shlex.split(parts[2])))
    statuses = [run_one(script, env, args, f"{prefix}_{i}.out", f"{prefix}_{i}.err")
                for i, (script, env, args) in enumerate(jobs)]
    with open(prefix + ".status", "w", encoding="utf-8") as f:
        f.write("".join(f"{s}\n" for s in statuses))
    return 0


if __name__ == "__main__":
    sys.exit(main())
