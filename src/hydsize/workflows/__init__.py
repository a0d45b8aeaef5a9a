"""The application layer: one function per job, called alike by the command line and the API.

Each module is one job::

    size      size the system and select its parts                     hydsize size
    verify    the design search: gain design, simulation, ranking      hydsize size --verify
    check     re-check a design's parts (and its stored verification)  hydsize check
    simulate  one simulation (scenario, events), or the environment envelope
                                                                       hydsize simulate
    assumptions  the assumption ledger of a simulation: which verdict rests on which
              assumed number                                 hydsize simulate --assumptions
    analyze   linearisation at the hold equilibrium                    hydsize analyze
    sweep     many simulations with parameters varied                  hydsize sweep
    report    the calculation sheet (HTML or Markdown)                 hydsize report
    export    the design as a Hopsan model (.hmf)                      hydsize export
    catalog   the catalogues' parts                                    hydsize catalog
    inputs    what the jobs take: requirements and designs, from a file, an example or memory
    values    people's values (``"12 s"``, a pint quantity, an SI float) → SI, option ranges

Conventions, the same in every job:

* ``job(INPUT, OPTIONS, *, observers) -> RESULT``: the input is a typed object (a
  :class:`~hydsize.workflows.inputs.RequirementsFile` or a
  :class:`~hydsize.io.design_file.LoadedDesign`); the options a frozen dataclass of SI
  floats, enums and paths (``SimulateOptions(duration=12.0)``); observers are callbacks
  (progress, each finished run, a warning) that change nothing; the result an object with
  ``passed``, ``unknown`` and ``accepted`` — the one verdict
  (:func:`hydsize.checks.verdict`): ``passed`` and, under ``strict``, nothing unknown (and
  no flip of the assumption ledger); what the command line shows, the JSON ``"passed"``
  and the exit status 0 — and ``to_json()`` (what ``--json`` prints).
* Every domain check is made here, so the command line and the API refuse the same input
  with the same message.  Messages name library keys — a file's key, or the name of an
  option field (``duration``, ``scheduler``); prose names other options in backquotes
  (`` `out` ``).  The command line shows its option names instead
  (:func:`hydsize.errors.renamed_message`).
* Files are written through :mod:`hydsize.io` (atomically; nothing on bad input: every
  check comes before the first byte), figures and sheets are drawn by
  :mod:`hydsize.report`; a job prints nothing and returns data.
* A job imports what it needs when it runs, so ``hydsize --help`` and ``import hydsize``
  stay cheap.

Extension points: a new option is a field of the job's options dataclass, checked in the
job (``SimulateOptions.assumptions``, ``CheckOptions.assumptions``,
``ReportOptions.assumptions``); a new kind of run of a design is a new module here that
starts from :func:`hydsize.workflows.simulate.prepare` (the checked circuit, scenario and
limits of a simulation: :mod:`~hydsize.workflows.assumptions`) or from the design alone
(:mod:`~hydsize.workflows.export`), and returns its own result object.

Layer: above :mod:`hydsize.report` (which draws the results of the layers below it) and
everything else; below :mod:`hydsize.api` and :mod:`hydsize.cli`.
"""
