"""The design search of ``hydsize size --verify`` (docs/verify.md).

Layer: above :mod:`hydsize.design`, :mod:`hydsize.catalog`, :mod:`hydsize.io` and
:mod:`hydsize.batch`; below :mod:`hydsize.report` and :mod:`hydsize.workflows`.  Modules::

    build        a design from requirements: size, select, assemble (hydsize size)
    controller   gain rule and the bracket-and-bisect search of K_P by simulation
    candidates   candidate designs per role, near misses, pruning
    objective    ranking of verified designs (power | margin | size)
    robustness   runs over the [tolerances] box, pass rate and worst case
    verify       the search itself: verify_designs -> SearchResult
    record       the design file's [verification] table and check --verify

Its results are drawn by :mod:`hydsize.report.search`.

Public API::

    from hydsize.search.verify import verify_designs, SearchResult, DesignOutcome
"""
