"""Repair planning: every candidate repair on one patient's valve, closed by ValveClosure and
ranked by predicted closure.

    python3 scripts/plan_repair.py VALVE.csv [--out DIR] [--workers 2] [--resolution 120x15] [--no-plot]

(or pvbatch, or pvpython; /usr/bin/python3 needs PYTHONPATH=build/lib/python). In the ParaView
GUI the same planning is the filter Plan Repair (Filters > Mitral Valve), applied to the active
source: a cloud reader, a leaflet or a valve with chordae. Both call plan().

The valve is built once (PointCloudToLeaflet and ChordaeGenerator, or taken as given), then the
candidates are closed on `--workers` processes sharing a claim-file queue (cohort.py's claim):
`none`; resections of the segment that rises highest in the closed valve (ProlapseHeight)
(quadrangular for a posterior one, triangular for an anterior one) at its preset width and at
6 and 10 mm; neochordae to it; complete rings at the automatic size and the four nearest labels (2 mm steps, 24-40 mm);
an edge-to-edge stitch at A2-P2; and the resection (preset and 6 mm), the neochordae and the
stitch each with the automatic ring: 15 candidates. Each is closed by ValveClosure at 120 mmHg.

Ranking (documented in the README, section "Repair planning"), best first:
1. the free edge must not rise more than 2 mm above the annulus (ValveClosure's
   FreeEdgeHeight: above the chord joining the annulus's anterior and posterior hinges in
   each long-axis slice, as echocardiography judges prolapse; Carpentier's prolapse is the
   free edge overriding the orifice, and a leaflet body that bulges above the annulus with its
   edge below is billowing, not prolapse);
2. residual regurgitation at most mild (effective regurgitant orifice < 20 mm2, the ASE/EACVI
   grading of Zoghbi et al. 2017: mild < 20, moderate < 40, severe >= 40 mm2; a repair is judged
   successful when it leaves no more than mild MR); beyond that, the lower grade, and within
   a grade the smaller orifice;
3. among those, no tissue removed before tissue removed ("respect rather than resect", Perier
   et al. 2008): resection is warranted only when it buys what the others cannot;
4. no regurgitant orifice (< 1 mm2) before a small one;
5. the longer mean coaptation height (5-8 mm is the surgical goal of a durable repair);
6. less tissue removed (leaflet area lost), then the lower peak membrane stress.
A candidate whose closure did not converge ranks last.

Writes DIR/plan.csv, DIR/plan.png (coaptation height and orifice per candidate; Debian's
python3-matplotlib), DIR/plan.pvsm (a ParaView state opening the top three closed valves side
by side, written by a separate process so that no proxy enters a running GUI session) and the
closed valves as DIR/<candidate>.vtu; prints the ranked table and the time taken.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import cohort  # noqa: E402  (the procedure registry, the claim files, VTK messages)

SEGMENTS = ("A1", "A2", "A3", "P1", "P2", "P3")
GRADES = ((1.0, "none"), (20.0, "mild"), (40.0, "moderate"), (math.inf, "severe"))
PROLAPSE_LIMIT = 2.0  # mm, free edge above the annulus (ValveClosure's FreeEdgeHeight)
RING_COUNT = 5  # ring labels tried: the automatic size and the nearest labels about it
RING_LABELS = (24, 40)  # smallest and largest complete ring label (mm)
RESECTION_WIDTHS = (6, 10)  # mm, beside the segment preset's own width
POLL = 0.02  # s between looks at the queue
# ValveClosure's pressure increments for the plan: its own default. 10 would cut a closure's
# work by about a third, but moves coaptation heights by up to 8 % (ring-30 on the P2-prolapse
# sample: 3.61 mm at 10, 3.35 mm at 20) and so reorders candidates whose heights lie within
# that (README, Repair planning); --load-steps / LoadSteps trade that for speed.
LOAD_STEPS = 20


def say(text):
    print(text, flush=True)


def grade(orifice):
    for k, (limit, _) in enumerate(GRADES):
        if orifice < limit:
            return k
    return len(GRADES) - 1


def number(row, name, default=math.nan):
    try:
        return float(row.get(name, default))
    except (TypeError, ValueError):
        return default


# ---------------------------------------------------------------------------------------------
# The candidates.

def ring_sizes(auto_size):
    """The RING_COUNT labels (even mm) nearest the automatic size within the label range,
    nearest first (the smaller of two equally near): 26 gives 26, 24, 28, 30, 32."""
    labels = range(RING_LABELS[0], RING_LABELS[1] + 1, 2)
    return sorted(labels, key=lambda size: (abs(size - auto_size), size))[:RING_COUNT]


def first_candidates(auto_size):
    """The candidates that do not depend on which segment prolapses: known before any closure.
    The costliest (the stitches, which pull the free edges together) come first, so that the
    last candidate to finish is a short one."""
    return ["none", "edge-to-edge-A2P2+ring-auto", "edge-to-edge-A2P2"] + \
        ["ring-%d" % size for size in ring_sizes(auto_size)]


def segment_candidates(most):
    """The candidates acting on the segment @p most, the one that rises highest."""
    technique = "quadrangular" if most.startswith("P") else "triangular"
    resection = "%s-%s" % (technique, most)
    neochordae = "neochordae-%s" % most
    return ([resection + "+ring-auto", resection + "-w%d+ring-auto" % RESECTION_WIDTHS[0],
             neochordae + "+ring-auto", resection] +
            ["%s-w%d" % (resection, w) for w in RESECTION_WIDTHS] + [neochordae])


def candidates(most, auto_size):
    """Every candidate procedure name for a valve whose most prolapsing segment is @p most."""
    return first_candidates(auto_size) + segment_candidates(most)


def most_prolapsing(row):
    """The segment that rises highest above the annulus in a closed valve's @p row (ValveClosure's
    ProlapseHeightA1 … P3: each segment's highest node above the hinge chord of its long-axis
    slice, the reference that also grades prolapse; posterior on a tie) and that height, or
    (None, nan) when the table has none of them. On the valve family's prolapse members this is
    the scallop made to prolapse, as the free edge's own height is not: chordae hold a
    prolapsing scallop's edge down while its body rises."""
    heights = {s: number(row, "closed.ProlapseHeight" + s) for s in SEGMENTS}
    heights = {s: h for s, h in heights.items() if not math.isnan(h)}
    if not heights:
        return None, math.nan
    most = max(heights, key=lambda s: (heights[s], s.startswith("P")))
    return most, heights[most]


# ---------------------------------------------------------------------------------------------
# The valve, built once.

class Valve:
    """What every candidate starts from: `leaflet` (what leaflet procedures cut: the leaflet,
    or the given valve with its chordae), `valve` (with chordae), `tips` (the papillary tips
    ChordaeGenerator keeps after a resection, or None to place them automatically)."""

    def __init__(self, kind, leaflet, valve, tips, name):
        self.kind, self.leaflet, self.valve, self.tips, self.name = kind, leaflet, valve, tips, name


def input_kind(data):
    """'cloud', 'leaflet' or 'valve' (a leaflet with chordae) for a data object; None for
    anything else."""
    if data is None:
        return None
    if data.IsA("vtkTable"):
        return "cloud"
    if not data.IsA("vtkPointSet"):
        return None
    if data.GetNumberOfCells() == 0 or data.GetPointData().GetArray("NSET_FREE_EDGE") is None:
        return "cloud"
    cells = data.GetCellData()
    for name in ("ELSET_CHORDAE_MAIN", "ELSET_CHORDAE_SUB"):
        array = cells.GetArray(name)
        if array is not None and array.GetRange(0)[1] > 0:
            return "valve"
    return "leaflet"


def build_valve(filters, source, resolution, element_type=0):
    """The Valve for @p source: a cloud file (CSV with an optional NAME.json sidecar) or a
    data object (a cloud table or point set, a leaflet, a valve with chordae); a cloud is
    meshed with PointCloudToLeaflet's ElementType @p element_type (0 triangles, 1 quads)."""
    messages = cohort.Messages()
    sidecar = {}
    name = "valve"
    if isinstance(source, str):
        sidecar = cohort.read_sidecar(source)
        name = os.path.splitext(os.path.basename(source))[0]
        source = cohort.read_cloud(messages, source)
    kind = input_kind(source)
    if kind is None:
        raise cohort.CaseError("the plan needs a point cloud, a leaflet or a valve with chordae, "
                               "not a %s" % (source.GetClassName() if source else "missing input"))
    tips = cohort.sidecar_tips(sidecar)
    if kind == "cloud":
        leaflet = cohort.new_filter(filters, messages, "PointCloudToLeaflet")
        leaflet.SetInputData(source)
        if "columns" in sidecar:
            leaflet.SetCircumferentialPoints(int(sidecar["columns"]))
        leaflet.SetCircumferentialResolution(resolution[0])
        leaflet.SetRadialResolution(resolution[1])
        leaflet.SetElementType(element_type)
        messages.update(leaflet, "PointCloudToLeaflet")
        source = leaflet.GetOutput()
        if source.GetNumberOfCells() == 0:
            raise cohort.CaseError("PointCloudToLeaflet: no leaflet could be built from the cloud")
    if kind == "valve":
        found = [source.GetFieldData().GetArray(k) for k in ("PapillaryTip1", "PapillaryTip2")]
        if all(a is not None and a.GetNumberOfTuples() for a in found):
            tips = [list(a.GetTuple3(0)) for a in found]  # the valve's own tips, kept after a resection
        return Valve(kind, source, source, tips, name)
    chordae = cohort.new_chordae(filters, messages, tips)
    chordae.SetInputData(source)
    messages.update(chordae, "ChordaeGenerator")
    return Valve(kind, source, chordae.GetOutput(), tips, name)


def automatic_ring_size(filters, valve):
    """The label Annuloplasty's AutoSize chooses for the valve (mm)."""
    messages = cohort.Messages()
    ring = cohort.new_filter(filters, messages, "Annuloplasty")
    cohort.set_property(ring, "ring-auto", "RingType", "Complete")
    cohort.set_property(ring, "ring-auto", "AutoSize", 1)
    ring.SetInputData(valve.valve)
    messages.update(ring, "Annuloplasty")
    size = ring.GetOutput().GetFieldData().GetArray("RingSize")
    return int(round(size.GetTuple1(0))) if size is not None else 30


# ---------------------------------------------------------------------------------------------
# One candidate.

def producer(data):
    from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
    source = vtkTrivialProducer()
    source.SetOutput(data)
    return source


def table_rows(table, prefix, row):
    for name, value in cohort.measures(table).items():
        if name != "SolveTime":
            row[prefix + name] = "%.6g" % value


def close_candidate(filters, valve, name, load_steps=LOAD_STEPS):
    """(row, closed valve) of candidate @p name: its procedures through cohort's registry
    (leaflet procedures, then ChordaeGenerator, then valve procedures), ValveMetrics and
    ValveClosure at 120 mmHg in @p load_steps increments; a failure is a 'failed' row and no
    valve."""
    started, cpu = time.perf_counter(), time.process_time()
    row = {"valve": valve.name, "procedure": name}
    try:
        messages = cohort.Messages()
        steps = cohort.parse_procedure(name, filters)
        leaflet_steps = [s for s in steps if s[0] == "leaflet"]
        source = producer(valve.leaflet if leaflet_steps else valve.valve)
        for _, function, match in leaflet_steps:
            algorithm = function(filters, messages, match)
            if algorithm is not None:
                algorithm.SetInputConnection(source.GetOutputPort(0))
                messages.update(algorithm, match.group(0))
                source = algorithm
        if leaflet_steps:
            chordae = cohort.new_chordae(filters, messages, valve.tips)
            chordae.SetInputConnection(source.GetOutputPort(0))
            messages.update(chordae, "ChordaeGenerator")
            source = chordae
        for _, function, match in [s for s in steps if s[0] == "valve"]:
            algorithm = function(filters, messages, match)
            algorithm.SetInputConnection(source.GetOutputPort(0))
            messages.update(algorithm, match.group(0))
            source = algorithm
        if source.GetOutputDataObject(0).GetNumberOfCells() == 0:
            raise cohort.CaseError("%s left no elements" % name)
        metrics = cohort.new_filter(filters, messages, "ValveMetrics")
        metrics.SetInputConnection(source.GetOutputPort(0))
        messages.update(metrics, "ValveMetrics")
        table_rows(metrics.GetOutput(), "", row)
        built = time.perf_counter()
        closure = cohort.new_filter(filters, messages, "ValveClosure")
        closure.SetLoadSteps(int(load_steps))
        closure.SetInputConnection(source.GetOutputPort(0))
        messages.update(closure, "ValveClosure")
        table_rows(closure.GetOutputDataObject(1), "closed.", row)
        closed = closure.GetOutputDataObject(0)
        row.update(status=cohort.DONE, error="", warnings=" ".join(messages.warnings),
                   build_seconds="%.3f" % (built - started),
                   closure_seconds="%.3f" % (time.perf_counter() - built))
    except Exception as error:  # one candidate never stops the others
        message = str(error) if isinstance(error, cohort.CaseError) else "%s: %s" % (
            type(error).__name__, error)
        row.update(status=cohort.FAILED, error=" ".join(message.split()))
        closed = None
    row["seconds"] = "%.3f" % (time.perf_counter() - started)
    row["cpu_seconds"] = "%.3f" % (time.process_time() - cpu)
    return row, closed


# ---------------------------------------------------------------------------------------------
# The queue: OUT/.plan holds the valve (valve.vtu, leaflet.vtu), the candidate list
# (queue.json, complete once the intact valve's closure named the prolapsing segment), one
# claim file and one row per candidate. Every worker process takes the next unclaimed one.

def read_json(path):
    with open(path) as handle:
        return json.load(handle)


def write_json(path, value):
    cohort.write_atomic(path, json.dumps(value))


def write_mesh(mesh, path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    writer.SetDataModeToAppended()
    writer.SetEncodeAppendedData(False)
    writer.SetCompressorTypeToNone()
    if not writer.Write():
        raise OSError("could not write %s" % path)
    return path


def read_mesh(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def as_unstructured(data):
    if data.IsA("vtkUnstructuredGrid"):
        return data
    from vtkmodules.vtkFiltersCore import vtkAppendFilter
    append = vtkAppendFilter()
    append.SetInputData(data)
    append.Update()
    return append.GetOutput()


def work(filters, folder, valve, out, load_steps, alive=lambda: True, progress=None, log=say,
         label=0):
    """Closes candidates from the queue in @p folder until it is complete and every one is
    claimed; the process that closes `none` completes the queue. @p alive() says, when nothing
    is left to claim, whether waiting for the queue to grow is still worth it."""
    claims, rows = os.path.join(folder, "claims"), os.path.join(folder, "rows")
    while True:
        queue = read_json(os.path.join(folder, "queue.json"))
        name = next((n for n in queue["names"] if cohort.claim(claims, n)), None)
        if name is None:
            if queue["complete"] or not alive():  # all taken, or nobody left to complete it
                return
            time.sleep(POLL)
            continue
        row, closed = close_candidate(filters, valve, name, load_steps)
        row["worker"] = label
        if closed is not None:
            row["closed_valve"] = os.path.join(out, name + ".vtu")
            write_mesh(closed, row["closed_valve"])
        if name == "none":
            names = queue["names"]
            most, height = most_prolapsing(row) if closed is not None else (None, math.nan)
            if most is not None:
                row["most_prolapsing"] = most
                row["most_prolapsing_height"] = "%.4g" % height
                names = names + [n for n in segment_candidates(most) if n not in names]
            write_json(os.path.join(folder, "queue.json"), {"names": names, "complete": True})
        write_json(os.path.join(rows, name + ".json"), row)
        log("  [worker %d] %-30s %-6s %6s s  %s" % (label, name, row.get("status"), row.get("seconds"),
                                                    row.get("error", "")[:100]))
        if progress:
            progress(name, row)


def end_with_parent():
    """On Linux, this process gets SIGTERM when its parent ends (a closed GUI, a killed plan),
    so that no helper closes candidates nobody waits for."""
    try:
        import ctypes
        import signal
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def wait_for_file(path, parent):
    """Waits until @p path exists; False when the parent process @p parent ended first."""
    while not os.path.exists(path):
        if os.getppid() != parent:
            return False
        time.sleep(POLL)
    return True


def worker_main(folder, label):
    """A helper process: waits for the valve, then works the queue while its parent lives."""
    parent = os.getppid()
    end_with_parent()
    ready = os.path.join(folder, "ready.json")
    if not wait_for_file(ready, parent):
        return 1
    setup = read_json(ready)
    from mitralkit import MitralKitFilters as filters
    tips = setup["tips"]
    valve = Valve(setup["kind"], read_mesh(setup["leaflet"]), read_mesh(setup["valve"]), tips, setup["name"])
    work(filters, folder, valve, setup["out"], setup["load_steps"],
         alive=lambda: os.getppid() == parent, label=label)
    return 0


def worker_python():
    """An interpreter that imports VTK and mitralkit: $MITRALKIT_PYTHON, this one when it is a
    plain Python, else Debian's (pvpython and the GUI report their own binaries)."""
    chosen = os.environ.get("MITRALKIT_PYTHON")
    if chosen:
        return chosen
    if os.path.basename(sys.executable).startswith("python") and os.path.exists(sys.executable):
        return sys.executable
    for path in ("/usr/bin/python3", shutil.which("python3"), shutil.which("pvpython")):
        if path and os.path.exists(path):
            return path
    raise cohort.CaseError("no Python interpreter found for the plan's worker processes; "
                           "set MITRALKIT_PYTHON")


def spawn(arguments):
    """This script in a new process (`--worker` or `--write-state`), with mitralkit importable."""
    import mitralkit
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(mitralkit.__file__)))
    env = dict(os.environ)
    env.setdefault("MITRALKIT_THREADS", "1")  # the workers share the cores: one thread each
    env["PYTHONPATH"] = os.pathsep.join([package_dir, HERE] + [
        p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return subprocess.Popen([worker_python(), os.path.abspath(__file__)] + arguments, env=env,
                            stdin=subprocess.DEVNULL)


# ---------------------------------------------------------------------------------------------
# Ranking and the outputs.

def coaptation_height(row):
    """Mean coaptation height, 0 where the leaflets do not coapt (the table gives NaN)."""
    value = number(row, "closed.CoaptationHeightMean", 0.0)
    return 0.0 if math.isnan(value) else value


def rank(rows):
    """Rows sorted best first by the rule in the file comment; each gets rank and grade."""
    intact_area = next((number(r, "LeafletArea") for r in rows if r["procedure"] == "none"), math.nan)

    def key(row):
        converged = number(row, "closed.Converged", 0.0) == 1.0
        orifice = number(row, "closed.RegurgitantOrificeArea", math.inf)
        edge = number(row, "closed.FreeEdgeHeight", math.inf)
        removed = max(0.0, intact_area - number(row, "LeafletArea", intact_area))
        row["removed_area"] = "%.4g" % removed
        row["grade"] = GRADES[grade(orifice)][1] if converged else "not converged"
        row["prolapse"] = "yes" if not edge <= PROLAPSE_LIMIT else "no"
        acceptable = grade(orifice) <= 1
        return (not converged, not edge <= PROLAPSE_LIMIT, 0 if acceptable else grade(orifice),
                0.0 if acceptable else orifice, acceptable and removed > 0.0, grade(orifice) > 0,
                -coaptation_height(row), removed, number(row, "closed.MaxMembraneStress", math.inf),
                orifice)

    ordered = sorted(rows, key=key)
    for k, row in enumerate(ordered):
        row["rank"] = k + 1
    return ordered


def write_state_script(top, path):
    """The Python state opening the closed valves @p top [(name, file)] side by side
    (pvpython, or the GUI's Python shell: exec(open(PATH).read())); run with a .pvsm path as
    its argument it also saves that state."""
    with open(path, "w") as handle:
        handle.write("# Opens the top %d closed valves of the plan side by side (pvpython or the\n"
                     "# ParaView GUI's Python shell: exec(open(PATH).read())).\n" % len(top))
        handle.write("from paraview.simple import *\nviews = []\nlayout = None\n")
        for k, (name, valve) in enumerate(top):
            handle.write("valve = XMLUnstructuredGridReader(registrationName=%r, FileName=[%r])\n"
                         % ("%d %s" % (k + 1, name), valve))
            handle.write("view = CreateView('RenderView') if views else GetActiveViewOrCreate('RenderView')\n")
            handle.write("if layout is None:\n    layout = GetLayout(view)\nelse:\n"
                         "    AssignViewToLayout(view=view, layout=layout, hint=0)\n")
            handle.write("views.append(view)\nshown = Show(valve, view)\n")
            handle.write("ColorBy(shown, ('POINTS', 'Coapted'))\nview.ResetCamera()\n")
            handle.write("view.OrientationAxesVisibility = 0\n")
        handle.write("if len(views) > 1:\n    AddCameraLink(views[0], views[1], 'link12')\n")
        handle.write("if len(views) > 2:\n    AddCameraLink(views[0], views[2], 'link13')\n")
        handle.write("import sys\nif len(sys.argv) > 1 and sys.argv[1].endswith('.pvsm'):\n"
                     "    SaveState(sys.argv[1])\n")
    return path


def queue_drained(folder):
    """Whether every candidate of the complete queue in @p folder has been claimed: from then on
    a worker that finds nothing to claim leaves its core idle until the last closure ends."""
    try:
        queue = read_json(os.path.join(folder, "queue.json"))
    except (OSError, ValueError):
        return False
    claims = os.path.join(folder, "claims")
    return queue["complete"] and all(cohort.claimed(claims, n) for n in queue["names"])


def state_main(folder):
    """The state writer: imports paraview.simple once the last candidates are being closed (on
    the core the first idle worker leaves, not one a closure needs), then runs the state script
    the plan leaves in @p folder/state.json."""
    parent = os.getppid()
    end_with_parent()
    request = os.path.join(folder, "state.json")
    while not queue_drained(folder) and not os.path.exists(request):
        if os.getppid() != parent:
            return 1
        time.sleep(5 * POLL)
    import paraview.simple  # noqa: F401  (the slow part, overlapped with the last closures)
    if not wait_for_file(request, parent):
        return 1
    script, pvsm = read_json(request)
    sys.argv = [script, pvsm]
    exec(compile(open(script).read(), script, "exec"), {"__name__": "plan_state"})
    return 0 if os.path.exists(pvsm) else 1


def write_plot(ranked, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = [r["procedure"] for r in ranked]
    height = [coaptation_height(r) for r in ranked]
    orifice = [number(r, "closed.RegurgitantOrificeArea", 0.0) for r in ranked]
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    top.bar(range(len(names)), height, color="tab:green")
    top.set_ylabel("coaptation height, mean (mm)")
    bottom.bar(range(len(names)), orifice, color="tab:red")
    bottom.set_ylabel("regurgitant orifice (mm$^2$)")
    bottom.set_xticks(range(len(names)))
    bottom.set_xticklabels(["%d %s" % (r["rank"], r["procedure"]) for r in ranked], rotation=40,
                           ha="right", fontsize=8)
    top.set_title("Candidate repairs, best first (ValveClosure at 120 mmHg)")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


COLUMNS = ["rank", "procedure", "status", "grade", "prolapse", "closed.RegurgitantOrificeArea",
           "closed.CoaptationHeightMean", "closed.CoaptationArea", "closed.FreeEdgeHeight",
           "closed.BillowHeight", "removed_area", "closed.MaxMembraneStress", "closed.Converged",
           "RingSize", "seconds", "closure_seconds", "error"]


def print_table(ranked, log):
    log("\n%4s  %-30s %-13s %-8s %10s %10s %9s %9s %7s" % (
        "rank", "candidate", "grade", "prolapse", "ROA mm2", "coapt. mm", "edge mm", "removed", "s"))
    for row in ranked:
        log("%4d  %-30s %-13s %-8s %10.2f %10.2f %9.2f %9.1f %7.1f" % (
            row["rank"], row["procedure"], row["grade"], row["prolapse"],
            number(row, "closed.RegurgitantOrificeArea"), number(row, "closed.CoaptationHeightMean"),
            number(row, "closed.FreeEdgeHeight"), number(row, "removed_area", 0.0),
            number(row, "seconds")))


# ---------------------------------------------------------------------------------------------
# The plan: what the command line and the GUI's Plan Repair both run.

class PlanError(Exception):
    """The plan could not be made (the valve itself cannot be built or closed)."""


def plan(source, out, workers=2, resolution=(120, 15), plot=True, state=True, log=say,
         progress=None, load_steps=LOAD_STEPS):
    """Every candidate repair of @p source (a cloud CSV path, or a cloud table or point set, a
    leaflet, a valve with chordae) closed on @p workers processes and ranked. Writes @p out's
    plan.csv (and plan.png, plan.pvsm on request) and returns a dict: ranked (rows, best
    first), seconds, timings (valve, closures, outputs), most (the prolapsing segment),
    ring (the automatic size), workers, files."""
    started = time.perf_counter()
    from mitralkit import MitralKitFilters as filters
    out = os.path.abspath(out)
    folder = os.path.join(out, ".plan")
    shutil.rmtree(folder, ignore_errors=True)
    for sub in ("claims", "rows"):
        os.makedirs(os.path.join(folder, sub))
    workers = max(1, int(workers))
    helpers = [spawn(["--worker", folder, str(k)]) for k in range(1, workers)]
    writer = spawn(["--write-state", folder]) if state else None
    done = []
    try:
        valve = build_valve(filters, source, resolution)
        ring = automatic_ring_size(filters, valve)
        names = first_candidates(ring)
        write_json(os.path.join(folder, "queue.json"), {"names": names, "complete": False})
        setup = {"kind": valve.kind, "name": valve.name, "tips": valve.tips, "out": out,
                 "load_steps": load_steps,
                 "leaflet": write_mesh(as_unstructured(valve.leaflet), os.path.join(folder, "leaflet.vtu")),
                 "valve": write_mesh(as_unstructured(valve.valve), os.path.join(folder, "valve.vtu"))}
        write_json(os.path.join(folder, "ready.json"), setup)
        built = time.perf_counter()
        log("plan_repair: %s (%s) built in %.1f s; automatic ring %d mm; %d worker process(es)"
            % (valve.name, valve.kind, built - started, ring, workers))

        def report(name, row):
            done.append(name)
            if progress:
                progress(len(os.listdir(os.path.join(folder, "rows"))), row)

        def helpers_left():  # False once every helper ended with the queue still open
            return not (helpers and all(h.poll() is not None for h in helpers) and
                        not read_json(os.path.join(folder, "queue.json"))["complete"])

        work(filters, folder, valve, out, load_steps, alive=helpers_left, progress=report, log=log)
        rows = collect(folder, helpers)
        for helper in helpers:
            helper.wait(timeout=60)
    except BaseException:  # no helper is left waiting for a valve that will not come
        for process in helpers + ([writer] if writer else []):
            if process.poll() is None:
                process.kill()
                process.wait()
        raise
    closed = time.perf_counter()
    by_name = {row["procedure"]: row for row in rows}
    none = by_name.get("none", {})
    if none.get("status") != cohort.DONE:
        if writer:
            writer.kill()
        raise PlanError("the valve itself could not be closed: %s" % none.get("error", "no row"))
    log("plan_repair: the leaflet rises highest at %s (%s mm above the annulus)" % (
        none.get("most_prolapsing"), none.get("most_prolapsing_height")))
    ranked = rank(rows)
    files = {"csv": os.path.join(out, "plan.csv")}
    with open(files["csv"], "w", newline="") as handle:
        table = csv.DictWriter(handle, fieldnames=COLUMNS, extrasaction="ignore")
        table.writeheader()
        table.writerows(ranked)
    if plot:
        files["plot"] = os.path.join(out, "plan.png")
        write_plot(ranked, files["plot"])
    if writer:
        top = [(r["procedure"], r["closed_valve"]) for r in ranked if r.get("closed_valve")][:3]
        script = write_state_script(top, os.path.join(out, "plan_state.py"))
        pvsm = os.path.join(out, "plan.pvsm")
        write_json(os.path.join(folder, "state.json"), [script, pvsm])
        files["state_script"] = script
        try:
            if writer.wait(timeout=120) == 0:
                files["state"] = pvsm
        except subprocess.TimeoutExpired:
            writer.kill()
    finished = time.perf_counter()
    cpu = {}
    for row in rows:
        cpu[row.get("worker", 0)] = cpu.get(row.get("worker", 0), 0.0) + number(row, "cpu_seconds", 0.0)
    return {"ranked": ranked, "seconds": finished - started, "workers": workers, "ring": ring,
            "most": none.get("most_prolapsing"), "files": files,
            "timings": {"valve": built - started, "closures": closed - built,
                        "outputs": finished - closed,
                        "candidate_seconds": sum(number(r, "seconds", 0.0) for r in rows),
                        "worker_cpu": [cpu[k] for k in sorted(cpu)]}}


def collect(folder, helpers):
    """Every candidate's row once the queue is complete; a candidate claimed by a helper that
    ended without its row becomes a failed row."""
    rows_dir = os.path.join(folder, "rows")
    while True:
        queue = read_json(os.path.join(folder, "queue.json"))
        missing = [n for n in queue["names"] if not os.path.exists(os.path.join(rows_dir, n + ".json"))]
        if queue["complete"] and not missing:
            return [read_json(os.path.join(rows_dir, n + ".json")) for n in queue["names"]]
        if all(h.poll() is not None for h in helpers):
            codes = ", ".join(str(h.returncode) for h in helpers)
            for name in missing:
                write_json(os.path.join(rows_dir, name + ".json"), {
                    "procedure": name, "status": cohort.FAILED, "seconds": "0",
                    "error": "its worker process ended (exit status %s) before closing it" % codes})
            if not queue["complete"]:
                write_json(os.path.join(folder, "queue.json"), {"names": queue["names"], "complete": True})
            continue
        time.sleep(POLL)


# ---------------------------------------------------------------------------------------------
# Plan Repair in the GUI: the script of its Programmable Filter proxy (XML/PlanRepair.xml).

TABLE_COLUMNS = [("rank", "int"), ("procedure", "str"), ("grade", "str"), ("prolapse", "str"),
                 ("closed.RegurgitantOrificeArea", "float"), ("closed.CoaptationHeightMean", "float"),
                 ("closed.FreeEdgeHeight", "float"), ("removed_area", "float"),
                 ("closed.MaxMembraneStress", "float"), ("closed.Converged", "float"),
                 ("RingSize", "float"), ("status", "str"), ("error", "str"), ("seconds", "float")]


def default_folder():
    return os.path.join(os.path.expanduser("~"), "MitralKitPlans",
                        time.strftime("plan-%Y%m%d-%H%M%S"))


def ranking_table(result, table):
    """Fills the vtkTable @p table with the ranked candidates (one row each, best first) and
    field data PlanFolder, PlanSeconds, AutomaticRingSize, ProlapsingSegment."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkStringArray
    kinds = {"int": vtkIntArray, "float": vtkDoubleArray, "str": vtkStringArray}
    for name, kind in TABLE_COLUMNS:
        column = kinds[kind]()
        column.SetName(name.replace("closed.", ""))
        for row in result["ranked"]:
            value = row.get(name, "")
            if kind == "int":
                column.InsertNextValue(int(value))
            elif kind == "float":
                column.InsertNextValue(number(row, name))
            else:
                column.InsertNextValue(str(value))
        table.AddColumn(column)
    fields = table.GetFieldData()
    for name, value in (("PlanFolder", os.path.dirname(result["files"]["csv"])),
                        ("ProlapsingSegment", result["most"] or "")):
        array = vtkStringArray()
        array.SetName(name)
        array.InsertNextValue(value)
        fields.AddArray(array)
    for name, value in (("PlanSeconds", result["seconds"]), ("AutomaticRingSize", result["ring"]),
                        ("PlanWorkers", result["workers"])):
        array = vtkDoubleArray()
        array.SetName(name)
        array.InsertNextValue(value)
        fields.AddArray(array)
    return table


def plan_filter(algorithm, workers=2, resolution=(120, 15), out="", load_steps=LOAD_STEPS):
    """Plan Repair's RequestData: plans the filter's input and fills its output table."""
    data = algorithm.GetInputDataObject(0, 0)
    total = len(candidates("P2", 30))

    def progress(count, _row):
        algorithm.UpdateProgress(min(0.99, count / float(total)))

    table = algorithm.GetOutputDataObject(0)
    table.Initialize()
    try:
        result = plan(data, out or default_folder(), workers=workers, resolution=resolution,
                      progress=progress, load_steps=load_steps)
    except (PlanError, cohort.CaseError) as error:  # the reason, and an empty table
        from vtkmodules.vtkCommonCore import vtkOutputWindow
        vtkOutputWindow.GetInstance().DisplayErrorText("Plan Repair: %s" % error)
        return None
    ranking_table(result, table)
    best = result["ranked"][0]
    print("Plan Repair: %d candidates in %.0f s on %d workers; best %s; plan in %s" % (
        len(result["ranked"]), result["seconds"], result["workers"], best["procedure"],
        result["files"]["csv"]))
    return result


# ---------------------------------------------------------------------------------------------

def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--worker":
        return worker_main(sys.argv[2], int(sys.argv[3]))
    if len(sys.argv) == 3 and sys.argv[1] == "--write-state":
        return state_main(sys.argv[2])
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("valve", help="the ordered point cloud (CSV x,y,z; a NAME.json sidecar is read)")
    parser.add_argument("--out", default=None, help="output folder (default: plan_<valve>)")
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1),
                        help="processes closing candidates (default: 2, or 1 on one core)")
    parser.add_argument("--resolution", default="120x15", help="leaflet mesh, columns x rows")
    parser.add_argument("--no-plot", action="store_true", help="do not draw plan.png")
    parser.add_argument("--load-steps", type=int, default=LOAD_STEPS,
                        help="ValveClosure's pressure increments (default %d)" % LOAD_STEPS)
    args = parser.parse_args()
    cloud = os.path.abspath(args.valve)
    name = os.path.splitext(os.path.basename(cloud))[0]
    out = os.path.abspath(args.out or "plan_" + name)
    os.makedirs(out, exist_ok=True)
    resolution = tuple(int(v) for v in args.resolution.lower().split("x"))
    try:
        result = plan(cloud, out, workers=args.workers, resolution=resolution, plot=not args.no_plot,
                      load_steps=args.load_steps)
    except (PlanError, cohort.CaseError) as error:
        print("plan_repair: %s: %s" % (name, error))
        return 1
    print_table(result["ranked"], print)
    files = result["files"]
    t = result["timings"]
    print("\nplan_repair: %d candidates in %.1f s on %d worker process(es) (valve %.1f s, closures "
          "%.1f s wall / %.1f s of candidate time, outputs %.1f s); %s" % (
              len(result["ranked"]), result["seconds"], result["workers"], t["valve"], t["closures"],
              t["candidate_seconds"], t["outputs"],
              ", ".join(files[k] for k in ("csv", "state", "plot") if k in files)))
    print("plan_repair: processor time of the closures per worker: %s s (the wall-clock time on "
          "free cores is about the largest, plus the valve and the outputs); load average %s" % (
              ", ".join("%.1f" % c for c in t["worker_cpu"]), load_average()))
    return 0


def load_average():
    try:
        with open("/proc/loadavg") as handle:
            return handle.read().split()[0]
    except OSError:
        return "?"


if __name__ == "__main__":
    try:
        status = main()
    except Exception as error:  # a clear message, never a hang
        import traceback
        traceback.print_exc()
        print("plan_repair: failed: %s" % error)
        status = 1
    sys.stdout.flush()
    sys.exit(status)
