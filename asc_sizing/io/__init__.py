"""The gates every run's files pass through, at the ground floor of the package.

* :mod:`~asc_sizing.io.inputs`: every file or directory a command reads (regular files or ``-``
  only, size caps, each input recorded);
* :mod:`~asc_sizing.io.outputs`: every file a command writes (atomic, modes kept, links written
  through, never over an input, no two outputs of a run with one name); standard library only;
* :mod:`~asc_sizing.io.columns`: the checks of data columns (dtypes, units, timestamps,
  non-finite samples, plausible ranges);
* :mod:`~asc_sizing.io.work`: the work estimate of a data-sized run and its caps;
* :mod:`~asc_sizing.io.problems`: :class:`~asc_sizing.io.problems.Problem` and
  :class:`~asc_sizing.io.problems.InputError`, what bad input raises.

docs/inputs-and-outputs.md states the rules and the caps.
"""
