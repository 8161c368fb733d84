"""MitralKit cohort run: many valves x many procedures, one deck and one CSV row per case, the
cases handed out to every process that runs the same command.

    pvbatch scripts/cohort.py --clouds DIR --procedures none,quadrangular-P2,triangular-A2 --out OUT
    mpirun -np 4 pvbatch --symmetric scripts/cohort.py --clouds DIR ... --out OUT

Each case (cloud x procedure) is a plain VTK pipeline of MitralKit's filters (no ParaView
proxies, so processes never wait on each other): cloud CSV -> PointCloudToLeaflet -> leaflet
procedures (resections) -> ChordaeGenerator -> valve procedures (ring, stitch, chordae edits) ->
AbaqusWriter (deck OUT/VALVE_PROCEDURE.inp), ValveMetrics and ValveClosure (its table as
closed.<Measure> columns; --no-closure leaves it out).

- Work queue: a process takes the next case by creating its claim file with
  os.open(O_CREAT | O_EXCL) in OUT/.claims/RUN; whoever creates it runs the case. This needs no
  messages, so it works with MPI ranks (pvbatch --symmetric under mpirun or srun) and with
  independent processes started by a scheduler (give them the same --run-id, or let the
  scheduler's job id name the run).
- One failing case never stops the others: it becomes a row with status "failed" and its error.
- Resumable: cases whose row in OUT/metrics.csv (or OUT/.rows) says "done" are skipped, unless
  --force; failed cases are tried again.
- A sidecar NAME.json beside NAME.csv gives what is known of a traced valve: "columns" (C),
  "rows" (R), "papillary_muscle_1" and "papillary_muscle_2" (tips, input coordinates, mm) and
  "notes". Without it C and R are read from the cloud's order and the tips are estimated.
- The run ends with a summary (done, failed, skipped, time per case); the exit status is 1 when
  a case failed, 0 otherwise.

Needs PYTHONPATH to hold build/lib/python (the `mitralkit` package).
"""
import argparse
import csv
import glob
import json
import os
import re
import socket
import sys
import time
import traceback

SEGMENTS = ("A1", "A2", "A3", "P1", "P2", "P3")
SEGMENT_PATTERN = "(%s)" % "|".join(SEGMENTS)
DONE, FAILED = "done", "failed"
FIRST_COLUMNS = ["valve", "procedure", "status", "error", "columns", "rows", "deck", "seconds"]


class CaseError(Exception):
    """A case that cannot be completed, with the reason in the surgeon's or analyst's words."""


# ---------------------------------------------------------------------------------------------
# VTK messages: each filter's errors and warnings are caught, so that a case fails with them.

class Messages:
    def __init__(self):
        self.errors = []
        self.warnings = []
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING

        @calldata_type(VTK_STRING)
        def on_error(_obj, _event, text):
            self.errors.append(self.clean(text))

        @calldata_type(VTK_STRING)
        def on_warning(_obj, _event, text):
            self.warnings.append(self.clean(text))

        self._callbacks = (on_error, on_warning)

    @staticmethod
    def clean(text):
        """The message itself, without VTK's 'ERROR: In file, line N / class (0x...):' prefix."""
        text = str(text).strip()
        match = re.search(r"\(0x[0-9a-fA-F]+\): (.*)", text, re.S)
        return " ".join((match.group(1) if match else text).split())

    def watch(self, algorithm):
        algorithm.AddObserver("ErrorEvent", self._callbacks[0])
        algorithm.AddObserver("WarningEvent", self._callbacks[1])
        return algorithm

    def update(self, algorithm, what):
        """Runs @p algorithm; a reported error fails the case, naming the step."""
        algorithm.Update()
        self.check(what)

    def check(self, what):
        if self.errors:
            raise CaseError("%s: %s" % (what, " ".join(self.errors)))


def new_filter(filters, messages, name, procedure=None):
    """A new MitralKit filter vtk<name>; a clear case error when this build does not have it."""
    cls = getattr(filters, "vtk" + name, None)
    if cls is None:
        raise CaseError("%s needs the %s filter (vtk%s), which the loaded MitralKit does not have"
                        % ("procedure %r" % procedure if procedure else "the cohort", name, name))
    return messages.watch(cls())


def set_property(algorithm, procedure, name, value):
    """Sets @p name: Set<name>To<value>() for a named choice, else Set<name>(value)."""
    if isinstance(value, str):
        method = getattr(algorithm, "Set%sTo%s" % (name, value), None)
        if method is not None:
            method()
            return
    method = getattr(algorithm, "Set" + name, None)
    if method is None:
        raise CaseError("procedure %r: %s has no property %s" % (procedure, algorithm.GetClassName(), name))
    method(value)


# ---------------------------------------------------------------------------------------------
# Procedures: a registry of name patterns, each with the step it acts on and a function that
# returns the filter applying it (connected by the caller). Chain them with '+'
# (e.g. quadrangular-P2+ring-auto): leaflet procedures run before ChordaeGenerator, valve
# procedures after it, each group in the order given.

REGISTRY = []


def procedure(pattern, step, needs, help_text):
    """Registers @p function for names matching @p pattern; @p needs names the MitralKit filters
    it uses, checked before the case starts."""
    def register(function):
        REGISTRY.append((re.compile(pattern + "$"), step, function, help_text, needs))
        return function
    return register


@procedure("none", "leaflet", (), "none: the valve as traced")
def no_procedure(filters, messages, match):
    return None


@procedure(r"(quadrangular|triangular)-" + SEGMENT_PATTERN + r"(?:-w(\d+(?:\.\d+)?))?", "leaflet",
           ("ResectionClip",),
           "quadrangular-<segment>, triangular-<segment> (-w<mm> for a width): resection placed on a "
           "Carpentier segment")
def resection(filters, messages, match):
    clip = new_filter(filters, messages, "ResectionClip", match.group(0))
    if match.group(1) == "quadrangular":
        clip.SetTechniqueToQuadrangular()
    else:
        clip.SetTechniqueToTriangular()
    clip.SetSegment(1 + SEGMENTS.index(match.group(2)))
    if match.group(3):
        clip.SetSegmentWidth(float(match.group(3)))
    return clip


@procedure(r"ring-(auto|\d+(?:\.\d+)?)", "valve", ("Annuloplasty",),
           "ring-<size mm>, ring-auto: complete annuloplasty ring, sized by hand or from the valve")
def ring(filters, messages, match):
    name = match.group(0)
    annuloplasty = new_filter(filters, messages, "Annuloplasty", name)
    set_property(annuloplasty, name, "RingType", "Complete")
    if match.group(1) == "auto":
        set_property(annuloplasty, name, "AutoSize", 1)
    else:
        set_property(annuloplasty, name, "AutoSize", 0)
        set_property(annuloplasty, name, "RingSize", float(match.group(1)))
    return annuloplasty


@procedure("edge-to-edge-A2P2", "valve", ("EdgeToEdgeRepair",),
           "edge-to-edge-A2P2: Alfieri stitch joining the two free edges at the A2-P2 midline")
def edge_to_edge(filters, messages, match):
    name = match.group(0)
    stitch = new_filter(filters, messages, "EdgeToEdgeRepair", name)
    set_property(stitch, name, "Position", 0.0)  # valve-frame angle 0: the A2-P2 midline
    return stitch


@procedure("neochordae-" + SEGMENT_PATTERN, "valve", ("ChordaeEdit",),
           "neochordae-<segment>: artificial chordae to the segment's free edge")
def neochordae(filters, messages, match):
    name = match.group(0)
    edit = new_filter(filters, messages, "ChordaeEdit", name)
    set_property(edit, name, "AddNeochordae", 1)
    set_property(edit, name, "Segment", match.group(1))
    return edit


@procedure(r"clefts(?:-(0\.\d+))?", "valve", ("ScallopClefts",),
           "clefts, clefts-<fraction>: the indentations between P1, P2 and P3 cut from the free "
           "edge to half (or that fraction of) the leaflet height; chain it before rupture-P2")
def clefts(filters, messages, match):
    name = match.group(0)
    cut = new_filter(filters, messages, "ScallopClefts", name)
    if match.group(1):
        set_property(cut, name, "CleftDepth", float(match.group(1)))
    return cut


@procedure("rupture-" + SEGMENT_PATTERN, "valve", ("ChordaeEdit",),
           "rupture-<segment>: the chordae of the segment cut (a flail scallop)")
def rupture(filters, messages, match):
    name = match.group(0)
    edit = new_filter(filters, messages, "ChordaeEdit", name)
    set_property(edit, name, "CutChordae", 1)
    set_property(edit, name, "Segment", match.group(1))
    return edit


def parse_procedure(name, filters):
    """[(step, function, match)] for a '+'-chained procedure name; CaseError for an unknown one
    or one whose filters the loaded MitralKit lacks."""
    steps = []
    for part in name.split("+"):
        for pattern, step, function, _, needs in REGISTRY:
            match = pattern.match(part)
            if match:
                for needed in needs:
                    if not hasattr(filters, "vtk" + needed):
                        raise CaseError("procedure %r needs the %s filter (vtk%s), which the loaded "
                                        "MitralKit does not have" % (part, needed, needed))
                steps.append((step, function, match))
                break
        else:
            raise CaseError("unknown procedure %r (known: %s; chain them with '+')" % (
                part, "; ".join(entry[3] for entry in REGISTRY)))
    return steps


# ---------------------------------------------------------------------------------------------
# One case.

def read_sidecar(cloud_path):
    """The traced valve's known facts from NAME.json beside NAME.csv, or {}."""
    path = os.path.splitext(cloud_path)[0] + ".json"
    if not os.path.exists(path):
        return {}
    try:
        with open(path) as handle:
            sidecar = json.load(handle)
    except ValueError as error:
        raise CaseError("the sidecar %s is not valid JSON (%s)" % (path, error))
    if not isinstance(sidecar, dict):
        raise CaseError("the sidecar %s holds a %s, not an object" % (path, type(sidecar).__name__))
    for key in ("papillary_muscle_1", "papillary_muscle_2"):
        tip = sidecar.get(key)
        if tip is not None and (not isinstance(tip, list) or len(tip) != 3):
            raise CaseError("the sidecar %s: %s is %r, not [x, y, z]" % (path, key, tip))
    if ("papillary_muscle_1" in sidecar) != ("papillary_muscle_2" in sidecar):
        raise CaseError("the sidecar %s gives one papillary tip; give both or neither" % path)
    return sidecar


def measures(table):
    """{Measure: Value} of a ValveMetrics or ValveClosure table (vtkTable), in its row order."""
    return {table.GetValueByName(r, "Measure").ToString(): table.GetValueByName(r, "Value").ToDouble()
            for r in range(table.GetNumberOfRows())}


def sidecar_tips(sidecar):
    """The two papillary tips [[x, y, z], [x, y, z]] the sidecar gives (read_sidecar checks that
    it gives both or neither), else None."""
    if "papillary_muscle_1" not in sidecar:
        return None
    return [[float(v) for v in sidecar[key]] for key in ("papillary_muscle_1", "papillary_muscle_2")]


def new_chordae(filters, messages, tips):
    """A ChordaeGenerator (not connected) at @p tips, or placing its tips itself when None."""
    chordae = new_filter(filters, messages, "ChordaeGenerator")
    if tips:
        chordae.SetAutoPlacePapillaryMuscles(False)
        chordae.SetPapillaryMuscle1(*tips[0])
        chordae.SetPapillaryMuscle2(*tips[1])
    return chordae


def read_cloud(messages, path):
    from vtkmodules.vtkIOInfovis import vtkDelimitedTextReader
    if os.path.getsize(path) == 0:
        raise CaseError("%s is an empty file" % path)
    reader = messages.watch(vtkDelimitedTextReader())
    reader.SetFileName(path)
    reader.SetHaveHeaders(True)
    reader.SetDetectNumericColumns(True)
    messages.update(reader, "reading " + path)
    return reader.GetOutput()


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array is not None and array.GetNumberOfTuples() else None


def run_case(filters, cloud_path, procedure_name, args, resolution):
    started = time.perf_counter()
    messages = Messages()
    valve = os.path.splitext(os.path.basename(cloud_path))[0]
    steps = parse_procedure(procedure_name, filters)
    sidecar = read_sidecar(cloud_path)
    row = {"valve": valve, "procedure": procedure_name}

    leaflet = new_filter(filters, messages, "PointCloudToLeaflet")
    leaflet.SetInputData(read_cloud(messages, cloud_path))
    if "columns" in sidecar:
        leaflet.SetCircumferentialPoints(int(sidecar["columns"]))
    leaflet.SetCircumferentialResolution(resolution[0])
    leaflet.SetRadialResolution(resolution[1])
    messages.update(leaflet, "PointCloudToLeaflet")
    mesh = leaflet.GetOutput()
    if mesh.GetNumberOfCells() == 0:
        raise CaseError("PointCloudToLeaflet: no leaflet could be built from %s" % cloud_path)
    points = leaflet.GetInputDataObject(0, 0).GetNumberOfRows()
    columns = int(sidecar.get("columns") or field_value(mesh, "InferredColumns") or 0)
    row["columns"], row["rows"] = columns, (points // columns if columns else "")
    if "rows" in sidecar and columns and int(sidecar["rows"]) * columns != points:
        raise CaseError("the sidecar says %s x %s points, the cloud has %d" % (
            sidecar["columns"], sidecar["rows"], points))

    source = leaflet
    for step, function, match in [s for s in steps if s[0] == "leaflet"]:
        algorithm = function(filters, messages, match)
        if algorithm is not None:
            algorithm.SetInputConnection(source.GetOutputPort(0))
            messages.update(algorithm, match.group(0))
            source = algorithm
    chordae = new_chordae(filters, messages, sidecar_tips(sidecar))
    chordae.SetInputConnection(source.GetOutputPort(0))
    messages.update(chordae, "ChordaeGenerator")
    source = chordae
    for step, function, match in [s for s in steps if s[0] == "valve"]:
        algorithm = function(filters, messages, match)
        algorithm.SetInputConnection(source.GetOutputPort(0))
        messages.update(algorithm, match.group(0))
        source = algorithm
    if source.GetOutputDataObject(0).GetNumberOfCells() == 0:
        raise CaseError("%s left no elements" % procedure_name)

    deck = os.path.join(args.out, "%s_%s.inp" % (valve, procedure_name))
    writer = new_filter(filters, messages, "AbaqusWriter")
    writer.SetInputConnection(source.GetOutputPort(0))
    writer.SetFileName(deck)
    writer.SetDialect(1 if args.dialect == "CalculiX" else 0)
    written = time.perf_counter()
    writer.Write()
    row["_deck_seconds"] = time.perf_counter() - written
    messages.check("AbaqusWriter")
    if writer.GetErrorCode():
        raise CaseError("AbaqusWriter: the deck %s could not be written" % deck)
    row["deck"] = deck
    metrics = new_filter(filters, messages, "ValveMetrics")
    metrics.SetInputConnection(source.GetOutputPort(0))
    messages.update(metrics, "ValveMetrics")
    for name, value in measures(metrics.GetOutput()).items():
        row[name] = "%.6g" % value
    if not args.no_closure:
        # Does it close? ValveClosure at full pressure; its rows as closed.<Measure>.
        closed = new_filter(filters, messages, "ValveClosure")
        closed.SetInputConnection(source.GetOutputPort(0))
        messages.update(closed, "ValveClosure")
        sink = getattr(args, "closed_sink", None)
        if sink is not None:  # a caller that keeps the closed valve (plan_repair.py)
            sink(closed.GetOutputDataObject(0))
        for name, value in measures(closed.GetOutputDataObject(1)).items():
            if name != "SolveTime":
                row["closed." + name] = "%.6g" % value
    row["status"] = DONE
    row["error"] = ""
    row["warnings"] = " ".join(messages.warnings)
    row["seconds"] = "%.4f" % (time.perf_counter() - started)
    return row


def guarded_case(filters, cloud_path, procedure_name, args, resolution):
    """run_case, with any failure turned into a 'failed' row carrying its message."""
    started = time.perf_counter()
    try:
        return run_case(filters, cloud_path, procedure_name, args, resolution)
    except Exception as error:  # one case never stops the others
        message = str(error) if isinstance(error, CaseError) else "%s: %s" % (type(error).__name__, error)
        if not isinstance(error, CaseError):
            traceback.print_exc(file=sys.stdout)
        return {"valve": os.path.splitext(os.path.basename(cloud_path))[0], "procedure": procedure_name,
                "status": FAILED, "error": " ".join(message.split()),
                "seconds": "%.4f" % (time.perf_counter() - started)}


# ---------------------------------------------------------------------------------------------
# The queue: claims, rows, the merged CSV.

def controller():
    try:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
        c = vtkMultiProcessController.GetGlobalController()
    except ImportError:
        c = None
    if c is None or c.GetNumberOfProcesses() <= 1:
        return 0, 1, None
    return c.GetLocalProcessId(), c.GetNumberOfProcesses(), c


def case_key(cloud_path, procedure_name):
    return "%s_%s" % (os.path.splitext(os.path.basename(cloud_path))[0], procedure_name)


def write_atomic(path, text):
    temporary = "%s.%s.%d.tmp" % (path, socket.gethostname(), os.getpid())
    with open(temporary, "w") as handle:
        handle.write(text)
    os.replace(temporary, path)


def run_name(args, rank, ranks, comm):
    """The name every process of this run shares (and a later run does not)."""
    if args.run_id:
        return args.run_id
    if ranks > 1:
        path = os.path.join(args.out, ".run-id")
        if rank == 0:
            write_atomic(path, "mpi-%d-%d\n" % (time.time_ns(), os.getpid()))
        comm.Barrier()
        with open(path) as handle:
            return handle.read().strip()
    for variable in ("SLURM_ARRAY_JOB_ID", "SLURM_JOB_ID", "PBS_JOBID", "LSB_JOBID", "JOB_ID"):
        if os.environ.get(variable):
            return "job-" + re.sub(r"[^A-Za-z0-9_.-]", "_", os.environ[variable])
    return "process-%d-%d" % (time.time_ns(), os.getpid())


def claim_path(folder, key):
    return os.path.join(folder, key + ".claim")


def claimed(folder, key):
    """Whether some process has claimed @p key in @p folder."""
    return os.path.exists(claim_path(folder, key))


def claim(folder, key):
    """True for the one process that creates @p key's claim file."""
    try:
        handle = os.open(claim_path(folder, key), os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
    except FileExistsError:
        return False
    os.write(handle, ("%s %d\n" % (socket.gethostname(), os.getpid())).encode())
    os.close(handle)
    return True


def read_rows(out):
    """Every case row known in @p out: metrics.csv, overridden by the newer per-case rows."""
    rows = {}
    path = os.path.join(out, "metrics.csv")
    if os.path.exists(path):
        with open(path, newline="") as handle:
            for row in csv.DictReader(handle):
                rows[(row.get("valve"), row.get("procedure"))] = row
    for path in glob.glob(os.path.join(out, ".rows", "*.json")):
        try:
            with open(path) as handle:
                row = json.load(handle)
        except (OSError, ValueError):
            continue  # being written by another process
        rows[(row["valve"], row["procedure"])] = row
    return rows


def write_csv(out, rows):
    names = FIRST_COLUMNS + sorted({k for row in rows.values() for k in row
                                    if not k.startswith("_")} - set(FIRST_COLUMNS))
    ordered = [rows[key] for key in sorted(rows)]
    path = os.path.join(out, "metrics.csv")
    temporary = "%s.%s.%d.tmp" % (path, socket.gethostname(), os.getpid())
    with open(temporary, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=names, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(ordered)
    os.replace(temporary, path)
    return path


def process_age():
    """Seconds since this process started (Linux /proc), or None elsewhere: what pvbatch's own
    start-up and the imports cost before the cohort's first case."""
    try:
        with open("/proc/self/stat") as handle:
            started = float(handle.read().rsplit(")", 1)[1].split()[19]) / os.sysconf("SC_CLK_TCK")
        with open("/proc/uptime") as handle:
            return float(handle.read().split()[0]) - started
    except (OSError, ValueError, IndexError):
        return None


def costliest_first(cases, previous):
    """The cases in the order the queue hands them out: longest first, so that the last case
    to finish (which every other rank waits for) is a short one. A case's cost is its time in
    an earlier run of this folder where known, else estimated from its procedure (each chained
    repair and each resection adds a closure's worth of work) and its cloud's size."""
    def cost(case):
        cloud, procedure_name = case
        known = previous.get((os.path.splitext(os.path.basename(cloud))[0], procedure_name), {})
        try:
            return (0, -float(known["seconds"]))
        except (KeyError, TypeError, ValueError):
            parts = procedure_name.split("+")
            weight = len([p for p in parts if p != "none"]) + sum(
                1 for p in parts if p.startswith(("quadrangular", "triangular", "edge-to-edge")))
            return (1, -weight, -os.path.getsize(cloud) if os.path.exists(cloud) else 0)
    return sorted(cases, key=cost)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clouds", required=True, help="folder of ordered point clouds (*.csv)")
    parser.add_argument("--procedures", default="none,quadrangular-P2,triangular-A2",
                        help="comma-separated procedures, each a '+'-chain of: " +
                        "; ".join(entry[3] for entry in REGISTRY))
    parser.add_argument("--out", required=True, help="output folder for decks and metrics.csv")
    parser.add_argument("--dialect", default="Abaqus", choices=["Abaqus", "CalculiX"])
    parser.add_argument("--no-closure", action="store_true",
                        help="leave out ValveClosure (the closed.* columns)")
    parser.add_argument("--resolution", default="120x15",
                        help="leaflet nodes around x from annulus to free edge (default 120x15)")
    parser.add_argument("--force", action="store_true", help="run the cases already done again")
    parser.add_argument("--run-id", default="",
                        help="name shared by independent processes of one run (default: the MPI "
                        "run, or the scheduler's job id)")
    args = parser.parse_args()
    try:
        resolution = [int(v) for v in args.resolution.lower().split("x")]
        if len(resolution) != 2:
            raise ValueError
    except ValueError:
        parser.error("--resolution %r is not AROUNDxRADIAL, e.g. 120x15" % args.resolution)
    procedures = [p.strip() for p in args.procedures.split(",") if p.strip()]
    for name in procedures:  # a misspelt name is a usage error, not a column of failed cases
        for part in name.split("+"):
            if not any(entry[0].match(part) for entry in REGISTRY):
                parser.error("unknown procedure %r in --procedures (known: %s; chain them with '+')"
                             % (part, "; ".join(entry[3] for entry in REGISTRY)))
    imported = time.perf_counter()
    from mitralkit import MitralKitFilters as filters
    imported = time.perf_counter() - imported

    rank, ranks, comm = controller()
    if ranks > 1:  # one closure per rank and core: the solver's own threads would contend
        os.environ.setdefault("MITRALKIT_THREADS", "1")
    startup = process_age()
    started = time.perf_counter()
    clouds = sorted(glob.glob(os.path.join(args.clouds, "*.csv")))
    if not clouds:
        parser.error("--clouds %s holds no *.csv cloud" % args.clouds)
    cases = [(c, p) for c in clouds for p in procedures]
    os.makedirs(os.path.join(args.out, ".rows"), exist_ok=True)
    run = run_name(args, rank, ranks, comm)
    claims = os.path.join(args.out, ".claims", run)
    os.makedirs(claims, exist_ok=True)
    previous = read_rows(args.out)
    done_before = set() if args.force else {
        key for key, row in previous.items() if row.get("status") == DONE}
    if rank == 0:
        print("cohort: %d cases (%d valves x %d procedures), %d done before%s, on %d rank(s); run %s"
              % (len(cases), len(clouds), len(procedures), len(done_before & {
                  (os.path.splitext(os.path.basename(c))[0], p) for c, p in cases}),
                 " (--force: all run again)" if args.force else "", ranks, run), flush=True)

    queued = time.perf_counter()
    busy = decks = 0.0
    for k, (cloud, procedure_name) in enumerate(costliest_first(cases, previous)):
        valve = os.path.splitext(os.path.basename(cloud))[0]
        if (valve, procedure_name) in done_before:
            continue
        key = case_key(cloud, procedure_name)
        if not claim(claims, key):
            continue
        row = guarded_case(filters, cloud, procedure_name, args, resolution)
        row["_run"], row["_rank"] = run, rank
        busy += float(row["seconds"])
        decks += row.get("_deck_seconds", 0.0)
        write_atomic(os.path.join(args.out, ".rows", key + ".json"), json.dumps(row))
        print("cohort: [rank %d] case %d/%d %s %s: %s in %s s%s" % (
            rank, k + 1, len(cases), valve, procedure_name, row["status"], row["seconds"],
            (" -- " + row["error"]) if row["status"] == FAILED else ""), flush=True)

    finished = time.perf_counter()
    if comm:
        comm.Barrier()
    waited = time.perf_counter() - finished
    merged = time.perf_counter()
    rows = read_rows(args.out)
    mine = [rows.get((os.path.splitext(os.path.basename(c))[0], p)) for c, p in cases]
    ran = [row for row in mine if row is not None and row.get("_run") == run]
    failed = [row for row in mine if row is not None and row.get("status") == FAILED]
    pending = sum(1 for row in mine if row is None)
    if rank == 0:
        path = write_csv(args.out, rows)
        # Independent processes sharing a run (no communicator: a scheduler's array job) end at
        # about the same time: this one may have read the rows just before another wrote its
        # last one, and then replace that one's complete CSV with its own. So it reads again
        # and writes again until what it wrote is all there is; the last process to write a
        # row then always writes a CSV that holds it.
        for _ in range(100):
            latest = read_rows(args.out) if comm is None else rows
            if latest == rows:
                break
            rows = latest
            path = write_csv(args.out, rows)
        merged = time.perf_counter() - merged
        seconds = [float(row["seconds"]) for row in ran]
        timing = ("%.2f s per case (min %.2f, max %.2f)" % (
            sum(seconds) / len(seconds), min(seconds), max(seconds))) if seconds else "no case run"
        print("cohort: %d cases: %d done, %d failed, %d skipped (done before)%s, on %d rank(s) in "
              "%.2f s; %s; metrics in %s" % (
                  len(cases), sum(1 for row in ran if row.get("status") == DONE), len(failed),
                  sum(1 for row in mine if row is not None and row.get("status") == DONE
                      and row.get("_run") != run),
                  (", %d still running elsewhere" % pending) if pending else "", ranks,
                  time.perf_counter() - started, timing, path), flush=True)
        for row in failed:
            print("cohort: failed: %s %s -- %s" % (row["valve"], row["procedure"], row["error"]), flush=True)
        if failed:
            print("cohort: %d of %d cases failed" % (len(failed), len(cases)), flush=True)
    # Where the wall-clock time went on this rank: what no number of ranks divides (start-up,
    # set-up, waiting for the last case elsewhere, the merge) beside the cases themselves.
    print("cohort: [rank %d] timing: start-up %s s (from the process's start; mitralkit import "
          "%.2f s), set-up %.2f s, cases %.2f s (decks %.2f s) + queue %.2f s, waiting at the end "
          "%.2f s%s" % (
              rank, "%.2f" % startup if startup is not None else "?", imported, queued - started,
              busy, decks,
              finished - queued - busy, waited,
              ", merge %.2f s" % merged if rank == 0 else ""), flush=True)
    if comm:
        comm.Barrier()
    return 1 if failed else 0


if __name__ == "__main__":
    try:
        status = main()
    except SystemExit:
        raise
    except Exception:  # an uncaught exception would leave the other ranks waiting forever
        traceback.print_exc()
        sys.stdout.flush()
        os._exit(2)
    sys.stdout.flush()
    sys.stderr.flush()
    if status:
        os._exit(status)
