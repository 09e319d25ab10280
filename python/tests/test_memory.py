"""Memory of a long sweep: the result arrays and little more.

A sweep's columns are built typed while it runs (8 bytes a number, one
Python str per distinct text) and handed to numpy without a copy, so its
peak memory is about the arrays it returns. Before, a 10^6-point sweep
peaked at 2.3 GB for 0.29 GB of arrays (a Vec of impacts, a Vec of rows,
then 32 bytes and a String per cell): 8x.
"""

import subprocess
import sys
import textwrap


def test_a_long_sweep_peaks_near_the_size_of_its_arrays():
    code = textwrap.dedent("""
        import resource, gwimpact
        vs = gwimpact.velocities(0.05, 1.0, 100000, log=True)
        gwimpact.sweep("smooth", vs[:10], engine="exact")  # the scene's tables, rayon's threads
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        d = gwimpact.sweep("smooth", vs, engine="exact")
        grown = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 - before
        print(grown, sum(a.nbytes for a in d.values()))
    """)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    grown, arrays = map(int, p.stdout.split())
    assert arrays > 25e6  # 37 columns of 10^5 rows
    # the arrays, plus what is fixed (a chunk of 4096 impacts in flight, the
    # interning tables): 1.4x measured at 10^5 points, 1.04x at 10^6; the
    # bound is far below the 8x of building every cell first
    assert grown < 2 * arrays, (grown, arrays)
