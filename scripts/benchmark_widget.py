"""A resection-box drag as a pvpython user (or the GUI's box widget) makes it: the box moves, and
ResectionClip then ChordaeGenerator re-execute; the median over the moves, timed.

    pvpython scripts/benchmark_widget.py PLUGIN CLOUD.csv [MOVES]
PLUGIN is the built plugin (build/lib/paraview-X.Y/plugins/MitralKit/MitralKit.so). Prints one
line: the median milliseconds per move, then the number of moves.
"""
import os
import statistics
import sys
import time

from paraview.simple import CSVReader, LoadPlugin


def main():
    plugin, cloud = sys.argv[1], sys.argv[2]
    moves = int(sys.argv[3]) if len(sys.argv) > 3 else 51
    LoadPlugin(os.path.abspath(plugin), remote=False, ns=globals())
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[os.path.abspath(cloud)]))  # noqa: F821
    clip = ResectionClip(Input=leaflet)  # noqa: F821  (the default box, on P2 of the sample)
    valve = ChordaeGenerator(Input=clip)  # noqa: F821
    valve.UpdatePipeline()
    removed = clip.GetDataInformation().GetFieldDataInformation().GetArrayInformation("RemovedArea")
    if removed is None or removed.GetComponentRange(0)[0] <= 0.0:
        raise SystemExit("the box removes no tissue from %s" % cloud)
    centre = list(clip.BoxCenter)
    times = []
    for move in range(moves):
        # A drag of up to 0.5 mm along the box's own y axis, the widget's small steps.
        clip.BoxCenter = [centre[0], centre[1] + 0.01 * (move % 50 + 1), centre[2]]
        started = time.perf_counter()
        valve.UpdatePipeline()
        times.append(time.perf_counter() - started)
    print("%.2f %d" % (1e3 * statistics.median(times), moves))


main()
