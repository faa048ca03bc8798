"""The types, as make test checks them (run by the test venv's python):
mypy --strict passes on the installed package and on user_script.py; on user_errors.py it reports an error
on exactly the lines marked "# E:"; stubtest finds the stub _core.pyi true
to the compiled module; user_script.py runs. Prints "N passed, M failed"."""

import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CACHE = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, ".mypy_cache")


def mypy(*args):
    cmd = [sys.executable, "-m", "mypy", "--strict", "--cache-dir", CACHE, *args]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


checks = []

rc, out = mypy("-p", "trampedach")
checks.append(("mypy --strict -p trampedach (the installed package's own annotations)", rc == 0, out))

rc, out = mypy(os.path.join(HERE, "user_script.py"))
checks.append(("mypy --strict user_script.py", rc == 0, out))

errors = os.path.join(HERE, "user_errors.py")
with open(errors) as f:
    want = {i for i, line in enumerate(f, 1) if "# E:" in line}
rc, out = mypy(errors)
got = {int(m.group(1)) for m in re.finditer(r"^[^:\n]*user_errors\.py:(\d+): error:", out, re.M)}
checks.append((f"mypy --strict user_errors.py: errors on lines {sorted(want)}", rc == 1 and got == want,
               f"errors on lines {sorted(got)}\n{out}"))

os.makedirs(CACHE, exist_ok=True)
config = os.path.join(CACHE, "stubtest.ini")  # stubtest takes its cache directory from a config file
with open(config, "w") as f:
    f.write(f"[mypy]\ncache_dir = {CACHE}\n")
r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "--mypy-config-file", config, "trampedach._core"],
                   capture_output=True, text=True)
checks.append(("stubtest trampedach._core", r.returncode == 0, r.stdout + r.stderr))

script = os.path.join(HERE, "user_script.py")
r = subprocess.run([sys.executable, script], capture_output=True, text=True)
checks.append(("python user_script.py", r.returncode == 0 and r.stdout.startswith("alpha = 1.7673, 7 alphas"),
               r.stdout + r.stderr))

failed = 0
for what, ok, out in checks:
    if not ok:
        failed += 1
        print(f"FAILED: {what}\n{out}")
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
