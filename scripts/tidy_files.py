#!/usr/bin/env python3
"""clang-tidy over the compile commands' files that match a pattern, with a result cache.

A file is checked again only when what clang-tidy would see changes: the key is a hash of
clang-tidy's version, the .clang-tidy file, the compile command and the file preprocessed
(every header it includes inlined), with the checkout's path taken out so a fresh clone
hits. Only clean results are kept; a file with findings is checked every time.

  tidy_files.py BUILD_DIR ROOT PATTERN [--jobs N] [--cache DIR]
Prints each finding with its context; exits 1 if any file has findings.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys

TIDY = "clang-tidy-14"
CLANG = "clang++-14"
# g++'s warning flags that clang does not know would fail the preprocessing
EXTRA = ["-Wno-unknown-warning-option"]


def compile_args(entry):
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    kept, skip = [], False
    for arg in args[1:]:
        if skip:
            skip = False
        elif arg == "-o":
            skip = True
        elif arg not in ("-c", entry["file"]):
            kept.append(arg)
    return kept


def cache_key(entry, root, config):
    args = compile_args(entry)
    preprocessed = subprocess.run(
        [CLANG, *args, *EXTRA, "-E", entry["file"]], cwd=entry["directory"],
        capture_output=True, check=True).stdout
    digest = hashlib.sha256(config)
    for part in (" ".join(args).encode(), entry["file"].encode(), preprocessed):
        digest.update(part.replace(root.encode(), b"@ROOT@"))
        digest.update(b"\0")
    return digest.hexdigest()


def check(entry, build, root, config, cache):
    key = cache_key(entry, root, config) if cache else None
    marker = os.path.join(cache, key) if key else None
    if marker and os.path.exists(marker):
        return entry["file"], True, "", True
    result = subprocess.run(
        [TIDY, "-p", build, "--quiet", *[f"--extra-arg={a}" for a in EXTRA], entry["file"]],
        capture_output=True, text=True)
    clean = result.returncode == 0
    if clean and marker:
        os.makedirs(cache, exist_ok=True)
        with open(marker + ".tmp", "w", encoding="utf-8") as out:
            out.write(entry["file"].replace(root, "@ROOT@") + "\n")
        os.replace(marker + ".tmp", marker)
    noise = re.compile(r"^([0-9]+ warnings? (and [0-9]+ errors? )?generated|Suppressed [0-9]+ "
                       r"warnings|Use -header-filter|Error while processing)")
    text = "\n".join(line for line in (result.stdout + result.stderr).splitlines()
                     if line.strip() and not noise.match(line))
    return entry["file"], clean, text, False


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build")
    parser.add_argument("root")
    parser.add_argument("pattern")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--cache", default="", help="folder of clean results ('' for none)")
    options = parser.parse_args()
    root = os.path.realpath(options.root)
    with open(os.path.join(options.build, "compile_commands.json"), encoding="utf-8") as f:
        entries = [e for e in json.load(f) if re.search(options.pattern, e["file"])]
    with open(os.path.join(root, ".clang-tidy"), "rb") as f:
        config = f.read()
    config += subprocess.run([TIDY, "--version"], capture_output=True, check=True).stdout
    failed, cached = [], 0
    with concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
        jobs = [pool.submit(check, e, options.build, root, config, options.cache)
                for e in entries]
        for job in jobs:
            name, clean, text, hit = job.result()
            cached += hit
            if not clean:
                failed.append(name)
                print(text, flush=True)
    print(f"clang-tidy: {len(entries)} files, {cached} unchanged since a clean check, "
          f"{len(failed)} with findings")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
