"""texgl's autograder: a pytest plugin (`autograder.plugin`), a sandboxed worker for the student's hooks
(`sandbox.py` runs `worker.py`), image comparison (`compare.py`), probe verdicts (`expect.py`), reports
(`report.py`) and reference images (`references.py`). `texgl grade` and `texgl references` drive it.

Nothing here is imported by the worker except `autograder.protocol` and `autograder.worker`.
"""
