"""Design space, operating temperature and tolerances around one spec.

* :mod:`.paths` - dotted spec paths (``actuators.front.gear.ratio``), their units and limits, and
  applying values to a validated spec;
* :mod:`.batch` - every required check of both axles for N spec variants in one batch (engine
  equations per distinct requirement set, the transient model batched over all variants);
* :mod:`.hints` - the single-parameter interval that makes every required check pass;
* :mod:`.explore` - a grid over one or two spec paths (``asc explore``);
* :mod:`.temperature` - the checks at the operating-temperature corners;
* :mod:`.tolerance` - worst-case corners, quasi-random Monte Carlo, Sobol indices, tornado
  (``asc tolerance``; needs scipy, the ``design`` extra).
"""
