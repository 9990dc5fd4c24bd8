#!/usr/bin/env python3
"""Hostile command lines against the comparison binaries (issue 19's sweep).

  python3 .ci/hostile.py [CASES] [SEED]    (after cargo build --release;
  HOSTILE_PROFILE=debug for the binaries cargo test built, as CI runs it)

Each case runs one release binary with a few flags drawn from SCENES.md's
table and odd values (empty, signs, NaN, huge, a FIFO, a folder, a link,
a name with a newline, a repeated flag), in a fresh folder, and holds it
to what SCENES.md and issue 19 ask: exit 0 or 2 and nothing else (no
panic, no abort, no signal, no hang); on 2, exactly one line on standard
error, nothing on standard output, no file left; on 0, the path printed
and a PNG there, and nothing else left. Prints the failures and a count;
exits 1 if any case failed.
"""
import os, random, shutil, stat, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROFILE = os.environ.get("HOSTILE_PROFILE", "release")  # debug: what cargo test built
BIN = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), PROFILE)
BINARIES = ["affine", "barycentric", "rational", "clipping", "pipeline", "normals", "cubemap", "reflection", "opengl"]
NUMBERS = ["0", "-0", "1", "-1", "2", "7", "-.5", "-1e-3", "-1e1", "1e9", "1e-45", "89.999", "90", "-90",
           "179.9", "180", "nan", "NaN", "inf", "-inf", "0x10", " 5", "5 ", "abc", "", "½", "3.", ".5e1",
           "99999999999999999999", "4096", "8192", "8193"]
PATHS = ["missing.png", "dir", "fifo", "link", "loop", "dev-null", "new\nline.png", "empty.png",
         "text.png", "no/such/dir/x.png", "a" * 300 + ".png"]
FLAGS = {
    "--scene": ["quad", "floor", "skybox", "mirror", "bumps", "QUAD", ""],
    "--width": NUMBERS, "--height": NUMBERS, "--tilt": NUMBERS, "--distance": NUMBERS,
    "--pitch": NUMBERS, "--extent": NUMBERS, "--fov": NUMBERS, "--checks": NUMBERS, "--yaw": NUMBERS,
    "--eta": NUMBERS, "--exposure": NUMBERS,
    "--cubemap": PATHS, "--normal-map": PATHS, "--texture": PATHS,
    "--material": ["mirror", "glass", "steel", ""], "--convention": ["gl", "dx", "GL", ""],
    "--panel": ["affine", "correct", "both", "split", ""], "--shade": ["checker", "uv", "normal", "lit", "x"],
    "--out": PATHS + ["x.png", "out.png"],
    "--bogus": ["1"],
}


def plant(folder):
    os.mkdir(os.path.join(folder, "dir"))
    os.mkfifo(os.path.join(folder, "fifo"))
    open(os.path.join(folder, "empty.png"), "wb").close()
    with open(os.path.join(folder, "text.png"), "w") as f:
        f.write("not a picture\n")
    os.symlink("target-of-link", os.path.join(folder, "link"))
    os.symlink("loop", os.path.join(folder, "loop"))
    os.symlink("/dev/null", os.path.join(folder, "dev-null"))
    return set(os.listdir(folder))


# The flags each binary's scene takes, and values it accepts: most cases
# stay near what a binary draws, so that drawing is tried as often as refusing.
OWN = {
    "affine": ["--tilt", "--distance", "--fov", "--checks", "--texture", "--shade", "--panel"],
    "barycentric": ["--tilt", "--distance", "--fov", "--checks", "--texture", "--shade", "--panel"],
    "rational": ["--tilt", "--distance", "--fov", "--checks", "--texture", "--shade", "--panel"],
    "clipping": ["--pitch", "--extent", "--fov", "--checks", "--texture", "--shade", "--panel"],
    "pipeline": ["--scene", "--tilt", "--fov", "--checks", "--shade", "--panel"],
    "normals": ["--tilt", "--distance", "--fov", "--checks", "--normal-map", "--convention", "--shade", "--panel"],
    "cubemap": ["--yaw", "--pitch", "--fov", "--cubemap", "--exposure", "--panel"],
    "reflection": ["--tilt", "--distance", "--fov", "--material", "--eta", "--cubemap", "--exposure", "--panel"],
    "opengl": ["--scene", "--tilt", "--pitch", "--yaw", "--fov", "--checks", "--material", "--eta",
               "--cubemap", "--normal-map", "--convention", "--texture", "--shade", "--panel"],
}
SANE = ["1", "2", "3", "5", "10", "30", "45", "-30", "0.5", "-0.25", "60", "75"]


def case(rng):
    binary = rng.choice(BINARIES)
    args = []
    for _ in range(rng.randint(1, 3)):
        own = rng.random() < 0.7
        flag = rng.choice(OWN[binary] if own else list(FLAGS))
        values = FLAGS[flag]
        if own and values is NUMBERS and rng.random() < 0.6:
            values = SANE
        args += [flag, rng.choice(values)]
    if rng.random() < 0.2 and args:
        args += args[:2]  # a repeated flag
    if "--width" not in args:
        args += ["--width", "24"]
    if "--height" not in args:
        args += ["--height", "20"]
    if "--out" not in args and rng.random() < 0.9:
        args += ["--out", "x.png"]
    return binary, args


STATS = {}


def check(binary, args):
    folder = tempfile.mkdtemp(prefix="hostile-")
    try:
        planted = plant(folder)
        try:
            r = subprocess.run([os.path.join(BIN, binary)] + args, cwd=folder, capture_output=True, timeout=120)
        except subprocess.TimeoutExpired:
            return "hangs (over 120 s)"
        err = r.stderr.decode("utf-8", "replace")
        out = r.stdout.decode("utf-8", "replace")
        left = set(os.listdir(folder)) - planted
        STATS[r.returncode] = STATS.get(r.returncode, 0) + 1
        if r.returncode == 2:
            if len(err.splitlines()) != 1 or not err.endswith("\n"):
                return f"exit 2 with {len(err.splitlines())} lines: {err!r}"
            if out:
                return f"exit 2 printed {out!r}"
            if left:
                return f"exit 2 left {sorted(left)}"
            return None
        if r.returncode != 0:
            return f"exit {r.returncode}: {err[-300:]!r}"
        printed = out.strip("\n")
        path = os.path.join(folder, printed)
        if "\n" in printed or not os.path.isfile(path):
            return f"exit 0 printed {out!r}, no file there"
        with open(path, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                return "exit 0 and not a PNG"
        top = printed.split("/")[0]
        extra = left - {top}
        if extra:
            return f"exit 0 left {sorted(extra)}"
        return None
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def main():
    cases = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 19)
    failures = 0
    for k in range(cases):
        binary, args = case(rng)
        why = check(binary, args)
        if why:
            failures += 1
            print(f"FAIL {binary} {args!r}: {why}")
    drawn, refused = STATS.get(0, 0), STATS.get(2, 0)
    print(f"{cases - failures} of {cases} cases behave as SCENES.md and issue 19 say "
          f"({drawn} drawn, {refused} refused in one line)")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
