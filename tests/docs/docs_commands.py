"""Runs every command line shown in the code blocks of README.md and docs/*.md, in the order
the page shows them, and fails on a non-zero exit: a page whose example does not run is a bug.

Each page runs in its own scratch directory that holds the examples (sweeps/examples/) and
links to the build and the scripts, so an example that writes into docs/ writes into the
scratch copy. Durations are cut so that the whole takes a minute or two (SHORTEN below: the
same flags with small values, the examples' and the pages' configs with short runs); a code
block whose first line is "# NAME.toml" is written there as that file before the commands
after it run. Lines that are no command to run here are skipped, each for a reason that is
printed (SKIP: the set-up, build and test commands CI itself runs; usage lines with
placeholders such as CONFIG.toml or [--flag]; outputs shown in a block).

    /usr/bin/python3 tests/docs/docs_commands.py SOURCE_DIR BUILD_DIR [PAGE.md ...]

Exit status 0 if every command ran, 1 if one failed (it says which, with its output), 2 for
bad arguments."""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# Commands shown but not run here, with the reason (matched at the start of the line).
SKIP = {
    "bash scripts/test.sh": "the README's test command: CI runs it (.ci/run)",
    "cmake ": "the README's build: this test runs in that build",
    "cd build && ctest": "the README's test command: CI runs it",
    "bash scripts/kc_tables.sh": "regenerates the validation tables (minutes); tested by tests/scripts",
    "sbatch ": "needs a Slurm cluster",
    "pip ": "installs into an environment: tests/package/pip_test.sh does, in throw-away ones",
    "SNAKESWEEP_PREBUILT=": "installs into an environment: tests/package/pip_test.sh does, in throw-away ones",
    "PYTHONPATH=build/python /usr/bin/python3 python/examples/quickstart.py":
        "the same command is the test test_python_quickstart (tests/CMakeLists.txt)",
}
# Stand-ins: a command that sets up a machine is replaced by the part later lines need.
INSTEAD = {
    "bash scripts/demo.sh": "build/sweeps/snakesweep run sweeps/examples/demo.toml -o out/demo.h5 --force",
}
# Flags whose values make a command run long, and the short values used here.
SHORTEN = {"--duration": "4", "--transient": "2", "--warmup": "4", "--settle": "2", "--window": "1",
           "--record": "2", "--trial": "4", "--horizon": "2", "--k-hi": "0.6", "--tol": "0.1"}
# Flags added where a command does not give them, for the same reason (by subcommand, or by
# subcommand and its own subcommand).
ADD = {"continuation": ["--warmup", "--settle", "--window"], "kc": ["--trial", "--settle", "--window", "--horizon",
                                                                  "--k-hi", "--tol"]}
# Flags of one subcommand given a smaller range: the wheel's curves over 0.9 <= a <= 1.1 (where
# most of them meet) instead of 0.6..2.
SHORTEN_OF = {"wheel curves": {"--a": "0.9:1.1"}}
# A `--vary NAME=v1,v2,...` list of more than two values runs its first two here (kc's search
# over eight car counts is the same search eight times).
VARY_LIST = re.compile(r"^([A-Za-z_]+=)([^,]+,[^,]+),.*$")
PLACEHOLDER = re.compile(r"\b(CONFIG|OUT|OUTDIR|FILE|PICTURE|T|NAME|DIR)\.(toml|h5|tsv|png|csv)\b|\bOUTDIR\b|\$\w|[\[\]]")
OPTIONAL = re.compile(r"\s*\[-[^\]|]*\]")  # "[--tol 0.005]": an optional part, left out
EXECUTABLES = ("snakesweep", "build/sweeps/snakesweep", "/usr/bin/python3", "python3", "bash", "mpirun", "sbatch",
               "cmake", "cd")


def shorten_config(text):
    """A config's runs made short: [fixed] duration and transient, [continuation] times, an
    ensemble's seed range two members; and
    a sweep that does not ask for model tests runs none (by default the twin simulations run
    100-200 s per residual run whatever the run's length; tests/sweeps/studies and
    tests/sweeps/cli run them)."""
    for key, value in (("duration", "4"), ("transient", "2"), ("warmup", "4"), ("settle", "2"), ("window", "1")):
        text = re.sub(rf"^(\s*{key}\s*=\s*)[0-9.e+]+", rf"\g<1>{value}", text, flags=re.M)
    # an ensemble's seeds: two members per cell (an ensemble of eight is the same runs 4x)
    text = re.sub(r"^(\s*seed\s*=\s*\{\s*from\s*=\s*)(\d+)(\s*,\s*to\s*=\s*)\d+",
                  lambda m: f"{m.group(1)}{m.group(2)}{m.group(3)}{int(m.group(2)) + 1}", text, flags=re.M)
    if not re.search(r"^\s*\[vary\]|^\s*\[fixed\]", text, flags=re.M):
        return text  # not a sweep config
    if re.search(r"^\s*model_tests\s*=", text, flags=re.M):
        return text  # a config that asks for them shows them
    if re.search(r"^\s*\[classify\]\s*$", text, flags=re.M):
        return re.sub(r"^(\s*\[classify\]\s*)$", r'\1\nmodel_tests = "off"', text, count=1, flags=re.M)
    return text + '\n[classify]\nmodel_tests = "off"\n'



def blocks(page):
    """(kind, lines) of the page's code blocks (indented by four spaces or fenced), in order."""
    out, current, fenced = [], [], False
    lines = open(page, encoding="utf-8").read().split("\n")
    for line in lines + [""]:
        if line.strip().startswith("```"):
            if fenced:
                out.append(current)
                current = []
            fenced = not fenced
            continue
        if fenced or line.startswith("    ") or (current and not line.strip()):
            current.append(line[4:] if not fenced and line.startswith("    ") else line)
        elif current:
            out.append(current)
            current = []
    if current:  # a block that ends the page
        out.append(current)
    return [b for b in out if any(line.strip() for line in b)]


def commands(block):
    """The block's command lines: continuations joined, trailing comments dropped."""
    out, i = [], 0
    while i < len(block):
        line = block[i].strip()
        while line.endswith("\\") and i + 1 < len(block):
            i += 1
            line = line[:-1].rstrip() + " " + block[i].strip()
        i += 1
        if line:
            out.append(re.sub(r"\s+#\s.*$", "", line).strip())
    return out


def is_command(line):
    words = line.split()
    while words and re.match(r"^[A-Z_]+=\S*$", words[0]):  # VAR=value before the command
        words = words[1:]
    if not words:
        return False
    first = words[0]
    if re.match(r"^(build/sweeps/)?snakesweep \S+: ", line):  # a message shown, not a command
        return False
    return first in EXECUTABLES or first.endswith((".py", ".sh"))


def prepared(line, binary):
    """The line as it runs here: snakesweep from the build, scripts by Debian's python, durations cut."""
    for start, instead in INSTEAD.items():
        if line.startswith(start):
            line = instead
    words = shlex.split(line)
    env = []
    while re.match(r"^[A-Z_]+=\S*$", words[0]):
        env.append(words.pop(0))
    if words[0] in ("snakesweep", "build/sweeps/snakesweep"):
        words[0] = binary
        sub = words[1] if len(words) > 1 else ""
        for flag in ADD.get(sub, []):
            if flag not in words:
                words += [flag, SHORTEN[flag]]
        own = SHORTEN_OF.get(" ".join(words[1:3]), {})
        for n in range(len(words) - 1):
            if words[n] in own:
                words[n + 1] = own[words[n]]
    elif words[0].endswith(".py"):
        words = ["/usr/bin/python3"] + words
    for n in range(len(words) - 1):
        if words[n] in SHORTEN:
            words[n + 1] = SHORTEN[words[n]]
        elif words[n] == "--vary":
            words[n + 1] = VARY_LIST.sub(r"\1\2", words[n + 1])
    return env + words


def run_page(page, source, build):
    """Runs the page's commands in a scratch directory; returns (ran, skipped, failures)."""
    ran, skipped, failures = [], [], []
    binary = os.path.join(build, "sweeps", "snakesweep")
    with tempfile.TemporaryDirectory(prefix="docs_commands_") as work:
        os.makedirs(os.path.join(work, "sweeps", "examples"))
        for f in glob.glob(os.path.join(source, "sweeps", "examples", "*.toml")):
            with open(f) as src, open(os.path.join(work, "sweeps", "examples", os.path.basename(f)), "w") as dst:
                dst.write(shorten_config(src.read()))
        os.symlink(os.path.join(source, "scripts"), os.path.join(work, "scripts"))
        os.symlink(os.path.join(source, "python"), os.path.join(work, "python"))
        os.makedirs(os.path.join(work, "build", "sweeps"))
        os.symlink(binary, os.path.join(work, "build", "sweeps", "snakesweep"))
        if os.path.isdir(os.path.join(build, "python")):  # the Python module, where it was built
            os.symlink(os.path.join(build, "python"), os.path.join(work, "build", "python"))
        for d in ("out", "docs/validation/continuation", "docs/figures", "docs/readme"):
            os.makedirs(os.path.join(work, d), exist_ok=True)
        for block in blocks(page):
            name = re.match(r"^#\s+(\S+\.toml)\s*$", block[0].strip())
            if name:  # a config shown as a file: written for the commands after it
                with open(os.path.join(work, name.group(1)), "w") as f:
                    f.write(shorten_config("\n".join(block) + "\n"))
                continue
            for line in commands(block):
                if not is_command(line):
                    continue
                reason = next((why for start, why in SKIP.items() if line.startswith(start)), None)
                line = OPTIONAL.sub("", line)  # a usage line runs without its optional parts
                if reason is None and PLACEHOLDER.search(line) and not any(line.startswith(s) for s in INSTEAD):
                    reason = "a usage line with placeholders"
                if reason:
                    skipped.append((line, reason))
                    continue
                # a pipeline: each command prepared, run by bash with pipefail
                shell = " | ".join(" ".join(shlex.quote(w) for w in prepared(part.strip(), binary))
                                   for part in line.split(" | "))
                words = ["bash", "-o", "pipefail", "-c", shell]
                t0 = time.monotonic()
                try:
                    r = subprocess.run(words, cwd=work, capture_output=True, text=True, timeout=300)
                    status, output = r.returncode, (r.stdout + r.stderr)
                except subprocess.TimeoutExpired:
                    status, output = "timeout (300 s)", ""
                ran.append((line, time.monotonic() - t0))
                if status != 0:
                    failures.append((line, shell, status, output[-1500:]))
    return ran, skipped, failures


def main():
    if len(sys.argv) < 3:
        sys.stderr.write(__doc__)
        sys.exit(2)
    source, build = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    pages = sys.argv[3:] or [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs", "*.md")))
    if not shutil.which(os.path.join(build, "sweeps", "snakesweep")):
        sys.stderr.write(f"docs_commands: no snakesweep in {build}/sweeps\n")
        sys.exit(2)
    total, failed = 0, 0
    for page in pages:
        ran, skipped, failures = run_page(page, source, build)
        rel = os.path.relpath(page, source)
        total += len(ran)
        for line, seconds in ran:
            print(f"{'FAIL' if any(f[0] == line for f in failures) else 'ok  '}  {seconds:5.1f} s  {rel}: {line}")
        for line, why in skipped:
            print(f"skip  {rel}: {line}  ({why})")
        for line, words, status, output in failures:
            failed += 1
            print(f"\n{rel}: `{line}` exited {status}\n  ran: {words}\n" + "".join("  | " + l + "\n" for l in output.splitlines()))
    print(f"docs_commands: {total} commands run, {failed} failed")
    if total == 0:
        print("docs_commands: no command found: the extraction is broken")
        sys.exit(1)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
