"""Test-session set-up.

The component kernels are plain Python functions (``@kernel`` only marks them); the
simulator's compiled copies come from :mod:`hydsize.simulation.runtime`.  Component tests
call the Python functions; tests/test_runtime.py checks that the compiled copies give the
same floats, and tests/test_compiled_ahead.py that the ahead-of-time module and the JIT do.
"""
