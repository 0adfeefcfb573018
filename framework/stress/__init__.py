"""`texgl stress`: every solution hook on the GL device against its float64 oracle, on adversarial inputs.

cases.py builds the inputs per hook (each group inside the hook's stated contract), measure.py runs them through
the Prober and measures the error, NaN/Inf and out-of-range results, table.py prints them, command.py is the CLI.
"""
