"""SaveData as a pvpython user calls it: the deck of a leaflet with chordae, timed.

    pvpython scripts/benchmark_savedata.py PLUGIN CLOUD.csv AROUND DOWN OUT.inp [REPEATS]
PLUGIN is the built plugin (build/lib/paraview-X.Y/plugins/MitralKit/MitralKit.so). Prints one line: seconds (median), megabytes, MB/s, elements.
"""
import os
import statistics
import sys
import time

from paraview.simple import CSVReader, LoadPlugin, SaveData


def main():
    plugin, cloud, out = sys.argv[1], sys.argv[2], sys.argv[5]
    around, down = int(sys.argv[3]), int(sys.argv[4])
    repeats = int(sys.argv[6]) if len(sys.argv) > 6 else 3
    LoadPlugin(os.path.abspath(plugin), remote=False, ns=globals())
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[os.path.abspath(cloud)]),  # noqa: F821
                                  CircumferentialResolution=around, RadialResolution=down)
    valve = ChordaeGenerator(Input=leaflet)  # noqa: F821
    valve.UpdatePipeline()
    elements = valve.GetDataInformation().GetNumberOfCells()
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        SaveData(out, proxy=valve)
        times.append(time.perf_counter() - started)
    seconds = statistics.median(times)
    megabytes = os.path.getsize(out) / 1e6
    print("%.3f %.2f %.1f %d" % (seconds, megabytes, megabytes / seconds, elements))


main()
