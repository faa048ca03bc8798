"""check_inlists.py INLIST...: every key of every namelist in the inlists is
a name that MESA's own defaults file for that namelist declares
($MESA_DIR/star/defaults/*.defaults, eos, kap, astero). Prints the unknown
ones and 'N keys, M unknown'; exits 1 if M > 0. (MESA's readers stop on an
unknown key only when the star runs, which needs MESA's data.)"""
import os
import re
import sys

MESA_DIR = os.environ["MESA_DIR"]
DEFAULTS = {
    "star_job": "star/defaults/star_job.defaults",
    "controls": "star/defaults/controls.defaults",
    "pgstar": "star/defaults/pgstar.defaults",
    "eos": "eos/defaults/eos.defaults",
    "kap": "kap/defaults/kap.defaults",
    "astero_search_controls": "astero/defaults/astero_search.defaults",
    "astero_pgstar_controls": "astero/defaults/astero_pgstar.defaults",
}
KEY = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(\([^)]*\))?\s*=")


def declared(namelist):
    names = set()
    with open(os.path.join(MESA_DIR, DEFAULTS[namelist])) as f:
        for line in f:
            m = KEY.match(line.split("!")[0])
            if m:
                names.add(m.group(1).lower())
    return names


def main(files):
    n = bad = 0
    for path in files:
        known = None
        with open(path) as f:
            for line in f:
                line = line.split("!")[0].strip()
                if line.startswith("&"):
                    known = declared(line[1:].split()[0].lower())
                elif line.startswith("/"):
                    known = None
                elif known is not None:
                    m = KEY.match(line)
                    if m:
                        n += 1
                        if m.group(1).lower() not in known:
                            bad += 1
                            print(f"{path}: {m.group(1)}: not in MESA's defaults")
    print(f"{n} keys, {bad} unknown")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
