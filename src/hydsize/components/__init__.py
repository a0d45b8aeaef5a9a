"""Physics of each circuit component (docs/model.md §3): frozen parameter dataclasses + pure functions.

Every function takes and returns plain SI floats (pressures gauge unless a name says
``_abs``).  The scalar functions are marked ``@kernel`` (:mod:`hydsize.components._kernel`) and
stay Python functions; the simulation layer compiles copies of them with numba for the
right-hand side (:mod:`hydsize.simulation.runtime`).
Nothing here imports pint, rich or typer, or touches a file.
"""
