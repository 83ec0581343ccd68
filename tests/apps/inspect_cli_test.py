"""End-to-end checks of `inertigrasp inspect`: JSON keys and values on
a generated box, the text report, and one-line errors with a non-zero exit
for files that cannot be used. Run by CTest: inspect_cli_test.py TOOL."""
import json
import math
import os
import subprocess
import sys
import tempfile

TOOL = sys.argv[1]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(*args):
    return subprocess.run([TOOL, *args], capture_output=True, text=True, timeout=120)


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    return path


# A 1 x 2 x 3 box as an OFF file, outward triangles.
BOX_OFF = """OFF
8 12 0
0 0 0
1 0 0
0 2 0
1 2 0
0 0 3
1 0 3
0 2 3
1 2 3
3 0 2 1
3 1 2 3
3 4 5 6
3 5 7 6
3 0 1 4
3 1 5 4
3 2 6 3
3 3 6 7
3 0 4 2
3 2 4 6
3 1 3 5
3 3 7 5
"""

with tempfile.TemporaryDirectory() as tmp:
    box = write(tmp, "box.off", BOX_OFF)
    result = run("inspect", box, "--json", "--density", "2")
    check(result.returncode == 0, f"inspect box exited {result.returncode}: {result.stderr}")
    if result.returncode == 0:
        j = json.loads(result.stdout)
        for key in ("file", "triangles", "closed", "repair", "volume", "center_of_mass", "inertia",
                    "principal_moments", "principal_axes"):
            check(key in j, f"JSON lacks key {key}")
        check(j["triangles"] == 12, f"triangles {j['triangles']}")
        check(j["closed"] is True and j["contact_surface_closed"] is True, "box not closed")
        check(j["solid"] == "contact-surface" and j["mass_approximate"] is False, f"solid {j.get('solid')}")
        check(j["import"]["reader"] == "inertigrasp-off" and j["import"]["precision"] == "double",
              f"import {j.get('import')}")
        check(math.isclose(j["volume"], 6.0, rel_tol=1e-12), f"volume {j['volume']}")
        check(math.isclose(j["mass"], 12.0, rel_tol=1e-12), f"mass {j['mass']}")
        check(all(math.isclose(a, b, rel_tol=1e-12) for a, b in zip(j["center_of_mass"], [0.5, 1.0, 1.5])),
              f"centre of mass {j['center_of_mass']}")
        # I = (m/12) diag(b^2+c^2, a^2+c^2, a^2+b^2), m = 12: diag(13, 10, 5); ascending moments.
        check(all(math.isclose(a, b, rel_tol=1e-12) for a, b in zip(j["principal_moments"], [5.0, 10.0, 13.0])),
              f"principal moments {j['principal_moments']}")
        check(math.isclose(j["inertia"][0][0], 13.0, rel_tol=1e-12), f"Ixx {j['inertia'][0][0]}")
        check(abs(j["inertia"][0][1]) < 1e-12, f"Ixy {j['inertia'][0][1]}")

    # The same box without its top (two triangles): the contact surface stays
    # open, the solid is the box with the hole filled (the hole is 0.73 of
    # the diagonal: filled only with a larger --max-hole-fraction), else an
    # approximate envelope.
    open_top = write(tmp, "open_top.off", BOX_OFF.replace("8 12 0", "8 10 0").replace("3 4 5 6\n3 5 7 6\n", ""))
    filled = run("inspect", open_top, "--json", "--max-hole-fraction", "0.8")
    check(filled.returncode == 0, f"inspect open_top exited {filled.returncode}: {filled.stderr}")
    if filled.returncode == 0:
        j = json.loads(filled.stdout)
        check(j["solid"] == "hole-filled" and j["closed"] is True and j["contact_surface_closed"] is False,
              f"open top: solid {j['solid']}, closed {j['closed']}, contact surface closed {j['contact_surface_closed']}")
        check(j["triangles"] == 10 and j["repair"]["solid_triangles"] == 12, f"open top triangles {j['triangles']}")
        check(math.isclose(j["volume"], 6.0, rel_tol=1e-12), f"open top volume {j['volume']}")
    wrapped = run("inspect", open_top, "--json")
    if wrapped.returncode == 0:
        j = json.loads(wrapped.stdout)
        check(j["solid"] == "alpha-wrap" and j["mass_approximate"] is True, f"open top by default: {j['solid']}")
        check(j["repair"]["volume_uncertainty"] > 0, "an envelope without an uncertainty")
    else:
        failures.append(f"inspect open_top (default) exited {wrapped.returncode}: {wrapped.stderr}")

    scaled = run("inspect", box, "--json", "--scale", "0.5")
    if scaled.returncode == 0:
        check(math.isclose(json.loads(scaled.stdout)["volume"], 0.75, rel_tol=1e-12), "scale 0.5 volume")
    else:
        failures.append(f"scaled inspect failed: {scaled.stderr}")

    text = run("inspect", box)
    check(text.returncode == 0 and "centre of mass" in text.stdout, "text report lacks the centre of mass")

    for name, content in (("empty.off", ""), ("garbage.stl", "\x00\x01garbage\xff" * 10),
                          ("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")):
        bad = write(tmp, name, content)
        r = run("inspect", bad)
        check(r.returncode != 0, f"{name}: exit code 0")
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        check(len(lines) == 1 and name in lines[0], f"{name}: stderr not one line naming the file: {r.stderr!r}")

    missing = run("inspect", os.path.join(tmp, "missing.obj"))
    check(missing.returncode != 0 and "missing.obj" in missing.stderr, "missing file not reported")

    # An open surface is refused by default (never a silent wrong mass) ...
    open_box = write(tmp, "open.off", BOX_OFF.replace("8 12 0", "8 11 0").rsplit("3 3 7 5", 1)[0])
    r = run("inspect", open_box, "--wrap", "never")
    check(r.returncode != 0 and "open.off" in r.stderr, f"open box accepted: {r.stdout[:200]} {r.stderr}")
    # ... and reported without mass properties when the caller accepts it.
    r = run("inspect", open_box, "--wrap", "never", "--accept-open", "--json")
    if r.returncode == 0:
        check(json.loads(r.stdout)["volume"] is None, "--accept-open reports a volume for an open box")
    else:
        failures.append(f"--accept-open refused the open box: {r.stderr}")

if failures:
    print("\n".join(failures))
    print(f"0 passed, {len(failures)} failed")
    sys.exit(1)
print("inspect CLI: all checks passed")
