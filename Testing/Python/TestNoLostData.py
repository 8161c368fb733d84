"""The deck writer never loses a user's file. On a full disk the write fails part-way; in a
folder that takes no new file it fails before the first byte. Either way the writer reports an
error naming the deck and the reason, an existing deck is untouched and no temporary file is
left behind.

Both failures are made for real wherever the test runs, as root or not:
- full disk: a 256 KiB tmpfs where one can be mounted (root with mount rights); elsewhere a
  file-size limit of 256 KiB on this process (RLIMIT_FSIZE, which binds root too), so that the
  write of the deck (about 760 kB) fails part-way with EFBIG, the same path as ENOSPC;
- read-only folder: that tmpfs remounted read-only; elsewhere, without root, a folder without
  write permission; elsewhere (root, which ignores permissions, and no mount) the deck's folder
  is a regular file, below which no one can create a file (ENOTDIR): no deck can exist there,
  so the file standing in for the folder is what must survive.
Each case prints which way it was made.
"""
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check

PRECIOUS = "precious\n"
LIMIT = 256 * 1024


def mount(folder, options):
    """Mounts a tmpfs on `folder`; False where that is not allowed, or when MITRALKIT_NO_MOUNT
    is set (ctest's pvpython.NoLostDataNoMount runs the ways without mounting that way)."""
    if os.environ.get("MITRALKIT_NO_MOUNT"):
        return False
    return subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", folder],
                          capture_output=True).returncode == 0


def write_precious(path):
    with open(path, "w") as handle:
        handle.write(PRECIOUS)


def expect_failed_write(case, valve, deck, reasons, survivor, folder):
    """Writes `deck` expecting a failure for one of `reasons` (strerror texts); `survivor` must
    keep its text and `folder` must hold what it held before."""
    from paraview.simple import Delete
    before = sorted(os.listdir(folder))
    writer = AbaqusWriter(Input=valve, FileName=deck)  # noqa: F821 (from the plugin)
    code, error = mitraltest.write_catching_errors(writer)
    Delete(writer)
    check(code != 0, "%s: the writer reported no failure" % case)
    check("Cannot write the deck" in error and deck in error,
          "%s: the error does not name the deck: %r" % (case, error))
    check(any(reason in error for reason in reasons),
          "%s: the error does not give the reason (%s): %r" % (case, " or ".join(reasons), error))
    with open(survivor) as handle:
        check(handle.read() == PRECIOUS, "%s: %s was damaged" % (case, survivor))
    after = sorted(os.listdir(folder))
    check(after == before, "%s: files left behind: %s" % (case, sorted(set(after) - set(before))))
    print("%s: the write failed (%s) and %s survived" % (case, error.strip().rsplit(": ", 1)[-1], survivor))


def full_disk(valve, base):
    case = "full disk"
    folder = os.path.join(base, "full_disk")
    os.mkdir(folder)
    if mount(folder, "size=%d" % LIMIT):
        try:
            deck = os.path.join(folder, "valve.inp")
            write_precious(deck)
            print("%s: a %d KiB tmpfs" % (case, LIMIT // 1024))
            expect_failed_write(case, valve, deck, ["No space left on device"], deck, folder)
        finally:
            subprocess.run(["umount", folder])
        return
    deck = os.path.join(folder, "valve.inp")
    write_precious(deck)
    print("%s: no tmpfs can be mounted here; a file-size limit of %d KiB instead" % (case, LIMIT // 1024))
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    previous = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of the signal
    resource.setrlimit(resource.RLIMIT_FSIZE, (LIMIT, hard))
    try:
        expect_failed_write(case, valve, deck, ["File too large"], deck, folder)
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
        signal.signal(signal.SIGXFSZ, previous)


def read_only_folder(valve, base):
    case = "read-only folder"
    folder = os.path.join(base, "read_only")
    os.mkdir(folder)
    if mount(folder, "size=%d" % LIMIT):
        try:
            deck = os.path.join(folder, "valve.inp")
            write_precious(deck)
            check(subprocess.run(["mount", "-o", "remount,ro", folder]).returncode == 0, "remount ro")
            print("%s: a tmpfs remounted read-only" % case)
            expect_failed_write(case, valve, deck, ["Read-only file system"], deck, folder)
        finally:
            subprocess.run(["umount", folder])
        return
    if os.geteuid() != 0:
        deck = os.path.join(folder, "valve.inp")
        write_precious(deck)
        os.chmod(folder, 0o555)
        try:
            print("%s: no tmpfs can be mounted here; a folder without write permission" % case)
            expect_failed_write(case, valve, deck, ["Permission denied"], deck, folder)
        finally:
            os.chmod(folder, 0o755)
        return
    stand_in = os.path.join(folder, "decks")
    write_precious(stand_in)
    print("%s: no tmpfs can be mounted here and root ignores permissions; the deck's folder is "
          "a regular file" % case)
    expect_failed_write(case, valve, os.path.join(stand_in, "valve.inp"), ["Not a directory"],
                        stand_in, folder)


def main():
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader
    valve = ChordaeGenerator(Input=PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("normal_valve")])))  # noqa: F821
    valve.UpdatePipeline()
    base = tempfile.mkdtemp(prefix="mitralkit-lostdata-")
    try:
        full_disk(valve, base)
        read_only_folder(valve, base)
    finally:
        shutil.rmtree(base, ignore_errors=True)


mitraltest.run(main)
