"""README.md "Getting started", run as written: every command of its code block (but
scripts/demo, which installs and builds: the suite's own build stands in for it) in a fresh folder
that holds the repository's assets/ and examples/ and the build as build/, one after the other,
each exiting 0 and leaving the files the README names.
    check_getting_started.py SOURCE_DIR BUILD_DIR WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from checklib import Checks  # noqa: E402

src, build, work = sys.argv[1:4]
checks = Checks("check_getting_started", verbose=True)
check = checks.check

readme = open(os.path.join(src, "README.md"), encoding="utf-8").read()
section = readme[readme.index("## Getting started"):]
block = re.search(r"```\n(.*?)```", section, re.S).group(1)
commands = []
for line in block.splitlines():
    cmd = re.sub(r"\s+#.*$", "", line).strip()  # the README's comments
    if cmd and not cmd.startswith("scripts/demo"):
        commands.append(cmd)
check(len(commands) >= 6, f"the block holds the commands ({len(commands)})", block)

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
for name in ("assets", "examples"):
    os.symlink(os.path.join(src, name), os.path.join(work, name))
os.symlink(build, os.path.join(work, "build"))
for cmd in commands:
    r = subprocess.run(["bash", "-c", cmd], cwd=work, capture_output=True, text=True, timeout=900)
    check(r.returncode == 0, f"exit 0: {cmd}", (r.stdout + r.stderr)[-3000:])

expect = ["captures/first/summary.json", "captures/first/plots/motions.png",
          "captures/first-video/video.mp4", "captures/case3/sweep.csv",
          "captures/case3/plots/sweep.png", "captures/examples/sweep"]
for f in expect:
    check(os.path.exists(os.path.join(work, f)), f"written: {f}")
table = open(os.path.join(work, "captures/case3/sweep.csv")).read().splitlines()
check(len(table) == 10 and all(",done," in row for row in table[1:]),
      "the sweep's nine cases are done", "\n".join(table[:3]))
checks.finish()
