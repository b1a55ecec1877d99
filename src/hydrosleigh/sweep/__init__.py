"""Parameter sweeps: a grid or a random sample over scenario parameters, to a table of results.

The sweep file (TOML)
---------------------
A base scenario -- the tables of a scenario file written inline, or ``base = "path.toml"``
(relative to the sweep file), or both (inline tables then override the base's keys) -- and a ``[sweep]``
table::

    base = "example.toml"          # optional

    [time]                         # inline tables override / complete the base
    start = -20.0
    stop = 60.0
    samples = 401

    [sweep]
    mode = "grid"                  # "grid" (every combination) or "random" (independent draws)
    samples = 1000                 # random only: the number of cases
    seed = 0                       # random only (default 0)
    chunk_size = 256               # cases per chunk, the unit of work and of resuming (default 256)
    settle_tolerance = 1e-3        # settled: | |P - centre| - radius | <= tolerance * radius (default 1e-3)

    [sweep.parameters]             # quoted dotted keys "table.key" or "table.key[i]" of the scenario
    "shape.blade_angle" = { min = 0.0, max = 1.5, num = 16 }     # grid: linspace; random: uniform
    "body.center_of_mass[0]" = { values = [0.0, 0.25, 0.5] }     # explicit values (grid and random)
    "fluid.density" = { min = 0.1, max = 10.0, num = 5, log = true }  # geometric / log-uniform
    "body.center_of_mass" = { values = [[0.5, 0.3], [0.2, 0.1]] }     # whole arrays as values

A grid runs the cases in the order of ``itertools.product`` over the parameters as written (the last
varies fastest); a random sample draws each parameter independently with ``numpy.random.default_rng(seed)``,
so a sweep file always defines the same cases in the same order.

The table
---------
One row per case, in case order: ``case``; the parameters (array values spread over ``name[i]``
columns); the asymptotic data of :func:`hydrosleigh.batch.asymptotics` (with ``regime`` by name and the
rotations as +1 counterclockwise / -1 clockwise / 0 straight); with initial data the trajectory measures
``max_distance`` (largest distance of the contact point P from its position at ``t = 0`` over the time
grid) and ``settle_time`` (the first grid time from which P stays within ``settle_tolerance * radius``
of the future limit circle, or ``settle_tolerance * max_distance`` when the radius is 0 -- the radius
of eq. (18) and the centres of Theorem 4.2 of [1]; the first grid time for data already on the line of
equilibria; NaN for ``Z = 0`` or when the grid ends before P settles); and ``error``, empty unless that
case's scenario was invalid (its other results are then NaN). CSV, or Parquet for an ``.parquet`` output
(needs pyarrow).

Chunks and resuming
-------------------
Each finished chunk is written atomically (temporary file, then ``os.replace``) to ``OUT.parts/``, next to
a manifest with a fingerprint of the sweep. Rerunning an interrupted sweep computes only the missing
chunks; the output is assembled from the chunk files in case order, so no row is lost or duplicated.
A parts directory of a different sweep is an error, never mixed in, and so is a folder without a valid
manifest (the parts folder is created with its manifest in one rename), a corrupt manifest, and a chunk
whose rows are not exactly its cases. One sweep at a time writes an output: a second one started on the
same ``--out`` while the first runs is refused (a lock the kernel releases when a process dies, so a
killed sweep can always be resumed). After assembly the parts are removed.

Execution
---------
Local processes by default (``concurrent.futures.ProcessPoolExecutor``, ``workers`` of them; one worker
runs in-process), or an existing Dask cluster (``scheduler="tcp://host:8786"``, the optional extra
``[distributed]``). A tqdm progress bar is shown when tqdm is installed. The output path and the connection
to the scheduler are checked before any case is computed; local workers exit as soon as the main process
ends (an error, Ctrl-C, SIGTERM, or SIGKILL).

The keys of the sweep file are those of :data:`hydrosleigh.io.schema.SWEEP_TABLES`. The package's modules:
:mod:`.spec` (the cases), :mod:`.measures` (one chunk's rows), :mod:`.store` (chunk files and manifest),
:mod:`.executors` (where chunks run), :mod:`.progress`, :mod:`.run` (:func:`run_sweep`).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from ..io.sweep_file import Parameter
from ..io.tables import read_table
from .measures import MEASURES, evaluate_chunk
from .run import SweepSummary, run_sweep
from .spec import Sweep, case_mapping, load_sweep, sweep_from_mapping

__all__ = ["MEASURES", "Parameter", "Sweep", "SweepSummary", "case_mapping", "evaluate_chunk", "load_sweep",
           "read_table", "run_sweep", "sweep_from_mapping"]
