#!/usr/bin/env python3
"""Runs a command and prints, as JSON, its exit status and the peak resident set of the process
it ran (the kernel's ru_maxrss of the waited-for child, in bytes).

    report/peak_memory.py COMMAND [ARG...]

report/generate measures whole raycast runs on a big mesh with it: what a user's machine must
hold, scene and accelerator together. Standard library only.
"""

import json
import resource
import subprocess
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: report/peak_memory.py COMMAND [ARG...]")
    status = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode
    # Linux reports ru_maxrss in kibibytes; this process has waited for no other child.
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
    json.dump({"status": status, "max_resident_bytes": peak}, sys.stdout)
    sys.stdout.write("\n")
    sys.exit(0 if status == 0 else 1)


if __name__ == "__main__":
    main()
