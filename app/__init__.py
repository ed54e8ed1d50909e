"""emogait's UI and study layer: the CLI, the Viser studio, the study server and the analysis.

Importing :mod:`app` is cheap and never imports viser; the studio modules import it themselves.
"""
