"""Runs every pvpython block of README.md marked `<!-- tested example -->`, as a user would
(from the repository root, in a fresh pvpython), and fails if any of them fails.

    pvpython TestReadmeExamples.py SOURCE_DIR PVPYTHON PLUGIN [CCX]

An example that runs ccx is left out, saying so, when CCX does not name a program (ctest passes
the configured ccx, or CCX-NOTFOUND where there is none); its folder is put first on PATH."""
import os
import re
import subprocess
import sys
import tempfile

# The examples load the plugin from the default build folder, below lib/paraview-X.Y/.
PLUGIN_IN_EXAMPLES = re.compile(r"build/lib/paraview-[0-9]+\.[0-9]+/plugins/MitralKit/MitralKit\.so")


def main():
    source, pvpython, plugin = sys.argv[1:4]
    ccx = sys.argv[4] if len(sys.argv) > 4 else ""
    have_ccx = bool(ccx) and os.path.isfile(ccx) and os.access(ccx, os.X_OK)
    with open(os.path.join(source, "README.md")) as handle:
        text = handle.read()
    blocks = re.findall(r"<!-- tested example -->\s*```python\n(.*?)```", text, re.S)
    if not blocks:
        raise SystemExit("README.md has no tested examples")
    environment = dict(os.environ)
    if have_ccx:
        environment["PATH"] = os.path.dirname(ccx) + os.pathsep + environment.get("PATH", "")
    ran = 0
    with tempfile.TemporaryDirectory() as folder:
        for number, block in enumerate(blocks, 1):
            if not PLUGIN_IN_EXAMPLES.search(block):
                raise SystemExit("README example %d does not load the plugin from build/lib/paraview-X.Y/"
                                 % number)
            if re.search(r"[\"']ccx[\"']", block) and not have_ccx:
                print("README example %d left out: it runs ccx, and no ccx was found (%r)" % (number, ccx))
                continue
            # The examples name the default build folder; point them at this build.
            code = PLUGIN_IN_EXAMPLES.sub(lambda _: plugin, block)
            path = os.path.join(folder, "example%d.py" % number)
            with open(path, "w") as handle:
                handle.write(code)
            run = subprocess.run([pvpython, path], cwd=source, capture_output=True, text=True,
                                 timeout=120, env=environment)
            print(run.stdout)
            if run.returncode != 0 or "Traceback" in run.stderr:
                print(run.stderr)
                raise SystemExit("README example %d failed" % number)
            ran += 1
    for leftover in ("repaired_valve.vtu",):
        if os.path.exists(os.path.join(source, leftover)):
            os.remove(os.path.join(source, leftover))
    print("%d of %d README examples ran" % (ran, len(blocks)))
    print("PASSED")


main()
