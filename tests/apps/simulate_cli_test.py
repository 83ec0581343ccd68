"""End-to-end checks of `inertigrasp simulate` on a plan of a generated
5 x 7 x 6 cm box with the parallel jaw: `physics` on the first K grasps with
the stable keys (success, slip_translation, slip_rotation, grip_force,
shake_acceleration, mass, sim_seconds, seconds) in SI units, the object's
mass from --density or --mass, --trajectory, the top-level `simulation` record, the same
physics on a second run (wall-clock seconds aside), a relative object file
found beside the plan, the decomposition cache, and one-line errors with exit code 2 for a missing
object file, malformed grasps, a file that is not a plan and bad options;
and `plan --simulate --density D`, whose physics `simulate` reproduces from
the density the plan file records.
Run by CTest: simulate_cli_test.py TOOL."""
import copy
import json
import os
import subprocess
import sys
import tempfile

TOOL = os.path.abspath(sys.argv[1])
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(*args, cwd=None):
    return subprocess.run([TOOL, *args], capture_output=True, text=True, timeout=300, cwd=cwd)


def box_off(sx, sy, sz):
    """A box centred on the origin, outward triangles."""
    v = [((sx if i & 1 else -sx) / 2, (sy if i & 2 else -sy) / 2, (sz if i & 4 else -sz) / 2) for i in range(8)]
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    lines = ["OFF", "8 12 0"] + [f"{x:.9g} {y:.9g} {z:.9g}" for x, y, z in v] + [f"3 {a} {b} {c}" for a, b, c in faces]
    return "\n".join(lines) + "\n"


def write_json(path, data):
    with open(path, "w") as f:
        json.dump(data, f)
    return path


def expect_input_error(name, result):
    lines = result.stderr.strip().splitlines()
    check(result.returncode == 2, f"{name}: exit {result.returncode} (stderr {result.stderr!r})")
    check(len(lines) == 1 and lines[0].startswith("inertigrasp: "), f"{name}: stderr {result.stderr!r}")


STABLE_KEYS = ("success", "slip_translation", "slip_rotation", "grip_force", "shake_acceleration", "mass",
               "sim_seconds", "seconds")

with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(tmp, "box.off"), "w") as f:
        f.write(box_off(0.05, 0.07, 0.06))
    # Planned from inside tmp with a relative object file name.
    r = run("plan", "box.off", "--gripper", "parallel-jaw", "--grasps", "3", "--json", "plan.json", "--threads", "1",
            cwd=tmp)
    check(r.returncode == 0, f"plan exited {r.returncode}: {r.stderr}")
    plan_file = os.path.join(tmp, "plan.json")
    with open(plan_file) as f:
        plan = json.load(f)
    check(plan["object"]["file"] == "box.off", f"object.file {plan['object']['file']}")
    check(len(plan["grasps"]) == 3, f"{len(plan['grasps'])} grasps planned")

    # From another directory: the object file is found beside the plan.
    out = os.path.join(tmp, "simulated.json")
    r = run("simulate", plan_file, "--grasps", "2", "--density", "500", "--json", out, "--threads", "1")
    check(r.returncode == 0, f"simulate exited {r.returncode}: {r.stderr}")
    check("grasps held" in r.stdout, f"table missing: {r.stdout}")
    if r.returncode == 0:
        with open(out) as f:
            result = json.load(f)
        grasps = result["grasps"]
        check(len(grasps) == 3, "simulate dropped grasps")
        check("physics" not in grasps[2], "physics on a grasp beyond --grasps")
        volume = 0.05 * 0.07 * 0.06
        for i, g in enumerate(grasps[:2]):
            phys = g.get("physics")
            check(phys is not None, f"grasp {i}: no physics")
            if phys is None:
                continue
            for key in STABLE_KEYS:
                check(key in phys, f"grasp {i}: physics.{key} missing")
            check(phys["status"] == "completed", f"grasp {i}: status {phys['status']} {phys['reason']}")
            check(phys["success"] is True, f"grasp {i}: the box was not held: {phys}")
            check(abs(phys["mass"] - 500 * volume) < 1e-9, f"grasp {i}: mass {phys['mass']}")
            check(phys["grip_force"] == 20.0, f"grasp {i}: grip_force {phys['grip_force']}")
            check(0 <= phys["slip_translation"] < 0.01 and 0 <= phys["slip_rotation"] < 0.2618,
                  f"grasp {i}: slip {phys['slip_translation']} m, {phys['slip_rotation']} rad")
            check(phys["shake_acceleration"] > 4.9, f"grasp {i}: shake_acceleration {phys['shake_acceleration']}")
            check(phys["sim_seconds"] > 1.0 and phys["seconds"] > 0, f"grasp {i}: times {phys}")
            check(phys["time_of_loss"] is None and phys["phase_of_loss"] is None, f"grasp {i}: lost {phys}")
        sim = result["simulation"]
        check(sim["engine"].startswith("MuJoCo 2.2"), f"engine {sim['engine']}")
        check(sim["object"]["decomposition"]["pieces"] == 1, f"box pieces {sim['object']['decomposition']}")
        check(sim["protocol"]["peak_linear_acceleration"] == grasps[0]["physics"]["shake_acceleration"],
              "peak acceleration differs between physics and simulation.protocol")
        check(sim["object"]["density"] == 500, f"density {sim['object']['density']}")

        # Same inputs, same physics (wall-clock seconds aside); --mass; stdout.
        r2 = run("simulate", plan_file, "--grasps", "2", "--density", "500", "--json", "-", "--threads", "2")
        check(r2.returncode == 0, f"second simulate exited {r2.returncode}: {r2.stderr}")
        if r2.returncode == 0:
            again = json.loads(r2.stdout)
            for i in range(2):
                a, b = dict(grasps[i]["physics"]), dict(again["grasps"][i]["physics"])
                a.pop("seconds"), b.pop("seconds")
                check(a == b, f"grasp {i}: physics differ between runs:\n{a}\n{b}")
        r3 = run("simulate", plan_file, "--grasps", "1", "--mass", "0.25", "--trajectory", "50", "--json", "-")
        check(r3.returncode == 0, f"--mass 0.25: {r3.returncode} {r3.stderr}")
        if r3.returncode == 0:
            phys = json.loads(r3.stdout)["grasps"][0]["physics"]
            check(phys["mass"] == 0.25, f"--mass 0.25 gave {phys['mass']}")
            trajectory = phys.get("trajectory", [])
            check(len(trajectory) == phys["steps"] // 50 and all(len(p) == 8 for p in trajectory),
                  f"--trajectory 50: {len(trajectory)} poses for {phys['steps']} steps")
            check("trajectory" not in grasps[0]["physics"], "a trajectory without --trajectory")

    # The decomposition cache: the second run reads it, with the same physics.
    cache = os.path.join(tmp, "cache")
    runs = [run("simulate", plan_file, "--grasps", "1", "--decomposition-cache", cache, "--json", "-") for _ in range(2)]
    check(all(c.returncode == 0 for c in runs), f"cached runs: {[c.stderr for c in runs]}")
    if all(c.returncode == 0 for c in runs):
        first, second = (json.loads(c.stdout) for c in runs)
        flags = [x["simulation"]["object"]["decomposition"]["from_cache"] for x in (first, second)]
        check(flags == [False, True], f"from_cache {flags}")
        a, b = first["grasps"][0]["physics"], second["grasps"][0]["physics"]
        a.pop("seconds"), b.pop("seconds")
        check(a == b, "physics differ with the decomposition from the cache")
        check(len(os.listdir(cache)) == 1, f"cache holds {os.listdir(cache)}")

    # plan --simulate: the same physics as simulate on the same plan; the
    # density is recorded in the plan file and simulate takes it from there.
    box_volume = 0.05 * 0.07 * 0.06
    r = run("plan", "box.off", "--gripper", "parallel-jaw", "--grasps", "3", "--threads", "1", "--simulate",
            "--density", "400", "--json", "simulated_plan.json", cwd=tmp)
    check(r.returncode == 0, f"plan --simulate exited {r.returncode}: {r.stderr}")
    check("grasps held" in r.stdout, f"plan --simulate printed no physics table: {r.stdout}")
    if r.returncode == 0:
        with open(os.path.join(tmp, "simulated_plan.json")) as f:
            simulated = json.load(f)
        check(simulated["physics_object"] == {"density": 400.0, "mass": None},
              f"physics_object {simulated.get('physics_object')}")
        check(all(all(k in g.get("physics", {}) for k in STABLE_KEYS) for g in simulated["grasps"]),
              "plan --simulate: a grasp without the stable physics keys")
        check(all(abs(g["physics"]["mass"] - 400 * box_volume) < 1e-9 for g in simulated["grasps"]),
              f"plan --simulate masses {[g['physics']['mass'] for g in simulated['grasps']]}")
        again = run("simulate", os.path.join(tmp, "simulated_plan.json"), "--json", "-", "--threads", "1")
        check(again.returncode == 0, f"simulate of a simulated plan exited {again.returncode}: {again.stderr}")
        if again.returncode == 0:
            redone = json.loads(again.stdout)
            for i, (g, h) in enumerate(zip(simulated["grasps"], redone["grasps"])):
                a, b = dict(g["physics"]), dict(h["physics"])
                a.pop("seconds"), b.pop("seconds")
                check(a == b, f"grasp {i}: plan --simulate and simulate (recorded density) differ")
        default = run("plan", "box.off", "--gripper", "parallel-jaw", "--grasps", "1", "--json", "-", cwd=tmp)
        check(json.loads(default.stdout)["physics_object"] == {"density": 1000.0, "mass": None},
              "plan without --density does not record the default density")
        check("physics" not in json.loads(default.stdout)["grasps"][0], "plan without --simulate simulated")
    expect_input_error("plan density and mass", run("plan", os.path.join(tmp, "box.off"), "--simulate",
                                                     "--density", "1", "--mass", "1"))
    expect_input_error("plan negative mass", run("plan", os.path.join(tmp, "box.off"), "--simulate", "--mass", "-1"))

    # Bad plans: one line, exit 2.
    def broken(name, edit):
        bad = copy.deepcopy(plan)
        edit(bad)
        return write_json(os.path.join(tmp, name + ".json"), bad)

    cases = {
        "missing object file": lambda p: p["object"].update(file="missing.off"),
        "X_OG not 4x4": lambda p: p["grasps"][0].update(X_OG=[[1, 0, 0], [0, 1, 0]]),
        "X_OG not rigid": lambda p: p["grasps"][0]["X_OG"][0].__setitem__(1, 0.5),
        "contact without mu": lambda p: p["grasps"][0]["contacts"][1].pop("mu"),
        "mu not a number": lambda p: p["grasps"][0]["contacts"][0].update(mu="high"),
        "negative mu": lambda p: p["grasps"][0]["contacts"][0].update(mu=-1),
        "one contact": lambda p: p["grasps"][0]["contacts"].pop(),
        "no grasps": lambda p: p.pop("grasps"),
        "unknown gripper": lambda p: p.update(gripper="no-such-gripper"),
        "bad scale": lambda p: p["object"].update(scale=-1),
    }
    for name, edit in cases.items():
        expect_input_error(name, run("simulate", broken(name.replace(" ", "_"), edit)))
    missing = run("simulate", broken("missing_object_file", cases["missing object file"]))
    check("missing.off" in missing.stderr, f"missing object file not named: {missing.stderr!r}")
    malformed = run("simulate", broken("contact_without_mu", cases["contact without mu"]))
    check("grasps[0].contacts[1]" in malformed.stderr, f"malformed grasp not located: {malformed.stderr!r}")
    not_json = os.path.join(tmp, "not_a_plan.json")
    with open(not_json, "w") as f:
        f.write("{ this is not json")
    expect_input_error("not JSON", run("simulate", not_json))
    expect_input_error("no plan file", run("simulate", os.path.join(tmp, "nowhere.json")))
    expect_input_error("density and mass", run("simulate", plan_file, "--density", "1", "--mass", "1"))
    expect_input_error("negative density", run("simulate", plan_file, "--density", "-5"))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("simulate_cli_test: all checks passed")
