"""The numerical procedures that experiments share: each a module, below the experiments.

- :mod:`~evs.analysis.procedures.maps`: the discrete maps of Fig. 3(b)-(d) and S5 (the grid,
  the maps, their resumable results); :mod:`~evs.analysis.procedures.map_points`: one point's
  method.
- :mod:`~evs.analysis.procedures.discrete_soliton`: the chain driven by the continuum soliton
  and fitted (Fig. 3(a)).
- :mod:`~evs.analysis.procedures.impacts`: a shipped scene with an impact (u_max, v_max); one
  row's u_j(t).
- :mod:`~evs.analysis.procedures.strip_wave`: the free 6-row strip's pulse: launch, cut,
  relaunch; the travelling-wave residual.
- :mod:`~evs.analysis.procedures.collisions`: head-on collisions of two pulses, each measured
  against the same pulse alone.

A procedure imports the models through their public API only, and nothing of
:mod:`evs.analysis.experiments` or above (``tests/system/test_architecture.py``). Each has a
``VERSION``, an int bumped by hand when a change to it changes its results: a result it keeps
is keyed by its inputs and the VERSIONs, with the code digest stored as a second check
(:mod:`evs.analysis.cache`, "Procedures' results").
"""
